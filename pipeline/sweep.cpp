#include "pipeline/sweep.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <mutex>
#include <thread>

#include "control/random.h"
#include "frontend/diagnostic_codes.h"
#include "frontend/number_format.h"
#include "frontend/spec_params.h"
#include "pipeline/closed_loop.h"

namespace ltlc::pipeline {

namespace {

using control::RandomStream;

std::optional<double> parse_number(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The numeric parameter a --vary key names, by trying it as an override on a copy.
bool is_numeric_override(const spec::Spec& spec, const std::string& name, std::string& error) {
  if (name.rfind("start.", 0) == 0 || name == "seed") {
    error = "'" + name + "' cannot be varied (starts and seeds are sampled by the sweep itself)";
    return false;
  }
  spec::Spec copy = spec;
  Diagnostics d;
  // A value every numeric domain accepts (positive, ≥ 1, an integer).
  if (!spec::apply_override(copy, name + "=1", d)) {
    error = d.begin()->message;
    return false;
  }
  if (name == "navigation") {
    error = "'navigation' is not a number";
    return false;
  }
  return true;
}

struct StartSampler {
  const spec::Spec& spec;
  const StartSampling& s;
  std::uint64_t seed;

  double draw(std::uint64_t i, std::uint64_t robot, std::uint64_t attempt, int c) const {
    const std::uint64_t b = (attempt << 24) | (robot << 1) | static_cast<std::uint64_t>(c);
    return control::uniform01(control::random_bits(seed, RandomStream::SweepStart, i, b));
  }

  // Robot by robot: draw until the disk is free of the wall and of the robots placed
  // before it.  Returns false when a robot needed more than max_tries draws.
  bool place(std::uint64_t i, SampleInputs& in, std::size_t& failed_robot) const {
    const std::size_t m = spec.robots.size();
    in.start.assign(2 * m, 0.0);
    const double cx = spec.workspace.center.x, cy = spec.workspace.center.y;
    const double R = spec.workspace.radius;
    for (std::size_t r = 0; r < m; ++r) {
      const double rad = spec.robots[r].radius;
      bool placed = false;
      for (std::uint32_t t = 0; t < s.max_tries && !placed; ++t) {
        double x = 0, y = 0;
        if (s.mode == StartSampling::Mode::Box) {
          x = s.x0 + (s.x1 - s.x0) * draw(i, r, t, 0);
          y = s.y0 + (s.y1 - s.y0) * draw(i, r, t, 1);
        } else if (spec.workspace.shape == spec::WorkspaceShape::Rectangle) {
          // Uniform in the rectangle of centres that keep the robot inside.
          const spec::Point lo = spec.workspace.lower, hi = spec.workspace.upper;
          x = lo.x + rad + (hi.x - lo.x - 2 * rad) * draw(i, r, t, 0);
          y = lo.y + rad + (hi.y - lo.y - 2 * rad) * draw(i, r, t, 1);
        } else {
          // Uniform in the disk of centres that keep the robot inside: radius R − r_i.
          const double rho = (R - rad) * std::sqrt(draw(i, r, t, 0));
          const double th = 6.283185307179586 * draw(i, r, t, 1);
          x = cx + rho * std::cos(th);
          y = cy + rho * std::sin(th);
        }
        // Rejection keeps the draw uniform in the free workspace: inside, off the
        // obstacles, off the robots placed before.
        bool ok = spec.workspace.clearance({x, y}) > rad;
        for (const spec::Obstacle& o : spec.obstacles) {
          if (!(std::hypot(x - o.center.x, y - o.center.y) > rad + o.radius)) ok = false;
        }
        for (std::size_t q = 0; q < r && ok; ++q) {
          const double d = std::hypot(x - in.start[2 * q], y - in.start[2 * q + 1]);
          if (!(d >= s.min_separation && d > rad + spec.robots[q].radius)) ok = false;
        }
        if (ok) {
          in.start[2 * r] = x;
          in.start[2 * r + 1] = y;
          placed = true;
        } else {
          ++in.start_rejections;
        }
      }
      if (!placed) {
        failed_robot = r;
        return false;
      }
    }
    return true;
  }
};

bool spec_has_noise(const spec::Spec& s) {
  return s.sim.observation_noise > 0 || s.sim.disturbance > 0 || s.sim.sampling_jitter > 0;
}

}  // namespace

std::optional<VariedParameter> parse_varied_parameter(const std::string& text, std::string& error) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    error = "--vary expects NAME=LO..HI or NAME=N(MEAN,SIGMA), got '" + text + "'";
    return std::nullopt;
  }
  VariedParameter v;
  v.name = text.substr(0, eq);
  const std::string rhs = text.substr(eq + 1);
  if (rhs.size() > 3 && rhs.rfind("N(", 0) == 0 && rhs.back() == ')') {
    const std::string inner = rhs.substr(2, rhs.size() - 3);
    const std::size_t comma = inner.find(',');
    std::optional<double> mu, sigma;
    if (comma != std::string::npos) {
      mu = parse_number(std::string_view(inner).substr(0, comma));
      sigma = parse_number(std::string_view(inner).substr(comma + 1));
    }
    if (!mu || !sigma) {
      error =
          "--vary " + v.name + ": expected N(MEAN,SIGMA) with finite numbers, got '" + rhs + "'";
      return std::nullopt;
    }
    if (*sigma < 0) {
      error =
          "--vary " + v.name + ": the standard deviation " + format_number(*sigma) + " is negative";
      return std::nullopt;
    }
    v.distribution = VariedParameter::Distribution::Normal;
    v.a = *mu;
    v.b = *sigma;
    return v;
  }
  const std::size_t dots = rhs.find("..");
  std::optional<double> lo, hi;
  if (dots != std::string::npos) {
    lo = parse_number(std::string_view(rhs).substr(0, dots));
    hi = parse_number(std::string_view(rhs).substr(dots + 2));
  }
  if (!lo || !hi) {
    error = "--vary " + v.name + ": expected LO..HI or N(MEAN,SIGMA), got '" + rhs + "'";
    return std::nullopt;
  }
  if (*lo > *hi) {
    error = "--vary " + v.name + ": the range " + format_number(*lo) + ".." + format_number(*hi) +
            " has min > max";
    return std::nullopt;
  }
  v.a = *lo;
  v.b = *hi;
  return v;
}

std::vector<std::string> SampleInputs::overrides(const spec::Spec& spec) const {
  std::vector<std::string> out;
  for (std::size_t r = 0; r < spec.robots.size() && 2 * r + 1 < start.size(); ++r) {
    out.push_back("start." + spec.robots[r].name + "=" + format_number(start[2 * r]) + "," +
                  format_number(start[2 * r + 1]));
  }
  for (const auto& [name, value] : parameters) out.push_back(name + "=" + format_number(value));
  if (noise_seed) out.push_back("seed=" + std::to_string(*noise_seed));
  return out;
}

const char* to_string(SampleOutcome o) {
  switch (o) {
    case SampleOutcome::Converged:
      return "converged";
    case SampleOutcome::NotConverged:
      return "not-converged";
    case SampleOutcome::Collision:
      return "collision";
    case SampleOutcome::Infeasible:
      return "infeasible";
    case SampleOutcome::NotFinite:
      return "not-finite";
    case SampleOutcome::ToleranceUnmet:
      return "tolerance-unmet";
    case SampleOutcome::Blocked:
      return "blocked";
    case SampleOutcome::Invalid:
      return "invalid";
    case SampleOutcome::Error:
      return "error";
  }
  return "error";
}

std::optional<SampleOutcome> sample_outcome_from_string(std::string_view s) {
  for (std::size_t k = 0; k < kSampleOutcomes; ++k) {
    const auto o = static_cast<SampleOutcome>(k);
    if (s == to_string(o)) return o;
  }
  return std::nullopt;
}

std::optional<Sweep> prepare_sweep(const spec::Spec& spec, const Task& base,
                                   const SweepOptions& options, Diagnostics& diags) {
  bool ok = true;
  auto bad = [&](const DiagnosticCode& code, const std::string& msg) {
    diags.error(code, {}, msg);
    ok = false;
  };
  if (options.samples == 0) bad(diag::sweep_bad_option, "--samples must be at least 1, got 0");
  for (const VariedParameter& v : options.vary) {
    std::string err;
    if (!is_numeric_override(spec, v.name, err)) bad(diag::sweep_bad_option, "--vary: " + err);
    if (v.distribution == VariedParameter::Distribution::Uniform && v.a > v.b) {
      bad(diag::sweep_bad_option, "--vary " + v.name + ": the range has min > max");
    }
    if (v.distribution == VariedParameter::Distribution::Normal && v.b < 0) {
      bad(diag::sweep_bad_option, "--vary " + v.name + ": the standard deviation is negative");
    }
  }
  const StartSampling& st = options.starts;
  if (!(st.min_separation >= 0) || !std::isfinite(st.min_separation)) {
    bad(diag::sweep_bad_option,
        "--min-separation must be a finite number >= 0, got " + format_number(st.min_separation));
  }
  if (st.max_tries == 0) bad(diag::sweep_bad_option, "--start-tries must be at least 1");
  if (st.mode == StartSampling::Mode::Box) {
    const double cx = spec.workspace.center.x, cy = spec.workspace.center.y;
    const double R = spec.workspace.radius;
    double rmax = 0;
    for (const spec::Robot& r : spec.robots) rmax = std::max(rmax, r.radius);
    if (!(st.x0 <= st.x1) || !(st.y0 <= st.y1)) {
      bad(diag::sweep_start_box, "the start box [" + format_number(st.x0) + ", " +
                                     format_number(st.x1) + "] x [" + format_number(st.y0) + ", " +
                                     format_number(st.y1) + "] has min > max");
    } else {
      for (double x : {st.x0, st.x1}) {
        for (double y : {st.y0, st.y1}) {
          if (spec.workspace.shape == spec::WorkspaceShape::Rectangle) {
            const double c = spec.workspace.clearance({x, y});
            if (c <= rmax && ok) {
              bad(diag::sweep_start_box,
                  "the start box corner (" + format_number(x) + ", " + format_number(y) +
                      ") is outside the workspace for a robot of radius " + format_number(rmax) +
                      ": its distance to the nearest side is " + format_compared(c, rmax) +
                      " <= " + format_number(rmax));
            }
            continue;
          }
          const double d = std::hypot(x - cx, y - cy) + rmax;
          if (d >= R && ok) {
            bad(diag::sweep_start_box,
                "the start box corner (" + format_number(x) + ", " + format_number(y) +
                    ") is outside the workspace for a robot of radius " + format_number(rmax) +
                    ": |corner - centre| + r = " + format_compared(d, R) +
                    " >= " + format_number(R));
          }
        }
      }
    }
  }
  if (!ok) return std::nullopt;

  Sweep sw;
  sw.spec = &spec;
  sw.base = &base;
  sw.options = options;
  sw.inputs.resize(options.samples);
  const StartSampler sampler{spec, st, options.seed};
  const bool noise = spec_has_noise(spec);
  for (std::uint64_t i = 0; i < options.samples; ++i) {
    SampleInputs& in = sw.inputs[i];
    in.index = i;
    if (st.mode == StartSampling::Mode::Spec) {
      in.start = spec.start_state();
    } else {
      std::size_t failed = 0;
      if (!sampler.place(i, in, failed)) {
        diags.error(diag::sweep_start_rejected, {},
                    "sample " + std::to_string(i) + ": no collision-free start for robot '" +
                        spec.robots[failed].name + "' after " + std::to_string(st.max_tries) +
                        " draws (" + std::to_string(in.start_rejections) +
                        " draws rejected in this sample); lower --min-separation, enlarge "
                        "the start box or raise --start-tries");
        return std::nullopt;
      }
    }
    sw.start_rejections += in.start_rejections;
    for (std::size_t p = 0; p < options.vary.size(); ++p) {
      const VariedParameter& v = options.vary[p];
      double value = 0;
      if (v.distribution == VariedParameter::Distribution::Uniform) {
        value = v.a + (v.b - v.a) * control::uniform01(control::random_bits(
                                        options.seed, RandomStream::SweepParameter, i, p));
      } else {
        value =
            v.a + v.b * control::standard_normal(options.seed, RandomStream::SweepParameter, i, p);
      }
      in.parameters.emplace_back(v.name, value);
    }
    if (noise) {
      in.noise_seed = control::random_bits(options.seed, RandomStream::SweepSeed, i) >> 11;
    }
  }
  return sw;
}

std::optional<spec::Spec> sample_spec(const Sweep& sweep, const SampleInputs& in,
                                      std::string& error) {
  spec::Spec s = *sweep.spec;
  Diagnostics d;
  if (!spec::apply_overrides(s, in.overrides(s), d)) {
    error = d.begin()->message;
    return std::nullopt;
  }
  return s;
}

SampleResult run_sample(const Task& task, const SampleInputs& in, bool lookahead) {
  SampleResult r;
  r.inputs = in;
  try {
    RunOptions ro;
    ro.lookahead = lookahead;
    ro.start = in.start;
    const ClosedLoopRun run = simulate(task, ro);
    const control::Trace& tr = run.trace;
    r.time_to_converge = tr.converged_at;
    r.end_time = tr.samples.empty() ? 0.0 : tr.samples.back().t;
    r.min_clearance = tr.min_pair_clearance;
    r.min_wall_clearance = tr.min_wall_clearance;
    r.controller_switches = tr.controller_switches;
    r.transitions = static_cast<std::uint32_t>(run.transitions.size());
    r.rhs_evaluations = tr.rhs_evaluations;
    using SR = control::StopReason;
    if (!run.supervisor_error.empty()) {
      r.outcome = SampleOutcome::Blocked;
      r.reason = run.supervisor_error;
    } else {
      switch (tr.reason) {
        case SR::Converged:
          r.outcome = SampleOutcome::Converged;
          break;
        case SR::Horizon:
          r.outcome = SampleOutcome::NotConverged;
          break;
        case SR::Collision:
          r.outcome = SampleOutcome::Collision;
          break;
        case SR::Infeasible:
          r.outcome = SampleOutcome::Infeasible;
          break;
        case SR::NotFinite:
          r.outcome = SampleOutcome::NotFinite;
          break;
        case SR::ToleranceUnmet:
          r.outcome = SampleOutcome::ToleranceUnmet;
          break;
      }
      r.reason = std::string(control::to_string(tr.reason)) +
                 (tr.message.empty() ? "" : ": " + tr.message);
    }
  } catch (const std::exception& e) {
    r.outcome = SampleOutcome::Error;
    r.reason = e.what();
  }
  return r;
}

std::vector<SampleResult> run_sweep(const Sweep& sweep, const SweepRunOptions& options) {
  const std::uint64_t n = sweep.inputs.size();
  std::vector<std::optional<SampleResult>> results(n);
  for (const SampleResult& r : options.done) {
    if (r.inputs.index < n) results[r.inputs.index] = r;
  }
  std::vector<std::uint64_t> todo;
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!results[i]) todo.push_back(i);
  }
  std::mutex lock;
  std::uint64_t finished = n - todo.size();
  const unsigned jobs = std::max(1u, options.jobs);
  const std::uint64_t batch = std::max<std::uint64_t>(options.batch, jobs);
  const bool vary = !sweep.options.vary.empty() || spec_has_noise(*sweep.spec);
  for (std::uint64_t first = 0; first < todo.size(); first += batch) {
    const std::uint64_t last = std::min<std::uint64_t>(todo.size(), first + batch);
    // The spec work of this batch, on this thread: one Task per sample when numbers
    // other than the start change; otherwise the shared base task and a start.
    std::vector<std::optional<Task>> tasks(last - first);
    for (std::uint64_t k = first; k < last; ++k) {
      const SampleInputs& in = sweep.inputs[todo[k]];
      std::string err;
      std::optional<spec::Spec> s = sample_spec(sweep, in, err);
      if (!s) {
        SampleResult r;
        r.inputs = in;
        r.outcome = SampleOutcome::Invalid;
        r.reason = err;
        results[in.index] = std::move(r);
        continue;
      }
      if (vary) tasks[k - first] = retune_task(*sweep.base, *s);
    }
    std::atomic<std::uint64_t> next{first};
    auto worker = [&] {
      for (;;) {
        const std::uint64_t k = next.fetch_add(1);
        if (k >= last) return;
        const SampleInputs& in = sweep.inputs[todo[k]];
        if (results[in.index]) continue;  // Invalid
        SampleResult r = run_sample(tasks[k - first] ? *tasks[k - first] : *sweep.base, in,
                                    sweep.options.lookahead);
        std::lock_guard<std::mutex> g(lock);
        results[in.index] = std::move(r);
        ++finished;
        if (options.progress) options.progress(finished, n);
      }
    };
    std::vector<std::thread> pool;
    for (unsigned j = 1; j < jobs; ++j) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    if (options.checkpoint) {
      std::vector<const SampleResult*> sofar;
      for (const auto& r : results) {
        if (r) sofar.push_back(&*r);
      }
      options.checkpoint(sofar);
    }
  }
  std::vector<SampleResult> out;
  out.reserve(n);
  for (auto& r : results) out.push_back(std::move(*r));
  return out;
}

std::pair<double, double> wilson_interval(std::uint64_t k, std::uint64_t n, double z) {
  if (n == 0 || k > n) throw InvalidArgument("wilson_interval: need 0 <= k <= n and n > 0");
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double denom = 1 + z2 / nn;
  const double centre = (p + z2 / (2 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw InvalidArgument("quantile of an empty sample");
  const double h = (static_cast<double>(sorted.size()) - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace ltlc::pipeline
