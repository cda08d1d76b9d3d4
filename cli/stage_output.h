#pragma once
/// \file
/// Output of the pipeline stages, shared by their subcommands and `ltlc run`: each writes
/// a stage's artifacts (atomically) and prints its summary and diagnostics, and returns
/// the exit status (docs/cli.md).

#include <functional>
#include <string>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "pipeline/check.h"
#include "pipeline/compile.h"
#include "pipeline/simulate.h"

namespace ltlc::cli {

/// The compile options of `--mode paper|game` and `--policy fewest-first|sticky`.
pipeline::CompileOptions compile_options(const std::string& mode, const std::string& policy,
                                         bool formation_checks = false);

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
