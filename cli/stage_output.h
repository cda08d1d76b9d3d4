#pragma once
/// \file
/// Output of the pipeline stages, shared by their subcommands and `ltlc run`: each writes
/// a stage's artifacts (atomically) and prints its summary and diagnostics, and returns
/// the exit status (docs/cli.md).

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "pipeline/check.h"
#include "pipeline/compile.h"
#include "pipeline/simulate.h"

namespace ltlc::cli {

/// The options of the stages that compile a spec, the same in every subcommand:
/// --mode, --policy, --set and (where Δ is stepped) --no-lookahead.
struct StageOptions {
  std::string mode = "game";
  std::string policy = "auto";
  std::vector<std::string> sets;
  bool no_lookahead = false;
  std::size_t max_deterministic_states = 4096;
};

/// Registers them on `sub`; `lookahead` adds --no-lookahead; `prefix` starts each help
/// text (e.g. "With --spec: ").
void add_stage_options(CLI::App* sub, StageOptions& o, bool lookahead,
                       const std::string& prefix = "");

/// The compile options of `--mode game|paper` and `--policy auto|fewest-first|sticky`.
pipeline::CompileOptions compile_options(const std::string& mode, const std::string& policy,
                                         bool formation_checks = false);
pipeline::CompileOptions compile_options(const StageOptions& o, bool formation_checks = false);

/// Reads the spec at `path` and applies the `--set` overrides; on error prints the
/// diagnostics (`json`: as JSON) and returns nullopt.
std::optional<spec::Spec> load_stage_spec(const std::string& path,
                                          const std::vector<std::string>& sets, Diagnostics& diags,
                                          bool json);

/// Report options of `ltlc check` (colour on a terminal unless --json or NO_COLOR).
verify::ReportOptions report_options(bool strict, bool json);

/// `ltlc compile`: the five files (all or none) into `out_dir`, the summary, `diags`.
int emit_compile(const spec::Spec& spec, const pipeline::Compiled& compiled,
                 const std::string& out_dir, bool json, Diagnostics& diags);

/// `ltlc simulate`: the artifacts into `out_dir`, the summary, `diags`.
int emit_simulation(const pipeline::SimulationResult& result, const std::string& out_dir, bool json,
                    Diagnostics& diags);

/// `ltlc check`: the setup diagnostics, the report, and the JUnit report to `junit`
/// (if not empty).
int emit_check(const pipeline::CheckReport& report, bool json, const std::string& junit);

/// Progress of a simulation on standard error (only on a terminal), and its clean-up.
std::function<void(double t, double horizon)> simulation_progress(bool enabled);
void end_simulation_progress(bool enabled);

}  // namespace ltlc::cli
