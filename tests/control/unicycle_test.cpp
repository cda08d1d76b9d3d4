// Unicycle robots (docs/control.md, "Unicycle robots"): the off-axis point linearisation
// against a hand-derived kinematic step, the radius inflation as a property over random
// states, the common saturation factor, and a closed loop of two unicycles checked from
// its samples (clearance of the bodies, the nonholonomic constraint).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "control/simulate.h"
#include "frontend/diagnostic.h"
#include "runtime/ltlc_runtime.h"

namespace ltlc::control {
namespace {

TEST(Unicycle, CommandsGiveTheOffAxisPointTheWantedVelocity) {
  // Second opinion: step the unicycle kinematics by a tiny h with (v, ω) and difference
  // the off-axis point; the quotient must be u.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> a(-4, 4), len(0.005, 0.3);
  for (int k = 0; k < 500; ++k) {
    const double th = a(rng), ux = a(rng), uy = a(rng), l = len(rng);
    const auto cmd = runtime::unicycle_command(ux, uy, th, l);
    const double h = 1e-7;
    double p0[2], p1[2];
    runtime::off_axis_point(0.3, -0.2, th, l, p0);
    // Exact arc of the unicycle over h (constant v, ω), then the new point.
    const double th1 = th + cmd.omega * h;
    const double x1 =
        0.3 + (std::abs(cmd.omega) > 1e-12 ? cmd.v / cmd.omega * (std::sin(th1) - std::sin(th))
                                           : cmd.v * h * std::cos(th));
    const double y1 =
        -0.2 + (std::abs(cmd.omega) > 1e-12 ? -cmd.v / cmd.omega * (std::cos(th1) - std::cos(th))
                                            : cmd.v * h * std::sin(th));
    runtime::off_axis_point(x1, y1, th1, l, p1);
    EXPECT_NEAR((p1[0] - p0[0]) / h, ux, 1e-5 * (1 + std::abs(ux) + std::abs(cmd.omega)));
    EXPECT_NEAR((p1[1] - p0[1]) / h, uy, 1e-5 * (1 + std::abs(uy) + std::abs(cmd.omega)));
  }
}

TEST(Unicycle, BodyClearanceAtLeastInflatedPointClearance) {
  // The guarantee of the radius inflation: over random centres and headings, every body
  // clearance (pair, wall) is at least the clearance of the disks of radius r + ℓ around
  // the off-axis points, which is what the navigation function keeps positive.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-1.2, 1.2), ang(-7, 7), rad(0.02, 0.2),
      off(0.001, 0.1);
  const double R = 1.5;
  int positive_points = 0;
  for (int k = 0; k < 20000; ++k) {
    double c[2][2], p[2][2], r[2], l[2];
    for (int i = 0; i < 2; ++i) {
      c[i][0] = pos(rng);
      c[i][1] = pos(rng);
      r[i] = rad(rng);
      l[i] = off(rng);
      runtime::off_axis_point(c[i][0], c[i][1], ang(rng), l[i], p[i]);
      const double wall_body = R - std::hypot(c[i][0], c[i][1]) - r[i];
      const double wall_point = R - std::hypot(p[i][0], p[i][1]) - (r[i] + l[i]);
      ASSERT_GE(wall_body, wall_point - 1e-12);
    }
    const double body = std::hypot(c[0][0] - c[1][0], c[0][1] - c[1][1]) - r[0] - r[1];
    const double point =
        std::hypot(p[0][0] - p[1][0], p[0][1] - p[1][1]) - (r[0] + l[0]) - (r[1] + l[1]);
    ASSERT_GE(body, point - 1e-12);
    positive_points += point > 0;
  }
  EXPECT_GT(positive_points, 10000);  // the property is exercised where it matters
}

TEST(Unicycle, OneScaleFactorMeetsEveryLimitAndKeepsTheDirection) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> a(-3, 3), lim(0.1, 2);
  const double inf = std::numeric_limits<double>::infinity();
  int limited = 0;
  for (int k = 0; k < 2000; ++k) {
    std::vector<UnicycleRobot> uni = {{0, 0.05, 0.1, lim(rng), inf}, {2, 0.03, 0.1, inf, lim(rng)}};
    Eigen::VectorXd u(6);
    for (Eigen::Index i = 0; i < 6; ++i) u(i) = a(rng);
    const double th[2] = {a(rng), a(rng)};
    std::vector<runtime::UnicycleCommand<double>> cmd;
    const double sigma = unicycle_commands(th, u, uni, cmd);
    ASSERT_GT(sigma, 0.0);
    ASSERT_LE(sigma, 1.0);
    limited += sigma < 1;
    EXPECT_LE(std::abs(cmd[0].v), uni[0].max_speed * (1 + 1e-12));
    EXPECT_LE(std::abs(cmd[1].omega), uni[1].max_turn_rate * (1 + 1e-12));
    // The unsaturated commands scaled by σ: the points move along u, σ times as fast.
    for (std::size_t j = 0; j < 2; ++j) {
      const auto full = runtime::unicycle_command(
          u(2 * static_cast<Eigen::Index>(uni[j].robot)),
          u(2 * static_cast<Eigen::Index>(uni[j].robot) + 1), th[j], uni[j].offset);
      EXPECT_DOUBLE_EQ(cmd[j].v, sigma * full.v);
      EXPECT_DOUBLE_EQ(cmd[j].omega, sigma * full.omega);
    }
  }
  EXPECT_GT(limited, 100);
}

TEST(Unicycle, TwoUnicyclesSwapWithoutTouchingAndNeverSlide) {
  // Two unicycles exchange sides in the pure navigation-function flow (no supervisor); the
  // navigation function is built on the inflated radii, as pipeline/closed_loop.cpp does.
  const double r = 0.1, l = 0.04;
  Team team;
  team.radii = {r + l, r + l};
  team.goals = {{0.8, 0.05}, {-0.8, -0.05}};
  NavParams np;
  np.kind = NavKind::Normalised;
  np.k = 4;
  np.lambda = 1;
  np.h = 0.5;
  np.d_s = 0.4;
  // γ_ref from the off-axis points at the start (as pipeline/closed_loop.cpp does), and the
  // spec language's default far-field gain, so that the flat far field does not stall them.
  const double l0 = l;
  Eigen::VectorXd p0(4);
  p0 << -0.8 - l0, 0.05, 0.8 - l0, -0.05;
  np.gamma_ref = runtime::reference_gamma(runtime::NavKind::Normalised,
                                          goal_distance_squared(team, p0));
  const NavigationFunction nf(team, Workspace{Eigen::Vector2d::Zero(), 1.5}, np);
  BlendParams blend;
  blend.k1 = 2;
  blend.far_field_rate = 0.2;
  SimulationParams sp;
  sp.sample_period = 0.01;
  sp.horizon = 40;
  sp.goal_tolerance = 0.01;
  sp.unicycles = {{0, l, r, 1.0, 8.0}, {1, l, r, 1.0, 8.0}};
  Eigen::VectorXd x0(6);
  // Centres, then the headings (no timers): robot 1 faces away from its goal.
  x0 << -0.8, 0.05, 0.8, -0.05, M_PI, M_PI;
  const Trace tr = simulate(nf, blend, SecondaryBank(2), {}, nullptr, x0, sp);
  ASSERT_TRUE(tr.ok()) << tr.message;
  ASSERT_EQ(tr.reason, StopReason::Converged)
      << tr.samples.back().x.transpose() << " phi " << tr.samples.back().phi << " u "
      << tr.samples.back().u_norm;
  EXPECT_GT(tr.min_pair_clearance, 0.0);
  // From the samples alone: body clearance, the goal reached by the off-axis points, the
  // limits, and the lateral velocity of each centre ≈ 0 (ẋ sin θ − ẏ cos θ = 0).
  double min_body = std::numeric_limits<double>::infinity(), lateral = 0, speed = 0;
  for (std::size_t k = 0; k < tr.samples.size(); ++k) {
    const Eigen::VectorXd& x = tr.samples[k].x;
    ASSERT_EQ(x.size(), 6);
    min_body = std::min(min_body, (x.segment<2>(0) - x.segment<2>(2)).norm() - 2 * r);
    if (k == 0) continue;
    const Eigen::VectorXd& y = tr.samples[k - 1].x;
    const double h = tr.samples[k].t - tr.samples[k - 1].t;
    for (int i = 0; i < 2; ++i) {
      const double th = 0.5 * (x(4 + i) + y(4 + i));
      const double vx = (x(2 * i) - y(2 * i)) / h, vy = (x(2 * i + 1) - y(2 * i + 1)) / h;
      lateral = std::max(lateral, std::abs(vx * std::sin(th) - vy * std::cos(th)));
      speed = std::max(speed, std::hypot(vx, vy));
      EXPECT_LE(std::abs(x(4 + i) - y(4 + i)) / h, 8.0 * 1.01);
    }
  }
  EXPECT_GT(min_body, 0.0);
  EXPECT_NEAR(min_body, tr.min_pair_clearance, 1e-12);
  EXPECT_LE(speed, 1.0 * 1.01);
  EXPECT_GT(speed, 0.1);
  EXPECT_LT(lateral, 0.02 * speed) << "the centres slide sideways";
  const Eigen::VectorXd p = control_state(tr.samples.back().x, sp.unicycles);
  EXPECT_LE((p.head(4) - nf.goal()).lpNorm<Eigen::Infinity>(), 0.01);
}

TEST(Unicycle, BadUnicyclesAreRejected) {
  const NavigationFunction nf(Team{{0.1}, {{0.5, 0}}}, Workspace{Eigen::Vector2d::Zero(), 1.5},
                              NavParams{});
  SimulationParams sp;
  sp.unicycles = {{0, 0.0, 0.1}};
  Eigen::VectorXd x0(3);
  x0 << 0, 0, 0;
  EXPECT_THROW(simulate(nf, BlendParams{}, SecondaryBank(1), {}, nullptr, x0, sp), InvalidArgument);
  sp.unicycles = {{0, 0.05, 0.1}};
  EXPECT_THROW(simulate(nf, BlendParams{}, SecondaryBank(1), {}, nullptr, x0.head(2), sp),
               InvalidArgument);
}

}  // namespace
}  // namespace ltlc::control
