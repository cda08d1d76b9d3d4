// The pairwise form (docs/control.md "Pairwise"): agreement with the normalised
// relation form where they must agree, the grid search against brute force, and scaling.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/navigation_function.h"
#include "paper_setup.h"

namespace ltlc::control {
namespace {

using testing::random_free;

NavParams params(NavKind kind) {
  NavParams p = testing::paper_params(kind);
  p.gamma_ref = 3.0;
  return p;
}

Team random_team(std::size_t m, double R, std::mt19937_64& rng) {
  // Goals on a lattice (spacing 0.2 > d_s) so that they are free.
  Team t;
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(m))));
  std::uniform_real_distribution<double> rad(0.03, 0.06);
  for (std::size_t i = 0; i < m; ++i) {
    t.radii.push_back(rad(rng));
    t.goals.emplace_back(0.2 * static_cast<double>(i % side) - 0.1 * static_cast<double>(side),
                         0.2 * static_cast<double>(i / side) - 0.1 * static_cast<double>(side));
  }
  (void)R;
  return t;
}

TEST(Pairwise, EqualsNormalisedForTwoRobots) {
  // With m = 2 there is one pair and one relation (level 1, C = 1), so Π_R g_R/G_far is
  // ĝ_1(β̂)/ĝ_1(1): the two forms are the same function.
  std::mt19937_64 rng(30);
  const Team t = random_team(2, 0.6, rng);
  const Workspace ws{{0.05, 0}, 0.6};
  const NavigationFunction a(t, ws, params(NavKind::Normalised));
  const NavigationFunction b(t, ws, params(NavKind::Pairwise));
  int close = 0;
  for (int s = 0; s < 200; ++s) {
    const Eigen::VectorXd x = random_free(a, rng, 1e-4);
    const NavEval ea = a.evaluate(x), eb = b.evaluate(x);
    EXPECT_NEAR(ea.phi, eb.phi, 1e-14);
    EXPECT_LE((ea.grad - eb.grad).norm(), 1e-13 * std::max(1.0, ea.grad.norm()));
    close += (x.segment<2>(0) - x.segment<2>(2)).norm() < 0.15;
  }
  EXPECT_GT(close, 5);
}

TEST(Pairwise, EqualsNormalisedWhenNoPairWithinSaturationDistance) {
  std::mt19937_64 rng(31);
  for (std::size_t m : {3U, 4U, 5U}) {
    const Team t = random_team(m, 1.0, rng);
    const Workspace ws{{0, 0}, 1.0};
    const NavigationFunction a(t, ws, params(NavKind::Normalised));
    const NavigationFunction b(t, ws, params(NavKind::Pairwise));
    int checked = 0;
    for (int s = 0; s < 300 && checked < 15; ++s) {
      const Eigen::VectorXd x = random_free(a, rng);
      const NavEval eb = b.evaluate(x);
      if (b.evaluate_generic<double>(std::span<const double>(x.data(), x.size()), false)
              .close_pairs != 0) {
        continue;
      }
      ++checked;
      const NavEval ea = a.evaluate(x);
      EXPECT_NEAR(ea.phi, eb.phi, 1e-14 * std::max(1.0, ea.phi));
      EXPECT_LE((ea.grad - eb.grad).norm(), 1e-12 * std::max(1e-300, ea.grad.norm()));
    }
    EXPECT_GE(checked, 5) << m;
  }
}

/// Independent O(m²) evaluation of the pairwise φ (no grid, direct product, no logs).
double brute_pairwise_phi(const NavigationFunction& nf, const Eigen::VectorXd& x,
                          std::uint32_t* close) {
  const auto& t = nf.team();
  const auto& p = nf.params();
  const double R = nf.workspace().radius;
  double G = 1, gamma = 0;
  *close = 0;
  auto g1 = [&](double b) { return b + p.lambda * b / (b + 1); };
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Eigen::Vector2d xi = x.segment<2>(static_cast<Eigen::Index>(2 * i));
    gamma += (xi - t.goals[i]).squaredNorm();
    G *= 1 - (xi - nf.workspace().centre).squaredNorm() / std::pow(R - t.radii[i], 2);
    for (std::size_t j = i + 1; j < t.size(); ++j) {
      const double d2 = (xi - x.segment<2>(static_cast<Eigen::Index>(2 * j))).squaredNorm();
      const double rr = t.radii[i] + t.radii[j];
      if (d2 >= p.d_s * p.d_s) continue;
      ++*close;
      const double z = (d2 - rr * rr) / (p.d_s * p.d_s - rr * rr);
      G *= g1(1 - std::pow(1 - z, 3)) / g1(1);
    }
  }
  const double gh = gamma / p.gamma_ref;
  return gh / std::pow(std::pow(gh, p.k) + G, 1 / p.k);
}

TEST(Pairwise, GridSearchMatchesBruteForce) {
  std::mt19937_64 rng(32);
  for (std::size_t m : {10U, 40U, 90U}) {
    const Team t = random_team(m, 1.2, rng);
    NavParams p = params(NavKind::Pairwise);
    p.gamma_ref = static_cast<double>(m);
    const Workspace ws{{0, 0}, 0.25 * std::sqrt(static_cast<double>(m)) + 0.5};
    const NavigationFunction nf(t, ws, p);
    std::uint32_t total_close = 0;
    for (int s = 0; s < 10; ++s) {
      // Dense clusters: each robot jittered around its goal, resampled until it is
      // clear of the robots placed before it.
      Eigen::VectorXd x = nf.goal();
      std::normal_distribution<double> jitter(0, 0.04);
      for (std::size_t i = 0; i < m; ++i) {
        const auto a = static_cast<Eigen::Index>(2 * i);
        for (;;) {
          const Eigen::Vector2d c = t.goals[i] + Eigen::Vector2d(jitter(rng), jitter(rng));
          bool ok = true;
          for (std::size_t j = 0; j < i && ok; ++j) {
            ok = (c - x.segment<2>(static_cast<Eigen::Index>(2 * j))).norm() >
                 t.radii[i] + t.radii[j] + 1e-4;
          }
          if (ok) {
            x.segment<2>(a) = c;
            break;
          }
        }
      }
      ASSERT_TRUE(nf.evaluate(x).feasible);
      std::uint32_t close = 0;
      const double ref = brute_pairwise_phi(nf, x, &close);
      const auto r = nf.evaluate_generic<double>(std::span<const double>(x.data(), x.size()), false);
      EXPECT_EQ(r.close_pairs, close);
      EXPECT_NEAR(r.phi, ref, 1e-12 * std::max(ref, 1e-3));
      total_close += close;
    }
    EXPECT_GT(total_close, 0U) << m;
  }
}

TEST(Pairwise, CloseNeighboursOnlyScaleLinearly) {
  // On a lattice with spacing 0.12 < d_s every robot has ≤ 4 close neighbours (the
  // diagonal 0.17 > d_s), so the close-pair count is ≤ 2m whatever m is.
  for (std::size_t side : {4U, 16U, 32U}) {
    Team t;
    Eigen::VectorXd x(static_cast<Eigen::Index>(2 * side * side));
    for (std::size_t i = 0; i < side * side; ++i) {
      t.radii.push_back(0.05);
      const Eigen::Vector2d p(0.12 * static_cast<double>(i % side), 0.12 * static_cast<double>(i / side));
      t.goals.push_back(p + Eigen::Vector2d(0.001, 0.002));
      x.segment<2>(static_cast<Eigen::Index>(2 * i)) = p;
    }
    NavParams p = params(NavKind::Pairwise);
    const NavigationFunction nf(t, Workspace{{0, 0}, 0.2 * static_cast<double>(side) + 1}, p);
    const auto r = nf.evaluate_generic<double>(std::span<const double>(x.data(), x.size()), true);
    ASSERT_TRUE(r.feasible);
    EXPECT_EQ(r.close_pairs, 2 * side * (side - 1));
  }
}

}  // namespace
}  // namespace ltlc::control
