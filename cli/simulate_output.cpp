#include "cli/simulate_output.h"

#include <cstdio>
#include <iostream>

#include "cli/common.h"
#include "cli/figure.h"

namespace ltlc::cli {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::vector<Frame> frames_of(const spec::Spec& spec, const ClosedLoopRun& run) {
  std::vector<Frame> frames;
  const std::size_t dim = spec.dimension();
  for (const control::TraceSample& s : run.trace.samples) {
    Frame f;
    f.t = s.t;
    f.xy.assign(s.x.data(), s.x.data() + dim);
    if (s.state >= 0 && static_cast<std::size_t>(s.state) < run.state_names.size())
      f.state = run.state_names[static_cast<std::size_t>(s.state)];
    for (std::size_t c = 0; c < run.controller_names.size(); ++c) {
      if ((s.controllers >> c) & 1u) f.active += (f.active.empty() ? "" : " ") + run.controller_names[c];
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace

int simulate_spec(const spec::Spec& spec, const std::string& mode, bool lookahead, bool progress,
                  SimulationArtifacts& out, Diagnostics& diags) {
  synthesis::PipelineOptions popt;
  popt.mode = mode == "game" ? synthesis::Mode::Game : synthesis::Mode::Paper;
  synthesis::PipelineResult compiled = synthesis::compile_task(spec, popt, diags);
  if (compiled.status == synthesis::PipelineStatus::Error || !compiled.task) return kExitError;
  if (compiled.status == synthesis::PipelineStatus::Unrealizable) {
    out.summary_text = "the specification must be refined:\n" + compiled.explanation;
    return kExitNegative;
  }
  out.task = std::move(compiled.task);
  ClosedLoopOptions copt;
  copt.lookahead = lookahead;
  double last_shown = -1;
  if (progress) {
    copt.progress = [&last_shown](double t, double horizon) {
      if (t - last_shown >= 0.5 || t == 0) {
        std::fprintf(stderr, "\r  simulating: t = %6.2f / %.2f s", t, horizon);
        std::fflush(stderr);
        last_shown = t;
      }
    };
  }
  ClosedLoopRun run;
  try {
    run = run_closed_loop(spec, *out.task, copt);
  } catch (const std::exception& e) {
    if (progress) std::fprintf(stderr, "\n");
    diags.error("simulation-failed", {}, e.what());
    return kExitError;
  }
  if (progress) std::fprintf(stderr, "\r%60s\r", "");

  Scene scene;
  scene.title = spec.name + " (ltlc simulate)";
  scene.workspace_x = spec.workspace.center.x;
  scene.workspace_y = spec.workspace.center.y;
  scene.workspace_radius = spec.workspace.radius;
  for (const spec::Robot& r : spec.robots) scene.robots.push_back({r.name, r.radius, r.goal.x, r.goal.y});
  std::vector<Frame> frames = frames_of(spec, run);
  out.files["trace.csv"] = trace_to_csv(spec, run);
  out.summary_json = summary_to_json(spec, run);
  out.files["summary.json"] = out.summary_json;
  out.files["figure.svg"] = render_figure_svg(scene, frames);
  out.files["animation.html"] = render_animation_html(scene, frames);

  const control::Trace& tr = run.trace;
  std::string& s = out.summary_text;
  s += "task " + spec.name + ": " + std::to_string(tr.samples.size()) + " samples, stopped: " +
       control::to_string(tr.reason);
  if (!tr.samples.empty()) s += " at t = " + fixed(tr.samples.back().t, 2) + " s";
  s += "\n";
  if (tr.converged_at >= 0) s += "  converged at t = " + fixed(tr.converged_at, 2) + " s\n";
  s += "  min clearance " + fixed(tr.min_pair_clearance, 4) + ", min wall clearance " +
       fixed(tr.min_wall_clearance, 4) + ", controller switches " +
       std::to_string(tr.controller_switches) + "\n";
  s += "  automaton: start " + (run.initial ? run.state_names[*run.initial] : std::string("-"));
  for (const auto& t : run.transitions) s += ", " + t.from + "->" + t.to + " at " + fixed(t.t, 2) + " s";
  s += "\n";
  if (!tr.message.empty()) s += "  " + tr.message + "\n";
  if (!run.supervisor_error.empty()) s += "  supervisor: " + run.supervisor_error + "\n";

  bool failed = !tr.ok() || !run.supervisor_error.empty();
  if (failed) {
    diags.error("simulation-failed", {},
                !run.supervisor_error.empty() ? run.supervisor_error
                                              : std::string(control::to_string(tr.reason)) +
                                                    (tr.message.empty() ? "" : ": " + tr.message));
  }
  out.run = std::move(run);
  if (failed) return kExitError;
  return tr.converged_at >= 0 ? kExitOk : kExitNegative;
}

}  // namespace ltlc::cli
