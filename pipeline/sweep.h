#pragma once
/// \file
/// Campaigns over one compiled task (docs/sweep.md): N closed-loop runs with sampled
/// starts, parameters and noise seeds, on a pool of threads, and their statistics.
///
/// Sample i is a pure function of (seed, i) and the options (control/random.h), never
/// of the thread that runs it, so the results are the same for any number of threads.
/// Every sample is also a spec: the base spec with `--set` overrides (`start.R1=x,y`,
/// `k1=v`, `seed=n`), which is how a failure is written out as a file that `ltlc run`
/// reproduces (pipeline/sweep_output.h).
///
/// Threads: the spec work (overrides, retune_task) happens on the calling thread; the
/// workers only simulate Tasks (pipeline/closed_loop.h).

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frontend/cancel.h"
#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "pipeline/task.h"

namespace ltlc::pipeline {

/// A parameter sampled per run (`--vary k1=1.5..3`, `--vary k1=N(2,0.2)`).
struct VariedParameter {
  enum class Distribution : std::uint8_t { Uniform, Normal };
  std::string name;  ///< a `--set` key of a number: k1, eps3, T_s, gain.pf1, ...
  Distribution distribution = Distribution::Uniform;
  double a = 0;  ///< Uniform: the low end; Normal: the mean
  double b = 0;  ///< Uniform: the high end; Normal: σ
};

/// Parses "NAME=LO..HI" or "NAME=N(MEAN,SIGMA)"; an error message on failure.
std::optional<VariedParameter> parse_varied_parameter(const std::string& text, std::string& error);

/// Where the starts come from.
struct StartSampling {
  enum class Mode : std::uint8_t {
    Spec,  ///< the spec's starts (only parameters and noise vary)
    Free,  ///< uniform in the free workspace, robot by robot, with a minimum separation
    Box,   ///< uniform in the box [x0, x1] × [y0, y1] (every robot), same separation rule
  };
  Mode mode = Mode::Free;
  /// Centres at least this far apart, and never closer than r_i + r_j.
  double min_separation = 0;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  ///< Box
  /// Draws per robot before the campaign is rejected (`sweep-start-rejected`).
  std::uint32_t max_tries = 1000;
};

/// Where the start headings of the unicycle robots come from (docs/sweep.md, "Starts").
struct HeadingSampling {
  enum class Mode : std::uint8_t {
    Spec,   ///< the spec's headings (after the base overrides)
    Free,   ///< uniform on [−π, π)
    Range,  ///< uniform on [lo, hi) (every unicycle), hi − lo ≤ 2π
  };
  Mode mode = Mode::Free;
  double lo = 0, hi = 0;  ///< Range
};

struct SweepOptions {
  std::uint64_t samples = 0;
  std::uint64_t seed = 0;
  StartSampling starts;
  HeadingSampling headings;
  std::vector<VariedParameter> vary;
  /// Overrides of the base spec applied to every sample before its own (they are
  /// already in the spec handed to prepare_sweep; kept to write sample specs).
  std::vector<std::string> base_overrides;
  bool lookahead = true;
};

/// The inputs of one sample, as overrides of the base spec.
struct SampleInputs {
  std::uint64_t index = 0;
  std::vector<double> start;  ///< stacked robot coordinates
  /// Start headings (radians), one per unicycle robot in robot order (empty without any).
  std::vector<double> headings;
  std::vector<std::pair<std::string, double>> parameters;  ///< in --vary order
  std::optional<std::uint64_t> noise_seed;                 ///< when the spec has noise
  std::uint32_t start_rejections = 0;  ///< draws rejected before this start was found
  /// `start.R=x,y`, `heading.R=θ`, `NAME=v`, `seed=n` (without the base overrides).
  std::vector<std::string> overrides(const spec::Spec& spec) const;
};

enum class SampleOutcome : std::uint8_t {
  Converged,
  NotConverged,  ///< not by the horizon
  Collision,
  Infeasible,  ///< left the workspace / free space
  NotFinite,
  ToleranceUnmet,  ///< the integrator could not meet the tolerances
  Blocked,         ///< Δ could not step (or no initial state)
  Invalid,         ///< the sampled parameters are outside their ranges (not simulated)
  Error,           ///< the run threw
  Crashed,         ///< the worker process running it died (a signal, or exited)
  Timeout,         ///< it ran longer than the per-sample time limit and was killed
};
const char* to_string(SampleOutcome o);
std::optional<SampleOutcome> sample_outcome_from_string(std::string_view s);
inline constexpr std::size_t kSampleOutcomes = 11;
/// Whether a result carries simulation metrics (clearances, times): not for samples
/// that were not simulated or whose run did not finish.
inline bool has_metrics(SampleOutcome o) {
  return o != SampleOutcome::Invalid && o != SampleOutcome::Error && o != SampleOutcome::Crashed &&
         o != SampleOutcome::Timeout;
}

struct SampleResult {
  SampleInputs inputs;
  SampleOutcome outcome = SampleOutcome::Error;
  double time_to_converge = -1;  ///< −1: did not converge
  double end_time = 0;           ///< time of the last sample
  double min_clearance = 0;      ///< robot pairs (∞ for one robot)
  double min_wall_clearance = 0;
  /// Robot–obstacle pairs: min over samples of ‖x_i − c_o‖ − r_i − ρ_o (∞ without obstacles).
  double min_obstacle_clearance = std::numeric_limits<double>::infinity();
  std::uint32_t controller_switches = 0;
  std::uint32_t transitions = 0;
  std::uint64_t rhs_evaluations = 0;
  std::string reason;  ///< the stop reason and message, or the error
};

/// A prepared campaign: the base task, the spec, every sample's inputs.
struct Sweep {
  const spec::Spec* spec = nullptr;
  const Task* base = nullptr;
  SweepOptions options;
  std::vector<SampleInputs> inputs;  ///< index order
  std::uint64_t start_rejections = 0;
};

/// Validates the options against the spec and draws every sample's inputs.  Bad options
/// (no samples, min > max, σ < 0, an unknown or non-numeric parameter, a box outside the
/// workspace, a heading range with min > max or wider than 2π or on a spec without
/// unicycles, a start that cannot be placed after max_tries draws) are diagnostics;
/// nullopt then.  `spec` (with the base overrides applied) and `base` (its task) must
/// outlive the result.
std::optional<Sweep> prepare_sweep(const spec::Spec& spec, const Task& base,
                                   const SweepOptions& options, Diagnostics& diags);

/// The spec of sample `in` (base spec + its overrides); nullopt and `error` if the
/// sampled values are outside their ranges.
std::optional<spec::Spec> sample_spec(const Sweep& sweep, const SampleInputs& in,
                                      std::string& error);

/// Runs one sample: `task` with the sample's parameters (retune_task; the base task when
/// only the start varies) from the sample's start.  Never throws.
SampleResult run_sample(const Task& task, const SampleInputs& in, bool lookahead);

/// How the samples run in parallel (docs/sweep.md, "Isolation").
enum class SweepIsolation : std::uint8_t {
  /// Threads of this process: cheapest, but a sample that crashes takes the campaign
  /// with it and a runaway one cannot be stopped.
  Threads,
  /// A pool of forked worker processes (POSIX): a sample that dies by a signal is
  /// recorded as `crashed` and one that exceeds `sample_timeout` is killed and recorded
  /// as `timeout`; the worker is replaced and the campaign goes on.
  Processes,
};

/// Runs one sample in a worker: the default is the sample's own task (sample_spec,
/// retune_task, run_sample).  Replaceable so that the tests can make a sample really
/// crash or hang; not reachable from the command line.
using SampleRunner = std::function<SampleResult(const Task& task, const SampleInputs& in)>;

struct SweepRunOptions {
  unsigned jobs = 1;  ///< threads or worker processes (≥ 1)
  SweepIsolation isolation = SweepIsolation::Threads;
  /// Processes: wall-clock seconds one sample may take before its worker is killed
  /// (0: no limit).
  double sample_timeout = 0;
  SampleRunner runner;  ///< empty: run_sample
  /// Polled on the calling thread between samples (and every 100 ms while it waits for
  /// worker processes): true stops the campaign with ltlc::Cancelled, the samples in
  /// flight abandoned (threads finish theirs; processes are killed).
  std::function<bool()> cancelled;
  /// Samples already done (e.g. read back from runs.jsonl): kept, not run again.
  std::vector<SampleResult> done;
  /// Called after each batch with all results so far (index order, complete prefix
  /// first): e.g. to write runs.jsonl so that a killed campaign loses only the batch
  /// in flight.  Runs on the calling thread.
  std::function<void(const std::vector<const SampleResult*>& finished)> checkpoint;
  /// Called from a worker thread (under a lock) after each sample.
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;
  std::uint64_t batch = 256;
};

/// Runs every sample not in `options.done`; the results in index order.
std::vector<SampleResult> run_sweep(const Sweep& sweep, const SweepRunOptions& options);

/// Runs the samples `indices` (into sweep.inputs) with the pool of `options` (jobs,
/// isolation, sample_timeout, runner, progress; not done/checkpoint/batch); the results
/// in the order of `indices`.  The building block of run_sweep and of the MPI
/// distribution (pipeline/sweep_mpi.h).
std::vector<SampleResult> run_samples(const Sweep& sweep, const std::vector<std::uint64_t>& indices,
                                      const SweepRunOptions& options);

// ---- statistics (docs/sweep.md, "Summary") ----

/// The Wilson score interval for k successes in n trials at normal quantile z
/// (z = 1.959963984540054 for 95 %).  n must be > 0.
std::pair<double, double> wilson_interval(std::uint64_t k, std::uint64_t n,
                                          double z = 1.959963984540054);

/// The q-quantile of `sorted` (ascending, not empty) by linear interpolation between
/// order statistics (Hyndman and Fan's definition 7, R's default).
double quantile(const std::vector<double>& sorted, double q);

}  // namespace ltlc::pipeline
