#include "pipeline/simulate.h"

#include "pipeline/run_output.h"

namespace ltlc::pipeline {

SimulationResult simulate_task(const Task& task, const RunOptions& options, Diagnostics& diags) {
  SimulationResult out;
  ClosedLoopRun run;
  try {
    run = simulate(task, options);
  } catch (const std::exception& e) {
    diags.error("simulation-failed", {}, e.what());
    return out;
  }
  out.files["trace.csv"] = trace_csv(task, run);
  out.summary_json = summary_json(task, run);
  out.files["summary.json"] = out.summary_json;
  out.files["figure.svg"] = figure_svg(task, run);
  out.files["animation.html"] = animation_html(task, run);
  out.summary_text = summary_text(task, run);
  const control::Trace& tr = run.trace;
  if (!tr.ok() || !run.supervisor_error.empty()) {
    diags.error("simulation-failed", {},
                !run.supervisor_error.empty() ? run.supervisor_error
                                              : std::string(control::to_string(tr.reason)) +
                                                    (tr.message.empty() ? "" : ": " + tr.message));
    out.status = SimulationStatus::Failed;
  } else {
    out.status =
        tr.converged_at >= 0 ? SimulationStatus::Converged : SimulationStatus::NotConverged;
  }
  out.run = std::move(run);
  return out;
}

SimulationResult simulate_spec(const spec::Spec& spec, const CompileOptions& compile_options,
                               const RunOptions& options, Diagnostics& diags) {
  CompileOptions c = compile_options;
  c.formation_checks = false;
  Compiled compiled = compile(spec, c, diags);
  SimulationResult out;
  if (compiled.status == synthesis::PipelineStatus::Unrealizable) {
    out.status = SimulationStatus::MustRefine;
    out.summary_text = "the specification must be refined:\n" + compiled.explanation;
    return out;
  }
  if (!compiled.task) return out;
  return simulate_task(*compiled.task, options, diags);
}

}  // namespace ltlc::pipeline
