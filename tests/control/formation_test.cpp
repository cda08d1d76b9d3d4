// Zero sets of linear secondary controllers (docs/navigation.md §7, §10.11; errata E14, E18), with
// a dense second opinion (Eigen FullPivLU rank, direct residual checks).

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "control/formation.h"
#include "control/secondary.h"
#include "frontend/diagnostic.h"
#include "paper_setup.h"

namespace ltlc::control {
namespace {

using Status = FormationAnalysis::Status;

Eigen::Vector2d member(const FormationAnalysis& a, std::uint32_t robot) {
  for (const auto& m : a.members) {
    if (m.robot == robot) return m.position;
  }
  ADD_FAILURE() << "robot " << robot << " not in the analysis";
  return Eigen::Vector2d::Zero();
}
bool pinned(const FormationAnalysis& a, std::uint32_t robot) {
  for (const auto& m : a.members) {
    if (m.robot == robot) return m.pinned;
  }
  return false;
}

TEST(Formation, PaperTriangleAndStall) {
  for (double s : {1.0, 0.1}) {
    SCOPED_TRACE(s);
    const LinearController c = make_linear_controller(
        "pf1&pst4", testing::paper_A_triangle(), testing::paper_B_triangle(), 6.0, s);
    const FormationAnalysis a = analyze_zero_set(c);
    EXPECT_EQ(a.status, Status::Ok);
    EXPECT_EQ(a.rank, 6U);
    EXPECT_EQ(a.null_dimension, 2U);
    EXPECT_TRUE(a.translation);
    EXPECT_LT(a.residual, 1e-12);
    EXPECT_EQ(a.reference, 0U);
    EXPECT_LT((member(a, 1) - s * Eigen::Vector2d(-1, 1)).norm(), 1e-12);
    EXPECT_LT((member(a, 2) - s * Eigen::Vector2d(-1, -1)).norm(), 1e-12);
    EXPECT_TRUE(pinned(a, 3));
    EXPECT_FALSE(pinned(a, 0));
    EXPECT_LT(member(a, 3).norm(), 1e-12);
    // Dense second opinion: rank and the solution really is a zero.
    Eigen::FullPivLU<Eigen::MatrixXd> lu(testing::paper_A_triangle());
    EXPECT_EQ(lu.rank(), 6);
    EXPECT_LT((Eigen::MatrixXd(c.A) * a.solution + c.B).norm(), 1e-12);
  }
  const auto a = analyze_zero_set(make_linear_controller(
      "t", testing::paper_A_triangle(), testing::paper_B_triangle(), 6.0, 1.0));
  EXPECT_EQ(a.summary, "x2 = x1 + (-1, 1), x3 = x1 + (-1, -1), x4 = (0, 0)");
}

TEST(Formation, PaperDiamond) {
  const double s = 0.1;
  const LinearController c = make_linear_controller("pf2", testing::paper_A_diamond(),
                                                    testing::paper_B_diamond(), 6.0, s);
  const FormationAnalysis a = analyze_zero_set(c);
  EXPECT_EQ(a.status, Status::Ok);
  EXPECT_EQ(a.rank, 6U);
  EXPECT_TRUE(a.translation);
  EXPECT_EQ(a.involved.size(), 4U);
  for (std::uint32_t r = 0; r < 4; ++r) EXPECT_FALSE(pinned(a, r));
  EXPECT_LT((member(a, 1) - s * Eigen::Vector2d(1, -1)).norm(), 1e-12);
  EXPECT_LT((member(a, 2) - s * Eigen::Vector2d(1, 1)).norm(), 1e-12);
  EXPECT_LT((member(a, 3) - s * Eigen::Vector2d(2, 0)).norm(), 1e-12);
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(testing::paper_A_diamond()).rank(), 6);
  // Any translate of the formation is a zero; nothing else near it is.
  Eigen::VectorXd x = a.solution;
  for (int r = 0; r < 4; ++r) x.segment<2>(2 * r) += Eigen::Vector2d(0.37, -0.2);
  EXPECT_LT((c.A * x + c.B).norm(), 1e-12);
  x(5) += 1e-3;
  EXPECT_GT((c.A * x + c.B).norm(), 1e-4);
}

TEST(Formation, SplitControllersAddUp) {
  // Errata E18: rows 1-6 are p_f1, rows 7-8 p_St4; their sum is the printed matrix.
  const LinearController tri = formation_controller(
      "pf1", 4, {0, 1, 2}, {{0, 0}, {-0.1, 0.1}, {-0.1, -0.1}}, 6.0);
  const LinearController st = stall_controller("pst4", 4, 3, {0, 0}, 6.0);
  const FormationAnalysis a = analyze_zero_set(tri);
  EXPECT_EQ(a.status, Status::Ok);
  EXPECT_EQ(a.involved, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_LT((member(a, 1) - Eigen::Vector2d(-0.1, 0.1)).norm(), 1e-12);
  LinearController sum = tri;
  sum.A = tri.A + st.A;
  sum.B = tri.B + st.B;
  const FormationAnalysis b = analyze_zero_set(sum);
  EXPECT_EQ(b.status, Status::Ok);
  EXPECT_TRUE(pinned(b, 3));
  EXPECT_LT((member(b, 2) - Eigen::Vector2d(-0.1, -0.1)).norm(), 1e-12);
  EXPECT_EQ(tri.moved_robots, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(st.moved_robots, (std::vector<std::uint32_t>{3}));
}

TEST(Formation, InconsistentAndUnderdetermined) {
  // x1 − x2 = (0.1, 0) and x1 − x2 = (0.2, 0) at once: no zero.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  Eigen::VectorXd B = Eigen::VectorXd::Zero(4);
  A(0, 0) = 1;
  A(0, 2) = -1;
  A(1, 0) = 1;
  A(1, 2) = -1;
  B(0) = -0.1;
  B(1) = -0.2;
  A(2, 1) = 1;
  A(2, 3) = -1;
  A(3, 1) = -1;
  A(3, 3) = 1;
  FormationAnalysis a = analyze_zero_set(make_linear_controller("bad", A, B, 1.0));
  EXPECT_EQ(a.status, Status::Inconsistent);
  EXPECT_NEAR(a.residual, 0.1 / std::sqrt(2.0), 1e-12);  // least-squares distance
  EXPECT_NE(a.summary.find("inconsistent"), std::string::npos);
  // Only the x-coordinates related: y is free per robot (null space 3 > translation).
  Eigen::MatrixXd A2 = Eigen::MatrixXd::Zero(4, 4);
  A2(0, 0) = 1;
  A2(0, 2) = -1;
  A2(2, 2) = 1;
  A2(2, 0) = -1;
  a = analyze_zero_set(make_linear_controller("loose", A2, Eigen::VectorXd::Zero(4), 1.0));
  EXPECT_EQ(a.status, Status::Underdetermined);
  EXPECT_EQ(a.rank, 1U);
  EXPECT_EQ(a.null_dimension, 3U);
  EXPECT_FALSE(a.translation);
  // A robot regulated to a point alone: rank 2, fully pinned.
  a = analyze_zero_set(stall_controller("st", 3, 1, {0.3, -0.4}, 2.0));
  EXPECT_EQ(a.status, Status::Ok);
  EXPECT_EQ(a.rank, 2U);
  EXPECT_EQ(a.null_dimension, 0U);
  EXPECT_TRUE(pinned(a, 1));
  EXPECT_LT((member(a, 1) - Eigen::Vector2d(0.3, -0.4)).norm(), 1e-12);
  EXPECT_THROW(make_linear_controller("x", Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Zero(3), 1),
               InvalidArgument);
}

TEST(Formation, RandomFormationsRecovered) {
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int s = 0; s < 20; ++s) {
    const std::size_t m = 3 + static_cast<std::size_t>(s % 6);
    std::vector<std::uint32_t> robots;
    std::vector<Eigen::Vector2d> offsets;
    for (std::uint32_t r = 0; r < m; ++r) {
      if (r == 0 || u(rng) > -0.3) {
        robots.push_back(r);
        offsets.emplace_back(u(rng), u(rng));
      }
    }
    if (robots.size() < 2) continue;
    const FormationAnalysis a =
        analyze_zero_set(formation_controller("f", m, robots, offsets, 1.0));
    ASSERT_EQ(a.status, Status::Ok);
    EXPECT_EQ(a.rank, 2 * robots.size() - 2);
    for (std::size_t q = 1; q < robots.size(); ++q) {
      EXPECT_LT((member(a, robots[q]) - (offsets[q] - offsets[0])).norm(), 1e-10);
    }
  }
}

}  // namespace
}  // namespace ltlc::control
