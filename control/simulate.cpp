#include "control/simulate.h"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "control/random.h"
#include "frontend/diagnostic.h"
#include "frontend/number_format.h"
#include "runtime/ltlc_runtime.h"

namespace ltlc::control {

// Note [hybrid time model]: the supervisor runs only at t_k = k·T_s (docs/navigation.md §8.12), so
// the right-hand side is smooth in t between samples except at the corners of the ramps
// (c1, c2±, c3, fading). Dormand–Prince error control handles those by shrinking the
// step; below `min_step` a step is forced without error control (docs/navigation.md §8.10) so that
// a corner cannot stall the run. A trial step whose stages or end point leave the open free space
// is rejected and halved (docs/navigation.md §8.6); if that reaches the floor the run stops with a
// Collision / Infeasible error rather than stepping through an obstacle.

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::Converged:
      return "converged";
    case StopReason::Horizon:
      return "horizon";
    case StopReason::Collision:
      return "collision";
    case StopReason::Infeasible:
      return "infeasible";
    case StopReason::NotFinite:
      return "not-finite";
    case StopReason::ToleranceUnmet:
      return "tolerance-unmet";
  }
  return "?";
}

namespace {

using State = std::vector<double>;

struct Clearance {
  double pair = std::numeric_limits<double>::infinity();
  double wall = std::numeric_limits<double>::infinity();
  double obstacle = std::numeric_limits<double>::infinity();  ///< min ‖x_i − c_o‖ − r_i − ρ_o
  std::uint32_t pi = 0, pj = 0, wi = 0, oi = 0, oo = 0;
  bool finite = true;
};

// `radii` are the bodies' (a unicycle's r, not the r + ℓ the navigation function sees).
Clearance clearance(const NavigationFunction& nf, const std::vector<double>& radii,
                    const Eigen::VectorXd& x) {
  Clearance c;
  const std::size_t m = radii.size();
  for (Eigen::Index a = 0; a < static_cast<Eigen::Index>(2 * m); ++a) {
    if (!std::isfinite(x(a))) c.finite = false;
  }
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d xi = x.segment<2>(static_cast<Eigen::Index>(2 * i));
    // The disk's expression in this order keeps the recorded clearances bit-identical.
    const Workspace& ws = nf.workspace();
    const double w =
        ws.rectangle ? ws.clearance(xi) - radii[i] : ws.radius - radii[i] - (xi - ws.centre).norm();
    if (w < c.wall) {
      c.wall = w;
      c.wi = static_cast<std::uint32_t>(i);
    }
    for (std::size_t o = 0; o < ws.obstacles.size(); ++o) {
      const double d = (xi - ws.obstacles[o].centre).norm() - radii[i] - ws.obstacles[o].radius;
      if (d < c.obstacle) {
        c.obstacle = d;
        c.oi = static_cast<std::uint32_t>(i);
        c.oo = static_cast<std::uint32_t>(o);
      }
    }
    // O(m²): clearance is diagnostics at samples only.
    for (std::size_t j = i + 1; j < m; ++j) {
      const double d =
          (xi - x.segment<2>(static_cast<Eigen::Index>(2 * j))).norm() - radii[i] - radii[j];
      if (d < c.pair) {
        c.pair = d;
        c.pi = static_cast<std::uint32_t>(i);
        c.pj = static_cast<std::uint32_t>(j);
      }
    }
  }
  return c;
}

/// The closed-loop right-hand side for a held controller set.
struct ClosedLoop {
  const NavigationFunction* nf;
  const BlendParams* blend;
  const SecondaryBank* bank;
  const Fader* fader;
  ControllerBits active = 0;
  bool infeasible_seen = false;
  std::uint64_t* evaluations;
  const Eigen::VectorXd* disturbance = nullptr;  ///< added to the robots' velocities
  /// Whether the state of the latest evaluation is feasible.  A pointer, like
  /// `evaluations`: odeint takes the system by value, so a flag in the object would be
  /// set in its copy.
  bool* last_feasible = nullptr;
  const Eigen::VectorXd* goal = nullptr;                  ///< g, for the far-field gain
  const std::vector<UnicycleRobot>* unicycles = nullptr;  ///< never null

  /// u and the diagnostics at one state.  With unicycles the law reads their off-axis
  /// points, and u is those points' velocity.
  Eigen::VectorXd control(const Eigen::VectorXd& state, double t, NavEval* nav_out,
                          BlendWeights* w) const {
    Eigen::VectorXd moved;
    if (!unicycles->empty()) moved = control_state(state, *unicycles);
    const Eigen::VectorXd& x = unicycles->empty() ? state : moved;
    const auto n = static_cast<Eigen::Index>(nf->dimension());
    NavEval nav = nf->evaluate(x.head(n));
    Eigen::VectorXd u2 = fader->apply(t, bank->signal(x, active));
    const double d = blend->far_field_rate > 0 ? (x.head(n) - *goal).norm() : 0.0;
    Eigen::VectorXd u = global_control(nav.phi, d, nav.grad, u2, *blend, w);
    if (nav_out != nullptr) *nav_out = std::move(nav);
    return u;
  }

  void operator()(const State& xs, State& dxdt, double t) {
    ++*evaluations;
    const Eigen::Map<const Eigen::VectorXd> x(xs.data(), static_cast<Eigen::Index>(xs.size()));
    NavEval nav;
    BlendWeights w;
    const Eigen::VectorXd u = control(x, t, &nav, &w);
    if (!nav.feasible) infeasible_seen = true;
    if (last_feasible != nullptr) *last_feasible = nav.feasible;
    dxdt.resize(xs.size());
    derivative(xs.data(), u, dxdt);
  }

  /// ẋ at state `x` from u: the robots' velocities (plus the disturbance), then the timer
  /// rates, then the unicycles' turn rates.
  void derivative(const double* x, const Eigen::VectorXd& u, State& dxdt) const {
    const auto n = static_cast<Eigen::Index>(nf->dimension());
    const auto timers = static_cast<Eigen::Index>(bank->timers());
    Eigen::Map<Eigen::VectorXd> dx(dxdt.data(), static_cast<Eigen::Index>(dxdt.size()));
    dx.head(n) = u;
    if (disturbance != nullptr) dx.head(n) += *disturbance;
    if (timers > 0) dx.segment(n, timers) = bank->timer_rates(active);
    if (!unicycles->empty()) steer(x, dx);
  }

  /// The point velocities in dx.head(n) become the unicycles' (v, ω) (runtime section 9),
  /// all scaled by one factor σ ≤ 1 for the limits (holonomic robots too, so that the
  /// stacked velocity keeps its direction: docs/control.md, "Unicycle robots").
  void steer(const double* x, Eigen::Map<Eigen::VectorXd>& dx) const {
    const auto n = static_cast<Eigen::Index>(nf->dimension());
    const auto first_heading = n + static_cast<Eigen::Index>(bank->timers());
    std::vector<runtime::UnicycleCommand<double>> cmds;
    const double sigma = unicycle_commands(x + first_heading, dx.head(n), *unicycles, cmds);
    if (sigma < 1.0) dx.head(n) *= sigma;
    for (std::size_t j = 0; j < unicycles->size(); ++j) {
      const auto a = static_cast<Eigen::Index>(2 * (*unicycles)[j].robot);
      const auto h = first_heading + static_cast<Eigen::Index>(j);
      double rates[3];
      runtime::unicycle_rates<double>(cmds[j], x[h], rates);
      dx(a) = rates[0];
      dx(a + 1) = rates[1];
      dx(h) = rates[2];
    }
  }
};

StopReason classify(const Clearance& c) {
  if (!c.finite) return StopReason::NotFinite;
  if (c.pair <= 0.0 || c.obstacle <= 0.0) return StopReason::Collision;
  return StopReason::Infeasible;
}

std::string describe(const Clearance& c, double t) {
  char buf[160];
  if (!c.finite) {
    std::snprintf(buf, sizeof buf, "non-finite state at t = %.6g", t);
  } else if (c.pair <= 0.0) {
    std::snprintf(buf, sizeof buf, "robots %u and %u collide at t = %.6g", c.pi + 1, c.pj + 1, t);
  } else if (c.obstacle <= 0.0) {
    std::snprintf(buf, sizeof buf, "robot %u touches obstacle %u at t = %.6g", c.oi + 1, c.oo + 1,
                  t);
  } else {
    std::snprintf(buf, sizeof buf, "robot %u leaves the workspace at t = %.6g", c.wi + 1, t);
  }
  return buf;
}

}  // namespace

double unicycle_commands(const double* headings, const Eigen::Ref<const Eigen::VectorXd>& u,
                         const std::vector<UnicycleRobot>& unicycles,
                         std::vector<runtime::UnicycleCommand<double>>& commands) {
  const std::size_t k = unicycles.size();
  commands.resize(k);
  std::vector<double> vmax(k), wmax(k);
  for (std::size_t j = 0; j < k; ++j) {
    const UnicycleRobot& r = unicycles[j];
    const auto a = static_cast<Eigen::Index>(2 * r.robot);
    commands[j] = runtime::unicycle_command(u(a), u(a + 1), headings[j], r.offset);
    vmax[j] = r.max_speed;
    wmax[j] = r.max_turn_rate;
  }
  const double sigma = runtime::unicycle_scale(commands.data(), vmax.data(), wmax.data(), k);
  for (runtime::UnicycleCommand<double>& c : commands) {
    c.v *= sigma;
    c.omega *= sigma;
  }
  return sigma;
}

Eigen::VectorXd control_state(const Eigen::VectorXd& x,
                              const std::vector<UnicycleRobot>& unicycles) {
  Eigen::VectorXd p = x;
  if (unicycles.empty()) return p;
  const Eigen::Index first_heading = x.size() - static_cast<Eigen::Index>(unicycles.size());
  for (std::size_t j = 0; j < unicycles.size(); ++j) {
    const auto a = static_cast<Eigen::Index>(2 * unicycles[j].robot);
    runtime::off_axis_point(x(a), x(a + 1), x(first_heading + static_cast<Eigen::Index>(j)),
                            unicycles[j].offset, p.data() + a);
  }
  return p;
}

Trace simulate(const NavigationFunction& nf, const BlendParams& blend, SecondaryBank bank,
               const std::vector<Observer>& observers, const Supervisor& supervisor,
               const Eigen::VectorXd& x0, const SimulationParams& params) {
  namespace odeint = boost::numeric::odeint;
  const auto n = static_cast<Eigen::Index>(nf.dimension());
  if (bank.robots() != nf.robots()) {
    throw InvalidArgument("simulate: the controller bank and the navigation function differ in m");
  }
  const std::vector<UnicycleRobot>& unicycles = params.unicycles;
  if (x0.size() != n + static_cast<Eigen::Index>(bank.timers() + unicycles.size())) {
    throw InvalidArgument("simulate: the initial state must have 2m + timers + unicycles entries");
  }
  std::vector<double> body = nf.team().radii;
  for (std::size_t j = 0; j < unicycles.size(); ++j) {
    const UnicycleRobot& r = unicycles[j];
    if (r.robot >= nf.robots() || (j > 0 && r.robot <= unicycles[j - 1].robot) ||
        !(r.offset > 0.0) || !(r.body_radius > 0.0) || !(r.max_speed > 0.0) ||
        !(r.max_turn_rate > 0.0)) {
      throw InvalidArgument(
          "simulate: unicycles need increasing robot indices, offsets, radii and limits > 0");
    }
    body[r.robot] = r.body_radius;
  }
  if (!(params.sample_period > 0.0) || !(params.horizon >= 0.0) || !(params.min_step > 0.0)) {
    throw InvalidArgument("simulate: sample period and step floor must be > 0");
  }
  if (observers.size() > runtime::kMaxBits)
    throw InvalidArgument("simulate: at most " + std::to_string(runtime::kMaxBits) + " observers");
  if (!(params.observation_noise >= 0.0) || !(params.disturbance >= 0.0) ||
      !(params.sampling_jitter >= 0.0) || !(params.sampling_jitter < params.sample_period)) {
    throw InvalidArgument(
        "simulate: noise levels must be >= 0 and the sampling jitter below the sample period");
  }
  // The sampling instants (Note [hybrid time model]), late by the jitter if any.
  auto sample_time = [&](std::int64_t k) {
    const double t = decimal_multiple(k, params.sample_period);
    if (params.sampling_jitter == 0.0 || k == 0) return t;
    return t +
           params.sampling_jitter * uniform01(random_bits(params.seed, RandomStream::SamplingJitter,
                                                          static_cast<std::uint64_t>(k)));
  };
  Eigen::VectorXd disturbance = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd observed;

  Trace trace;
  Fader fader(blend.eps3);
  std::uint64_t evaluations = 0;
  bool end_feasible = true;
  const Eigen::VectorXd goal = nf.goal();
  ClosedLoop loop{&nf,
                  &blend,
                  &bank,
                  &fader,
                  0,
                  false,
                  &evaluations,
                  params.disturbance > 0.0 ? &disturbance : nullptr,
                  &end_feasible,
                  &goal,
                  &unicycles};
  Eigen::VectorXd x = x0;
  // The state the law reads (off-axis points for unicycles; x itself otherwise).
  auto law_state = [&](const Eigen::VectorXd& s) {
    return unicycles.empty() ? s : control_state(s, unicycles);
  };
  {
    const Clearance c = clearance(nf, body, x);
    trace.min_pair_clearance = c.pair;
    trace.min_wall_clearance = c.wall;
    trace.min_obstacle_clearance = c.obstacle;
    if (!c.finite || c.pair <= 0.0 || c.wall <= 0.0 || c.obstacle <= 0.0) {
      trace.reason = classify(c);
      trace.message = "initial state outside the free space: " + describe(c, 0.0);
      return trace;
    }
    if (!unicycles.empty() && !nf.evaluate(law_state(x).head(n)).feasible) {
      // The bodies are free but a disk of radius r + ℓ around an off-axis point is not.
      trace.reason = StopReason::Infeasible;
      trace.message =
          "initial state outside the free space of the off-axis points (radius r + offset): "
          "reduce the offset or turn the unicycle";
      return trace;
    }
  }
  odeint::runge_kutta_dopri5<State> rk;
  auto stepper = odeint::make_controlled(params.abs_tol, params.rel_tol, rk);
  const auto samples =
      static_cast<std::uint32_t>(std::floor(params.horizon / params.sample_period + 1e-9)) + 1;
  double dt = params.sample_period / 4.0;
  for (std::uint32_t k = 0; k < samples; ++k) {
    // t_k = k·T_s as the decimal it is (frontend/number_format.h): 2.01, not 2.0100000000000002.
    const double tk = sample_time(k);
    // Observers and supervisor at the sample (zero-order hold on the controller set).
    // With observation noise the observers read perturbed robot coordinates.
    const Eigen::VectorXd* seen = &x;
    if (params.observation_noise > 0.0) {
      observed = x;
      for (Eigen::Index j = 0; j < n; ++j) {
        observed(j) +=
            params.observation_noise * standard_normal(params.seed, RandomStream::ObservationNoise,
                                                       k, static_cast<std::uint64_t>(j));
      }
      seen = &observed;
    }
    ObservationBits obs = 0;
    for (std::size_t o = 0; o < observers.size(); ++o) {
      if (observers[o].holds(*seen)) obs |= ObservationBits{1} << o;
    }
    if (params.disturbance > 0.0) {
      for (Eigen::Index j = 0; j < n; ++j) {
        disturbance(j) =
            params.disturbance * standard_normal(params.seed, RandomStream::Disturbance, k,
                                                 static_cast<std::uint64_t>(j));
      }
    }
    SupervisorOutput sup = supervisor ? supervisor(k, x, obs) : SupervisorOutput{};
    if (bank.size() < runtime::kMaxBits && (sup.controllers >> bank.size()) != 0) {
      throw InvalidArgument("simulate: the supervisor activated controller bits beyond the " +
                            std::to_string(bank.size()) + " controllers of the bank");
    }
    if (k == 0) {
      bank.on_switch(0, sup.controllers, law_state(x));
      fader.set_active(sup.controllers, tk, Eigen::VectorXd::Zero(n));
    } else if (sup.controllers != loop.active) {
      // u⁻ = the u2* applied just before the switch (errata E12).
      const Eigen::VectorXd xl = law_state(x);
      const Eigen::VectorXd before = fader.apply(tk, bank.signal(xl, loop.active));
      bank.on_switch(loop.active, sup.controllers, xl);
      fader.set_active(sup.controllers, tk, before);
      ++trace.controller_switches;
    }
    loop.active = sup.controllers;
    TraceSample row;
    row.t = tk;
    row.x = x;
    row.state = sup.state;
    row.observations = obs;
    row.controllers = sup.controllers;
    // u at the sample serves the trace row and, below, the first derivative of the
    // interval: the right-hand side at (t_k, x) with the new controller set is
    // exactly this u, so it is evaluated once.
    Eigen::VectorXd u_k;
    {
      NavEval nav;
      BlendWeights w;
      u_k = loop.control(x, tk, &nav, &w);
      row.phi = nav.phi;
      row.beta = w.beta;
      row.u_norm = u_k.norm();
    }
    trace.samples.push_back(std::move(row));
    const Clearance c = clearance(nf, body, x);
    trace.min_pair_clearance = std::min(trace.min_pair_clearance, c.pair);
    trace.min_wall_clearance = std::min(trace.min_wall_clearance, c.wall);
    trace.min_obstacle_clearance = std::min(trace.min_obstacle_clearance, c.obstacle);
    // Convergence is the law's: a unicycle's off-axis point reaches the goal.
    const Eigen::VectorXd xg = law_state(x);
    double worst = 0.0;
    for (std::size_t i = 0; i < nf.robots(); ++i) {
      const auto s = static_cast<Eigen::Index>(2 * i);
      worst = std::max(worst, (xg.segment<2>(s) - goal.segment<2>(s)).norm());
    }
    if (worst <= params.goal_tolerance) {
      if (trace.converged_at < 0.0) trace.converged_at = tk;
      if (params.stop_at_convergence) {
        trace.reason = StopReason::Converged;
        break;
      }
    }
    if (k + 1 == samples) {
      trace.reason = trace.converged_at >= 0.0 ? StopReason::Converged : StopReason::Horizon;
      break;
    }
    // Integrate to the next sample.
    const double t_next = sample_time(std::int64_t{k} + 1);
    State xs(x.data(), x.data() + x.size());
    // The right-hand side changed at the sample (new controller set): the FSAL derivative
    // of the previous interval is stale, so start from a fresh one and pass it explicitly.
    State dxs(xs.size()), trial(xs.size()), dtrial(xs.size());
    double t = tk;
    loop.derivative(x.data(), u_k, dxs);
    while (t < t_next) {
      const double h = std::min(dt, t_next - t);
      const bool last = h == t_next - t;
      double t_trial = t;
      loop.infeasible_seen = false;
      bool accepted = false;
      if (h <= params.min_step) {
        if (trace.forced_steps >= params.max_forced_steps) {
          char buf[256];
          std::snprintf(buf, sizeof buf,
                        "the integrator cannot meet rtol = %g, atol = %g: %llu steps were "
                        "forced at the %g s floor by t = %.6g; loosen the tolerances",
                        params.rel_tol, params.abs_tol,
                        static_cast<unsigned long long>(trace.forced_steps), params.min_step, t);
          trace.reason = StopReason::ToleranceUnmet;
          trace.message = buf;
          trace.rhs_evaluations = evaluations;
          return trace;
        }
        rk.do_step(loop, xs, dxs, t_trial, trial, dtrial, h);
        t_trial += h;
        accepted = true;
        ++trace.forced_steps;
      } else {
        double h_io = h;
        accepted = stepper.try_step(loop, xs, dxs, t_trial, trial, dtrial, h_io) == odeint::success;
        dt = accepted ? std::max(h_io, params.min_step) : h_io;
      }
      const Eigen::Map<const Eigen::VectorXd> xt(trial.data(),
                                                 static_cast<Eigen::Index>(trial.size()));
      // Dormand–Prince's last evaluation (the FSAL derivative) is the right-hand side at
      // the trial point itself, so its feasibility is the end point's, without another
      // evaluation of the navigation function.
      const bool free = !accepted || (!loop.infeasible_seen && end_feasible);
      if (accepted && free) {
        std::swap(xs, trial);
        std::swap(dxs, dtrial);
        t = last ? t_next : t_trial;
        continue;
      }
      ++trace.rejected_steps;
      if (!free) {
        if (h <= params.min_step) {
          const Clearance cc = clearance(nf, body, xt);
          trace.reason = cc.finite && cc.pair > 0.0 && cc.wall > 0.0 && cc.obstacle > 0.0
                             ? StopReason::Collision
                             : classify(cc);
          trace.message = "cannot stay in the free space: " + describe(cc, t_trial);
          trace.rhs_evaluations = evaluations;
          return trace;
        }
        dt = std::max(h / 2.0, params.min_step);
      }
    }
    x = Eigen::Map<const Eigen::VectorXd>(xs.data(), static_cast<Eigen::Index>(xs.size()));
    if (!x.allFinite()) {
      trace.reason = StopReason::NotFinite;
      trace.message = "non-finite state at t = " + std::to_string(t_next);
      trace.rhs_evaluations = evaluations;
      return trace;
    }
  }
  trace.rhs_evaluations = evaluations;
  return trace;
}

}  // namespace ltlc::control
