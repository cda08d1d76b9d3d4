#pragma once
// Differential checks of a generated controller header against ltlc's own
// libraries (synthesis::step, control::NavigationFunction, blend, fade,
// SecondaryBank, the spec's observers, pipeline::simulate).  Each generated
// header is wrapped in an Adapter (see spec_test.cpp.in) so that one template
// serves every spec.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "control/blend.h"
#include "pipeline/closed_loop.h"
#include "pipeline/source.h"
#include "pipeline/task.h"
#include "synthesis/codegen_pipeline.h"

namespace ltlc::codegen_test {

struct Loaded {
  spec::Spec spec;
  synthesis::CompiledTask task;
  pipeline::Task run_task;  ///< the same task as the pipeline simulates it
};

inline Loaded load(const std::string& path,
                   synthesis::Policy policy = synthesis::Policy::FewestFirst) {
  Diagnostics d;
  std::optional<spec::Spec> s = pipeline::load_spec(path, d);
  if (!s) throw InvalidArgument("cannot load " + path);
  synthesis::PipelineResult r = synthesis::compile_task(*s, {.policy = policy}, d);
  if (r.status != synthesis::PipelineStatus::Ok) throw InvalidArgument(path + " is not realizable");
  pipeline::Task t = pipeline::make_task(*s, *r.task);
  return {std::move(*s), std::move(*r.task), std::move(t)};
}

/// Relative-or-absolute closeness: |a − b| ≤ tol·max(1, |b|).
inline bool close(double a, double b, double tol) {
  if (std::isnan(a) || std::isnan(b)) return false;
  return std::abs(a - b) <= tol * std::max(1.0, std::abs(b));
}

template <class A>
void check_step_exhaustive(const Loaded& l) {
  const synthesis::DeltaTable& t = l.task.table;
  const std::size_t nobs = t.signature.observations.size(), nctl = t.signature.controllers.size();
  ASSERT_LE(nobs, 12u);
  ASSERT_LE(nctl, 12u);
  std::size_t cases = 0;
  for (synthesis::StateId s = 0; s <= t.num_states(); ++s) {  // one past: InvalidState
    for (std::uint32_t o = 0; o < (1u << nobs); ++o) {
      for (std::uint32_t v = 0; v < (1u << nctl); ++v) {
        const synthesis::StepResult want = synthesis::step(t, s, o, v);
        const typename A::Step got = A::step(s, o, v);
        ASSERT_EQ(got.status, static_cast<std::uint32_t>(want.status)) << s << " " << o << " " << v;
        ASSERT_EQ(got.next, want.next);
        ASSERT_EQ(got.controllers, want.controllers);
        ASSERT_EQ(got.free, want.free);
        ASSERT_EQ(got.edge, want.edge);
        ASSERT_EQ(A::lookahead(s, o, v), synthesis::apply_lookahead(t, want, o));
        ++cases;
      }
    }
  }
  for (std::uint32_t o = 0; o < (1u << nobs); ++o) {
    std::optional<synthesis::StateId> want = synthesis::choose_initial(l.task.nb, t, o);
    const typename A::Init got = A::choose_initial(o);
    ASSERT_EQ(got.found, want.has_value());
    if (want) {
      ASSERT_EQ(got.state, *want);
    }
  }
  EXPECT_GT(cases, 0u);
}

/// Random observation sequences: the library loop of pipeline/closed_loop.cpp
/// (choose_initial at the first sample, step with the applied vector,
/// lookahead) against the generated Controller, compared at every sample.
template <class A>
void check_random_sequences(const Loaded& l, unsigned sequences, unsigned length,
                            std::uint32_t seed) {
  const synthesis::DeltaTable& t = l.task.table;
  const std::size_t nobs = t.signature.observations.size();
  std::mt19937 rng(seed);
  std::size_t steps = 0, switches = 0;
  for (unsigned q = 0; q < sequences; ++q) {
    typename A::Controller gen{};
    std::optional<synthesis::StateId> cur;
    synthesis::ControllerBits vec = 0;
    // The library's Δ as the closed loop applies it (the spec's minimum dwell,
    // the lookahead), from synthesis's own tables.
    synthesis::DeltaStepper ref(
        t, A::kLookahead,
        synthesis::dwell_samples_for(l.spec.sim.min_dwell, l.spec.sim.sampling_period));
    // Sticky observation sequences (each bit flips with probability 1/4) reach deep states.
    std::uint32_t o = nobs ? rng() & ((1u << nobs) - 1) : 0;
    for (unsigned k = 0; k < length; ++k) {
      if (k > 0)
        for (std::size_t b = 0; b < nobs; ++b)
          if (rng() % 4 == 0) o ^= 1u << b;
      if (k == 0) {
        cur = synthesis::choose_initial(l.task.nb, t, o);
        if (!cur) {
          EXPECT_NE(A::controller_step(gen, o).status, 0u);
          break;
        }
      }
      // With assumptions, observations they rule out end a sequence at once
      // (an empty cell): draw another one, so that the sequences go deep.
      for (int tries = 0;
           tries < 16 && !l.task.nb.monitor_names.empty() && nobs && t.best(*cur, o).empty();
           ++tries)
        o = rng() & ((1u << nobs) - 1);
      const synthesis::StepResult want = ref.step(*cur, o, vec);
      const typename A::Step got = A::controller_step(gen, o);
      ASSERT_EQ(got.status, static_cast<std::uint32_t>(want.status)) << "seq " << q << " k " << k;
      if (want.status != synthesis::StepStatus::Ok) break;
      const synthesis::ControllerBits applied = want.controllers;
      ASSERT_EQ(got.next, want.next) << "seq " << q << " k " << k;
      ASSERT_EQ(got.controllers, applied) << "seq " << q << " k " << k;
      ASSERT_EQ(A::controller_state(gen), want.next);
      if (applied != vec) ++switches;
      vec = applied;
      cur = want.next;
      ++steps;
    }
  }
  EXPECT_GT(steps, sequences);  // the sequences did run
  ::testing::Test::RecordProperty("steps", static_cast<int>(steps));
  ::testing::Test::RecordProperty("switches", static_cast<int>(switches));
}

inline Eigen::VectorXd to_eigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// The start the law reads: a unicycle's off-axis point (docs/control.md, "Unicycle robots").
inline std::vector<double> law_start_state(const spec::Spec& s) {
  std::vector<double> x;
  for (const spec::Robot& r : s.robots) {
    const spec::Point p = r.control_start();
    x.insert(x.end(), {p.x, p.y});
  }
  return x;
}

/// Random free configurations near the start, the goal and the segment between.
inline std::vector<double> random_state(const spec::Spec& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1), n(-0.15, 0.15);
  const std::vector<double> a = s.start_state(), b = s.goal_state();
  const double lambda = u(rng);
  std::vector<double> x(a.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = (1 - lambda) * a[i] + lambda * b[i] + n(rng);
  return x;
}

/// φ, ∇φ, β, u, fading, secondary signals, timer rates and observers to 1e-12.
template <class A>
void check_continuous(const Loaded& l, unsigned samples, std::uint32_t seed) {
  const spec::Spec& s = l.spec;
  const synthesis::Signature& sig = l.task.nb.signature;
  pipeline::ControlModel model = pipeline::build_control_model(l.run_task);
  const std::size_t n = s.dimension(), nctl = sig.controllers.size();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), mag(-3, 1), tau(-0.1, 1.2);
  unsigned feasible = 0, blended = 0;
  auto check_nav = [&](const std::vector<double>& x) {
    const control::NavEval lib = model.nf.evaluate(to_eigen(x));
    const typename A::Nav gen = A::navigation(x, model.nf.params().gamma_ref);
    ASSERT_EQ(gen.feasible, lib.feasible);
    ASSERT_TRUE(close(gen.phi, lib.phi, 1e-12)) << gen.phi << " vs " << lib.phi;
    if (!lib.feasible) return;
    ++feasible;
    for (std::size_t c = 0; c < n; ++c)
      ASSERT_TRUE(close(gen.grad[c], lib.grad[static_cast<Eigen::Index>(c)], 1e-12))
          << c << ": " << gen.grad[c] << " vs " << lib.grad[static_cast<Eigen::Index>(c)];
  };
  // γ_ref belongs to the run: the generated reference_gamma of the start is the library's.
  ASSERT_EQ(A::reference_gamma(law_start_state(s)), model.nf.params().gamma_ref);
  check_nav(s.goal_state());
  check_nav(law_start_state(s));
  for (unsigned k = 0; k < samples; ++k) {
    const std::vector<double> x = random_state(s, rng);
    check_nav(x);
    const control::NavEval lib = model.nf.evaluate(to_eigen(x));
    if (!lib.feasible) continue;
    // Blending with random secondary signals of random magnitude.
    std::vector<double> u2(n);
    const double scale = std::pow(10.0, mag(rng));
    for (double& v : u2) v = scale * u(rng);
    if (k % 7 == 0) std::fill(u2.begin(), u2.end(), 0.0);  // the guard of errata E11
    std::vector<double> grad(lib.grad.data(), lib.grad.data() + n);
    control::BlendWeights lw;
    const Eigen::VectorXd lu = control::global_control(lib.grad, to_eigen(u2), model.blend, &lw);
    const typename A::Blend gw = A::blend(grad, u2);
    ASSERT_TRUE(close(gw.c1, lw.c1, 1e-12));
    ASSERT_TRUE(close(gw.c2_minus, lw.c2_minus, 1e-12));
    ASSERT_TRUE(close(gw.c2_plus, lw.c2_plus, 1e-12));
    ASSERT_TRUE(close(gw.c2_plus_c3, lw.c2_plus_c3, 1e-12));
    ASSERT_TRUE(close(gw.beta, lw.beta, 1e-12));
    if (lw.beta > 0) ++blended;
    const std::vector<double> gu = A::global_control(grad, u2);
    for (std::size_t c = 0; c < n; ++c)
      ASSERT_TRUE(close(gu[c], lu[static_cast<Eigen::Index>(c)], 1e-12));
    // With the far-field gain, at the point's φ and at a φ where it may act (with the
    // gradient scaled down so that k1‖∇φ‖ falls below the speed floor).
    const double dist = (to_eigen(x) - model.nf.goal()).norm();
    for (const double phi : {lib.phi, 0.995, 0.9999}) {
      const Eigen::VectorXd flat = lib.grad * (phi == lib.phi ? 1.0 : 1e-6);
      std::vector<double> fg(flat.data(), flat.data() + n);
      const Eigen::VectorXd lf =
          control::global_control(phi, dist, flat, to_eigen(u2), model.blend);
      const std::vector<double> gf = A::global_control(x, phi, fg, u2);
      for (std::size_t c = 0; c < n; ++c)
        ASSERT_TRUE(close(gf[c], lf[static_cast<Eigen::Index>(c)], 1e-12));
    }
    // Fading (corrected eq. 6).
    std::vector<double> um(n);
    for (double& v : um) v = u(rng);
    const double t = tau(rng) * s.global.eps3;
    const Eigen::VectorXd lf = control::fade(t, s.global.eps3, to_eigen(um), to_eigen(u2));
    const std::vector<double> gf = A::fade(t, um, u2);
    for (std::size_t c = 0; c < n; ++c)
      ASSERT_TRUE(close(gf[c], lf[static_cast<Eigen::Index>(c)], 1e-12));
    // Secondary controllers and timers for a random active set.
    const std::uint32_t bits = nctl ? static_cast<std::uint32_t>(rng()) & ((1u << nctl) - 1) : 0;
    const Eigen::VectorXd lsig = model.bank.signal(to_eigen(x), bits);
    const std::vector<double> gsig = A::secondary(bits, x);
    for (std::size_t c = 0; c < n; ++c)
      ASSERT_TRUE(close(gsig[c], lsig[static_cast<Eigen::Index>(c)], 1e-12)) << "secondary " << c;
    const Eigen::VectorXd lrates = model.bank.timer_rates(bits);
    const std::vector<double> grates = A::timer_rates(bits);
    ASSERT_EQ(grates.size(), model.bank.timers());
    for (std::size_t k2 = 0; k2 < model.bank.timers(); ++k2)
      ASSERT_EQ(grates[k2], lrates[static_cast<Eigen::Index>(k2)]);
    // Observers over the full state (robots, then timers).
    Eigen::VectorXd full =
        Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n + model.bank.timers()));
    full.head(static_cast<Eigen::Index>(n)) = to_eigen(x);
    std::vector<double> timers(model.bank.timers(), 0.0);
    for (std::size_t k2 = 0; k2 < model.bank.timers(); ++k2) {
      const double v = 3.0 * (u(rng) + 1);
      full[static_cast<Eigen::Index>(n + k2)] = v;
      timers[k2] = v;
    }
    std::uint32_t lo = 0;
    for (std::size_t o = 0; o < model.observers.size(); ++o)
      if (model.observers[o].holds(full)) lo |= 1u << o;
    ASSERT_EQ(A::observe(x, timers), lo);
    // And the spec's interpreter (spec::evaluate over the observer trees and the regions'
    // own geometry), independent of the runtime's postfix programs and region tables.
    const synthesis::LawData& law = l.run_task.law;
    std::vector<double> by_controller(s.controllers.size(), 0.0);
    for (std::size_t k2 = 0; k2 < law.timer_names.size(); ++k2) {
      for (std::size_t c = 0; c < s.controllers.size(); ++c)
        if (s.controllers[c].predicate == law.timer_names[k2]) by_controller[c] = timers[k2];
    }
    std::uint32_t li = 0;
    for (std::size_t o = 0; o < law.observation_names.size(); ++o) {
      const spec::Observer* ob = s.find_observer(law.observation_names[o]);
      if (ob && spec::evaluate(ob->expr, x, by_controller)) li |= 1u << o;
    }
    ASSERT_EQ(A::observe(x, timers), li);
  }
  // The disks of radius r + ℓ around a unicycle's point fill more of the random states.
  EXPECT_GT(feasible, A::kUnicycles > 0 ? samples / 3 : samples / 2);
  ::testing::Test::RecordProperty("blended", static_cast<int>(blended));
}

/// The generated (v, ω) and off-axis points equal the library's (control/simulate.h) at
/// random centres, headings and point velocities, with and without active limits.
template <class A>
void check_unicycle_commands(const Loaded& l, unsigned samples, std::uint32_t seed) {
  static_assert(A::kUnicycles > 0, "instantiated only for specs with unicycles");
  const spec::Spec& s = l.spec;
  pipeline::ControlModel model = pipeline::build_control_model(l.run_task);
  const std::vector<control::UnicycleRobot>& uni = model.sim.unicycles;
  ASSERT_EQ(uni.size(), A::kUnicycles);
  const std::size_t n = s.dimension();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ang(-7, 7), vel(-2, 2);
  unsigned limited = 0;
  for (unsigned k = 0; k < samples; ++k) {
    const std::vector<double> c = random_state(s, rng);
    std::vector<double> th(uni.size()), u(n);
    for (double& v : th) v = ang(rng);
    for (double& v : u) v = vel(rng);
    Eigen::VectorXd full(static_cast<Eigen::Index>(n + uni.size()));
    full.head(static_cast<Eigen::Index>(n)) = to_eigen(c);
    for (std::size_t j = 0; j < uni.size(); ++j) full(static_cast<Eigen::Index>(n + j)) = th[j];
    const Eigen::VectorXd lp = control::control_state(full, uni);
    const std::vector<double> gp = A::points(c, th);
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_TRUE(close(gp[i], lp(static_cast<Eigen::Index>(i)), 1e-15));
    std::vector<runtime::UnicycleCommand<double>> cmd;
    const double sigma = control::unicycle_commands(th.data(), to_eigen(u), uni, cmd);
    const typename A::Commands gc = A::commands(u, th);
    ASSERT_EQ(gc.scale, sigma);
    if (sigma < 1) ++limited;
    for (std::size_t j = 0; j < uni.size(); ++j) {
      ASSERT_EQ(gc.v[j], cmd[j].v) << "unicycle " << j;
      ASSERT_EQ(gc.omega[j], cmd[j].omega) << "unicycle " << j;
      // Hand-derived: (v, ω) reproduce u at the off-axis point (unsaturated), ṗ = σ·u.
      const std::size_t a = 2 * uni[j].robot;
      const double px = cmd[j].v * std::cos(th[j]) - uni[j].offset * cmd[j].omega * std::sin(th[j]);
      const double py = cmd[j].v * std::sin(th[j]) + uni[j].offset * cmd[j].omega * std::cos(th[j]);
      ASSERT_NEAR(px, sigma * u[a], 1e-12);
      ASSERT_NEAR(py, sigma * u[a + 1], 1e-12);
    }
  }
  ::testing::Test::RecordProperty("limited", static_cast<int>(limited));
}

/// Replays `ltlc simulate`'s closed loop (pipeline::simulate) through the
/// generated observers and Controller: at every sample they must give the
/// trace's observations, automaton state and controller vector.
template <class A>
void check_closed_loop_replay(const Loaded& l, double horizon) {
  const spec::Spec& s = l.spec;
  pipeline::RunOptions opt;
  opt.horizon = horizon;
  opt.lookahead = A::kLookahead;
  pipeline::ClosedLoopRun run = pipeline::simulate(l.run_task, opt);
  ASSERT_TRUE(run.trace.ok()) << run.trace.message;
  ASSERT_GT(run.trace.samples.size(), 10u);
  pipeline::ControlModel model = pipeline::build_control_model(l.run_task);
  const std::size_t n = s.dimension();
  typename A::Controller gen{};
  std::size_t changes = 0;
  std::uint32_t last = 0;
  for (std::size_t k = 0; k < run.trace.samples.size(); ++k) {
    const control::TraceSample& ts = run.trace.samples[k];
    std::vector<double> x(ts.x.data(), ts.x.data() + n);
    std::vector<double> timers(model.bank.timers(), 0.0);
    for (std::size_t t = 0; t < model.bank.timers(); ++t)
      timers[t] = ts.x[static_cast<Eigen::Index>(n + t)];
    const std::uint32_t o = A::observe(x, timers);
    ASSERT_EQ(o, ts.observations) << "sample " << k;
    const std::uint32_t before = A::controller_state(gen);
    const typename A::Step r = A::controller_step(gen, o);
    ASSERT_EQ(r.status, 0u) << "sample " << k;
    if (k > 0) {
      ASSERT_EQ(static_cast<std::int32_t>(before), ts.state) << "sample " << k;
    }
    ASSERT_EQ(r.controllers, ts.controllers) << "sample " << k;
    if (k > 0 && r.controllers != last) ++changes;
    last = r.controllers;
  }
  ::testing::Test::RecordProperty("controller_changes", static_cast<int>(changes));
}

/// The same hybrid closed loop integrated twice with one fixed-step RK4 scheme
/// (zero-order hold on the controller set at t_k = k·T_s, corrected fading):
/// once with the library's φ/β/u2/fading and once with the generated code.
/// The trajectories must agree to 1e-9.
/// The generated side's closed loop: the points its law reads (the off-axis points of
/// unicycles) and the right-hand side of robots, timers and headings under a controller
/// vector, through the generated navigation, fader, secondary laws, global law and
/// (v, ω) commands; shared by the per-sample replay and the whole-run comparison.
template <class A>
struct GeneratedDynamics {
  const pipeline::ControlModel& model;
  typename A::Fader& fg;
  std::size_t n, nt;

  std::vector<double> points(const std::vector<double>& x) const {
    std::vector<double> robots(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
    if constexpr (A::kUnicycles > 0) {
      std::vector<double> th(x.begin() + static_cast<std::ptrdiff_t>(n + nt), x.end());
      robots = A::points(robots, th);
    }
    return robots;
  }

  std::vector<double> rhs(const std::vector<double>& x, double t, std::uint32_t bits) const {
    const std::vector<double> robots = points(x);
    const typename A::Nav e = A::navigation(robots, model.nf.params().gamma_ref);
    const std::vector<double> u2s = A::fader_apply(fg, t, A::secondary(bits, robots));
    std::vector<double> d = A::global_control(robots, e.phi, e.grad, u2s);
    const std::vector<double> rates = A::timer_rates(bits);
    for (std::size_t k = 0; k < nt; ++k) d.push_back(rates[k]);
    if constexpr (A::kUnicycles > 0) {
      std::vector<double> th(x.begin() + static_cast<std::ptrdiff_t>(n + nt), x.end());
      const typename A::Commands c = A::commands(d, th);
      for (std::size_t i = 0; i < n; ++i) d[i] *= c.scale;
      for (std::size_t j = 0; j < model.sim.unicycles.size(); ++j) {
        const std::size_t a = 2 * model.sim.unicycles[j].robot;
        d[a] = c.v[j] * std::cos(th[j]);
        d[a + 1] = c.v[j] * std::sin(th[j]);
        d.push_back(c.omega[j]);
      }
    }
    return d;
  }

  /// One classical RK4 step of length dt from (x, t) under `bits`.
  void rk4(std::vector<double>& x, double t, double dt, std::uint32_t bits) const {
    auto axpy = [](const std::vector<double>& a, double h, const std::vector<double>& b) {
      std::vector<double> c(a.size());
      for (std::size_t i = 0; i < a.size(); ++i) c[i] = a[i] + h * b[i];
      return c;
    };
    const std::vector<double> g1 = rhs(x, t, bits);
    const std::vector<double> g2 = rhs(axpy(x, 0.5 * dt, g1), t + 0.5 * dt, bits);
    const std::vector<double> g3 = rhs(axpy(x, 0.5 * dt, g2), t + 0.5 * dt, bits);
    const std::vector<double> g4 = rhs(axpy(x, dt, g3), t + dt, bits);
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] += dt / 6 * (g1[i] + 2 * g2[i] + 2 * g3[i] + g4[i]);
  }
};

template <class A>
void check_rk4_trajectories(const Loaded& l, double horizon, unsigned substeps) {
  const spec::Spec& s = l.spec;
  const synthesis::DeltaTable& table = l.task.table;
  pipeline::ControlModel model = pipeline::build_control_model(l.run_task);
  const std::size_t n = s.dimension(), nt = model.bank.timers();
  const double Ts = s.sim.sampling_period, dt = Ts / substeps;
  // Library side.
  Eigen::VectorXd xl = model.x0;
  control::Fader fl(s.global.eps3);
  std::optional<synthesis::StateId> cur;
  synthesis::ControllerBits vl = 0;
  synthesis::DeltaStepper ref(table, A::kLookahead,
                              synthesis::dwell_samples_for(s.sim.min_dwell, s.sim.sampling_period));
  // Generated side.
  std::vector<double> xg(model.x0.data(), model.x0.data() + model.x0.size());
  typename A::Controller gen{};
  typename A::Fader fg{};
  auto lib_u2star = [&](const Eigen::VectorXd& x, double t) {
    return fl.apply(t, model.bank.signal(x, vl));
  };
  // Unicycles (the headings follow the timers): the law reads the off-axis points and the
  // point velocities become (v, ω) — the library's control::unicycle_commands on one side,
  // the generated off_axis_points / unicycle_commands on the other.
  const std::vector<control::UnicycleRobot>& uni = model.sim.unicycles;
  const std::size_t nu = uni.size();
  auto lib_rhs = [&](const Eigen::VectorXd& x, double t) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(x.size());
    const Eigen::VectorXd xp = control::control_state(x, uni);
    const control::NavEval e = model.nf.evaluate(xp.head(static_cast<Eigen::Index>(n)));
    d.head(static_cast<Eigen::Index>(n)) = control::global_control(
        e.phi, (xp.head(static_cast<Eigen::Index>(n)) - model.nf.goal()).norm(), e.grad,
        lib_u2star(xp, t), model.blend);
    if (nt)
      d.segment(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(nt)) =
          model.bank.timer_rates(vl);
    if (nu) {
      std::vector<runtime::UnicycleCommand<double>> cmd;
      const double sigma = control::unicycle_commands(
          x.data() + n + nt, d.head(static_cast<Eigen::Index>(n)), uni, cmd);
      d.head(static_cast<Eigen::Index>(n)) *= sigma;
      for (std::size_t j = 0; j < nu; ++j) {
        const auto a = static_cast<Eigen::Index>(2 * uni[j].robot);
        const auto h = static_cast<Eigen::Index>(n + nt + j);
        d(a) = cmd[j].v * std::cos(x(h));
        d(a + 1) = cmd[j].v * std::sin(x(h));
        d(h) = cmd[j].omega;
      }
    }
    return d;
  };
  const GeneratedDynamics<A> gdyn{model, fg, n, nt};
  const std::size_t samples = static_cast<std::size_t>(std::llround(horizon / Ts));
  // ω = u·(−sin θ, cos θ)/ℓ amplifies the last-bit differences of the two φ evaluations
  // by 1/ℓ (50 for ℓ = 0.02), and the heading feeds them back into every later step.
  double tolerance = 1e-9;
  for (const control::UnicycleRobot& r : uni) tolerance = std::max(tolerance, 1e-9 / r.offset);
  double max_diff = 0;
  std::size_t switches = 0;
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * Ts;
    // Supervisors: observations at the sample, then Δ.
    std::uint32_t ol = 0;
    for (std::size_t o = 0; o < model.observers.size(); ++o)
      if (model.observers[o].holds(xl)) ol |= 1u << o;
    if (k == 0) cur = synthesis::choose_initial(l.task.nb, table, ol);
    ASSERT_TRUE(cur.has_value());
    const synthesis::StepResult r = ref.step(*cur, ol, vl);
    ASSERT_EQ(r.status, synthesis::StepStatus::Ok);
    const Eigen::VectorXd before = lib_u2star(control::control_state(xl, uni), t);
    vl = r.controllers;
    cur = r.next;
    fl.set_active(vl, t, before);

    std::vector<double> robots(xg.begin(), xg.begin() + static_cast<std::ptrdiff_t>(n));
    std::vector<double> timers(nt, 0.0);
    for (std::size_t q = 0; q < nt; ++q) timers[q] = xg[n + q];
    const std::uint32_t og = A::observe(robots, timers);
    ASSERT_EQ(og, ol) << "sample " << k;
    const auto old_bits = A::controller_bits(gen);
    const std::vector<double> gbefore =
        A::fader_apply(fg, t, A::secondary(old_bits, gdyn.points(xg)));
    const typename A::Step gr = A::controller_step(gen, og);
    ASSERT_EQ(gr.controllers, vl) << "sample " << k;
    A::fader_set(fg, gr.controllers, t, gbefore);
    if (k > 0 && gr.controllers != old_bits) ++switches;
    for (unsigned sub = 0; sub < substeps; ++sub) {
      const double t0 = t + sub * dt;
      const Eigen::VectorXd k1 = lib_rhs(xl, t0);
      const Eigen::VectorXd k2 = lib_rhs(xl + 0.5 * dt * k1, t0 + 0.5 * dt);
      const Eigen::VectorXd k3 = lib_rhs(xl + 0.5 * dt * k2, t0 + 0.5 * dt);
      const Eigen::VectorXd k4 = lib_rhs(xl + dt * k3, t0 + dt);
      xl += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      gdyn.rk4(xg, t0, dt, gr.controllers);
    }
    for (std::size_t i = 0; i < xg.size(); ++i)
      max_diff = std::max(max_diff, std::abs(xg[i] - xl[static_cast<Eigen::Index>(i)]));
    ASSERT_LT(max_diff, tolerance) << "sample " << k;
    // A unicycle whose point is pushed backwards turns around: the heading's equilibrium is
    // unstable at rate ~‖u_i‖/ℓ, so two correct implementations drift apart exponentially.
    // Measured on specs/loizou2004_unicycle.ltlc without this restart (the two sides differ
    // only in round-off): 3e-9 at 0.75 s, 1e-5 at 1.75 s, 0.015 at 2.75 s, 0.44 at 14.75 s,
    // and the observations differ at 15.15 s.  Compare one sampling interval at a time from
    // the library's state here; check_generated_closed_loop runs the whole loop alone.
    if (nu > 0)
      for (std::size_t i = 0; i < xg.size(); ++i) xg[i] = xl[static_cast<Eigen::Index>(i)];
  }
  ::testing::Test::RecordProperty("max_state_difference_e15", static_cast<int>(max_diff * 1e15));
  ::testing::Test::RecordProperty("switches", static_cast<int>(switches));
}

/// One closed-loop run of the generated controller alone: at each sample t_k = k·T_s its
/// observers read its own state, its Controller steps, its fader is set, and its law and
/// (v, ω) are integrated with fixed-step RK4 (`substeps` steps per interval) to t_{k+1}.
/// The states, observations and controller vectors at the samples.
struct GeneratedRun {
  std::vector<std::vector<double>> x;
  std::vector<std::uint32_t> observations, controllers;
};

template <class A>
GeneratedRun run_generated(const Loaded& l, std::size_t samples, unsigned substeps) {
  const spec::Spec& s = l.spec;
  pipeline::ControlModel model = pipeline::build_control_model(l.run_task);
  const std::size_t n = s.dimension(), nt = model.bank.timers();
  const double Ts = s.sim.sampling_period, dt = Ts / substeps;
  std::vector<double> xg(model.x0.data(), model.x0.data() + model.x0.size());
  typename A::Controller gen{};
  typename A::Fader fg{};
  const GeneratedDynamics<A> gdyn{model, fg, n, nt};
  GeneratedRun out;
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * Ts;
    std::vector<double> robots(xg.begin(), xg.begin() + static_cast<std::ptrdiff_t>(n));
    std::vector<double> timers(xg.begin() + static_cast<std::ptrdiff_t>(n),
                               xg.begin() + static_cast<std::ptrdiff_t>(n + nt));
    const std::uint32_t o = A::observe(robots, timers);
    const auto old_bits = A::controller_bits(gen);
    const std::vector<double> before =
        A::fader_apply(fg, t, A::secondary(old_bits, gdyn.points(xg)));
    const typename A::Step r = A::controller_step(gen, o);
    A::fader_set(fg, r.controllers, t, before);
    out.x.push_back(xg);
    out.observations.push_back(o);
    out.controllers.push_back(r.controllers);
    for (unsigned sub = 0; sub < substeps; ++sub) gdyn.rk4(xg, t + sub * dt, dt, r.controllers);
  }
  return out;
}

/// The generated controller in closed loop on its own over the whole run of `ltlc
/// simulate` (to the interpreter's convergence), never re-synchronised, against the
/// interpreter's run (pipeline::simulate, Dormand–Prince with the spec's rtol/atol).
///
/// The states must agree at every sample within a tolerance derived from the two
/// integrators' step sizes.  Each side's global error is estimated by running it again
/// with finer steps: RK4 at dt = T_s/substeps and at dt/2 (Richardson: the error of the
/// dt run is 16/15 of their difference, RK4 being of order 4), the interpreter at its
/// tolerances and at 1/100 of them (its error ≈ the difference).  The tolerance at sample
/// k is 4 × (the larger of the two estimates up to k) + 1e-12: a factor for the estimates'
/// own error, and a floor for round-off.  The estimate is only meaningful when both RK4
/// runs take the same discrete path, which is asserted: with coarser steps the loop's
/// sensitivity (the heading's unstable equilibrium, check_rk4_trajectories) moves an
/// observation across a sample and the runs part.  Measured on
/// specs/loizou2004_unicycle.ltlc: with T_s/2 the RK4 error estimate is already 1.8e-3
/// after 0.5 s, with T_s/10 p_d14 fires 1.68 s late and with T_s/20 the dt and dt/2
/// runs differ by 0.47; with T_s/40 the estimates over the whole 24.6 s are 1.9e-4
/// (RK4) and 1.4e-4 (interpreter) and the largest difference is a quarter of the
/// tolerance.  Besides: the same automaton states in the same order, each transition
/// within `slack` seconds of the interpreter's, the same controller vectors at every
/// sample farther than `slack` from a transition, and, over the generated run to the
/// spec's horizon, the bodies never touching and inside the workspace and every
/// off-axis point within goal_tolerance of its goal at the horizon.
template <class A>
void check_generated_closed_loop(const Loaded& l, unsigned substeps, double slack) {
  const spec::Spec& s = l.spec;
  pipeline::RunOptions opt;
  opt.lookahead = A::kLookahead;
  const pipeline::ClosedLoopRun ref = pipeline::simulate(l.run_task, opt);
  ASSERT_TRUE(ref.trace.ok()) << ref.trace.message;
  ASSERT_GE(ref.trace.converged_at, 0) << "the interpreter's run must converge";
  pipeline::Task fine_task = l.run_task;
  fine_task.simulation.rel_tol /= 100;
  fine_task.simulation.abs_tol /= 100;
  const pipeline::ClosedLoopRun fine = pipeline::simulate(fine_task, opt);
  ASSERT_TRUE(fine.trace.ok()) << fine.trace.message;
  const std::size_t samples = ref.trace.samples.size();
  ASSERT_GT(samples, 10u);
  const double Ts = s.sim.sampling_period;
  // The generated loop runs to the spec's horizon: it must converge by then on its own.
  const auto horizon_samples = static_cast<std::size_t>(std::llround(s.sim.horizon / Ts)) + 1;
  ASSERT_GE(horizon_samples, samples);
  const GeneratedRun g = run_generated<A>(l, horizon_samples, substeps);
  // The finer interpreter run may converge a sample earlier or later.
  const std::size_t agree_samples = std::min(samples, fine.trace.samples.size());
  const GeneratedRun g2 = run_generated<A>(l, agree_samples, 2 * substeps);
  const std::size_t dim = g.x.front().size();
  ASSERT_EQ(static_cast<std::size_t>(ref.trace.samples.front().x.size()), dim);
  // 1. State by state, over the whole run.
  double est_gen = 0, est_int = 0, max_ratio = 0;
  for (std::size_t k = 0; k < agree_samples; ++k) {
    const control::TraceSample& ts = ref.trace.samples[k];
    ASSERT_EQ(g.controllers[k], g2.controllers[k])
        << "sample " << k << ": RK4 at dt and dt/2 part (dt too coarse for the estimate)";
    double e = 0, diff = 0;
    for (std::size_t i = 0; i < dim; ++i) {
      e = std::max(e, std::abs(g.x[k][i] - g2.x[k][i]));
      diff = std::max(diff, std::abs(g.x[k][i] - ts.x[static_cast<Eigen::Index>(i)]));
    }
    est_gen = std::max(est_gen, 16.0 / 15.0 * e);
    est_int = std::max(est_int, (ts.x - fine.trace.samples[k].x).lpNorm<Eigen::Infinity>());
    const double tolerance = 4 * std::max(est_gen, est_int) + 1e-12;
    max_ratio = std::max(max_ratio, diff / tolerance);
    ASSERT_LE(diff, tolerance) << "sample " << k << ": RK4 error estimate " << est_gen
                               << ", interpreter error estimate " << est_int;
  }
  // 2. The whole run: the automaton's path and the discrete vectors.
  auto transitions = [](const std::vector<std::uint32_t>& states) {
    std::vector<std::pair<std::size_t, std::uint32_t>> out;
    for (std::size_t k = 1; k < states.size(); ++k)
      if (states[k] != states[k - 1]) out.emplace_back(k, states[k]);
    return out;
  };
  std::vector<std::uint32_t> ref_states, gen_states;
  for (const control::TraceSample& ts : ref.trace.samples)
    ref_states.push_back(static_cast<std::uint32_t>(ts.state));
  typename A::Controller replay{};
  for (std::size_t k = 0; k < samples; ++k) {
    (void)A::controller_step(replay, g.observations[k]);
    gen_states.push_back(A::controller_state(replay));
  }
  // The trace records the state in which sample k's letter is read: shift by one.
  std::vector<std::uint32_t> gen_read(samples);
  for (std::size_t k = 1; k < samples; ++k) gen_read[k] = gen_states[k - 1];
  gen_read[0] = ref_states[0];
  const auto rt = transitions(ref_states), gt = transitions(gen_read);
  ASSERT_EQ(rt.size(), gt.size());
  double worst_shift = 0;
  for (std::size_t q = 0; q < rt.size(); ++q) {
    EXPECT_EQ(rt[q].second, gt[q].second) << "transition " << q;
    const double shift =
        std::abs(static_cast<double>(rt[q].first) - static_cast<double>(gt[q].first)) * Ts;
    worst_shift = std::max(worst_shift, shift);
    EXPECT_LE(shift, slack) << "transition " << q;
  }
  std::vector<double> event_times;
  for (const auto& [k, st] : rt) event_times.push_back(static_cast<double>(k) * Ts);
  for (const auto& [k, st] : gt) event_times.push_back(static_cast<double>(k) * Ts);
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * Ts;
    bool near_event = false;
    for (double e : event_times) near_event = near_event || std::abs(t - e) <= slack + Ts;
    // An observation may flip back later without a transition (p_d14 does), and its
    // flips shift like the transitions: the controller vectors are what must agree.
    if (near_event) continue;
    EXPECT_EQ(g.controllers[k], ref.trace.samples[k].controllers) << "sample " << k;
  }
  // 3. What the task promises, on the generated run alone (bodies at the centres).
  const std::size_t m = s.robots.size();
  double min_clear = std::numeric_limits<double>::infinity(), min_wall = min_clear;
  for (const std::vector<double>& x : g.x) {
    for (std::size_t i = 0; i < m; ++i) {
      const spec::Point c{x[2 * i], x[2 * i + 1]};
      min_wall = std::min(min_wall, s.workspace.clearance(c) - s.robots[i].radius);
      for (std::size_t j = 0; j < i; ++j) {
        min_clear = std::min(min_clear, std::hypot(c.x - x[2 * j], c.y - x[2 * j + 1]) -
                                            s.robots[i].radius - s.robots[j].radius);
      }
    }
  }
  EXPECT_GT(min_clear, 0);
  EXPECT_GT(min_wall, 0);
  std::vector<double> last = g.x.back();
  if constexpr (A::kUnicycles > 0) {
    const std::size_t nt = last.size() - 2 * m - A::kUnicycles;
    std::vector<double> c(last.begin(), last.begin() + static_cast<std::ptrdiff_t>(2 * m));
    std::vector<double> th(last.begin() + static_cast<std::ptrdiff_t>(2 * m + nt), last.end());
    last = A::points(c, th);
  }
  double final_error = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double e =
        std::hypot(last[2 * i] - s.robots[i].goal.x, last[2 * i + 1] - s.robots[i].goal.y);
    final_error = std::max(final_error, e);
    EXPECT_LE(e, s.sim.goal_tolerance) << s.robots[i].name;
  }
  ::testing::Test::RecordProperty("samples", static_cast<int>(samples));
  ::testing::Test::RecordProperty("rk4_error_estimate_e12", static_cast<int>(est_gen * 1e12));
  ::testing::Test::RecordProperty("interpreter_error_estimate_e12",
                                  static_cast<int>(est_int * 1e12));
  ::testing::Test::RecordProperty("agree_max_difference_over_tolerance_e3",
                                  static_cast<int>(max_ratio * 1e3));
  ::testing::Test::RecordProperty("worst_transition_shift_ms",
                                  static_cast<int>(std::llround(worst_shift * 1e3)));
  ::testing::Test::RecordProperty("min_clearance_e6", static_cast<int>(min_clear * 1e6));
  std::fprintf(stderr,
               "generated closed loop: %zu samples, RK4 error estimate %.3g, interpreter %.3g, "
               "max diff/tolerance %.3g, worst transition shift %g s, min clearance %.6g, min "
               "wall clearance %.6g, final goal error %.3g\n",
               samples, est_gen, est_int, max_ratio, worst_shift, min_clear, min_wall, final_error);
}

}  // namespace ltlc::codegen_test
