// The blended global controller (paper eq. 3-7): switch functions, Prop. 3 pointwise
// (docs/navigation.md §10), the c3 guard (§10.9, errata E11) and the fading function (§10.10,
// errata E12).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "control/blend.h"
#include "control/navigation_function.h"
#include "frontend/diagnostic.h"
#include "paper_setup.h"

namespace ltlc::control {
namespace {

TEST(Blend, SwitchFunctionIsTheClampedRamp) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int s = 0; s < 1000; ++s) {
    const double x = u(rng), a = u(rng), k = std::abs(u(rng)) + 1e-3;
    EXPECT_NEAR(switch_ramp(x, a, k), std::clamp((x - a) / k, 0.0, 1.0), 1e-15);
  }
  EXPECT_EQ(sat(-3), -1);
  EXPECT_EQ(sat(0.25), 0.25);
  EXPECT_EQ(sat(7), 1);
  // c1 thresholds (errata E10): 0 for k1‖∇φ‖² ≤ ε1, 1 for ≥ 3ε1/2.
  BlendParams p;
  const double e1 = p.eps1;
  auto c1_at = [&](double k1g2) {
    Eigen::VectorXd g(1);
    g(0) = std::sqrt(k1g2 / p.k1);
    return blend_weights(g, Eigen::VectorXd::Zero(1), p).c1;
  };
  EXPECT_EQ(c1_at(e1 * 0.999), 0.0);
  EXPECT_EQ(c1_at(e1), 0.0);
  EXPECT_NEAR(c1_at(1.25 * e1), 0.5, 1e-12);
  EXPECT_EQ(c1_at(1.5 * e1 * 1.0001), 1.0);
  EXPECT_THROW(switch_ramp(0, 0, 0), InvalidArgument);
}

TEST(Blend, Proposition3Pointwise) {
  // φ̇ = ∇φ·u ≤ −min(k1‖∇φ‖², ε1/2) for random x (free) and random u2 of magnitudes
  // 1e-3..10, with the paper's φ and several blend parameter sets.
  const NavigationFunction nf(testing::paper_team(), testing::paper_workspace(),
                              testing::paper_params());
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> logmag(-3, 1);
  double worst = -1e300;
  int with_c1 = 0, limited = 0;
  for (const BlendParams& p : {BlendParams{}, BlendParams{1.0, 0.1, 0.01, 0.5},
                               BlendParams{3.0, 1e-4, 1e-6, 0.5}}) {
    for (int s = 0; s < 400; ++s) {
      const Eigen::VectorXd x = testing::random_free(nf, rng);
      const NavEval e = nf.evaluate(x);
      Eigen::VectorXd u2(8);
      for (auto& v : u2) v = gauss(rng);
      u2 *= std::pow(10.0, logmag(rng)) / u2.norm();
      if (s % 4 == 0) u2 = e.grad * (std::pow(10.0, logmag(rng)) / e.grad.norm());  // p > 0
      BlendWeights w;
      const Eigen::VectorXd u = global_control(e.grad, u2, p, &w);
      const double g2 = e.grad.squaredNorm();
      const double margin = e.grad.dot(u) + std::min(p.k1 * g2, p.eps1 / 2);
      worst = std::max(worst, margin);
      EXPECT_LE(margin, 1e-12);
      EXPECT_TRUE(std::isfinite(w.beta));
      EXPECT_GE(w.beta, 0.0);
      EXPECT_LE(w.beta, 1.0);
      if (w.c1 > 0) ++with_c1;
      if (w.c2_plus > 0 && w.c2_plus_c3 < w.c2_plus) ++limited;
    }
  }
  RecordProperty("worst_margin", std::to_string(worst));
  EXPECT_GT(with_c1, 100);  // the samples exercise the secondary branch
  EXPECT_GT(limited, 10);   // and the c3 limit
}

TEST(Blend, GuardedC3) {
  BlendParams p;
  Eigen::VectorXd g(4), u2(4), orth(4);
  g << 0.3, -0.2, 0.1, 0.4;
  u2 << 1, 2, 3, 4;
  orth << 0.2, 0.3, 0, 0;  // orthogonal to g
  ASSERT_EQ(g.dot(orth), 0.0);
  for (const auto& [grad, sig] : {std::pair{g, orth}, std::pair{Eigen::VectorXd(g), Eigen::VectorXd(Eigen::VectorXd::Zero(4))},
                                  std::pair{Eigen::VectorXd(Eigen::VectorXd::Zero(4)), u2}}) {
    BlendWeights w;
    const Eigen::VectorXd u = global_control(grad, sig, p, &w);
    EXPECT_EQ(w.beta, 0.0);
    EXPECT_EQ(w.c2_plus_c3, 0.0);
    EXPECT_TRUE(u.allFinite());
    EXPECT_EQ(u, -p.k1 * grad);
  }
  // p > 0 with a budget larger than p: c3 = 1; smaller: c3 = N/p exactly.
  BlendWeights w = blend_weights(g, 1e-3 * g, p);
  EXPECT_EQ(w.c2_plus_c3, w.c2_plus);
  w = blend_weights(g, 100 * g, p);
  const double N = p.k1 * g.squaredNorm() - p.eps1 / 2, pp = 100 * g.squaredNorm();
  EXPECT_DOUBLE_EQ(w.c2_plus_c3, N / pp);
  // The descent is then exactly ε1/2: φ̇ = −k1‖∇φ‖² + N = −ε1/2.
  EXPECT_NEAR(g.dot(global_control(g, 100 * g, p)), -p.eps1 / 2, 1e-15);
}

TEST(Blend, FadingContinuity) {
  const double e3 = 0.5;
  Eigen::VectorXd um(3), u2(3);
  um << 1, -2, 0.5;
  u2 << -0.3, 0.7, 2;
  EXPECT_EQ(fade(0, e3, um, u2), um);
  EXPECT_EQ(fade(e3, e3, um, u2), u2);
  EXPECT_EQ(fade(3 * e3, e3, um, u2), u2);
  for (double tau = 0; tau <= e3; tau += e3 / 16) {
    const double wo = switch_ramp(e3 - tau, 0, e3), wn = switch_ramp(tau, 0, e3);
    EXPECT_NEAR(wo + wn, 1.0, 1e-15);
    EXPECT_LE((fade(tau, e3, um, u2) - ((1 - tau / e3) * um + tau / e3 * u2)).norm(), 1e-15);
  }
  // Lipschitz in τ: no jump anywhere.
  double max_jump = 0;
  for (double tau = 0; tau < 2 * e3; tau += 1e-4) {
    max_jump = std::max(max_jump, (fade(tau + 1e-4, e3, um, u2) - fade(tau, e3, um, u2)).norm());
  }
  EXPECT_LT(max_jump, 1e-3);
  // The printed eq. (6): the old signal's weight is 0 for every τ ≥ 0 (errata E12), so
  // u2* jumps from u⁻ to 0 at the switch.
  for (double tau = 0; tau <= 2 * e3; tau += e3 / 8) {
    EXPECT_EQ(switch_ramp(e3 - tau, e3, e3), 0.0);
  }
  EXPECT_EQ(fade_as_printed(0, e3, um, u2).norm(), 0.0);
  EXPECT_NEAR((fade_as_printed(0, e3, um, u2) - um).norm(), um.norm(), 1e-15);
}

TEST(Blend, FaderSwitchesOnControllerSetChanges) {
  Fader f(0.5);
  Eigen::VectorXd a(2), b(2);
  a << 1, 0;
  b << 0, 1;
  f.set_active(0b011, 0.0, Eigen::VectorXd::Zero(2));
  EXPECT_EQ(f.apply(0.2, a), a);  // no fade from nothing at start
  EXPECT_EQ(f.switch_count(), 0U);
  // Set changes at t = 1 with u2* = a just before: fade a → b.
  f.set_active(0b100, 1.0, f.apply(1.0, a));
  EXPECT_EQ(f.apply(1.0, b), a);
  EXPECT_LE((f.apply(1.25, b) - 0.5 * (a + b)).norm(), 1e-15);
  // Automaton moves on (B → C) with the same controllers: no new fade.
  f.set_active(0b100, 1.01, f.apply(1.01, b));
  EXPECT_EQ(f.switch_count(), 1U);
  EXPECT_DOUBLE_EQ(f.switch_time(), 1.0);
  EXPECT_EQ(f.apply(1.5, b), b);
  // A switch in the middle of a fade starts from the blended value (continuity).
  Fader g(0.5);
  g.set_active(1, 0.0, Eigen::VectorXd::Zero(2));
  g.set_active(2, 1.0, a);
  const Eigen::VectorXd mid = g.apply(1.2, b);
  g.set_active(4, 1.2, mid);
  EXPECT_EQ(g.apply(1.2, -a), mid);
}

}  // namespace
}  // namespace ltlc::control
