// The hybrid closed loop: pure gradient flow of the default φ from random starts
// (docs/navigation.md §10), and the paper's example with a hand-written Δ (docs/navigation.md §7, §11).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/simulate.h"
#include "frontend/diagnostic.h"
#include "paper_setup.h"

namespace ltlc::control {
namespace {

#ifdef NDEBUG
constexpr int kFlowStarts = 40;
#else
constexpr int kFlowStarts = 6;
#endif

TEST(Simulate, GradientFlowReachesTheGoalFromRandomStarts) {
  const NavigationFunction nf(testing::paper_team(), testing::paper_workspace(),
                              testing::paper_params());
  std::mt19937_64 rng(40);
  BlendParams blend;  // u2 = 0: u = −k1∇φ exactly
  SimulationParams sp;
  sp.sample_period = 0.1;
  sp.horizon = 80;
  sp.goal_tolerance = 1e-3;
  sp.abs_tol = 1e-8;
  sp.rel_tol = 1e-6;
  int reached = 0;
  double min_clear = 1e9;
  for (int s = 0; s < kFlowStarts; ++s) {
    const Eigen::VectorXd x0 = testing::random_free(nf, rng, 0.02);
    const Trace tr = simulate(nf, blend, SecondaryBank(4), {}, nullptr, x0, sp);
    ASSERT_TRUE(tr.ok()) << tr.message;
    reached += tr.reason == StopReason::Converged;
    min_clear = std::min(min_clear, tr.min_pair_clearance);
    // φ never increases along the flow (beyond integration tolerance).
    for (std::size_t k = 1; k < tr.samples.size(); ++k) {
      EXPECT_LE(tr.samples[k].phi, tr.samples[k - 1].phi + 1e-9);
    }
  }
  EXPECT_EQ(reached, kFlowStarts);
  EXPECT_GT(min_clear, 0.0);
  RecordProperty("min_clearance", std::to_string(min_clear));
}

/// The paper's task: controllers 0 = p_f1 (rows 1-6), 1 = p_St4 (rows 7-8), 2 = p_f2;
/// observer 0 = p_d14 (X1 − X4 ≥ 0.3, errata E16). Δ as in the paper's table with the
/// "lookahead" resolution of ∅ (docs/navigation.md §7): A —¬pd14→ A (1,1,0), A —pd14→ B (0,0,1),
/// B → C (0,0,1), C → C (0,0,1).
struct PaperTask {
  SecondaryBank bank{4};
  std::vector<Observer> observers;
  PaperTask() {
    const double sB = 0.1, k = 6.0;
    Eigen::MatrixXd At = testing::paper_A_triangle();
    Eigen::VectorXd Bt = testing::paper_B_triangle();
    Eigen::MatrixXd Af = At, As = At;
    Eigen::VectorXd Bf = Bt, Bs = Bt;
    Af.bottomRows(2).setZero();
    Bf.tail(2).setZero();
    As.topRows(6).setZero();
    Bs.head(6).setZero();
    bank.add_linear(make_linear_controller("pf1", Af, Bf, k, sB));
    bank.add_linear(make_linear_controller("pst4", As, Bs, k, sB));
    bank.add_linear(make_linear_controller("pf2", testing::paper_A_diamond(),
                                           testing::paper_B_diamond(), k, sB));
    observers.push_back({"pd14", [](const Eigen::VectorXd& x) { return x(0) - x(6) >= 0.3; }});
  }
};

Supervisor paper_supervisor() {
  auto state = std::make_shared<int>(0);  // 0 = A, 1 = B, 2 = C
  return [state](std::uint32_t sample, const Eigen::VectorXd&, ObservationBits obs) {
    const bool pd14 = (obs & 1U) != 0;
    if (sample > 0) {
      if (*state == 0 && pd14) *state = 1;
      else if (*state == 1) *state = 2;
    }
    SupervisorOutput out;
    out.state = *state;
    out.controllers = (*state == 0 && !pd14) ? 0b011 : 0b100;
    return out;
  };
}

TEST(Simulate, PaperExample) {
  const NavigationFunction nf(testing::paper_team(), testing::paper_workspace(),
                              testing::paper_params());
  PaperTask task;
  SimulationParams sp;  // T_s = 0.01, horizon 30
  const Trace tr = simulate(nf, BlendParams{}, task.bank, task.observers, paper_supervisor(),
                            testing::paper_start(), sp);
  ASSERT_TRUE(tr.ok()) << tr.message;
  EXPECT_EQ(tr.reason, StopReason::Converged);
  RecordProperty("converged_at", std::to_string(tr.converged_at));
  // Sequence of automaton states A…A B C…C, controllers (1,1,0) then (0,0,1).
  std::size_t first_b = tr.samples.size();
  for (std::size_t k = 0; k < tr.samples.size(); ++k) {
    if (tr.samples[k].state != 0) {
      first_b = k;
      break;
    }
    EXPECT_EQ(tr.samples[k].controllers, 0b011U);
    // Robot 4 held near the origin once the stall has acted (E15: within 0.12).
    if (tr.samples[k].t > 1.5) {
      EXPECT_LT(tr.samples[k].x.segment<2>(6).norm(), 0.15);
    }
  }
  ASSERT_LT(first_b + 1, tr.samples.size());
  EXPECT_EQ(tr.samples[first_b].state, 1);
  EXPECT_EQ(tr.samples[first_b + 1].state, 2);
  for (std::size_t k = first_b; k < tr.samples.size(); ++k) {
    EXPECT_EQ(tr.samples[k].controllers, 0b100U);
    if (k > first_b) {
      EXPECT_EQ(tr.samples[k].state, 2);
    }
  }
  const double t_switch = tr.samples[first_b].t;
  RecordProperty("pd14_at", std::to_string(t_switch));
  EXPECT_GT(t_switch, 3.0);  // the triangle/stall phase happens (not reading (b) of E16)
  EXPECT_LT(t_switch, 8.0);
  EXPECT_EQ(tr.controller_switches, 1U);
  EXPECT_GT(tr.min_pair_clearance, 0.02);
  EXPECT_GT(tr.min_wall_clearance, 0.1);
  // φ non-increasing at every sample (docs/navigation.md §8.11).
  double max_increase = 0;
  for (std::size_t k = 1; k < tr.samples.size(); ++k) {
    max_increase = std::max(max_increase, tr.samples[k].phi - tr.samples[k - 1].phi);
  }
  EXPECT_LE(max_increase, 1e-9);
  RecordProperty("max_phi_increase", std::to_string(max_increase));
  RecordProperty("min_pair_clearance", std::to_string(tr.min_pair_clearance));
  RecordProperty("min_wall_clearance", std::to_string(tr.min_wall_clearance));
  RecordProperty("rhs_evaluations", std::to_string(tr.rhs_evaluations));
  RecordProperty("rejected_steps", std::to_string(tr.rejected_steps));
  RecordProperty("forced_steps", std::to_string(tr.forced_steps));
  RecordProperty("final_phi", std::to_string(tr.samples.back().phi));
}

TEST(Simulate, ErrorsAreReported) {
  const NavigationFunction nf(testing::paper_team(), testing::paper_workspace(),
                              testing::paper_params());
  Eigen::VectorXd x = testing::paper_start();
  x.segment<2>(2) = x.segment<2>(0);  // robots 1 and 2 on top of each other
  Trace tr = simulate(nf, BlendParams{}, SecondaryBank(4), {}, nullptr, x, SimulationParams{});
  EXPECT_EQ(tr.reason, StopReason::Collision);
  EXPECT_NE(tr.message.find("robots 1 and 2"), std::string::npos);
  x = testing::paper_start();
  x(0) = std::nan("");
  tr = simulate(nf, BlendParams{}, SecondaryBank(4), {}, nullptr, x, SimulationParams{});
  EXPECT_EQ(tr.reason, StopReason::NotFinite);
  EXPECT_THROW(simulate(nf, BlendParams{}, SecondaryBank(4), {}, nullptr, Eigen::VectorXd(3),
                        SimulationParams{}),
               InvalidArgument);
  // A supervisor naming a controller the bank does not have is API misuse.
  EXPECT_THROW(simulate(nf, BlendParams{}, SecondaryBank(4), {},
                        [](std::uint32_t, const Eigen::VectorXd&, ObservationBits) {
                          return SupervisorOutput{0b10, 0};
                        },
                        testing::paper_start(), SimulationParams{}),
               InvalidArgument);
  // A secondary controller pushing robot 1 into the wall at huge gain: the blend keeps φ
  // decreasing, so the run stays in the free space.
  SecondaryBank bank(4);
  bank.add_linear(stall_controller("wall", 4, 0, {-3, 0}, 50.0));
  SimulationParams sp;
  sp.horizon = 2;
  tr = simulate(nf, BlendParams{}, bank, {}, [](std::uint32_t, const Eigen::VectorXd&, ObservationBits) {
    return SupervisorOutput{1, 0};
  }, testing::paper_start(), sp);
  EXPECT_TRUE(tr.ok()) << tr.message;
  EXPECT_GT(tr.min_wall_clearance, 0.0);
}

TEST(Simulate, VirtualTimers) {
  const NavigationFunction nf(testing::paper_team(), testing::paper_workspace(),
                              testing::paper_params());
  SecondaryBank bank(4);
  const auto timer = bank.add_timer();
  SecondaryController c;
  c.name = "wait";
  c.kind = SecondaryController::Kind::Timer;
  c.timer = timer;
  bank.add(c);
  Eigen::VectorXd x0(9);
  x0 << testing::paper_start(), 0.0;
  std::vector<Observer> obs{{"elapsed", [](const Eigen::VectorXd& x) { return x(8) >= 0.5; }}};
  SimulationParams sp;
  sp.horizon = 1.0;
  sp.sample_period = 0.05;
  const Trace tr = simulate(nf, BlendParams{}, bank, obs,
                            [](std::uint32_t, const Eigen::VectorXd&, ObservationBits o) {
                              return SupervisorOutput{(o & 1U) ? 0U : 1U, 0};
                            },
                            x0, sp);
  ASSERT_TRUE(tr.ok()) << tr.message;
  // The timer runs while "wait" is on, fires the observer at t = 0.5, then stops.
  EXPECT_NEAR(tr.samples.back().x(8), 0.5, 1e-9);
  EXPECT_EQ(tr.samples[9].observations, 0U);
  EXPECT_EQ(tr.samples[10].observations, 1U);
}

}  // namespace
}  // namespace ltlc::control
