// Secondary controllers: signals add (paper Sec. IV), hold points, timers, validation.

#include <gtest/gtest.h>

#include "control/secondary.h"
#include "frontend/diagnostic.h"
#include "paper_setup.h"

namespace ltlc::control {
namespace {

TEST(Secondary, ActiveLinearSignalsAdd) {
  SecondaryBank bank(4);
  const auto f1 = bank.add_linear(make_linear_controller(
      "pf1&pst4", testing::paper_A_triangle(), testing::paper_B_triangle(), 6.0, 0.1));
  const auto f2 = bank.add_linear(make_linear_controller(
      "pf2", testing::paper_A_diamond(), testing::paper_B_diamond(), 3.0, 0.1));
  const Eigen::VectorXd x = testing::paper_start();
  const Eigen::VectorXd u1 =
      -6.0 * (testing::paper_A_triangle() * x + 0.1 * testing::paper_B_triangle());
  const Eigen::VectorXd u2 =
      -3.0 * (testing::paper_A_diamond() * x + 0.1 * testing::paper_B_diamond());
  EXPECT_LT((bank.signal(x, 1U << f1) - u1).norm(), 1e-14);
  EXPECT_LT((bank.signal(x, 1U << f2) - u2).norm(), 1e-14);
  EXPECT_LT((bank.signal(x, (1U << f1) | (1U << f2)) - (u1 + u2)).norm(), 1e-14);
  EXPECT_EQ(bank.signal(x, 0).norm(), 0.0);
}

TEST(Secondary, HoldKeepsTheSwitchOnPosition) {
  SecondaryBank bank(2);
  SecondaryController hold;
  hold.name = "hold2";
  hold.kind = SecondaryController::Kind::Hold;
  hold.robot = 1;
  hold.gain = 2.0;
  const auto c = bank.add(hold);
  Eigen::VectorXd x(4);
  x << 0, 0, 0.5, -0.25;
  bank.on_switch(0, 1U << c, x);
  Eigen::VectorXd y = x;
  y.segment<2>(2) += Eigen::Vector2d(0.1, 0.2);
  const Eigen::VectorXd u = bank.signal(y, 1U << c);
  EXPECT_EQ(u.head(2).norm(), 0.0);
  EXPECT_LT((u.tail(2) + 2.0 * Eigen::Vector2d(0.1, 0.2)).norm(), 1e-15);
  // Staying on does not move the hold point; switching off and on again does.
  bank.on_switch(1U << c, 1U << c, y);
  EXPECT_LT((bank.signal(y, 1U << c) - u).norm(), 1e-15);
  bank.on_switch(1U << c, 0, y);
  bank.on_switch(0, 1U << c, y);
  EXPECT_EQ(bank.signal(y, 1U << c).norm(), 0.0);
}

TEST(Secondary, TimersAndValidation) {
  SecondaryBank bank(2);
  const auto t0 = bank.add_timer();
  const auto t1 = bank.add_timer();
  SecondaryController a;
  a.name = "a";
  a.kind = SecondaryController::Kind::Timer;
  a.timer = t1;
  const auto ca = bank.add(a);
  EXPECT_EQ(bank.timers(), 2U);
  const Eigen::VectorXd r = bank.timer_rates(1U << ca);
  EXPECT_EQ(r(t0), 0.0);
  EXPECT_EQ(r(t1), 1.0);
  EXPECT_EQ(bank.timer_rates(0).norm(), 0.0);
  SecondaryController bad = a;
  bad.timer = 7;
  EXPECT_THROW(bank.add(bad), InvalidArgument);
  EXPECT_THROW(bank.add_linear(stall_controller("s", 3, 0, {0, 0}, 1.0)), InvalidArgument);
  EXPECT_THROW(formation_controller("f", 2, {0}, {{0, 0}}, 1.0), InvalidArgument);
  EXPECT_THROW(stall_controller("s", 2, 2, {0, 0}, 1.0), InvalidArgument);
}

}  // namespace
}  // namespace ltlc::control
