// The catalog of diagnostic codes: every code ltlc reports, in one table,
// read by frontend/diagnostic_codes.h (this file is included several times
// with different definitions of LTLC_DIAGNOSTIC, so it has no include guard).
// One entry per code:
//
//   LTLC_DIAGNOSTIC(identifier, "code", Severity, "docs/FILE.md#anchor", Coverage, "summary")
//
// * identifier: the code with '-' written '_' (ltlc::diag::identifier);
// * Severity: Error or Warning, the severity it is reported with;
// * the doc anchor: the section of docs/ that documents the code (its table
//   row names the code in backticks);
// * Coverage: Golden (a golden test under tests/golden shows it), UnitTest
//   (only the library API can produce it; a unit test does), or Unreachable
//   (no test input produces it: a safety net behind another check, a limit
//   that running time reaches first, or a failure of a package ltlc uses);
// * summary: one line.
//
// The DiagnosticCatalog tests check all of this against docs/ and tests/.
// Adding a code is one line here, one table row in its doc section and a
// golden test.  Keep the lines in the order of the doc sections.

// ---- docs/cli.md, "Formulas"
LTLC_DIAGNOSTIC(empty_formula, "empty-formula", Error, "docs/cli.md#formulas", Golden,
                "nothing to parse, or nothing after 'formula' in a spec")
LTLC_DIAGNOSTIC(unbalanced_paren, "unbalanced-paren", Error, "docs/cli.md#formulas", Golden,
                "a '(' without ')' or a stray ')'")
LTLC_DIAGNOSTIC(missing_operand, "missing-operand", Error, "docs/cli.md#formulas", Golden,
                "an operator without its operand")
LTLC_DIAGNOSTIC(unexpected_token, "unexpected-token", Error, "docs/cli.md#formulas", Golden,
                "a token the grammar does not allow here")
LTLC_DIAGNOSTIC(bad_token, "bad-token", Error, "docs/cli.md#formulas", Golden,
                "a character that is not LTL, or a bad quoted name")
LTLC_DIAGNOSTIC(nesting_too_deep, "nesting-too-deep", Error, "docs/cli.md#formulas", Golden,
                "a formula or observer nested deeper than the limit")
LTLC_DIAGNOSTIC(bad_bound, "bad-bound", Error, "docs/cli.md#formulas", Golden,
                "a malformed X[n], F[n..m] or G[n..m] bound")
LTLC_DIAGNOSTIC(bound_too_large, "bound-too-large", Error, "docs/cli.md#formulas", Golden,
                "a bound of X[n], F[n..m] or G[n..m] above 254")
LTLC_DIAGNOSTIC(formula_too_large, "formula-too-large", Error, "docs/cli.md#formulas", Golden,
                "a bounded operator whose expansion is too large")

// ---- docs/cli.md, "Spec syntax"
LTLC_DIAGNOSTIC(unknown_keyword, "unknown-keyword", Error, "docs/cli.md#spec-syntax", Golden,
                "unknown declaration, property, navigation kind or observer quantity")
LTLC_DIAGNOSTIC(bad_character, "bad-character", Error, "docs/cli.md#spec-syntax", Golden,
                "a character that cannot start a token")
LTLC_DIAGNOSTIC(unexpected_indentation, "unexpected-indentation", Error, "docs/cli.md#spec-syntax",
                Golden, "the first declaration is indented")
LTLC_DIAGNOSTIC(non_finite_number, "non-finite-number", Error, "docs/cli.md#spec-syntax", Golden,
                "nan, inf, or a literal that overflows a double")
LTLC_DIAGNOSTIC(duplicate_declaration, "duplicate-declaration", Error, "docs/cli.md#spec-syntax",
                Golden, "a second task, workspace, simulation or formula declaration")
LTLC_DIAGNOSTIC(duplicate_property, "duplicate-property", Error, "docs/cli.md#spec-syntax", Golden,
                "a property given twice in one declaration")
LTLC_DIAGNOSTIC(missing_property, "missing-property", Error, "docs/cli.md#spec-syntax", Golden,
                "a required property of a declaration is missing")
LTLC_DIAGNOSTIC(missing_section, "missing-section", Error, "docs/cli.md#spec-syntax", Golden,
                "no task, workspace, robot or formula declaration")
LTLC_DIAGNOSTIC(matrix_size, "matrix-size", Error, "docs/cli.md#spec-syntax", Golden,
                "a matrix or vector of the wrong size")
LTLC_DIAGNOSTIC(mixed_law_forms, "mixed-law-forms", Error, "docs/cli.md#spec-syntax", Golden,
                "a controller with both matrices and equations")
LTLC_DIAGNOSTIC(equation_without_coordinate, "equation-without-coordinate", Error,
                "docs/cli.md#spec-syntax", Golden,
                "an equation whose left side does not start with the coordinate it drives")
LTLC_DIAGNOSTIC(constant_observer, "constant-observer", Error, "docs/cli.md#spec-syntax", Golden,
                "a comparison with no observer quantity")
LTLC_DIAGNOSTIC(too_many_robots, "too-many-robots", Error, "docs/cli.md#spec-syntax", Golden,
                "more robots than the limit")

// ---- docs/cli.md, "Spec semantics"
LTLC_DIAGNOSTIC(duplicate_robot, "duplicate-robot", Error, "docs/cli.md#spec-semantics", Golden,
                "two robots with one name, or a robot listed twice in 'moves'")
LTLC_DIAGNOSTIC(duplicate_predicate, "duplicate-predicate", Error, "docs/cli.md#spec-semantics",
                Golden, "a predicate declared twice")
LTLC_DIAGNOSTIC(bad_predicate_name, "bad-predicate-name", Error, "docs/cli.md#spec-semantics",
                Golden, "a predicate name that reads as an LTL operator")
LTLC_DIAGNOSTIC(undeclared_predicate, "undeclared-predicate", Error, "docs/cli.md#spec-semantics",
                Golden, "a proposition of the formula, or a timer, with no declaration")
LTLC_DIAGNOSTIC(unused_predicate, "unused-predicate", Warning, "docs/cli.md#spec-semantics", Golden,
                "a controller or observation predicate the formula does not use")
LTLC_DIAGNOSTIC(missing_global, "missing-global", Error, "docs/cli.md#spec-semantics", Golden,
                "no global predicate")
LTLC_DIAGNOSTIC(multiple_globals, "multiple-globals", Error, "docs/cli.md#spec-semantics", Golden,
                "more than one global predicate")
LTLC_DIAGNOSTIC(negated_global, "negated-global", Error, "docs/cli.md#spec-semantics", Golden,
                "the global predicate occurs negated in the formula")
LTLC_DIAGNOSTIC(missing_law, "missing-law", Error, "docs/cli.md#spec-semantics", Golden,
                "a controller without a complete control law")
LTLC_DIAGNOSTIC(law_moves_unlisted_robot, "law-moves-unlisted-robot", Error,
                "docs/cli.md#spec-semantics", Golden, "a law drives a robot that is not in 'moves'")
LTLC_DIAGNOSTIC(duplicate_equation, "duplicate-equation", Error, "docs/cli.md#spec-semantics",
                Golden, "two equations drive the same coordinate")
LTLC_DIAGNOSTIC(negative_diagonal, "negative-diagonal", Warning, "docs/cli.md#spec-semantics",
                Golden, "a law pushes its driven coordinate away from the zero set")
LTLC_DIAGNOSTIC(zero_diagonal, "zero-diagonal", Warning, "docs/cli.md#spec-semantics", Golden,
                "a law's driven coordinate does not enter its own row")
LTLC_DIAGNOSTIC(undeclared_robot, "undeclared-robot", Error, "docs/cli.md#spec-semantics", Golden,
                "a reference to an unknown robot")
LTLC_DIAGNOSTIC(degenerate_distance, "degenerate-distance", Error, "docs/cli.md#spec-semantics",
                Golden, "dist(R, R)")
LTLC_DIAGNOSTIC(timer_not_controller, "timer-not-controller", Error, "docs/cli.md#spec-semantics",
                Golden, "timer(p) where p is not a controller predicate")
LTLC_DIAGNOSTIC(missing_observer, "missing-observer", Error, "docs/cli.md#spec-semantics", Golden,
                "an observation predicate without an observer")
LTLC_DIAGNOSTIC(invalid_observer, "invalid-observer", Error, "docs/cli.md#spec-semantics", Golden,
                "an and/or with fewer than two operands")
LTLC_DIAGNOSTIC(outside_workspace, "outside-workspace", Error, "docs/cli.md#spec-semantics", Golden,
                "a robot's start or goal disk leaves the workspace")
LTLC_DIAGNOSTIC(robots_overlap, "robots-overlap", Error, "docs/cli.md#spec-semantics", Golden,
                "two robots overlap at their starts or at their goals")
LTLC_DIAGNOSTIC(invalid_radius, "invalid-radius", Error, "docs/cli.md#spec-semantics", Golden,
                "a robot, obstacle, region or workspace radius that is not positive")
LTLC_DIAGNOSTIC(assume_global, "assume-global", Error, "docs/cli.md#spec-semantics", Golden,
                "an assumption about the global predicate, which always holds")
LTLC_DIAGNOSTIC(invalid_parameter, "invalid-parameter", Error, "docs/cli.md#spec-semantics", Golden,
                "a parameter outside its range")
LTLC_DIAGNOSTIC(invalid_workspace, "invalid-workspace", Error, "docs/cli.md#spec-semantics", Golden,
                "a rectangle workspace with x1 <= x0 or y1 <= y0")
LTLC_DIAGNOSTIC(duplicate_name, "duplicate-name", Error, "docs/cli.md#spec-semantics", Golden,
                "two obstacles or regions with one name, or a region named like a robot")
LTLC_DIAGNOSTIC(obstacle_outside_workspace, "obstacle-outside-workspace", Error,
                "docs/cli.md#spec-semantics", Golden,
                "an obstacle that is not strictly inside the workspace")
LTLC_DIAGNOSTIC(obstacles_overlap, "obstacles-overlap", Error, "docs/cli.md#spec-semantics", Golden,
                "two obstacles that overlap or touch")
LTLC_DIAGNOSTIC(robot_in_obstacle, "robot-in-obstacle", Error, "docs/cli.md#spec-semantics", Golden,
                "a robot's start or goal overlaps an obstacle")
LTLC_DIAGNOSTIC(narrow_passage, "narrow-passage", Warning, "docs/cli.md#spec-semantics", Golden,
                "a gap between obstacles, or an obstacle and the boundary, narrower than a robot")
LTLC_DIAGNOSTIC(unknown_region, "unknown-region", Error, "docs/cli.md#spec-semantics", Golden,
                "in(R, NAME), dist(R, NAME) or centre_x(NAME) naming no region")
LTLC_DIAGNOSTIC(region_too_few_vertices, "region-too-few-vertices", Error,
                "docs/cli.md#spec-semantics", Golden, "a polygon region with fewer than 3 vertices")
LTLC_DIAGNOSTIC(region_zero_area, "region-zero-area", Error, "docs/cli.md#spec-semantics", Golden,
                "a polygon region whose vertices are collinear")
LTLC_DIAGNOSTIC(region_self_intersecting, "region-self-intersecting", Error,
                "docs/cli.md#spec-semantics", Golden,
                "a polygon region whose edges cross or touch, or with a repeated vertex")
LTLC_DIAGNOSTIC(region_outside_workspace, "region-outside-workspace", Error,
                "docs/cli.md#spec-semantics", Golden, "a region not contained in the workspace")
LTLC_DIAGNOSTIC(unicycle_attribute, "unicycle-attribute", Error, "docs/cli.md#spec-semantics",
                Golden, "heading, offset or a limit on a robot without 'dynamics unicycle'")
LTLC_DIAGNOSTIC(invalid_offset, "invalid-offset", Error, "docs/cli.md#spec-semantics", Golden,
                "a unicycle's off-axis offset that is not positive")
LTLC_DIAGNOSTIC(invalid_limit, "invalid-limit", Error, "docs/cli.md#spec-semantics", Golden,
                "a unicycle's max_speed or max_turn_rate that is not positive")
LTLC_DIAGNOSTIC(offset_too_large, "offset-too-large", Error, "docs/cli.md#spec-semantics", Golden,
                "the disk of radius r + offset around a unicycle's off-axis point is not free")

// ---- docs/cli.md, "Input and command line"
LTLC_DIAGNOSTIC(json_syntax, "json-syntax", Error, "docs/cli.md#input-and-command-line", Golden,
                "the input is not JSON")
LTLC_DIAGNOSTIC(json_schema, "json-schema", Error, "docs/cli.md#input-and-command-line", Golden,
                "a JSON spec with a wrong, missing or mistyped field")
LTLC_DIAGNOSTIC(io_error, "io-error", Error, "docs/cli.md#input-and-command-line", Golden,
                "a file cannot be read")
LTLC_DIAGNOSTIC(usage, "usage", Error, "docs/cli.md#input-and-command-line", Golden,
                "a wrong combination of arguments")
LTLC_DIAGNOSTIC(bad_override, "bad-override", Error, "docs/cli.md#input-and-command-line", Golden,
                "a --set key or value that is not accepted")
LTLC_DIAGNOSTIC(timeout, "timeout", Error, "docs/cli.md#input-and-command-line", Golden,
                "the command ran longer than --timeout")
LTLC_DIAGNOSTIC(interrupted, "interrupted", Error, "docs/cli.md#input-and-command-line", Golden,
                "the command was stopped by SIGINT or SIGTERM")

// ---- docs/cli.md, "Automata and words"
LTLC_DIAGNOSTIC(hoa_syntax, "hoa-syntax", Error, "docs/cli.md#automata-and-words", Golden,
                "malformed HOA")
LTLC_DIAGNOSTIC(hoa_bad_version, "hoa-bad-version", Error, "docs/cli.md#automata-and-words", Golden,
                "a HOA version other than v1")
LTLC_DIAGNOSTIC(hoa_duplicate_header, "hoa-duplicate-header", Error,
                "docs/cli.md#automata-and-words", Golden, "a HOA header item given twice")
LTLC_DIAGNOSTIC(hoa_unknown_header, "hoa-unknown-header", Error, "docs/cli.md#automata-and-words",
                Golden, "an unknown HOA header item that starts with an uppercase letter")
LTLC_DIAGNOSTIC(hoa_bad_ap, "hoa-bad-ap", Error, "docs/cli.md#automata-and-words", Golden,
                "a reference to an undeclared atomic proposition")
LTLC_DIAGNOSTIC(hoa_bad_alias, "hoa-bad-alias", Error, "docs/cli.md#automata-and-words", Golden,
                "a reference to an undefined alias")
LTLC_DIAGNOSTIC(hoa_bad_state, "hoa-bad-state", Error, "docs/cli.md#automata-and-words", Golden,
                "a state number outside the declared states")
LTLC_DIAGNOSTIC(hoa_duplicate_state, "hoa-duplicate-state", Error, "docs/cli.md#automata-and-words",
                Golden, "a state defined twice")
LTLC_DIAGNOSTIC(hoa_bad_acc_set, "hoa-bad-acc-set", Error, "docs/cli.md#automata-and-words", Golden,
                "an acceptance set outside the declared ones")
LTLC_DIAGNOSTIC(hoa_missing_acceptance, "hoa-missing-acceptance", Error,
                "docs/cli.md#automata-and-words", Golden, "a HOA automaton without Acceptance")
LTLC_DIAGNOSTIC(hoa_implicit_labels, "hoa-implicit-labels", Error, "docs/cli.md#automata-and-words",
                Golden, "implicit labels with the wrong number of edges")
LTLC_DIAGNOSTIC(hoa_mixed_labels, "hoa-mixed-labels", Error, "docs/cli.md#automata-and-words",
                Golden, "labels on both a state and its edges")
LTLC_DIAGNOSTIC(hoa_acc_name_mismatch, "hoa-acc-name-mismatch", Warning,
                "docs/cli.md#automata-and-words", Golden,
                "acc-name disagrees with the Acceptance condition")
LTLC_DIAGNOSTIC(hoa_property_mismatch, "hoa-property-mismatch", Warning,
                "docs/cli.md#automata-and-words", Golden,
                "a declared property that the automaton does not have")
LTLC_DIAGNOSTIC(hoa_aborted, "hoa-aborted", Warning, "docs/cli.md#automata-and-words", Golden,
                "an automaton ended by --ABORT-- is dropped")
LTLC_DIAGNOSTIC(unsupported_acceptance, "unsupported-acceptance", Error,
                "docs/cli.md#automata-and-words", Golden,
                "an acceptance condition that is not generalized Büchi")
LTLC_DIAGNOSTIC(unsupported_alternation, "unsupported-alternation", Error,
                "docs/cli.md#automata-and-words", Golden, "universal branching in HOA")
LTLC_DIAGNOSTIC(word_syntax, "word-syntax", Error, "docs/cli.md#automata-and-words", Golden,
                "a malformed lasso word")
LTLC_DIAGNOSTIC(word_missing_cycle, "word-missing-cycle", Error, "docs/cli.md#automata-and-words",
                Golden, "a lasso word without cycle{...}")
LTLC_DIAGNOSTIC(word_empty_cycle, "word-empty-cycle", Error, "docs/cli.md#automata-and-words",
                Golden, "a lasso word with an empty cycle")
LTLC_DIAGNOSTIC(word_empty_letter, "word-empty-letter", Error, "docs/cli.md#automata-and-words",
                Golden, "an empty letter in a lasso word")
LTLC_DIAGNOSTIC(word_temporal_letter, "word-temporal-letter", Error,
                "docs/cli.md#automata-and-words", Golden,
                "a letter of a lasso word that is not a Boolean formula")
LTLC_DIAGNOSTIC(too_many_states, "too-many-states", Error, "docs/cli.md#automata-and-words", Golden,
                "a translation beyond --max-states")
LTLC_DIAGNOSTIC(too_many_acceptance_sets, "too-many-acceptance-sets", Error,
                "docs/cli.md#automata-and-words", Unreachable, "more than 32 eventualities")
LTLC_DIAGNOSTIC(no_deterministic_automaton, "no-deterministic-automaton", Warning,
                "docs/cli.md#automata-and-words", Golden,
                "translate --deterministic found no deterministic automaton")
LTLC_DIAGNOSTIC(translation_failed, "translation-failed", Error, "docs/cli.md#automata-and-words",
                Unreachable,
                "the task formula could not be translated, for a reason without its own code")

// ---- docs/cli.md, "Compile and simulate"
LTLC_DIAGNOSTIC(formation_inconsistent, "formation-inconsistent", Error,
                "docs/cli.md#compile-and-simulate", Golden,
                "a controller's zero set Ax + B = 0 is empty")
LTLC_DIAGNOSTIC(formation_underdetermined, "formation-underdetermined", Warning,
                "docs/cli.md#compile-and-simulate", Golden,
                "a controller's zero set has more freedom than a translation")
LTLC_DIAGNOSTIC(formation_overlap, "formation-overlap", Warning, "docs/cli.md#compile-and-simulate",
                Golden,
                "a controller's zero set puts two robots closer than the sum of their radii")
LTLC_DIAGNOSTIC(synthesis_limit, "synthesis-limit", Error, "docs/cli.md#compile-and-simulate",
                Golden,
                "more than 64 observations or controllers, or a state reads more observations than "
                "the Δ table can enumerate")
LTLC_DIAGNOSTIC(deterministic_budget_exceeded, "deterministic-budget-exceeded", Error,
                "docs/cli.md#compile-and-simulate", Golden,
                "the chosen-edge game is lost and the deterministic automaton is over budget")
LTLC_DIAGNOSTIC(chosen_edge_incomplete, "chosen-edge-incomplete", Warning,
                "docs/cli.md#compile-and-simulate", UnitTest,
                "the chosen-edge game is lost and no deterministic automaton can decide it")
LTLC_DIAGNOSTIC(bdd_error, "bdd-error", Error, "docs/cli.md#compile-and-simulate", Unreachable,
                "the BDD package failed (out of memory)")
LTLC_DIAGNOSTIC(simulation_failed, "simulation-failed", Error, "docs/cli.md#compile-and-simulate",
                Golden, "the closed loop stopped on a collision, an infeasible state or a NaN")
LTLC_DIAGNOSTIC(controller_never_activated, "controller-never-activated", Warning,
                "docs/cli.md#compile-and-simulate", Golden, "Δ never turns a controller on")
LTLC_DIAGNOSTIC(observation_never_read, "observation-never-read", Warning,
                "docs/cli.md#compile-and-simulate", Golden, "no kept state reads an observation")
LTLC_DIAGNOSTIC(state_unreachable, "state-unreachable", Warning, "docs/cli.md#compile-and-simulate",
                UnitTest, "a state of the automaton is unreachable from its initial states")
LTLC_DIAGNOSTIC(state_unreachable_under_delta, "state-unreachable-under-delta", Warning,
                "docs/cli.md#compile-and-simulate", Golden,
                "a kept state is never entered when Δ drives")
LTLC_DIAGNOSTIC(delta_non_accepting_cycle, "delta-non-accepting-cycle", Warning,
                "docs/cli.md#compile-and-simulate", Golden,
                "paper mode: Δ can run forever without an acceptance set")
LTLC_DIAGNOSTIC(assumptions_ignored, "assumptions-ignored", Warning,
                "docs/cli.md#compile-and-simulate", Golden,
                "paper mode does not use the spec's assumptions")
LTLC_DIAGNOSTIC(assume_no_deterministic_automaton, "assume-no-deterministic-automaton", Error,
                "docs/cli.md#compile-and-simulate", Golden,
                "an assumption conjunct without a deterministic automaton")
LTLC_DIAGNOSTIC(assume_unknown_predicate, "assume-unknown-predicate", Error,
                "docs/cli.md#compile-and-simulate", UnitTest,
                "an assumption (given to the library) over a proposition the task lacks")
LTLC_DIAGNOSTIC(assume_too_large, "assume-too-large", Error, "docs/cli.md#compile-and-simulate",
                Unreachable, "an assumption conjunct needs more automaton states than allowed")

// ---- docs/cli.md, "Code generation"
LTLC_DIAGNOSTIC(codegen_bad_namespace, "codegen-bad-namespace", Error,
                "docs/cli.md#code-generation", Golden, "--namespace is not a C++ namespace name")
LTLC_DIAGNOSTIC(codegen_bad_scalar, "codegen-bad-scalar", Error, "docs/cli.md#code-generation",
                Golden, "--scalar is neither double nor float")
LTLC_DIAGNOSTIC(codegen_no_robots, "codegen-no-robots", Error, "docs/cli.md#code-generation",
                UnitTest, "a spec without robots")
LTLC_DIAGNOSTIC(codegen_too_many_relations, "codegen-too-many-relations", Error,
                "docs/cli.md#code-generation", Golden,
                "a relation navigation function for more than 6 robots")
LTLC_DIAGNOSTIC(codegen_too_many_robots, "codegen-too-many-robots", Error,
                "docs/cli.md#code-generation", Golden, "more than 255 robots")
LTLC_DIAGNOSTIC(codegen_empty_table, "codegen-empty-table", Error, "docs/cli.md#code-generation",
                UnitTest, "the task has no Δ table")

// ---- docs/check.md, "Diagnostics"
LTLC_DIAGNOSTIC(csv_header, "csv-header", Error, "docs/check.md#diagnostics", Golden,
                "no header row, or an empty or duplicate column name")
LTLC_DIAGNOSTIC(csv_syntax, "csv-syntax", Error, "docs/check.md#diagnostics", Golden,
                "an unterminated double quote")
LTLC_DIAGNOSTIC(csv_field_count, "csv-field-count", Error, "docs/check.md#diagnostics", Golden,
                "a row with more or fewer fields than the header")
LTLC_DIAGNOSTIC(csv_value, "csv-value", Error, "docs/check.md#diagnostics", Golden,
                "a field that is not a truth value, a finite number or a time")
LTLC_DIAGNOSTIC(missing_column, "missing-column", Error, "docs/check.md#diagnostics", Golden,
                "a column a property needs is absent")
LTLC_DIAGNOSTIC(time_not_monotonic, "time-not-monotonic", Error, "docs/check.md#diagnostics",
                Golden, "the time column decreases")
LTLC_DIAGNOSTIC(line_too_long, "line-too-long", Error, "docs/check.md#diagnostics", Golden,
                "a line longer than --max-line-bytes")
LTLC_DIAGNOSTIC(jsonl_syntax, "jsonl-syntax", Error, "docs/check.md#diagnostics", Golden,
                "a JSON Lines record that is not JSON")
LTLC_DIAGNOSTIC(jsonl_value, "jsonl-value", Error, "docs/check.md#diagnostics", Golden,
                "a JSON Lines value of the wrong type")
LTLC_DIAGNOSTIC(jsonl_time, "jsonl-time", Error, "docs/check.md#diagnostics", Golden,
                "a JSON Lines record without its time key")
LTLC_DIAGNOSTIC(jsonl_empty, "jsonl-empty", Error, "docs/check.md#diagnostics", Golden,
                "a JSON Lines trace without records")
LTLC_DIAGNOSTIC(word_letter_not_concrete, "word-letter-not-concrete", Error,
                "docs/check.md#diagnostics", Golden,
                "a letter of a word trace that does not fix every proposition")
LTLC_DIAGNOSTIC(word_contradiction, "word-contradiction", Error, "docs/check.md#diagnostics",
                Golden, "a proposition both set and negated in one letter")
LTLC_DIAGNOSTIC(property_error, "property-error", Error, "docs/check.md#diagnostics", Golden,
                "a property that cannot be checked")
LTLC_DIAGNOSTIC(no_delta_table, "no-delta-table", Warning, "docs/check.md#diagnostics", Golden,
                "check --spec of an unrealizable task skips delta_conformance")

// ---- docs/cli.md, "Sweep campaigns"
LTLC_DIAGNOSTIC(sweep_bad_option, "sweep-bad-option", Error, "docs/cli.md#sweep-campaigns", Golden,
                "a sweep option out of range: no samples, min > max, a negative deviation")
LTLC_DIAGNOSTIC(sweep_start_box, "sweep-start-box", Error, "docs/cli.md#sweep-campaigns", Golden,
                "a start box with min > max or outside the workspace")
LTLC_DIAGNOSTIC(sweep_start_rejected, "sweep-start-rejected", Error, "docs/cli.md#sweep-campaigns",
                Golden, "no collision-free start after the bounded number of draws")
LTLC_DIAGNOSTIC(sweep_resume_mismatch, "sweep-resume-mismatch", Error,
                "docs/cli.md#sweep-campaigns", Golden,
                "--resume with a runs.jsonl of another campaign")
LTLC_DIAGNOSTIC(sweep_mpi_unavailable, "sweep-mpi-unavailable", Error,
                "docs/cli.md#sweep-campaigns", UnitTest,
                "sweep --mpi (or under mpirun) with an ltlc built without MPI")
LTLC_DIAGNOSTIC(sweep_falsify_metric, "sweep-falsify-metric", Error, "docs/cli.md#sweep-campaigns",
                Golden, "--falsify with an unknown metric or nothing to search")
LTLC_DIAGNOSTIC(sweep_mpi_error, "sweep-mpi-error", Error, "docs/cli.md#sweep-campaigns",
                Unreachable, "the MPI library failed (initialisation or a message)")
