#include "cli/stage_output.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/common.h"

namespace ltlc::cli {

pipeline::CompileOptions compile_options(const std::string& mode, const std::string& policy,
                                         bool formation_checks) {
  pipeline::CompileOptions o;
  o.mode = mode == "game" ? synthesis::Mode::Game : synthesis::Mode::Paper;
  o.policy = policy == "sticky" ? synthesis::Policy::Sticky : synthesis::Policy::FewestFirst;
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
