#pragma once
/// \file
/// The check stage: traces (files, or text in memory) against formulas, HOA automata and
/// a spec (its task formula, physical invariants, Δ conformance through the task's Δ, and
/// observer conformance in three-valued logic), with the reports as values.
///
/// The temporal properties are translated into automata with BDD guards: call check()
/// on one thread (the thread-safe outcome of a run is its summary, pipeline/run_output.h).

#include <optional>
#include <string>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "pipeline/compile.h"
#include "pipeline/task.h"
#include "verify/check.h"
#include "verify/report.h"

namespace ltlc::pipeline {

/// One trace: a file ("-" for standard input), or `text` already in memory shown as `name`.
struct TraceInput {
  std::string name;
  std::optional<std::string> text;
};

struct CheckOptions {
  std::vector<TraceInput> traces;
  std::vector<std::string> formulas;  ///< LTL over the trace's predicate columns
  std::vector<std::string> automata;  ///< HOA files
  std::string format = "auto";        ///< auto (from the name), csv, jsonl, word
  verify::Semantics semantics = verify::Semantics::Rv;
  bool stop_on_violation = false;
  std::size_t max_line_bytes = 1 << 20;
  std::size_t max_states = 100000;
  // physical invariants (with a spec, or from the trace's x_/y_ columns)
  std::optional<double> radius;
  std::vector<double> workspace;  ///< cx, cy, R
  std::optional<double> phi_tolerance;
  std::vector<std::string> goals;  ///< NAME=x,y
  std::optional<double> goal_epsilon;
  std::optional<double> deadline;
  bool swept = true;
  double collision_tolerance = 0;
  bool physical = true;  ///< with a spec: its physical invariants
  // with a spec: Δ conformance against its task, observer conformance
  CompileOptions compile;  ///< to compile the spec when no task is given
  bool lookahead = true;
  bool delta = true;
  bool observers = true;
  verify::ReportOptions report;
};

struct CheckReport {
  /// Problems of the setup (bad formula, unreadable automaton, usage): with errors,
  /// nothing was checked.
  Diagnostics diagnostics;
  std::vector<verify::TraceResult> results;
  std::string text, json, junit;  ///< the reports (empty after a setup error)
  int exit_status = 2;            ///< verify::exit_status, or 2 after a setup error
};

/// Checks the traces.  `spec` (may be null) adds its task formula and invariants; `task`
/// (may be null) is its compiled task, compiled here with options.compile when needed.
CheckReport check(const CheckOptions& options, const spec::Spec* spec, const Task* task);

}  // namespace ltlc::pipeline
