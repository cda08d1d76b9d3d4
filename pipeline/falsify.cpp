#include "pipeline/falsify.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>

#include "control/random.h"
#include "frontend/number_format.h"
#include "pipeline/sweep_output.h"

namespace ltlc::pipeline {

const char* to_string(FalsifyMetric m) {
  switch (m) {
    case FalsifyMetric::MinClearance:
      return "min_clearance";
    case FalsifyMetric::MinWallClearance:
      return "min_wall_clearance";
    case FalsifyMetric::MinObstacleClearance:
      return "min_obstacle_clearance";
    case FalsifyMetric::TimeToConverge:
      return "time_to_converge";
  }
  return "min_clearance";
}

std::optional<FalsifyMetric> falsify_metric_from_string(std::string_view s) {
  for (FalsifyMetric m : {FalsifyMetric::MinClearance, FalsifyMetric::MinWallClearance,
                          FalsifyMetric::MinObstacleClearance, FalsifyMetric::TimeToConverge}) {
    if (s == to_string(m)) return m;
  }
  return std::nullopt;
}

std::string falsify_metric_names() {
  return "min_clearance, min_wall_clearance, min_obstacle_clearance, time_to_converge";
}

std::optional<double> metric_value(FalsifyMetric m, const SampleResult& r) {
  if (!has_metrics(r.outcome)) return std::nullopt;
  switch (m) {
    case FalsifyMetric::MinClearance:
      return r.min_clearance;
    case FalsifyMetric::MinWallClearance:
      return r.min_wall_clearance;
    case FalsifyMetric::MinObstacleClearance:
      return r.min_obstacle_clearance;
    case FalsifyMetric::TimeToConverge:
      return r.outcome == SampleOutcome::Converged ? r.time_to_converge
                                                   : std::numeric_limits<double>::infinity();
  }
  return std::nullopt;
}

bool worse(FalsifyMetric m, double a, double b) {
  return m == FalsifyMetric::TimeToConverge ? a > b : a < b;
}

namespace {

// The search space, scaled to [0, 1]^d: per robot (u, v) mapped as the sweep's sampler
// maps its draws (polar in the disk of admissible centres, or the box), then one
// coordinate per unicycle's heading when the sweep samples headings, then one
// coordinate per varied parameter.
struct Space {
  const Sweep& sweep;
  std::size_t robots = 0;
  bool starts = false;

  std::size_t unicycles() const {
    std::size_t n = 0;
    for (const spec::Robot& r : sweep.spec->robots) n += r.is_unicycle() ? 1 : 0;
    return n;
  }
  bool headings() const {
    return sweep.options.headings.mode != HeadingSampling::Mode::Spec && unicycles() > 0;
  }
  std::size_t dim() const {
    return (starts ? 2 * robots : 0) + (headings() ? unicycles() : 0) + sweep.options.vary.size();
  }

  // The inputs of point x; the separation violation (0: a start of the sampled space).
  SampleInputs inputs(const std::vector<double>& x, std::uint64_t index, double& violation) const {
    const spec::Spec& spec = *sweep.spec;
    const StartSampling& s = sweep.options.starts;
    SampleInputs in;
    in.index = index;
    std::size_t k = 0;
    if (starts) {
      const double cx = spec.workspace.center.x, cy = spec.workspace.center.y;
      const double R = spec.workspace.radius;
      in.start.assign(2 * robots, 0.0);
      for (std::size_t r = 0; r < robots; ++r) {
        const double u = x[k++], v = x[k++];
        const double rad = spec.robots[r].radius;
        if (s.mode == StartSampling::Mode::Box) {
          in.start[2 * r] = s.x0 + (s.x1 - s.x0) * u;
          in.start[2 * r + 1] = s.y0 + (s.y1 - s.y0) * v;
        } else {
          // Slightly inside R − r_i, as the sampler's strict test demands.
          const double rho = (R - rad) * (1 - 1e-9) * std::sqrt(u);
          const double th = 6.283185307179586 * v;
          in.start[2 * r] = cx + rho * std::cos(th);
          in.start[2 * r + 1] = cy + rho * std::sin(th);
        }
      }
    } else {
      in.start = spec.start_state();
    }
    const HeadingSampling& hs = sweep.options.headings;
    const bool draw_headings = headings();
    for (const spec::Robot& r : spec.robots) {
      if (!r.is_unicycle()) continue;
      if (!draw_headings) {
        in.headings.push_back(r.unicycle.heading);
        continue;
      }
      const double lo = hs.mode == HeadingSampling::Mode::Range ? hs.lo : -3.141592653589793;
      const double hi = hs.mode == HeadingSampling::Mode::Range ? hs.hi : 3.141592653589793;
      in.headings.push_back(lo + (hi - lo) * std::min(x[k++], 1 - 1e-16));
    }
    // The disks the navigation function keeps free: a unicycle's around its off-axis
    // point, of radius r + ℓ (docs/control.md, "Unicycle robots").
    std::vector<double> px(robots), py(robots), rc(robots);
    for (std::size_t a = 0, u = 0; a < robots; ++a) {
      const spec::Robot& r = spec.robots[a];
      const double ell = r.is_unicycle() ? r.unicycle.offset : 0.0;
      const double th = r.is_unicycle() ? in.headings[u++] : 0.0;
      px[a] = in.start[2 * a] + ell * std::cos(th);
      py[a] = in.start[2 * a + 1] + ell * std::sin(th);
      rc[a] = r.radius + ell;
    }
    violation = 0;
    for (std::size_t a = 0; a < robots; ++a) {
      if (draw_headings || starts) {
        const double wall = spec.workspace.clearance({px[a], py[a]});
        if (spec.robots[a].is_unicycle() && wall <= rc[a]) violation += rc[a] - wall;
      }
      for (std::size_t b = 0; b < a; ++b) {
        const double d = std::hypot(in.start[2 * a] - in.start[2 * b],
                                    in.start[2 * a + 1] - in.start[2 * b + 1]);
        const double need =
            std::max(s.min_separation, spec.robots[a].radius + spec.robots[b].radius) * (1 + 1e-12);
        if (starts && d <= need) violation += need - d;
        const double dc = std::hypot(px[a] - px[b], py[a] - py[b]);
        const double needc = (rc[a] + rc[b]) * (1 + 1e-12);
        if ((starts || draw_headings) && dc <= needc) violation += needc - dc;
      }
    }
    for (const VariedParameter& p : sweep.options.vary) {
      const double u = x[k++];
      const double value = p.distribution == VariedParameter::Distribution::Uniform
                               ? p.a + (p.b - p.a) * u
                               : p.a + p.b * (6 * u - 3);
      in.parameters.emplace_back(p.name, value);
    }
    return in;
  }
};

bool noisy(const spec::Spec& s) {
  return s.sim.observation_noise > 0 || s.sim.disturbance > 0 || s.sim.sampling_jitter > 0;
}

struct Search {
  const Sweep& sweep;
  const FalsifyOptions& options;
  Space space;
  FalsifyResult result;
  std::uint64_t limit = 0;  // simulations allowed so far (the phase's end)
  std::uint64_t calls = 0;
  std::optional<std::uint64_t> noise_seed;
  std::vector<double> best_x;
  double best_objective = std::numeric_limits<double>::infinity();

  // Minimised: the metric (clearances) or its negative (times); rejected points and
  // samples without metrics get a penalty above every simulated value.
  double objective(const std::vector<double>& x) {
    ++calls;
    if (result.evaluations.size() >= limit || calls > 50 * options.budget ||
        (options.cancelled && options.cancelled())) {
      throw nlopt::forced_stop();
    }
    double violation = 0;
    SampleInputs in = space.inputs(x, result.evaluations.size(), violation);
    if (violation > 0) {
      ++result.rejected_points;
      return 1e6 + violation;
    }
    in.noise_seed = noise_seed;
    std::string err;
    std::optional<spec::Spec> s = sample_spec(sweep, in, err);
    SampleResult r;
    if (!s) {
      r.inputs = in;
      r.outcome = SampleOutcome::Invalid;
      r.reason = err;
      ++result.rejected_points;
      return 1e6 + 1;
    }
    const bool retune = !sweep.options.vary.empty() || noisy(*sweep.spec);
    if (retune) {
      const Task task = retune_task(*sweep.base, *s);
      r = run_sample(task, in, sweep.options.lookahead);
    } else {
      r = run_sample(*sweep.base, in, sweep.options.lookahead);
    }
    const std::optional<double> v = metric_value(options.metric, r);
    double f = 1e6;
    if (v) {
      const double value = std::isinf(*v) ? 1e5 : *v;  // not converged: the worst time
      f = options.metric == FalsifyMetric::TimeToConverge ? -value : value;
      if (result.evaluations.empty() ||
          !metric_value(options.metric, result.evaluations[result.worst]) ||
          worse(options.metric, *v,
                *metric_value(options.metric, result.evaluations[result.worst]))) {
        result.worst = result.evaluations.size();
        result.worst_value = *v;
      }
    }
    if (f < best_objective) {
      best_objective = f;
      best_x = x;
    }
    result.evaluations.push_back(std::move(r));
    return f;
  }

  static double callback(const std::vector<double>& x, std::vector<double>& grad, void* data) {
    (void)grad;  // derivative-free methods only
    return static_cast<Search*>(data)->objective(x);
  }

  void run(nlopt::algorithm algo, std::vector<double> x0, std::uint64_t sims,
           const std::vector<double>& step) {
    limit = std::min<std::uint64_t>(options.budget, result.evaluations.size() + sims);
    if (result.evaluations.size() >= limit) return;
    const unsigned d = static_cast<unsigned>(space.dim());
    nlopt::opt opt(algo, d);
    opt.set_lower_bounds(std::vector<double>(d, 0.0));
    opt.set_upper_bounds(std::vector<double>(d, 1.0));
    opt.set_min_objective(callback, this);
    opt.set_maxeval(static_cast<int>(std::min<std::uint64_t>(50 * options.budget, 1u << 30)));
    if (algo == nlopt::GN_ISRES) opt.set_population(std::max(10u, 2 * (d + 1)));
    if (!step.empty()) opt.set_initial_step(step);
    opt.set_xtol_rel(1e-6);
    double f = 0;
    try {
      opt.optimize(x0, f);
    } catch (const nlopt::forced_stop&) {
      // The phase's budget is spent (or the run was cancelled): the best point so far
      // is kept by objective().
    } catch (const nlopt::roundoff_limited&) {
    }
  }
};

}  // namespace

FalsifyResult falsify(const Sweep& sweep, const FalsifyOptions& options) {
  Search s{sweep,
           options,
           Space{sweep, sweep.spec->robots.size(),
                 sweep.options.starts.mode != StartSampling::Mode::Spec},
           {},
           0,
           0,
           std::nullopt,
           {},
           std::numeric_limits<double>::infinity()};
  const std::size_t d = s.space.dim();
  if (d == 0) {
    throw InvalidArgument(
        "--falsify needs a space to search: sampled starts (--starts free or box), sampled "
        "headings or --vary");
  }
  if (noisy(*sweep.spec)) {
    s.noise_seed =
        control::random_bits(sweep.options.seed, control::RandomStream::SweepSeed, 0) >> 11;
  }
  nlopt::srand(options.seed);
  const auto global = static_cast<std::uint64_t>(
      std::llround(static_cast<double>(options.budget) * options.global_share));
  // The global phase starts from sample 0 of the sweep's own sampler: a feasible point.
  std::vector<double> x0(d, 0.5);
  s.run(nlopt::GN_ISRES, x0, global, {});
  s.result.global_simulations = s.result.evaluations.size();
  if (!s.best_x.empty() && !(options.cancelled && options.cancelled())) {
    // The local refinement around the best point, with steps of 5 % of the range.
    s.run(nlopt::LN_COBYLA, s.best_x, options.budget - s.result.evaluations.size(),
          std::vector<double>(d, 0.05));
  }
  s.result.local_simulations = s.result.evaluations.size() - s.result.global_simulations;
  return s.result;
}

}  // namespace ltlc::pipeline

namespace ltlc::pipeline {

namespace {

std::string value_text(FalsifyMetric m, std::optional<double> v) {
  if (!v) return "none";
  if (std::isinf(*v) && m == FalsifyMetric::TimeToConverge) return "not converged";
  return format_number(*v);
}

nlohmann::ordered_json value_json(std::optional<double> v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return *v;
}

}  // namespace

std::optional<std::size_t> random_worst(FalsifyMetric m, const std::vector<SampleResult>& rs) {
  std::optional<std::size_t> w;
  for (std::size_t k = 0; k < rs.size(); ++k) {
    const std::optional<double> v = metric_value(m, rs[k]);
    if (!v) continue;
    if (!w || worse(m, *v, *metric_value(m, rs[*w]))) w = k;
  }
  return w;
}

std::string falsify_json(const Sweep& sweep, const FalsifyOptions& o, const FalsifyResult& r,
                         const std::vector<SampleResult>& random, const std::string& spec_file) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["format"] = "ltlc-sweep-falsify";
  j["version"] = 1;
  j["task"] = sweep.spec->name;
  j["metric"] = to_string(o.metric);
  j["budget"] = o.budget;
  j["simulations"] = r.evaluations.size();
  j["global"] = {{"method", r.global_method}, {"simulations", r.global_simulations}};
  j["local"] = {{"method", r.local_method}, {"simulations", r.local_simulations}};
  j["rejected_points"] = r.rejected_points;
  Json worst = nullptr;
  std::optional<double> fv;
  if (!r.evaluations.empty()) {
    const SampleResult& w = r.evaluations[r.worst];
    fv = metric_value(o.metric, w);
    worst = Json::object();
    worst["evaluation"] = w.inputs.index;
    worst["value"] = value_json(fv);
    worst["outcome"] = to_string(w.outcome);
    worst["start"] = w.inputs.start;
    if (!w.inputs.headings.empty()) worst["heading"] = w.inputs.headings;
    Json params = Json::object();
    for (const auto& [k, v] : w.inputs.parameters) params[k] = v;
    worst["parameters"] = params;
    worst["seed"] = w.inputs.noise_seed ? Json(*w.inputs.noise_seed) : Json(nullptr);
    worst["spec"] = spec_file;
  }
  j["worst"] = worst;
  Json rnd;
  rnd["samples"] = random.size();
  const std::optional<std::size_t> rw = random_worst(o.metric, random);
  std::optional<double> rv;
  if (rw) rv = metric_value(o.metric, random[*rw]);
  rnd["worst"] =
      rw ? Json{{"sample", random[*rw].inputs.index}, {"value", value_json(rv)}} : Json(nullptr);
  j["random"] = rnd;
  // Which search found the worse case with the same number of simulations.
  std::string verdict = "equal";
  if (fv && (!rv || worse(o.metric, *fv, *rv))) verdict = "falsification";
  if (rv && (!fv || worse(o.metric, *rv, *fv))) verdict = "random";
  j["worse_case_found_by"] = verdict;
  return j.dump(2) + "\n";
}

std::string falsify_text(const Sweep& sweep, const FalsifyOptions& o, const FalsifyResult& r,
                         const std::vector<SampleResult>& random, const std::string& spec_file) {
  (void)sweep;
  std::string s = "falsification of " + std::string(to_string(o.metric)) + ": " +
                  std::to_string(r.evaluations.size()) + " simulations (" + r.global_method + " " +
                  std::to_string(r.global_simulations) + ", then " + r.local_method + " " +
                  std::to_string(r.local_simulations) + ")\n";
  std::optional<double> fv;
  if (!r.evaluations.empty()) fv = metric_value(o.metric, r.evaluations[r.worst]);
  s += "  worst found     " + value_text(o.metric, fv);
  if (!r.evaluations.empty()) {
    s += " (" + std::string(to_string(r.evaluations[r.worst].outcome)) + "), spec " + spec_file;
  }
  s += "\n";
  const std::optional<std::size_t> rw = random_worst(o.metric, random);
  s += "  random sampling " +
       value_text(o.metric, rw ? metric_value(o.metric, random[*rw]) : std::nullopt);
  if (rw) s += " (sample " + std::to_string(random[*rw].inputs.index) + ")";
  s += " with " + std::to_string(random.size()) + " simulations\n";
  return s;
}

std::string falsify_spec_file(const Sweep& sweep, const FalsifyOptions& o, const FalsifyResult& r,
                              std::string& file_name) {
  std::string name;
  std::string text = sample_spec_file(sweep, r.evaluations.at(r.worst).inputs, name);
  const std::string ext = name.substr(name.rfind('.'));
  file_name = "worst" + ext;
  if (ext == ".ltlc") {
    // Replace the sweep's header (its first two comment lines) with this one's.
    std::size_t cut = 0;
    for (int k = 0; k < 2; ++k) cut = text.find('\n', cut) + 1;
    text = "# The worst case of " + std::string(to_string(o.metric)) +
           " found by `ltlc sweep --falsify` (evaluation " +
           std::to_string(r.evaluations[r.worst].inputs.index) + "), with its values written " +
           "in.\n# Reproduce: ltlc run " + file_name + " -o DIR\n" + text.substr(cut);
  }
  return text;
}

}  // namespace ltlc::pipeline
