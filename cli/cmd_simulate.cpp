// `ltlc simulate`: the hybrid closed loop of a spec (paper Sec. IV-V), with
// its trace, summary and pictures.
#include <unistd.h>

#include "cli/common.h"
#include "cli/load_spec.h"
#include "cli/stage_output.h"
#include "pipeline/simulate.h"

namespace ltlc::cli {

namespace {

struct SimulateOptions {
  std::string spec;
  std::string out_dir;
  StageOptions stage;
  bool json = false;
  bool quiet = false;
};

int run(const SimulateOptions& o) {
  Diagnostics diags;
  std::optional<spec::Spec> sp = load_stage_spec(o.spec, o.stage.sets, diags, o.json);
  if (!sp) return kExitError;
  const bool progress = !o.quiet && ::isatty(STDERR_FILENO);
  pipeline::RunOptions ropt;
  ropt.lookahead = !o.stage.no_lookahead;
  ropt.progress = simulation_progress(progress);
  const pipeline::SimulationResult result =
      pipeline::simulate_spec(*sp, compile_options(o.stage), ropt, diags);
  end_simulation_progress(progress);
  return emit_simulation(result, o.out_dir, o.json, diags);
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SimulateOptions>();
  CLI::App* sub =
      app.add_subcommand("simulate",
                         "Simulate the closed loop of a spec: trace.csv, summary.json, figure.svg, "
                         "animation.html");
  sub->add_option("spec", opt->spec, "The task spec (.ltlc, or its JSON form; '-' for stdin)")
      ->required();
  sub->add_option("-o,--output", opt->out_dir, "Output directory (created if needed)")->required();
  add_stage_options(sub, opt->stage, true);
  sub->add_flag("--json", opt->json, "Print summary.json on stdout (diagnostics as JSON)");
  sub->add_flag("-q,--quiet", opt->quiet, "No progress output");
  sub->footer(
      "Exit status: 0 the robots converged, 1 they did not converge by the horizon or the task\n"
      "must be refined, 2 bad input or a failed run (collision, infeasible state, NaN).");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
