#pragma once
/// \file
/// The simulate stage as a function from a checked spec to its artifacts
/// (file name -> content), shared by `ltlc simulate` and `ltlc run`.

#include <map>
#include <string>

#include "cli/closed_loop.h"
#include "frontend/diagnostic.h"
#include "frontend/spec.h"

namespace ltlc::cli {

struct SimulationArtifacts {
  std::map<std::string, std::string> files;  ///< trace.csv, summary.json, figure.svg, animation.html
  std::string summary_json;
  std::string summary_text;
  std::optional<synthesis::CompiledTask> task;
  std::optional<ClosedLoopRun> run;
};

/// Compiles `spec` (mode "paper" or "game"), runs the closed loop and renders
/// the artifacts. Returns the exit status (0 converged, 1 not converged or
/// must be refined, 2 error); problems are appended to `diags`.
int simulate_spec(const spec::Spec& spec, const std::string& mode, bool lookahead, bool progress,
                  SimulationArtifacts& out, Diagnostics& diags);

}  // namespace ltlc::cli
