// `ltlc run`: the whole pipeline in one command (compile, simulate, check),
// every artifact in one directory.  The spec is read and its overrides applied
// once; each stage is the library call of its own subcommand, with the same
// options (mode, policy, lookahead, overrides) and the same output.
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "cli/common.h"
#include "cli/load_spec.h"
#include "cli/stage_output.h"
#include "pipeline/check.h"
#include "pipeline/compile.h"
#include "pipeline/simulate.h"

namespace ltlc::cli {

namespace {

struct RunOptions {
  std::string spec;
  std::string out_dir;
  StageOptions stage;
  bool strict = false;
  bool quiet = false;
};

int run(const RunOptions& o) {
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    std::cerr << "ltlc: error: cannot create '" << o.out_dir << "': " << ec.message() << "\n";
    return kExitError;
  }
  auto banner = [&](const char* stage) {
    if (!o.quiet) std::cout << "== " << stage << "\n" << std::flush;
  };
  banner("compile");
  Diagnostics diags;
  std::optional<spec::Spec> sp = load_stage_spec(o.spec, o.stage.sets, diags, false);
  if (!sp) return kExitError;
  const pipeline::Compiled compiled = pipeline::compile(*sp, compile_options(o.stage, true), diags);
  // 1: the specification must be refined; 2: bad input.
  if (int rc = emit_compile(*sp, compiled, o.out_dir, false, diags); rc != kExitOk) return rc;

  banner("simulate");
  Diagnostics sdiags;
  const bool progress = !o.quiet && ::isatty(STDERR_FILENO);
  pipeline::RunOptions ropt;
  ropt.lookahead = !o.stage.no_lookahead;
  ropt.progress = simulation_progress(progress);
  const pipeline::SimulationResult sim = pipeline::simulate_task(*compiled.task, ropt, sdiags);
  end_simulation_progress(progress);
  const int simulate = emit_simulation(sim, o.out_dir, false, sdiags);
  const auto trace = sim.files.find("trace.csv");
  if (trace == sim.files.end()) return simulate == kExitOk ? kExitError : simulate;

  banner("check");
  pipeline::CheckOptions c;
  c.traces.push_back({(std::filesystem::path(o.out_dir) / "trace.csv").string(), trace->second});
  c.compile = compile_options(o.stage);
  c.lookahead = ropt.lookahead;
  c.report = report_options(o.strict, false);
  const int verdict = emit_check(pipeline::check(c, &*sp, &*compiled.task), false,
                                 (std::filesystem::path(o.out_dir) / "junit.xml").string());

  if (simulate == kExitError || verdict == kExitError) return kExitError;
  if (verdict != kExitOk) return verdict;  // 1 violated, 3 presumably violated under --strict
  return simulate;                         // 1 if the robots did not converge
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run",
      "The whole pipeline: compile, simulate and check a spec; all artifacts in one "
      "directory");
  sub->add_option("spec", opt->spec, "The task spec (.ltlc)")->required();
  sub->add_option("-o,--output", opt->out_dir, "Output directory (created if needed)")->required();
  add_stage_options(sub, opt->stage, true);
  sub->add_flag("--strict", opt->strict, "Presumably violated and inconclusive verdicts fail the check (exit 3)");
  sub->add_flag("-q,--quiet", opt->quiet, "No stage banners or progress");
  sub->footer(
      "Writes automaton.hoa, nonblocking.hoa, automaton.dot, delta.json, delta.md (compile),\n"
      "trace.csv, summary.json, figure.svg, animation.html (simulate) and junit.xml (check).\n"
      "The spec's overrides, the mode, the policy and the lookahead apply to every stage.\n"
      "Exit status: 0 realizable, converged and every property holds; 1 the specification must\n"
      "be refined, a property is violated or the robots did not converge; 2 an error;\n"
      "3 presumably violated or inconclusive under --strict.");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
