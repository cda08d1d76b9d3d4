#pragma once
/// \file
/// The artifacts of a closed-loop run, as values: trace.csv, summary.json, the console
/// summary, figure.svg and animation.html.  All deterministic text (fixed number
/// formatting, no time stamps, no paths).

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/closed_loop.h"
#include "pipeline/figure.h"
#include "pipeline/task.h"

namespace ltlc::pipeline {

/// trace.csv: header `t,x_<robot>,y_<robot>,...,timer_<controller>...,state,<predicate>...,
/// phi,beta,u_norm` with one 0/1 column per spec predicate (global always 1), numbers as
/// %.9g.  The schema is documented in docs/control.md.
std::string trace_csv(const Task& task, const ClosedLoopRun& run);

/// The 0/1 predicate columns of trace.csv (Task::columns order), one row per sample,
/// row-major: Δ's controller and observation bits, global always 1, an observation Δ
/// does not read from its observer at the recorded state.
std::vector<std::uint8_t> trace_predicates(const Task& task, const ClosedLoopRun& run);

/// summary.json (schema ltlc-summary/1): convergence, times, clearances, monotonicity of φ,
/// transitions and controller switches.
std::string summary_json(const Task& task, const ClosedLoopRun& run);

/// The few lines `ltlc simulate` prints.
std::string summary_text(const Task& task, const ClosedLoopRun& run);

/// The run as the frames and the scene the pictures draw.
Scene scene_of(const Task& task);
std::vector<Frame> frames_of(const Task& task, const ClosedLoopRun& run);

/// figure.svg (a grid of snapshots like the paper's Fig. 4) and animation.html.
std::string figure_svg(const Task& task, const ClosedLoopRun& run);
std::string animation_html(const Task& task, const ClosedLoopRun& run);

}  // namespace ltlc::pipeline
