#pragma once
/// \file
/// The compile stage: spec → automaton → largest non-blocking sub-automaton → Δ, the
/// initial state under the start's observations, Δ's warnings, and the artifacts
/// (automaton.hoa, nonblocking.hoa, automaton.dot, delta.json, delta.md) as values.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "pipeline/task.h"
#include "synthesis/codegen_pipeline.h"

namespace ltlc::pipeline {

struct CompileOptions {
  synthesis::Mode mode = synthesis::Mode::Game;
  /// Δ's choice policy; unset: synthesis::default_policy (sticky in game mode on a task
  /// with acceptance, else fewest-first).
  std::optional<synthesis::Policy> policy;
  /// Analyse each linear controller's zero set first (pipeline/formation_checks.h);
  /// an inconsistent formation is an error.
  bool formation_checks = false;
  /// synthesis::PipelineOptions: chosen-edge synthesis, and the deterministic automaton's
  /// budget when its game is lost (docs/synthesis.md, "Chosen-edge synthesis").
  bool chosen_edge = true;
  std::size_t max_deterministic_states = 4096;
};

/// One compilation.  It holds the automata, whose guards are BDDs of BuDDy's
/// process-wide package: use it on one thread; `task` is the part to share.
struct Compiled {
  synthesis::PipelineStatus status = synthesis::PipelineStatus::Error;
  /// The automaton, the pruned one and Δ (status Ok and Unrealizable; then the table is
  /// empty).  `table.initial` is set for status Ok.
  std::optional<synthesis::CompiledTask> synthesis;
  std::string explanation;  ///< Unrealizable: why the specification must be refined
  /// Paper Sec. III: the observations O_0 at the start (timers at 0).
  runtime::Bits initial_observations = 0;
  /// Ok and some initial state can act under O_0.
  bool realizable = false;
  /// Δ's warnings (delta_warnings), for a realizable task.
  Diagnostics warnings;
  /// Status Ok: the task, free of BDDs and formulas.
  std::optional<Task> task;
};

/// Compiles `spec`.  Problems are appended to `diags` (translation failures, formation
/// errors with formation_checks, limits of the explicit Δ table or of the BDD package);
/// "the specification must be refined" is a result (status Unrealizable), not an error.
Compiled compile(const spec::Spec& spec, const CompileOptions& options, Diagnostics& diags);

/// What `ltlc compile` writes and prints.
struct CompileReport {
  std::vector<std::pair<std::string, std::string>> files;  ///< name, content, in order
  std::string text;  ///< the summary (without the closing "wrote ..." line)
  std::string json;  ///< the summary as JSON
};
CompileReport compile_report(const spec::Spec& spec, const Compiled& compiled);

}  // namespace ltlc::pipeline
