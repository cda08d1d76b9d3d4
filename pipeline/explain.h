#pragma once
/// \file
/// Why a closed-loop run ended without convergence (docs/control.md, "Explanations"):
/// read off the recorded trace and the task's own laws, evaluated again at the recorded
/// samples, never from a model of what should have happened.  summary.json carries the
/// result as `explanations`, the console summary as one line per entry.

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/closed_loop.h"
#include "pipeline/task.h"

namespace ltlc::pipeline {

/// One finding.  `kind` is one of (docs/control.md, "Explanations"):
///   waiting-for-observation  the automaton stayed in `state` from `since` on and one of
///                            the observations it reads there (`observation`) would have
///                            moved it on, but never took that value; `closest` is the best
///                            margin the observer reached (> 0 would have fired), at `at`
///   stalled                  `robots` moved slower than the stall speed from `since` on,
///                            away from their goals
///   flat-far-field           the stall is where φ ≈ 1, or φ > 0.5 with every proximity
///                            term saturated, and k1‖∇φ‖ is tiny
///   shallow-descent          the stall is where φ ≤ 0.5 but still nearly flat, no robot
///                            near another
///   local-minimum            the stall is at a critical point of φ away from the goals
///   beta-suppressed          active secondary controllers (`controllers`) were scaled by
///                            a mean β below 0.1 from `since` on; `factor` says which part
///                            of β did it (c1: ‖∇φ‖ too small; c2: the law is orthogonal
///                            to ∇φ; c3: the law would raise φ faster than the global
///                            controller lowers it)
///   formation-conflict       an active law (`controllers`) and −k1∇φ cancel: their sum
///                            is under a tenth of their sizes and they point apart
///   horizon                  `robots` were still moving towards their goals at the end
struct Explanation {
  std::string kind;
  std::string message;  ///< one sentence with the numbers, for the console
  double since = 0;     ///< start of the interval the finding holds over
  double at = 0;        ///< the time of `closest` (waiting-for-observation)
  std::string state;
  std::string observation;
  double closest = 0;
  std::vector<std::string> robots;
  std::vector<std::string> controllers;
  std::string factor;
  double phi = 0;        ///< mean φ over the interval (stalled causes)
  double grad_norm = 0;  ///< mean k1‖∇φ‖ over the interval
  double beta = 0;       ///< mean β over the interval
};

/// Thresholds of the analysis (docs/control.md, "Explanations").
struct ExplainOptions {
  /// A robot is stalled while it moves slower than this fraction of R_W per second.
  double stall_speed = 1e-3;
  /// ... for at least this long (seconds) and this fraction of the run.
  double stall_time = 1.0;
  double stall_fraction = 0.1;
};

/// The explanations of a run that did not converge (an empty list for a converged one
/// or one that stopped in error: its message says why).
std::vector<Explanation> explain_run(const Task& task, const ClosedLoopRun& run,
                                     const ExplainOptions& options = {});

}  // namespace ltlc::pipeline
