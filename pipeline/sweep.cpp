#include "pipeline/sweep.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>

#include "control/random.h"
#include "frontend/diagnostic_codes.h"
#include "frontend/number_format.h"
#include "frontend/spec_params.h"
#include "pipeline/closed_loop.h"
#include "pipeline/sweep_output.h"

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
  if (name.rfind("start.", 0) == 0 || name.rfind("heading.", 0) == 0 || name == "seed") {
    error = "'" + name +
            "' cannot be varied (starts, headings and seeds are sampled by the sweep itself)";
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
  const HeadingSampling& h;
  std::uint64_t seed;

  double draw(std::uint64_t i, std::uint64_t robot, std::uint64_t attempt, int c,
              RandomStream stream = RandomStream::SweepStart) const {
    const std::uint64_t b = (attempt << 24) | (robot << 1) | static_cast<std::uint64_t>(c);
    return control::uniform01(control::random_bits(seed, stream, i, b));
  }

  bool samples_headings() const {
    if (h.mode == HeadingSampling::Mode::Spec) return false;
    return spec.has_unicycles();
  }

  // Robot by robot: draw until the robot is free of the wall, the obstacles and the robots
  // placed before it.  A unicycle is judged by the disk of radius r + ℓ around its
  // off-axis point, which contains its body and is what the navigation function keeps
  // free (docs/control.md, "Unicycle robots"); its heading is drawn with its position
  // (another stream, so the positions of holonomic robots do not depend on it).  Returns
  // false when a robot needed more than max_tries draws.
  bool place(std::uint64_t i, SampleInputs& in, std::size_t& failed_robot) const {
    const std::size_t m = spec.robots.size();
    const bool positions = s.mode != StartSampling::Mode::Spec;
    const bool headings = samples_headings();
    in.start = spec.start_state();
    in.headings.clear();
    // Control points and radii: of the robots placed so far and of those not drawn.
    std::vector<double> px(m), py(m), rc(m);
    std::vector<bool> fixed(m);
    for (std::size_t r = 0; r < m; ++r) {
      const spec::Robot& robot = spec.robots[r];
      fixed[r] = !positions && !(robot.is_unicycle() && headings);
      const spec::Point p = robot.control_start();
      px[r] = p.x;
      py[r] = p.y;
      rc[r] = robot.control_radius();
    }
    const double cx = spec.workspace.center.x, cy = spec.workspace.center.y;
    const double R = spec.workspace.radius;
    const double lo = h.mode == HeadingSampling::Mode::Range ? h.lo : -3.141592653589793;
    const double hi = h.mode == HeadingSampling::Mode::Range ? h.hi : 3.141592653589793;
    for (std::size_t r = 0; r < m; ++r) {
      const spec::Robot& robot = spec.robots[r];
      const double rad = robot.radius;
      const bool uni = robot.is_unicycle();
      const double ell = uni ? robot.unicycle.offset : 0.0;
      if (fixed[r]) {
        // Nothing of this robot is drawn: the spec's start, which the checker accepted.
        if (uni) in.headings.push_back(robot.unicycle.heading);
        continue;
      }
      bool placed = false;
      for (std::uint32_t t = 0; t < s.max_tries && !placed; ++t) {
        double x = robot.start.x, y = robot.start.y;
        if (s.mode == StartSampling::Mode::Box) {
          x = s.x0 + (s.x1 - s.x0) * draw(i, r, t, 0);
          y = s.y0 + (s.y1 - s.y0) * draw(i, r, t, 1);
        } else if (!positions) {
          // --starts spec: the spec's position; only the heading is drawn.
        } else if (spec.workspace.shape == spec::WorkspaceShape::Rectangle) {
          // Uniform in the rectangle of centres that keep the robot inside.
          const spec::Point wl = spec.workspace.lower, wh = spec.workspace.upper;
          x = wl.x + rad + (wh.x - wl.x - 2 * rad) * draw(i, r, t, 0);
          y = wl.y + rad + (wh.y - wl.y - 2 * rad) * draw(i, r, t, 1);
        } else {
          // Uniform in the disk of centres that keep the robot inside: radius R − r_i.
          const double rho = (R - rad) * std::sqrt(draw(i, r, t, 0));
          const double th = 6.283185307179586 * draw(i, r, t, 1);
          x = cx + rho * std::cos(th);
          y = cy + rho * std::sin(th);
        }
        double theta = uni ? robot.unicycle.heading : 0.0;
        if (uni && headings) theta = lo + (hi - lo) * draw(i, r, t, 0, RandomStream::SweepHeading);
        const double qx = x + ell * std::cos(theta), qy = y + ell * std::sin(theta);
        // Rejection keeps the draw uniform in the free workspace: inside, off the
        // obstacles, off the robots placed before.
        bool ok = spec.workspace.clearance({qx, qy}) > rc[r];
        for (const spec::Obstacle& o : spec.obstacles) {
          if (!(std::hypot(qx - o.center.x, qy - o.center.y) > rc[r] + o.radius)) ok = false;
        }
        for (std::size_t q = 0; q < m && ok; ++q) {
          if (q >= r && !(q > r && fixed[q])) continue;
          const double d = std::hypot(qx - px[q], qy - py[q]);
          if (!(d > rc[r] + rc[q])) ok = false;
          if (positions && q < r &&
              !(std::hypot(x - in.start[2 * q], y - in.start[2 * q + 1]) >= s.min_separation)) {
            ok = false;
          }
        }
        if (ok) {
          in.start[2 * r] = x;
          in.start[2 * r + 1] = y;
          px[r] = qx;
          py[r] = qy;
          if (uni) in.headings.push_back(theta);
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
  std::size_t k = 0;
  for (const spec::Robot& r : spec.robots) {
    if (!r.is_unicycle() || k >= headings.size()) continue;
    out.push_back("heading." + r.name + "=" + format_number(headings[k++]));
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
    case SampleOutcome::Crashed:
      return "crashed";
    case SampleOutcome::Timeout:
      return "timeout";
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
  const HeadingSampling& hs = options.headings;
  if (hs.mode == HeadingSampling::Mode::Range) {
    const bool any_unicycle = spec.has_unicycles();
    const std::string range = "[" + format_number(hs.lo) + ", " + format_number(hs.hi) + ")";
    if (!any_unicycle) {
      bad(diag::sweep_bad_option,
          "--heading-range: no robot of the spec has a heading (only robots with 'dynamics "
          "unicycle' have one)");
    } else if (!std::isfinite(hs.lo) || !std::isfinite(hs.hi)) {
      bad(diag::sweep_bad_option, "--heading-range " + range + " is not finite");
    } else if (hs.lo > hs.hi) {
      bad(diag::sweep_bad_option, "--heading-range " + range + " has min > max");
    } else if (hs.hi - hs.lo > 6.283185307179586) {
      bad(diag::sweep_bad_option,
          "--heading-range " + range + " is wider than 2 pi (" + format_number(hs.hi - hs.lo) +
              " rad): it would cover some headings twice; use at most one turn");
    }
  }
  if (!ok) return std::nullopt;

  Sweep sw;
  sw.spec = &spec;
  sw.base = &base;
  sw.options = options;
  sw.inputs.resize(options.samples);
  const StartSampler sampler{spec, st, hs, options.seed};
  const bool noise = spec_has_noise(spec);
  for (std::uint64_t i = 0; i < options.samples; ++i) {
    SampleInputs& in = sw.inputs[i];
    in.index = i;
    if (st.mode == StartSampling::Mode::Spec && !sampler.samples_headings()) {
      in.start = spec.start_state();
      for (const spec::Robot& r : spec.robots) {
        if (r.is_unicycle()) in.headings.push_back(r.unicycle.heading);
      }
    } else {
      std::size_t failed = 0;
      if (!sampler.place(i, in, failed)) {
        diags.error(diag::sweep_start_rejected, {},
                    "sample " + std::to_string(i) + ": no collision-free start " +
                        std::string(sampler.samples_headings() ? "and heading " : "") +
                        "for robot '" + spec.robots[failed].name + "' after " +
                        std::to_string(st.max_tries) + " draws (" +
                        std::to_string(in.start_rejections) +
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
    if (!in.headings.empty()) ro.headings = in.headings;
    const ClosedLoopRun run = simulate(task, ro);
    const control::Trace& tr = run.trace;
    r.time_to_converge = tr.converged_at;
    r.end_time = tr.samples.empty() ? 0.0 : tr.samples.back().t;
    r.min_clearance = tr.min_pair_clearance;
    r.min_wall_clearance = tr.min_wall_clearance;
    r.min_obstacle_clearance = tr.min_obstacle_clearance;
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

namespace {

// A result for a sample whose run did not finish: no metrics.
SampleResult unfinished(const SampleInputs& in, SampleOutcome outcome, std::string reason) {
  SampleResult r;
  r.inputs = in;
  r.outcome = outcome;
  r.min_clearance = r.min_wall_clearance = r.min_obstacle_clearance =
      std::numeric_limits<double>::infinity();
  r.reason = std::move(reason);
  return r;
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGABRT:
      return "SIGABRT";
    case SIGFPE:
      return "SIGFPE";
    case SIGBUS:
      return "SIGBUS";
    case SIGILL:
      return "SIGILL";
    case SIGKILL:
      return "SIGKILL";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "signal " + std::to_string(sig);
  }
}

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

// One forked worker: it reads a position k (into the batch) from `to_child`, runs that
// sample and answers with the length and the runs.jsonl line of its result, which
// parses back to the same result (sample_json_line), so the campaign's files do not
// depend on the isolation.
struct Worker {
  pid_t pid = -1;
  int to_child = -1, from_child = -1;
  std::optional<std::size_t> busy;  ///< the position it is running
  std::chrono::steady_clock::time_point since;
};

[[noreturn]] void worker_main(int in, int out, const std::function<SampleResult(std::size_t)>& run,
                              const spec::Spec& spec) {
  // Ctrl-C and the time limit belong to the parent, which stops the campaign; a worker
  // left behind by a killed parent dies with it.
  ::signal(SIGINT, SIG_IGN);
  ::signal(SIGTERM, SIG_DFL);
  ::signal(SIGALRM, SIG_DFL);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() == 1) ::_exit(0);
  std::uint64_t k = 0;
  while (read_all(in, &k, sizeof k)) {
    const std::string line = sample_json_line(spec, run(static_cast<std::size_t>(k)));
    const std::uint64_t n = line.size();
    if (!write_all(out, &n, sizeof n) || !write_all(out, line.data(), line.size())) break;
  }
  // No exit handlers or static destructors of the parent's state in the child.
  ::_exit(0);
}

void run_in_processes(const Sweep& sweep, const std::vector<std::uint64_t>& indices,
                      const std::function<SampleResult(std::size_t)>& run,
                      const std::vector<bool>& skip,
                      std::vector<std::optional<SampleResult>>& results,
                      const SweepRunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const std::size_t n = indices.size();
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < n; ++k) {
    if (!skip[k]) todo.push_back(k);
  }
  const std::size_t jobs = std::min<std::size_t>(std::max(1u, options.jobs), todo.size());
  std::vector<Worker> workers(jobs);
  auto close_worker = [](Worker& w, bool kill) {
    if (w.pid <= 0) return 0;
    if (kill) ::kill(w.pid, SIGKILL);
    ::close(w.to_child);
    ::close(w.from_child);
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    w.pid = -1;
    w.busy.reset();
    return status;
  };
  auto spawn = [&](Worker& w) {
    int down[2], up[2];
    if (::pipe2(down, O_CLOEXEC) != 0)
      throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
    if (::pipe2(up, O_CLOEXEC) != 0) {
      ::close(down[0]);
      ::close(down[1]);
      throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int fd : {down[0], down[1], up[0], up[1]}) ::close(fd);
      throw std::runtime_error("fork: " + std::string(std::strerror(errno)));
    }
    if (pid == 0) {
      ::close(down[1]);
      ::close(up[0]);
      // The other workers' pipes are this process's only by inheritance: without them
      // a dead parent's workers see end of file.
      for (const Worker& o : workers) {
        if (o.pid > 0) {
          ::close(o.to_child);
          ::close(o.from_child);
        }
      }
      worker_main(down[0], up[1], run, *sweep.spec);
    }
    ::close(down[0]);
    ::close(up[1]);
    w.pid = pid;
    w.to_child = down[1];
    w.from_child = up[0];
    w.busy.reset();
  };
  // A write to a worker that died before reading must be an error, not a SIGPIPE.
  struct sigaction ignore {
  }, saved{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &saved);
  std::size_t next = 0, finished = 0;
  auto record = [&](std::size_t k, SampleResult r) {
    results[k] = std::move(r);
    ++finished;
    if (options.progress) options.progress(finished, n);
  };
  try {
    for (Worker& w : workers) spawn(w);
    while (finished < todo.size()) {
      // Hand out work to idle workers.
      for (Worker& w : workers) {
        if (w.busy || next >= todo.size()) continue;
        if (w.pid <= 0) spawn(w);
        const std::uint64_t k = todo[next];
        if (!write_all(w.to_child, &k, sizeof k)) {
          // It died between samples: its next sample was never started; replace it.
          close_worker(w, true);
          continue;
        }
        ++next;
        w.busy = static_cast<std::size_t>(k);
        w.since = Clock::now();
      }
      std::vector<pollfd> fds;
      std::vector<Worker*> who;
      int wait_ms = -1;
      const auto now = Clock::now();
      for (Worker& w : workers) {
        if (!w.busy) continue;
        fds.push_back({w.from_child, POLLIN, 0});
        who.push_back(&w);
        if (options.sample_timeout > 0) {
          const double left =
              options.sample_timeout - std::chrono::duration<double>(now - w.since).count();
          const int ms = std::max(0, static_cast<int>(std::ceil(left * 1000)));
          wait_ms = wait_ms < 0 ? ms : std::min(wait_ms, ms);
        }
      }
      if (fds.empty()) continue;  // every worker died while idle: respawned above
      if (options.cancelled) {
        if (options.cancelled()) throw Cancelled{};
        wait_ms = wait_ms < 0 ? 100 : std::min(wait_ms, 100);
      }
      const int pr = ::poll(fds.data(), fds.size(), wait_ms);
      if (pr < 0 && errno != EINTR)
        throw std::runtime_error("poll: " + std::string(std::strerror(errno)));
      for (std::size_t f = 0; f < fds.size(); ++f) {
        Worker& w = *who[f];
        const std::size_t k = *w.busy;
        const SampleInputs& in = sweep.inputs[indices[k]];
        if (fds[f].revents & (POLLIN | POLLHUP | POLLERR)) {
          std::uint64_t len = 0;
          std::string line;
          bool ok = read_all(w.from_child, &len, sizeof len) && len < (1u << 30);
          if (ok) {
            line.resize(len);
            ok = read_all(w.from_child, line.data(), len);
          }
          std::string err;
          std::optional<SampleResult> r;
          if (ok) r = parse_sample_json_line(line, err);
          if (r) {
            w.busy.reset();
            record(k, std::move(*r));
            continue;
          }
          const int status = close_worker(w, true);
          std::string why;
          if (WIFSIGNALED(status)) {
            why = "the worker process running it was killed by " + signal_name(WTERMSIG(status));
          } else if (WIFEXITED(status)) {
            why = "the worker process running it exited with status " +
                  std::to_string(WEXITSTATUS(status));
          } else {
            why = "the worker process running it stopped answering";
          }
          record(k, unfinished(in, SampleOutcome::Crashed, why));
        } else if (options.sample_timeout > 0 &&
                   std::chrono::duration<double>(Clock::now() - w.since).count() >=
                       options.sample_timeout) {
          close_worker(w, true);
          record(k, unfinished(in, SampleOutcome::Timeout,
                               "ran longer than the sample time limit of " +
                                   format_number(options.sample_timeout) + " s and was killed"));
        }
      }
    }
  } catch (...) {
    for (Worker& w : workers) close_worker(w, true);
    ::sigaction(SIGPIPE, &saved, nullptr);
    throw;
  }
  for (Worker& w : workers) close_worker(w, false);
  ::sigaction(SIGPIPE, &saved, nullptr);
}

}  // namespace

std::vector<SampleResult> run_samples(const Sweep& sweep, const std::vector<std::uint64_t>& indices,
                                      const SweepRunOptions& options) {
  const std::size_t n = indices.size();
  std::vector<std::optional<SampleResult>> results(n);
  const bool vary = !sweep.options.vary.empty() || spec_has_noise(*sweep.spec);
  // The spec work, on this thread: one Task per sample when numbers other than the
  // start change; otherwise the shared base task and a start.
  std::vector<std::optional<Task>> tasks(n);
  std::vector<bool> skip(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const SampleInputs& in = sweep.inputs[indices[k]];
    std::string err;
    std::optional<spec::Spec> s = sample_spec(sweep, in, err);
    if (!s) {
      SampleResult r;
      r.inputs = in;
      r.outcome = SampleOutcome::Invalid;
      r.reason = err;
      results[k] = std::move(r);
      skip[k] = true;
      continue;
    }
    if (vary) tasks[k] = retune_task(*sweep.base, *s);
  }
  const std::function<SampleResult(std::size_t)> run = [&](std::size_t k) {
    const Task& task = tasks[k] ? *tasks[k] : *sweep.base;
    const SampleInputs& in = sweep.inputs[indices[k]];
    return options.runner ? options.runner(task, in)
                          : run_sample(task, in, sweep.options.lookahead);
  };
  if (options.isolation == SweepIsolation::Processes) {
    run_in_processes(sweep, indices, run, skip, results, options);
  } else {
    std::mutex lock;
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::uint64_t progressed = 0;
    const std::thread::id caller = std::this_thread::get_id();
    auto worker = [&] {
      for (;;) {
        // The hook is asked on the calling thread only (a Python signal check must run
        // there); the other threads see its answer.
        if (options.cancelled && std::this_thread::get_id() == caller && options.cancelled()) {
          stop = true;
        }
        if (stop) return;
        const std::size_t k = next.fetch_add(1);
        if (k >= n) return;
        if (skip[k]) continue;
        SampleResult r = run(k);
        std::lock_guard<std::mutex> g(lock);
        results[k] = std::move(r);
        ++progressed;
        if (options.progress) options.progress(progressed, n);
      }
    };
    const unsigned jobs = std::max(1u, options.jobs);
    std::vector<std::thread> pool;
    for (unsigned j = 1; j < jobs && j < n; ++j) pool.emplace_back(worker);
    worker();
    // The calling thread keeps asking while the others finish their samples.
    while (options.cancelled && !stop) {
      bool busy = false;
      {
        std::lock_guard<std::mutex> g(lock);
        std::size_t have = 0;
        for (const auto& r : results) have += r ? 1 : 0;
        busy = have < n;
      }
      if (!busy) break;
      if (options.cancelled()) {
        stop = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    for (std::thread& t : pool) t.join();
    if (stop) throw Cancelled{};
  }
  std::vector<SampleResult> out;
  out.reserve(n);
  for (auto& r : results) out.push_back(std::move(*r));
  return out;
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
  std::uint64_t finished = n - todo.size();
  const unsigned jobs = std::max(1u, options.jobs);
  const std::uint64_t batch = std::max<std::uint64_t>(options.batch, jobs);
  SweepRunOptions local = options;
  local.done.clear();
  local.checkpoint = nullptr;
  for (std::uint64_t first = 0; first < todo.size(); first += batch) {
    const std::uint64_t last = std::min<std::uint64_t>(todo.size(), first + batch);
    const std::vector<std::uint64_t> indices(todo.begin() + static_cast<std::ptrdiff_t>(first),
                                             todo.begin() + static_cast<std::ptrdiff_t>(last));
    const std::uint64_t before = finished;
    if (options.progress) {
      local.progress = [&](std::uint64_t d, std::uint64_t) { options.progress(before + d, n); };
    }
    std::vector<SampleResult> batch_results = run_samples(sweep, indices, local);
    for (SampleResult& r : batch_results) {
      const std::uint64_t i = r.inputs.index;
      results[i] = std::move(r);
    }
    finished = before + indices.size();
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
  // The ends are exact at k = 0 and k = n, where rounding would leave 1e-17 off.
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw InvalidArgument("quantile of an empty sample");
  const double h = (static_cast<double>(sorted.size()) - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace ltlc::pipeline
