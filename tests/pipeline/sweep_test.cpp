// Campaigns (pipeline/sweep.h, docs/sweep.md): the statistics against hand-derived
// values, sampling that depends only on (seed, i), thread-count independence, and the
// second opinion that matters most: each sample's written spec file, read back,
// compiled and simulated on its own, gives exactly the sweep's result.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "control/random.h"
#include "frontend/number_format.h"
#include "frontend/spec_params.h"
#include "frontend/spec_parse.h"
#include "pipeline/closed_loop.h"
#include "pipeline/compile.h"
#include "pipeline/falsify.h"
#include "pipeline/simulate.h"
#include "pipeline/source.h"
#include "pipeline/sweep.h"
#include "pipeline/sweep_output.h"

namespace ltlc::pipeline {
namespace {

constexpr double kZ = 1.959963984540054;

TEST(SweepStats, WilsonIntervalMatchesHandDerivedValues) {
  // k = n: the lower end is n / (n + z²), the upper end 1.
  auto [lo8, hi8] = wilson_interval(8, 8);
  EXPECT_NEAR(lo8, 8 / (8 + kZ * kZ), 1e-15);
  EXPECT_DOUBLE_EQ(hi8, 1.0);
  // k = 0: [0, z² / (n + z²)].
  auto [lo0, hi0] = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(lo0, 0.0);
  EXPECT_NEAR(hi0, kZ * kZ / (10 + kZ * kZ), 1e-15);
  // 5 of 10: symmetric around 1/2; the tabulated Wilson interval is 0.2366 .. 0.7634.
  auto [lo5, hi5] = wilson_interval(5, 10);
  EXPECT_NEAR(lo5, 0.2366, 5e-5);
  EXPECT_NEAR(hi5, 0.7634, 5e-5);
  EXPECT_NEAR(lo5 + hi5, 1.0, 1e-15);
  // 295 of 300: p = 0.98333, z²/n = 0.012805, centre 0.977222, half-width 0.015638.
  auto [lo, hi] = wilson_interval(295, 300);
  EXPECT_NEAR(lo, 0.961584, 2e-6);
  EXPECT_NEAR(hi, 0.992861, 2e-6);
  EXPECT_THROW(wilson_interval(1, 0), InvalidArgument);
}

TEST(SweepStats, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile(v, 0), 1);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 1), 4);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.3), 7);
}

TEST(SweepRandom, NormalDrawsHaveMeanZeroAndUnitVariance) {
  double sum = 0, sq = 0;
  constexpr int kN = 200000;
  for (int i = 0; i < kN; ++i) {
    const double z = control::standard_normal(42, control::RandomStream::Disturbance,
                                              static_cast<std::uint64_t>(i));
    sum += z;
    sq += z * z;
  }
  // Standard errors: 1/√N ≈ 0.0022 for the mean, √(2/N) ≈ 0.0032 for the variance.
  EXPECT_NEAR(sum / kN, 0.0, 0.012);
  EXPECT_NEAR(sq / kN, 1.0, 0.016);
}

TEST(SweepParse, VaryAcceptsRangesAndNormalsAndRejectsTheRest) {
  std::string err;
  auto u = parse_varied_parameter("k1=1.5..3", err);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->name, "k1");
  EXPECT_EQ(u->a, 1.5);
  EXPECT_EQ(u->b, 3);
  auto n = parse_varied_parameter("gain.pf1=N(6,0.5)", err);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->distribution, VariedParameter::Distribution::Normal);
  EXPECT_FALSE(parse_varied_parameter("k1=3..1", err));
  EXPECT_NE(err.find("min > max"), std::string::npos);
  EXPECT_FALSE(parse_varied_parameter("k1=N(1,-1)", err));
  EXPECT_NE(err.find("negative"), std::string::npos);
  EXPECT_FALSE(parse_varied_parameter("k1=abc", err));
  EXPECT_FALSE(parse_varied_parameter("=1..2", err));
}

struct Paper {
  spec::Spec spec;
  Task task;
};

// The paper's spec with a short horizon (the tests need a few runs, not 30 s each)
// and the given overrides.
Paper paper(const std::vector<std::string>& sets) {
  Diagnostics d;
  auto sp = load_spec(std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004.ltlc", d);
  if (!sp || !spec::apply_overrides(*sp, sets, d)) throw std::runtime_error(render_text(d));
  Compiled c = compile(*sp, {}, d);
  if (!c.task) throw std::runtime_error(render_text(d));
  return {std::move(*sp), std::move(*c.task)};
}

SweepOptions options(std::uint64_t n, std::vector<std::string> sets) {
  SweepOptions o;
  o.samples = n;
  o.seed = 11;
  o.starts.min_separation = 0.2;
  o.base_overrides = std::move(sets);
  return o;
}

TEST(Sweep, SampleIDependsOnlyOnSeedAndIndex) {
  const std::vector<std::string> sets{"horizon=2"};
  const Paper p = paper(sets);
  SweepOptions a = options(5, sets), b = options(12, sets);
  std::string err;
  a.vary.push_back(*parse_varied_parameter("k1=1.5..3", err));
  b.vary = a.vary;
  Diagnostics d;
  auto sa = prepare_sweep(p.spec, p.task, a, d);
  auto sb = prepare_sweep(p.spec, p.task, b, d);
  ASSERT_TRUE(sa && sb) << render_text(d);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(sa->inputs[i].start, sb->inputs[i].start);
    EXPECT_EQ(sa->inputs[i].parameters, sb->inputs[i].parameters);
  }
  EXPECT_NE(sa->inputs[0].start, sa->inputs[1].start);
  // The start oracle: inside the workspace, centres ≥ 0.2 apart.
  for (const SampleInputs& in : sb->inputs) {
    for (std::size_t r = 0; r < p.spec.robots.size(); ++r) {
      EXPECT_LT(std::hypot(in.start[2 * r], in.start[2 * r + 1]) + p.spec.robots[r].radius,
                p.spec.workspace.radius);
      for (std::size_t q = 0; q < r; ++q) {
        EXPECT_GE(std::hypot(in.start[2 * r] - in.start[2 * q],
                             in.start[2 * r + 1] - in.start[2 * q + 1]),
                  0.2);
      }
    }
    EXPECT_GE(in.parameters[0].second, 1.5);
    EXPECT_LE(in.parameters[0].second, 3);
  }
}

TEST(Sweep, BadOptionsAreDiagnostics) {
  const Paper p = paper({"horizon=2"});
  auto codes = [&](SweepOptions o) {
    Diagnostics d;
    EXPECT_FALSE(prepare_sweep(p.spec, p.task, o, d));
    std::string out;
    for (const Diagnostic& x : d) out += x.code + " ";
    return out;
  };
  SweepOptions o = options(0, {});
  EXPECT_EQ(codes(o), "sweep-bad-option ");
  o = options(3, {});
  o.starts.mode = StartSampling::Mode::Box;
  o.starts.x0 = -1.6;
  o.starts.x1 = 0;
  o.starts.y0 = 0;
  o.starts.y1 = 0.5;
  EXPECT_EQ(codes(o), "sweep-start-box ");
  o = options(3, {});
  o.starts.min_separation = 3;  // more than the workspace's diameter
  EXPECT_EQ(codes(o), "sweep-start-rejected ");
  o = options(3, {});
  o.vary.push_back({"seed", VariedParameter::Distribution::Uniform, 0, 1});
  EXPECT_EQ(codes(o), "sweep-bad-option ");
}

// The sweep against separate runs: every sample's spec file, parsed, compiled and
// simulated alone, reproduces the sweep's result exactly (noise, jitter and varied
// parameters included).
TEST(Sweep, ResultsEqualSeparateRunsOfTheWrittenSampleSpecs) {
  const std::vector<std::string> sets{"horizon=3", "observation_noise=0.01", "disturbance=0.02",
                                      "sampling_jitter=0.002"};
  const Paper p = paper(sets);
  SweepOptions o = options(3, sets);
  std::string err;
  o.vary.push_back(*parse_varied_parameter("k1=1.5..3", err));
  o.vary.push_back(*parse_varied_parameter("gain.pf1=N(6,0.5)", err));
  Diagnostics d;
  auto sw = prepare_sweep(p.spec, p.task, o, d);
  ASSERT_TRUE(sw) << render_text(d);
  SweepRunOptions ro;
  ro.jobs = 2;
  const std::vector<SampleResult> rs = run_sweep(*sw, ro);
  ASSERT_EQ(rs.size(), 3u);
  for (const SampleResult& r : rs) {
    SCOPED_TRACE("sample " + std::to_string(r.inputs.index));
    ASSERT_TRUE(r.inputs.noise_seed);
    std::string name;
    const std::string text = sample_spec_file(*sw, r.inputs, name);
    EXPECT_EQ(name, "sample_" + std::to_string(r.inputs.index) + ".ltlc");
    Diagnostics pd;
    auto sp = spec::parse_spec(std::make_shared<SourceFile>(name, text), pd);
    ASSERT_TRUE(sp) << render_text(pd) << text;
    EXPECT_EQ(sp->sim.seed, static_cast<double>(*r.inputs.noise_seed));
    const SimulationResult sim = simulate_spec(*sp, {}, {}, pd);
    ASSERT_TRUE(sim.run);
    const control::Trace& tr = sim.run->trace;
    EXPECT_EQ(tr.converged_at, r.time_to_converge);
    EXPECT_EQ(tr.min_pair_clearance, r.min_clearance);
    EXPECT_EQ(tr.min_wall_clearance, r.min_wall_clearance);
    EXPECT_EQ(tr.rhs_evaluations, r.rhs_evaluations);
    EXPECT_EQ(tr.samples.back().t, r.end_time);
    EXPECT_EQ(tr.controller_switches, r.controller_switches);
    // The jitter moved the sampling instants off k·T_s, by less than the jitter.
    bool off_grid = false;
    for (std::size_t k = 1; k < tr.samples.size(); ++k) {
      const double grid = decimal_multiple(static_cast<std::int64_t>(k), 0.01);
      EXPECT_GE(tr.samples[k].t, grid);
      EXPECT_LT(tr.samples[k].t, grid + 0.002);
      off_grid = off_grid || tr.samples[k].t != grid;
    }
    EXPECT_TRUE(off_grid);
  }
  // The noise matters: the same samples without it give other numbers.
  const std::vector<std::string> quiet{"horizon=3"};
  const Paper q = paper(quiet);
  SweepOptions oq = options(3, quiet);
  oq.vary = o.vary;
  auto swq = prepare_sweep(q.spec, q.task, oq, d);
  ASSERT_TRUE(swq);
  const std::vector<SampleResult> rq = run_sweep(*swq, ro);
  EXPECT_FALSE(rq[0].inputs.noise_seed);
  EXPECT_EQ(rq[0].inputs.start, rs[0].inputs.start);
  EXPECT_NE(rq[0].rhs_evaluations, rs[0].rhs_evaluations);
}

// Obstacle clearance: each sample's min robot–obstacle clearance is the one a separate
// run of its spec file records, it reads back from runs.jsonl, and summary.json has it
// only for a spec with obstacles.
TEST(Sweep, ObstacleClearanceIsRecordedPerSample) {
  Diagnostics d;
  auto sp = load_spec(std::string(LTLC_SOURCE_DIR) + "/specs/warehouse.ltlc", d);
  const std::vector<std::string> sets{"horizon=2"};
  ASSERT_TRUE(sp && spec::apply_overrides(*sp, sets, d)) << render_text(d);
  ASSERT_FALSE(sp->obstacles.empty());
  Compiled c = compile(*sp, {}, d);
  ASSERT_TRUE(c.task) << render_text(d);
  SweepOptions o = options(2, sets);
  auto sw = prepare_sweep(*sp, *c.task, o, d);
  ASSERT_TRUE(sw) << render_text(d);
  SweepRunOptions ro;
  ro.jobs = 1;
  const std::vector<SampleResult> rs = run_sweep(*sw, ro);
  ASSERT_EQ(rs.size(), 2u);
  for (const SampleResult& r : rs) {
    SCOPED_TRACE("sample " + std::to_string(r.inputs.index));
    ASSERT_TRUE(std::isfinite(r.min_obstacle_clearance));
    std::string name;
    const std::string text = sample_spec_file(*sw, r.inputs, name);
    Diagnostics pd;
    auto s = spec::parse_spec(std::make_shared<SourceFile>(name, text), pd);
    ASSERT_TRUE(s) << render_text(pd);
    const SimulationResult sim = simulate_spec(*s, {}, {}, pd);
    ASSERT_TRUE(sim.run);
    EXPECT_EQ(sim.run->trace.min_obstacle_clearance, r.min_obstacle_clearance);
    std::string err;
    auto back = parse_sample_json_line(sample_json_line(*sp, r), err);
    ASSERT_TRUE(back) << err;
    EXPECT_EQ(back->min_obstacle_clearance, r.min_obstacle_clearance);
  }
  const auto summary = nlohmann::json::parse(sweep_summary_json(*sw, rs));
  EXPECT_EQ(summary["min_obstacle_clearance"]["count"], 2);
  EXPECT_EQ(summary["min_obstacle_clearance"]["min"].get<double>(),
            std::min(rs[0].min_obstacle_clearance, rs[1].min_obstacle_clearance));
  // Without obstacles: null in summary.json and in each runs.jsonl line.
  const Paper p = paper({"horizon=0.5"});
  auto swp = prepare_sweep(p.spec, p.task, options(1, {"horizon=0.5"}), d);
  ASSERT_TRUE(swp);
  const std::vector<SampleResult> rp = run_sweep(*swp, ro);
  EXPECT_TRUE(
      nlohmann::json::parse(sweep_summary_json(*swp, rp))["min_obstacle_clearance"].is_null());
  EXPECT_TRUE(
      nlohmann::json::parse(sample_json_line(p.spec, rp[0]))["min_obstacle_clearance"].is_null());
}

TEST(Sweep, OutputsDoNotDependOnTheNumberOfThreadsAndLinesReadBack) {
  const std::vector<std::string> sets{"horizon=1.5"};
  const Paper p = paper(sets);
  SweepOptions o = options(5, sets);
  Diagnostics d;
  auto sw = prepare_sweep(p.spec, p.task, o, d);
  ASSERT_TRUE(sw) << render_text(d);
  SweepRunOptions one, two;
  one.jobs = 1;
  two.jobs = 2;
  two.batch = 2;  // several batches, each checkpointed
  std::size_t checkpoints = 0;
  two.checkpoint = [&](const std::vector<const SampleResult*>& sofar) {
    ++checkpoints;
    EXPECT_EQ(sofar.size(), std::min<std::size_t>(5, 2 * checkpoints));
  };
  const auto r1 = run_sweep(*sw, one);
  const auto r2 = run_sweep(*sw, two);
  EXPECT_EQ(checkpoints, 3u);
  EXPECT_EQ(runs_jsonl(p.spec, r1), runs_jsonl(p.spec, r2));
  EXPECT_EQ(sweep_summary_json(*sw, r1), sweep_summary_json(*sw, r2));
  EXPECT_EQ(sweep_plots(*sw, r1), sweep_plots(*sw, r2));
  // Every line reads back to itself; a resumed run keeps the lines and matches.
  for (const SampleResult& r : r1) {
    std::string err;
    const std::string line = sample_json_line(p.spec, r);
    auto back = parse_sample_json_line(line, err);
    ASSERT_TRUE(back) << err;
    EXPECT_EQ(sample_json_line(p.spec, *back), line);
  }
  SweepRunOptions resumed;
  resumed.done = {r1[0], r1[3]};
  resumed.jobs = 2;
  EXPECT_EQ(runs_jsonl(p.spec, run_sweep(*sw, resumed)), runs_jsonl(p.spec, r1));
}

TEST(SweepIsolation, ProcessesGiveTheSameFilesAsThreads) {
  const std::vector<std::string> sets{"horizon=1"};
  const Paper p = paper(sets);
  SweepOptions o = options(6, sets);
  o.vary.push_back({"k1", VariedParameter::Distribution::Uniform, 1.5, 3});
  Diagnostics d;
  auto sw = prepare_sweep(p.spec, p.task, o, d);
  ASSERT_TRUE(sw) << render_text(d);
  SweepRunOptions threads, procs;
  threads.jobs = 2;
  procs.jobs = 3;
  procs.batch = 4;
  procs.isolation = SweepIsolation::Processes;
  const auto rt = run_sweep(*sw, threads);
  const auto rp = run_sweep(*sw, procs);
  EXPECT_EQ(runs_jsonl(p.spec, rt), runs_jsonl(p.spec, rp));
  EXPECT_EQ(sweep_summary_json(*sw, rt), sweep_summary_json(*sw, rp));
}

// A sample that really crashes (SIGSEGV, abort) or never returns, in a worker process:
// recorded as crashed / timeout, its worker replaced, and every other sample's result
// is the one it has without the bad samples.
TEST(SweepIsolation, ACrashOrAHangIsRecordedAndTheCampaignGoesOn) {
  // Short samples and a generous limit: on a loaded machine under the sanitizers a
  // regular sample must still finish far inside the time limit.
  const std::vector<std::string> sets{"horizon=0.1"};
  const Paper p = paper(sets);
  Diagnostics d;
  auto sw = prepare_sweep(p.spec, p.task, options(8, sets), d);
  ASSERT_TRUE(sw) << render_text(d);
  SweepRunOptions plain;
  const auto reference = run_sweep(*sw, plain);
  SweepRunOptions ro;
  ro.jobs = 2;
  ro.batch = 5;  // the crashes and the hang fall into both batches
  ro.isolation = SweepIsolation::Processes;
  ro.sample_timeout = 3.0;
  ro.runner = [&](const Task& task, const SampleInputs& in) {
    if (in.index == 1) {
      // The default action, not a sanitizer's handler (which would exit with a status).
      std::signal(SIGSEGV, SIG_DFL);
      std::raise(SIGSEGV);
    }
    if (in.index == 4) std::abort();
    if (in.index == 6) {
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    return run_sample(task, in, true);
  };
  const auto rs = run_sweep(*sw, ro);
  ASSERT_EQ(rs.size(), 8u);
  for (const SampleResult& r : rs) {
    const std::uint64_t i = r.inputs.index;
    if (i == 1 || i == 4) {
      EXPECT_EQ(r.outcome, SampleOutcome::Crashed) << i;
      EXPECT_NE(r.reason.find(i == 1 ? "SIGSEGV" : "SIGABRT"), std::string::npos) << r.reason;
      EXPECT_FALSE(has_metrics(r.outcome));
    } else if (i == 6) {
      EXPECT_EQ(r.outcome, SampleOutcome::Timeout);
      EXPECT_NE(r.reason.find("time limit of 3 s"), std::string::npos) << r.reason;
    } else {
      EXPECT_EQ(sample_json_line(p.spec, r), sample_json_line(p.spec, reference[i])) << i;
    }
  }
  // The crashed samples read back from runs.jsonl (a resumed campaign keeps them).
  for (const SampleResult& r : rs) {
    std::string err;
    auto back = parse_sample_json_line(sample_json_line(p.spec, r), err);
    ASSERT_TRUE(back) << err;
    EXPECT_EQ(back->outcome, r.outcome);
  }
  const std::string summary = sweep_summary_json(*sw, rs);
  EXPECT_NE(summary.find("\"crashed\": 2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"timeout\": 1"), std::string::npos) << summary;
}

// The falsifier's worst case is the worst of its evaluations (a scan), every
// evaluation is the sweep's own run of its inputs, and the worst case's spec file, read
// back and compiled on its own, gives the same metric value.
TEST(SweepFalsify, TheWorstCaseIsReproducedByItsSpecFile) {
  const std::vector<std::string> sets{"horizon=2"};
  const Paper p = paper(sets);
  SweepOptions o = options(6, sets);
  o.vary.push_back({"k1", VariedParameter::Distribution::Uniform, 1.5, 3});
  Diagnostics d;
  auto sw = prepare_sweep(p.spec, p.task, o, d);
  ASSERT_TRUE(sw) << render_text(d);
  FalsifyOptions fo;
  fo.metric = FalsifyMetric::MinClearance;
  fo.budget = 10;
  fo.seed = 3;
  const FalsifyResult f = falsify(*sw, fo);
  ASSERT_EQ(f.evaluations.size(), 10u);
  EXPECT_EQ(f.global_simulations + f.local_simulations, 10u);
  double scan = std::numeric_limits<double>::infinity();
  for (const SampleResult& r : f.evaluations) {
    if (auto v = metric_value(fo.metric, r)) scan = std::min(scan, *v);
  }
  EXPECT_EQ(f.worst_value, scan);
  EXPECT_EQ(*metric_value(fo.metric, f.evaluations[f.worst]), scan);
  // Deterministic for a seed.
  const FalsifyResult again = falsify(*sw, fo);
  EXPECT_EQ(runs_jsonl(p.spec, again.evaluations), runs_jsonl(p.spec, f.evaluations));
  // The spec file, read back, compiled and simulated alone.
  std::string name;
  const std::string text = falsify_spec_file(*sw, fo, f, name);
  EXPECT_EQ(name, "worst.ltlc");
  Diagnostics d2;
  auto back = load_spec_text("worst.ltlc", text, d2);
  ASSERT_TRUE(back) << render_text(d2) << text;
  Compiled c = compile(*back, {}, d2);
  ASSERT_TRUE(c.task) << render_text(d2);
  const ClosedLoopRun run = simulate(*c.task);
  EXPECT_EQ(run.trace.min_pair_clearance, f.worst_value);
  // Unknown metric names are refused; the time metric orders the other way.
  EXPECT_FALSE(falsify_metric_from_string("max_speed"));
  EXPECT_EQ(falsify_metric_from_string("min_obstacle_clearance"),
            FalsifyMetric::MinObstacleClearance);
  SampleResult near;
  near.outcome = SampleOutcome::Converged;
  near.min_obstacle_clearance = 0.125;
  EXPECT_EQ(metric_value(FalsifyMetric::MinObstacleClearance, near), 0.125);
  EXPECT_TRUE(worse(FalsifyMetric::TimeToConverge, 5, 3));
  EXPECT_TRUE(worse(FalsifyMetric::MinClearance, 0.01, 0.02));
}

}  // namespace
}  // namespace ltlc::pipeline

namespace ltlc::pipeline {
namespace {

// ---- start headings of unicycle robots (docs/sweep.md, "Samples") ----

constexpr double kPi = 3.141592653589793;

Paper unicycles(const std::vector<std::string>& sets) {
  Diagnostics d;
  auto sp = load_spec(std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004_unicycle.ltlc", d);
  if (!sp || !spec::apply_overrides(*sp, sets, d)) throw std::runtime_error(render_text(d));
  Compiled c = compile(*sp, {}, d);
  if (!c.task) throw std::runtime_error(render_text(d));
  return {std::move(*sp), std::move(*c.task)};
}

// The oracle of a sampled unicycle start, restated from docs/control.md: the disk of
// radius r + ℓ around p = c + ℓ(cos θ, sin θ) inside the workspace and apart from every
// other robot's such disk.
void expect_free_points(const spec::Spec& s, const SampleInputs& in) {
  ASSERT_EQ(in.headings.size(), s.robots.size());
  for (std::size_t r = 0; r < s.robots.size(); ++r) {
    const double ell = s.robots[r].unicycle.offset, rc = s.robots[r].radius + ell;
    const double px = in.start[2 * r] + ell * std::cos(in.headings[r]);
    const double py = in.start[2 * r + 1] + ell * std::sin(in.headings[r]);
    EXPECT_LT(std::hypot(px, py) + rc, s.workspace.radius);
    for (std::size_t q = 0; q < r; ++q) {
      const double lq = s.robots[q].unicycle.offset;
      const double qx = in.start[2 * q] + lq * std::cos(in.headings[q]);
      const double qy = in.start[2 * q + 1] + lq * std::sin(in.headings[q]);
      EXPECT_GT(std::hypot(px - qx, py - qy), rc + s.robots[q].radius + lq);
    }
  }
}

TEST(SweepHeadings, SampledUniformlyPerSeedAndIndexWithFreeOffAxisDisks) {
  const std::vector<std::string> sets{"horizon=1"};
  const Paper p = unicycles(sets);
  SweepOptions a = options(200, sets), b = options(7, sets);
  Diagnostics d;
  auto sa = prepare_sweep(p.spec, p.task, a, d);
  auto sb = prepare_sweep(p.spec, p.task, b, d);
  ASSERT_TRUE(sa && sb) << render_text(d);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(sa->inputs[i].start, sb->inputs[i].start);
    EXPECT_EQ(sa->inputs[i].headings, sb->inputs[i].headings);
  }
  // Uniform on [−π, π): in range, and the four quarters each get about a quarter of the
  // 800 draws (binomial σ ≈ 12; ±60 is 5σ).
  std::array<int, 4> quarter{};
  for (const SampleInputs& in : sa->inputs) {
    expect_free_points(p.spec, in);
    for (double th : in.headings) {
      EXPECT_GE(th, -kPi);
      EXPECT_LT(th, kPi);
      ++quarter[std::min(3, static_cast<int>((th + kPi) / (kPi / 2)))];
    }
  }
  for (int c : quarter) EXPECT_NEAR(c, 200, 60);
  // The overrides name every heading; the sample's spec has them.
  const std::vector<std::string> ov = sa->inputs[3].overrides(p.spec);
  EXPECT_NE(
      std::find(ov.begin(), ov.end(), "heading.R2=" + format_number(sa->inputs[3].headings[1])),
      ov.end());
  std::string err;
  auto s3 = sample_spec(*sa, sa->inputs[3], err);
  ASSERT_TRUE(s3) << err;
  for (std::size_t r = 0; r < 4; ++r)
    EXPECT_EQ(s3->robots[r].unicycle.heading, sa->inputs[3].headings[r]);

  // A range bounds them; `spec` keeps the spec's (0) while the positions still vary.
  SweepOptions o = options(50, sets);
  o.headings.mode = HeadingSampling::Mode::Range;
  o.headings.lo = 0.25;
  o.headings.hi = 0.5;
  auto sr = prepare_sweep(p.spec, p.task, o, d);
  ASSERT_TRUE(sr) << render_text(d);
  for (const SampleInputs& in : sr->inputs) {
    expect_free_points(p.spec, in);
    for (double th : in.headings) {
      EXPECT_GE(th, 0.25);
      EXPECT_LT(th, 0.5);
    }
  }
  o.headings.mode = HeadingSampling::Mode::Spec;
  auto ss = prepare_sweep(p.spec, p.task, o, d);
  ASSERT_TRUE(ss) << render_text(d);
  EXPECT_EQ(ss->inputs[2].headings, std::vector<double>(4, 0.0));
  EXPECT_NE(ss->inputs[2].start, p.spec.start_state());
  // Spec starts, sampled headings: the positions stay, the headings vary.
  o.headings.mode = HeadingSampling::Mode::Free;
  o.starts.mode = StartSampling::Mode::Spec;
  auto sh = prepare_sweep(p.spec, p.task, o, d);
  ASSERT_TRUE(sh) << render_text(d);
  EXPECT_EQ(sh->inputs[2].start, p.spec.start_state());
  EXPECT_NE(sh->inputs[2].headings, std::vector<double>(4, 0.0));
  for (const SampleInputs& in : sh->inputs) expect_free_points(p.spec, in);
}

TEST(SweepHeadings, BadRangesAreDiagnostics) {
  const Paper p = unicycles({"horizon=1"});
  auto message = [&](const spec::Spec& s, const Task& t, double lo, double hi) {
    SweepOptions o = options(3, {});
    o.headings.mode = HeadingSampling::Mode::Range;
    o.headings.lo = lo;
    o.headings.hi = hi;
    Diagnostics d;
    EXPECT_FALSE(prepare_sweep(s, t, o, d));
    EXPECT_EQ(d.size(), 1u);
    return d.size() ? d.begin()->code + ": " + d.begin()->message : std::string();
  };
  EXPECT_NE(
      message(p.spec, p.task, 1, 0).find("sweep-bad-option: --heading-range [1, 0) has min > max"),
      std::string::npos);
  EXPECT_NE(message(p.spec, p.task, -4, 4).find("wider than 2 pi"), std::string::npos);
  const Paper h = paper({"horizon=1"});
  EXPECT_NE(message(h.spec, h.task, 0, 1).find("no robot of the spec has a heading"),
            std::string::npos);
}

// The second opinion: each sample's written spec file, parsed, compiled and simulated on
// its own, gives the sweep's result exactly, headings included; the sampled heading is the
// trace's first heading.
TEST(SweepHeadings, ResultsEqualSeparateRunsOfTheWrittenSampleSpecs) {
  const std::vector<std::string> sets{"horizon=2"};
  const Paper p = unicycles(sets);
  SweepOptions o = options(3, sets);
  std::string err;
  o.vary.push_back(*parse_varied_parameter("k1=1.5..3", err));
  Diagnostics d;
  auto sw = prepare_sweep(p.spec, p.task, o, d);
  ASSERT_TRUE(sw) << render_text(d);
  SweepRunOptions ro;
  ro.jobs = 2;
  const std::vector<SampleResult> rs = run_sweep(*sw, ro);
  ASSERT_EQ(rs.size(), 3u);
  for (const SampleResult& r : rs) {
    SCOPED_TRACE("sample " + std::to_string(r.inputs.index));
    ASSERT_TRUE(has_metrics(r.outcome)) << r.reason;
    std::string name;
    const std::string text = sample_spec_file(*sw, r.inputs, name);
    Diagnostics pd;
    auto sp = spec::parse_spec(std::make_shared<SourceFile>(name, text), pd);
    ASSERT_TRUE(sp) << render_text(pd) << text;
    for (std::size_t q = 0; q < 4; ++q)
      EXPECT_EQ(sp->robots[q].unicycle.heading, r.inputs.headings[q]) << text;
    const SimulationResult sim = simulate_spec(*sp, {}, {}, pd);
    ASSERT_TRUE(sim.run);
    const control::Trace& tr = sim.run->trace;
    EXPECT_EQ(tr.converged_at, r.time_to_converge);
    EXPECT_EQ(tr.min_pair_clearance, r.min_clearance);
    EXPECT_EQ(tr.min_wall_clearance, r.min_wall_clearance);
    EXPECT_EQ(tr.rhs_evaluations, r.rhs_evaluations);
    EXPECT_EQ(tr.controller_switches, r.controller_switches);
    const Eigen::VectorXd& x0 = tr.samples.front().x;
    for (std::size_t q = 0; q < 4; ++q)
      EXPECT_EQ(x0[x0.size() - 4 + static_cast<Eigen::Index>(q)], r.inputs.headings[q]);
    // runs.jsonl carries the headings and reads back to the same inputs.
    std::string perr;
    auto back = parse_sample_json_line(sample_json_line(p.spec, r), perr);
    ASSERT_TRUE(back) << perr;
    EXPECT_EQ(back->inputs.headings, r.inputs.headings);
  }
  // The headings matter: the same positions facing the spec's way give other numbers.
  SweepOptions os = o;
  os.headings.mode = HeadingSampling::Mode::Spec;
  auto sws = prepare_sweep(p.spec, p.task, os, d);
  ASSERT_TRUE(sws) << render_text(d);
  const std::vector<SampleResult> rq = run_sweep(*sws, ro);
  EXPECT_EQ(rq[0].inputs.start, rs[0].inputs.start);
  EXPECT_NE(rq[0].rhs_evaluations, rs[0].rhs_evaluations);
}

// Falsification searches the headings too: with the spec's positions the only space is
// the four headings; every evaluated point keeps the off-axis disks free, and the worst
// case's spec file, simulated alone, has its clearance.
TEST(SweepHeadings, FalsifySearchesTheHeadings) {
  const std::vector<std::string> sets{"horizon=2"};
  const Paper p = unicycles(sets);
  SweepOptions o = options(4, sets);
  o.starts.mode = StartSampling::Mode::Spec;
  Diagnostics d;
  auto sw = prepare_sweep(p.spec, p.task, o, d);
  ASSERT_TRUE(sw) << render_text(d);
  FalsifyOptions fo;
  fo.metric = FalsifyMetric::MinClearance;
  fo.budget = 8;
  fo.seed = 1;
  const FalsifyResult f = falsify(*sw, fo);
  ASSERT_FALSE(f.evaluations.empty());
  for (const SampleResult& r : f.evaluations) {
    EXPECT_EQ(r.inputs.start, p.spec.start_state());
    expect_free_points(p.spec, r.inputs);
  }
  EXPECT_NE(f.evaluations[f.worst].inputs.headings, std::vector<double>(4, 0.0));
  std::string name;
  const std::string text = falsify_spec_file(*sw, fo, f, name);
  Diagnostics d2;
  auto back = load_spec_text("worst.ltlc", text, d2);
  ASSERT_TRUE(back) << render_text(d2) << text;
  for (std::size_t q = 0; q < 4; ++q)
    EXPECT_EQ(back->robots[q].unicycle.heading, f.evaluations[f.worst].inputs.headings[q]);
  Compiled c = compile(*back, {}, d2);
  ASSERT_TRUE(c.task) << render_text(d2);
  EXPECT_EQ(simulate(*c.task).trace.min_pair_clearance, f.worst_value);
}

}  // namespace
}  // namespace ltlc::pipeline
