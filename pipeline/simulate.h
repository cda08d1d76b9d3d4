#pragma once
/// \file
/// The simulate stage: a task's closed loop and its artifacts (trace.csv, summary.json,
/// figure.svg, animation.html) as values, for `ltlc simulate`, `ltlc run` and their tests.

#include <map>
#include <optional>
#include <string>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "pipeline/closed_loop.h"
#include "pipeline/compile.h"

namespace ltlc::pipeline {

enum class SimulationStatus : std::uint8_t {
  Converged,     ///< every robot reached its goal
  NotConverged,  ///< not by the horizon
  MustRefine,    ///< the task is not realizable: nothing was simulated
  Failed,  ///< the run stopped in error (collision, infeasible, NaN, Δ blocked); artifacts made
  Error,   ///< no run (bad input, synthesis failed, inconsistent model)
};

struct SimulationResult {
  SimulationStatus status = SimulationStatus::Error;
  std::map<std::string, std::string>
      files;  ///< trace.csv, summary.json, figure.svg, animation.html
  std::string summary_json;
  std::string summary_text;  ///< MustRefine: the explanation
  std::optional<ClosedLoopRun> run;
};

/// Runs `task` and renders the artifacts.  A failed run is a `simulation-failed` error in
/// `diags` (with the artifacts, which show where it failed).
SimulationResult simulate_task(const Task& task, const RunOptions& options, Diagnostics& diags);

/// Compiles `spec` (without the formation checks of the compile stage) and simulates it.
SimulationResult simulate_spec(const spec::Spec& spec, const CompileOptions& compile,
                               const RunOptions& options, Diagnostics& diags);

}  // namespace ltlc::pipeline
