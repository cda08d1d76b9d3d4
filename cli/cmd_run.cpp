// `ltlc run`: the whole pipeline in one command (compile, simulate, check),
// every artifact in one directory. Each stage runs exactly as its own
// subcommand would, so `ltlc run` never drifts from the individual commands.
// Owned by the lead.
#include <filesystem>
#include <iostream>

#include "cli/common.h"

namespace ltlc::cli {

namespace {

struct RunOptions {
  std::string spec;
  std::string out_dir;
  std::string mode = "game";
  std::vector<std::string> sets;
  bool strict = false;
  bool quiet = false;
};

// Parses and runs one subcommand in-process, as `ltlc <args...>` would.
int run_subcommand(const std::vector<std::string>& args) {
  CLI::App app{"ltlc", "ltlc"};
  app.require_subcommand(1);
  int exit_code = 0;
  for (const Command& c : commands()) c.add(app, exit_code);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 wants them reversed
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitError;
  }
  return exit_code;
}

int run(const RunOptions& o) {
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    std::cerr << "ltlc: error: cannot create '" << o.out_dir << "': " << ec.message() << "\n";
    return kExitError;
  }
  const std::string dir = o.out_dir;
  auto banner = [&](const char* stage) {
    if (!o.quiet) std::cout << "== " << stage << "\n" << std::flush;
  };

  banner("compile");
  int compile = run_subcommand({"compile", o.spec, "-o", dir, "--mode", o.mode});
  if (compile != kExitOk) return compile;  // 1: the specification must be refined; 2: bad input

  banner("simulate");
  std::vector<std::string> sim = {"simulate", o.spec, "-o", dir, "--mode", o.mode};
  if (o.quiet) sim.push_back("--quiet");
  for (const std::string& s : o.sets) {
    sim.push_back("--set");
    sim.push_back(s);
  }
  int simulate = run_subcommand(sim);
  const std::string trace = (std::filesystem::path(dir) / "trace.csv").string();
  if (!std::filesystem::exists(trace)) return simulate == kExitOk ? kExitError : simulate;

  banner("check");
  std::vector<std::string> check = {"check", "--spec", o.spec, trace, "--junit",
                                    (std::filesystem::path(dir) / "junit.xml").string()};
  if (o.strict) check.push_back("--strict");
  int verdict = run_subcommand(check);

  if (simulate == kExitError || verdict == kExitError) return kExitError;
  if (verdict != kExitOk) return verdict;  // 1 violated, 3 inconclusive under --strict
  return simulate;                          // 1 if the robots did not converge
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "The whole pipeline: compile, simulate and check a spec; all artifacts in one "
             "directory");
  sub->add_option("spec", opt->spec, "The task spec (.ltlc)")->required();
  sub->add_option("-o,--output", opt->out_dir, "Output directory (created if needed)")
      ->required();
  sub->add_option("--mode", opt->mode, "Synthesis mode")
      ->check(CLI::IsMember({"paper", "game"}))
      ->default_str("game");
  sub->add_option("--set", opt->sets, "Override a simulation parameter (see `ltlc simulate`)");
  sub->add_flag("--strict", opt->strict, "Presumably violated and inconclusive verdicts fail the check (exit 3)");
  sub->add_flag("-q,--quiet", opt->quiet, "No stage banners or progress");
  sub->footer(
      "Writes automaton.hoa, nonblocking.hoa, automaton.dot, delta.json, delta.md (compile),\n"
      "trace.csv, summary.json, figure.svg, animation.html (simulate) and junit.xml (check).\n"
      "Exit status: 0 realizable, converged and every property holds; 1 the specification must\n"
      "be refined, a property is violated or the robots did not converge; 2 an error;\n"
      "3 presumably violated or inconclusive under --strict.");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
