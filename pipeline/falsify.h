#pragma once
/// \file
/// Falsification (docs/sweep.md, "Falsification"): a search for the worst case of a
/// robustness metric over the space a sweep samples (the starts, the varied
/// parameters), with NLopt: a global method (GN_ISRES) and then a local refinement
/// (LN_COBYLA) from the best point found, within a budget of simulations.
///
/// The search runs on the calling thread (NLopt asks for one point at a time); each
/// point is a sample like a sweep's, so its spec file reproduces it under `ltlc run`.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/sweep.h"

namespace ltlc::pipeline {

/// What is minimised (a clearance) or maximised (a time).
enum class FalsifyMetric : std::uint8_t {
  MinClearance,          ///< min robot-pair clearance over the run (check's no-collision margin)
  MinWallClearance,      ///< min clearance to the workspace wall (check's in-workspace margin)
  MinObstacleClearance,  ///< min robot–obstacle clearance (check's no-obstacle-collision margin)
  TimeToConverge,        ///< time until every robot is at its goal (not converging is worst)
};
const char* to_string(FalsifyMetric m);
std::optional<FalsifyMetric> falsify_metric_from_string(std::string_view s);
/// The names, for diagnostics: "min_clearance, min_wall_clearance, min_obstacle_clearance,
/// time_to_converge".
std::string falsify_metric_names();

/// The value of the metric for one result, in its own units; nullopt when the sample
/// has none (not simulated, crashed).  A run that does not converge has time_to_converge
/// +∞ (the worst).
std::optional<double> metric_value(FalsifyMetric m, const SampleResult& r);
/// Whether a is a worse value of the metric than b.
bool worse(FalsifyMetric m, double a, double b);

struct FalsifyOptions {
  FalsifyMetric metric = FalsifyMetric::MinClearance;
  std::uint64_t budget = 100;       ///< simulations, both phases together
  double global_share = 0.5;        ///< of the budget, for the global phase
  std::uint64_t seed = 0;           ///< NLopt's random numbers (ISRES)
  std::function<bool()> cancelled;  ///< polled between simulations
};

struct FalsifyResult {
  /// Every simulated point in order (inputs.index = its number); the worst among them.
  std::vector<SampleResult> evaluations;
  std::size_t worst = 0;
  double worst_value = 0;
  std::uint64_t global_simulations = 0, local_simulations = 0;
  /// Points the optimiser proposed that are not starts of the sampled space (robots
  /// closer than the minimum separation): rejected without a simulation.
  std::uint64_t rejected_points = 0;
  std::string global_method = "GN_ISRES", local_method = "LN_COBYLA";
};

/// Searches the sweep's space (its options: starts mode, box, min separation, --vary;
/// a normal parameter is searched over mean ± 3σ).  With noise in the spec every point
/// uses the noise seed of sample 0, so the objective is a function of the point.
/// Throws InvalidArgument if the space is empty (the spec's starts and nothing varied).
FalsifyResult falsify(const Sweep& sweep, const FalsifyOptions& options);

}  // namespace ltlc::pipeline

namespace ltlc::pipeline {

/// The worst case of plain random sampling: the index into `results` of the sample
/// with the worst metric value, nullopt if none has one.
std::optional<std::size_t> random_worst(FalsifyMetric m, const std::vector<SampleResult>& results);

/// falsify.json: the metric, the budget, both phases, the worst case found (value,
/// outcome, inputs, its spec file `spec_file`) and the worst of the random samples.
std::string falsify_json(const Sweep& sweep, const FalsifyOptions& options,
                         const FalsifyResult& result, const std::vector<SampleResult>& random,
                         const std::string& spec_file);
/// The same as text (for the terminal and report.html).
std::string falsify_text(const Sweep& sweep, const FalsifyOptions& options,
                         const FalsifyResult& result, const std::vector<SampleResult>& random,
                         const std::string& spec_file);
/// The worst case's spec file (sample_spec_file with a header that says where it comes
/// from); `file_name` receives "worst.ltlc" (or ".json").
std::string falsify_spec_file(const Sweep& sweep, const FalsifyOptions& options,
                              const FalsifyResult& result, std::string& file_name);

}  // namespace ltlc::pipeline
