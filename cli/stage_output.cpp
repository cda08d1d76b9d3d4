#include "cli/stage_output.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "cli/common.h"
#include "cli/load_spec.h"
#include "cli/version.h"

namespace ltlc::cli {

void add_stage_options(CLI::App* sub, StageOptions& o, bool lookahead, const std::string& prefix) {
  sub->add_option("--mode", o.mode,
                  prefix +
                      "synthesis mode: game (default: solve the GR(1) game, so that every run "
                      "the environment can force is accepting) or paper (the paper's "
                      "non-blocking pruning); docs/synthesis.md")
      ->check(CLI::IsMember({"paper", "game"}))
      ->default_str("game");
  sub->add_option("--policy", o.policy,
                  prefix +
                      "Δ choice policy: fewest-first, sticky (keep the current vector while it "
                      "enables an allowed edge) or auto (default: sticky in game mode on tasks "
                      "with acceptance, else fewest-first); docs/synthesis.md")
      ->check(CLI::IsMember({"auto", "fewest-first", "sticky"}))
      ->default_str("auto");
  sub->add_option("--set", o.sets,
                  prefix + "override a parameter, e.g. --set k1=3 --set gain.pf1=4 (repeatable)")
      ->type_name("KEY=VALUE");
  sub->add_option("--max-deterministic-states", o.max_deterministic_states,
                  prefix +
                      "when the game in which Δ chooses the edges of a nondeterministic "
                      "automaton is lost, decide on the deterministic automaton if it has at "
                      "most N states (default 4096); docs/synthesis.md")
      ->check(CLI::PositiveNumber)
      ->type_name("N");
  if (lookahead) {
    sub->add_flag("--no-lookahead", o.no_lookahead,
                  prefix +
                      "controllers a label leaves free stay off (default: apply the next "
                      "state's Δ at once, errata E6)");
  }
}

pipeline::CompileOptions compile_options(const StageOptions& o, bool formation_checks) {
  pipeline::CompileOptions c = compile_options(o.mode, o.policy, formation_checks);
  c.max_deterministic_states = o.max_deterministic_states;
  return c;
}

std::optional<spec::Spec> load_stage_spec(const std::string& path,
                                          const std::vector<std::string>& sets, Diagnostics& diags,
                                          bool json) {
  std::optional<spec::Spec> sp = load_spec(path, diags);
  if (sp && !apply_overrides(*sp, sets, diags)) sp.reset();
  if (!sp) print_diagnostics(diags, json);
  return sp;
}

verify::ReportOptions report_options(bool strict, bool json) {
  verify::ReportOptions r;
  r.ltlc_version = LTLC_VERSION_STRING;
  r.strict = strict;
  r.color = !json && ::isatty(STDOUT_FILENO) && std::getenv("NO_COLOR") == nullptr;
  return r;
}

pipeline::CompileOptions compile_options(const std::string& mode, const std::string& policy,
                                         bool formation_checks) {
  pipeline::CompileOptions o;
  o.mode = mode == "game" ? synthesis::Mode::Game : synthesis::Mode::Paper;
  if (policy == "sticky")
    o.policy = synthesis::Policy::Sticky;
  else if (policy == "fewest-first")
    o.policy = synthesis::Policy::FewestFirst;
  o.formation_checks = formation_checks;
  return o;
}

int emit_compile(const spec::Spec& spec, const pipeline::Compiled& compiled,
                 const std::string& out_dir, bool json, Diagnostics& diags) {
  if (compiled.status == synthesis::PipelineStatus::Error || !compiled.synthesis) {
    print_diagnostics(diags, json);
    return kExitError;
  }
  const pipeline::CompileReport report = pipeline::compile_report(spec, compiled);
  if (std::string err = write_file_set(out_dir, report.files); !err.empty()) {
    diags.error("io-error", {}, err);
    print_diagnostics(diags, json);
    return kExitError;
  }
  diags.append(compiled.warnings);
  if (json) {
    std::cout << report.json;
  } else {
    std::cout << report.text << "wrote";
    for (const auto& f : report.files) std::cout << " " << f.first;
    std::cout << " to " << out_dir << "\n";
  }
  print_diagnostics(diags, json);
  return compiled.realizable ? kExitOk : kExitNegative;
}

int emit_simulation(const pipeline::SimulationResult& result, const std::string& out_dir, bool json,
                    Diagnostics& diags) {
  using S = pipeline::SimulationStatus;
  print_diagnostics(diags, json);
  if (result.status == S::Error) return kExitError;
  if (result.status != S::MustRefine) {
    const std::vector<std::pair<std::string, std::string>> files(result.files.begin(),
                                                                 result.files.end());
    if (std::string err = write_files(out_dir, files); !err.empty()) {
      std::cerr << "ltlc: error: " << err << "\n";
      return kExitError;
    }
  }
  std::cout << (json ? result.summary_json : result.summary_text);
  switch (result.status) {
    case S::Converged:
      return kExitOk;
    case S::NotConverged:
    case S::MustRefine:
      return kExitNegative;
    case S::Failed:
    case S::Error:
      break;
  }
  return kExitError;
}

int emit_check(const pipeline::CheckReport& report, bool json, const std::string& junit) {
  if (!report.diagnostics.empty()) {
    std::cerr << render_text(report.diagnostics, ::isatty(STDERR_FILENO));
  }
  if (report.diagnostics.has_errors()) return kExitError;
  std::cout << (json ? report.json : report.text);
  int rc = report.exit_status;
  if (!junit.empty()) {
    std::string err = write_file_atomic(junit, report.junit);
    if (!err.empty()) {
      std::cerr << "ltlc check: error: " << err << "\n";
      rc = kExitError;
    }
  }
  return rc;
}

std::function<void(double t, double horizon)> simulation_progress(bool enabled) {
  if (!enabled) return {};
  auto last_shown = std::make_shared<double>(-1);
  return [last_shown](double t, double horizon) {
    if (t - *last_shown >= 0.5 || t == 0) {
      std::fprintf(stderr, "\r  simulating: t = %6.2f / %.2f s", t, horizon);
      std::fflush(stderr);
      *last_shown = t;
    }
  };
}

void end_simulation_progress(bool enabled) {
  if (enabled) std::fprintf(stderr, "\r%60s\r", "");
}

}  // namespace ltlc::cli
