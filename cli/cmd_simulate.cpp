// `ltlc simulate`: the hybrid closed loop of a spec (paper Sec. IV-V), with
// its trace, summary and pictures. Owned by the lead (pipeline glue).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/closed_loop.h"
#include "cli/common.h"
#include "cli/figure.h"
#include "cli/load_spec.h"
#include "cli/simulate_output.h"

namespace ltlc::cli {

namespace {

struct SimulateOptions {
  std::string spec;
  std::string out_dir;
  std::vector<std::string> sets;
  bool json = false;
  bool no_lookahead = false;
  bool quiet = false;
  std::string mode = "game";
};

int run(const SimulateOptions& o) {
  Diagnostics diags;
  std::optional<spec::Spec> sp = load_spec(o.spec, diags);
  if (sp && !apply_overrides(*sp, o.sets, diags)) sp.reset();
  if (!sp) {
    print_diagnostics(diags, o.json);
    return kExitError;
  }
  SimulationArtifacts art;
  int rc = simulate_spec(*sp, o.mode, !o.no_lookahead, !o.quiet && ::isatty(STDERR_FILENO), art,
                         diags);
  print_diagnostics(diags, o.json);
  if (rc == kExitError && art.files.empty()) return rc;
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    std::cerr << "ltlc: error: cannot create '" << o.out_dir << "': " << ec.message() << "\n";
    return kExitError;
  }
  for (const auto& [name, content] : art.files) {
    std::string err = write_file_atomic(std::filesystem::path(o.out_dir) / name, content);
    if (!err.empty()) {
      std::cerr << "ltlc: error: " << err << "\n";
      return kExitError;
    }
  }
  if (o.json) {
    std::cout << art.summary_json;
  } else {
    std::cout << art.summary_text;
  }
  return rc;
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Simulate the closed loop of a spec: trace.csv, summary.json, figure.svg, "
                  "animation.html");
  sub->add_option("spec", opt->spec, "The task spec (.ltlc, or its JSON form; '-' for stdin)")
      ->required();
  sub->add_option("-o,--output", opt->out_dir, "Output directory (created if needed)")
      ->required();
  sub->add_option("--set", opt->sets,
                  "Override a parameter, e.g. --set k1=3 --set gain.pf1=4 (repeatable)");
  sub->add_option("--mode", opt->mode, "Synthesis mode")
      ->check(CLI::IsMember({"paper", "game"}))
      ->default_str("game");
  sub->add_flag("--no-lookahead", opt->no_lookahead,
                "Controllers a label leaves free stay off (default: apply the next state's Δ "
                "at once, errata E6)");
  sub->add_flag("--json", opt->json, "Print summary.json on stdout (diagnostics as JSON)");
  sub->add_flag("-q,--quiet", opt->quiet, "No progress output");
  sub->footer(
      "Exit status: 0 the robots converged, 1 they did not converge by the horizon or the task\n"
      "must be refined, 2 bad input or a failed run (collision, infeasible state, NaN).");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
