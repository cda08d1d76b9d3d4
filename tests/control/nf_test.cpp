// Properties of the navigation functions (docs/navigation.md §10.1-10.7) for all three kinds, with
// second opinions: central finite differences, a Dual-number instantiation of the same
// template, and independent brute-force products written here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <string>

#include "control/dual.h"
#include "control/navigation_function.h"
#include "frontend/diagnostic.h"
#include "paper_setup.h"

namespace ltlc::control {
namespace {

using testing::paper_params;
using testing::paper_start;
using testing::paper_team;
using testing::paper_workspace;
using testing::random_free;
using D = Dual<double>;

std::vector<D> seed(const Eigen::VectorXd& x, const Eigen::VectorXd& e) {
  std::vector<D> out;
  for (Eigen::Index i = 0; i < x.size(); ++i) out.emplace_back(x(i), e(i));
  return out;
}

/// ∇φ from the Dual instantiation of the value path (one direction per coordinate).
Eigen::VectorXd dual_gradient(const NavigationFunction& nf, const Eigen::VectorXd& x) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const auto xd = seed(x, Eigen::VectorXd::Unit(x.size(), i));
    g(i) = nf.evaluate_generic<D>(std::span<const D>(xd), false).phi.d;
  }
  return g;
}

Eigen::VectorXd fd_gradient(const NavigationFunction& nf, const Eigen::VectorXd& x, double h) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd a = x, b = x;
    a(i) += h;
    b(i) -= h;
    g(i) = (nf.value(a) - nf.value(b)) / (2 * h);
  }
  return g;
}

/// ∇φ assembled from ∇ln γ̂ and ∇ln Ĝ (direction form, docs/navigation.md §6.7):
/// ∇φ = r^{1/k}(1+r)^{−1−1/k}(∇ln γ̂ − ∇ln Ĝ/k). The log terms have no cancellation near
/// φ = 1, so their derivatives (Dual or finite differences) are accurate references even
/// where φ itself is 1 − 1e-12 and its own finite differences are rounding noise.
/// `dual` selects Dual directional derivatives, else central differences with step h.
Eigen::VectorXd log_gradient(const NavigationFunction& nf, const Eigen::VectorXd& x, bool dual,
                             double h = 1e-7) {
  const auto lt = nf.log_terms(x);
  const double k = nf.params().k;
  const double lnr = k * lt.ln_gamma_hat - lt.ln_G_hat();
  const double sp = lnr > 0 ? lnr + std::log1p(std::exp(-lnr)) : std::log1p(std::exp(lnr));
  const double c = std::exp(lnr / k - (1 + 1 / k) * sp);
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    double d_gamma = 0, d_G = 0;
    if (dual) {
      const auto xd = seed(x, Eigen::VectorXd::Unit(x.size(), i));
      const auto l = nf.log_terms_generic<D>(std::span<const D>(xd));
      d_gamma = l.ln_gamma_hat.d;
      d_G = l.ln_G_hat().d;
    } else {
      Eigen::VectorXd a = x, b = x;
      a(i) += h;
      b(i) -= h;
      const auto la = nf.log_terms(a), lb = nf.log_terms(b);
      d_gamma = (la.ln_gamma_hat - lb.ln_gamma_hat) / (2 * h);
      d_G = (la.ln_G_hat() - lb.ln_G_hat()) / (2 * h);
    }
    g(i) = c * (d_gamma - d_G / k);
  }
  return g;
}

double rel_err(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(a.norm(), 1e-300);
}

/// A team of m robots of radius r with goals on a row (spacing 0.2) around the origin.
Team row_team(std::size_t m, double r = 0.05) {
  Team t;
  for (std::size_t i = 0; i < m; ++i) {
    t.radii.push_back(r);
    t.goals.emplace_back(-0.1 * static_cast<double>(m - 1) + 0.2 * static_cast<double>(i), 0.3);
  }
  return t;
}

struct Case {
  const char* name;
  NavigationFunction nf;
};

// Case names live as long as the test binary.
const char* strdup_name(const std::string& s) {
  static std::vector<std::unique_ptr<std::string>> names;
  names.push_back(std::make_unique<std::string>(s));
  return names.back()->c_str();
}

/// A disk workspace with two obstacles off the row of goals (y = 0.3).
Workspace obstacle_disk() {
  Workspace w{{0, 0}, 1.0};
  w.obstacles = {{{0.0, -0.2}, 0.25}, {{-0.55, -0.45}, 0.12}};
  return w;
}

/// A rectangle [-1.2, 1.3] × [-0.7, 0.9] with three obstacles (one large against d_s, so
/// the pairwise grid lists it for every robot).
Workspace obstacle_rectangle() {
  Workspace w;
  w.rectangle = true;
  w.lower = {-1.2, -0.7};
  w.upper = {1.3, 0.9};
  w.obstacles = {{{0.1, -0.2}, 0.4}, {{-0.8, 0.55}, 0.1}, {{0.95, -0.35}, 0.2}};
  return w;
}

std::vector<Case> all_cases() {
  std::vector<Case> cs;
  cs.push_back({"normalised-paper", NavigationFunction(paper_team(), paper_workspace(),
                                                       paper_params(NavKind::Normalised))});
  cs.push_back({"printed-paper", NavigationFunction(paper_team(), paper_workspace(),
                                                    paper_params(NavKind::Printed))});
  cs.push_back({"pairwise-paper", NavigationFunction(paper_team(), paper_workspace(),
                                                     paper_params(NavKind::Pairwise))});
  NavParams p = paper_params(NavKind::Printed);
  cs.push_back({"printed-3", NavigationFunction(row_team(3), Workspace{{0, 0}, 0.8}, p)});
  p.kind = NavKind::Normalised;
  p.gamma_ref = 2;
  cs.push_back({"normalised-5", NavigationFunction(row_team(5), Workspace{{0.1, -0.1}, 1.0}, p)});
  p.kind = NavKind::Pairwise;
  cs.push_back({"pairwise-12", NavigationFunction(row_team(12), Workspace{{0, 0}, 1.5}, p)});
  // Obstacles and rectangles (docs/navigation.md, "Obstacles", "Rectangular workspace").
  for (NavKind kind : {NavKind::Normalised, NavKind::Printed, NavKind::Pairwise}) {
    NavParams q = paper_params(kind);
    q.gamma_ref = 1.5;
    const std::string k = to_string(kind);
    cs.push_back(
        {strdup_name(k + "-disk-obstacles"), NavigationFunction(row_team(3), obstacle_disk(), q)});
    cs.push_back(
        {strdup_name(k + "-rectangle-obstacles"),
         NavigationFunction(row_team(kind == NavKind::Pairwise ? 8 : 3), obstacle_rectangle(), q)});
  }
  return cs;
}

TEST(NavigationFunction, RangeAndGoal) {
  std::mt19937_64 rng(1);
  for (const auto& c : all_cases()) {
    SCOPED_TRACE(c.name);
    const Eigen::VectorXd g = c.nf.goal();
    const NavEval at_goal = c.nf.evaluate(g);
    EXPECT_TRUE(at_goal.feasible);
    EXPECT_EQ(at_goal.phi, 0.0);
    EXPECT_EQ(at_goal.grad.norm(), 0.0);
    for (int s = 0; s < 100; ++s) {
      const Eigen::VectorXd x = random_free(c.nf, rng);
      const NavEval e = c.nf.evaluate(x);
      ASSERT_TRUE(e.feasible);
      EXPECT_GT(e.phi, 0.0);
      EXPECT_LE(e.phi, 1.0);
      // φ < 1 wherever 1 − φ ≈ Ĝ/(kγ̂^k) is representable next to 1.
      const auto lt = c.nf.log_terms(x);
      if (lt.ln_G_hat() - c.nf.params().k * lt.ln_gamma_hat > std::log(1e-14)) {
        EXPECT_LT(e.phi, 1.0);
      }
      EXPECT_EQ(e.phi, c.nf.value(x));
      EXPECT_TRUE(e.grad.allFinite());
    }
  }
}

TEST(NavigationFunction, BoundaryAndFeasibility) {
  for (NavKind kind : {NavKind::Normalised, NavKind::Pairwise}) {
    SCOPED_TRACE(to_string(kind));
    const NavigationFunction nf(paper_team(), paper_workspace(), paper_params(kind));
    // Robot 2 approaches robot 1 (start spacing 0.2) to clearance δ.
    for (double delta : {1e-7, 1e-9, 1e-12}) {
      Eigen::VectorXd x = paper_start();
      x(2) = x(0) + 0.1 + delta;
      const NavEval e = nf.evaluate(x);
      ASSERT_TRUE(e.feasible);
      // 1 − φ ≤ Ĝ/(k γ̂^k) (φ = (1 + Ĝ/γ̂^k)^{−1/k}), and Ĝ ∝ δ at contact.
      const auto lt = nf.log_terms(x);
      const double bound = std::exp(lt.ln_G_hat() - 4 * lt.ln_gamma_hat) / 4;
      EXPECT_LE(1 - e.phi, bound * (1 + 1e-6) + 1e-15) << delta;
      EXPECT_LT(bound, 20 * delta) << delta;
      if (delta <= 1e-12) {
        EXPECT_GE(e.phi, 1 - 1e-9);
      }
    }
    // Wall clearance 1e-9: robot 4 pushed to the boundary.
    Eigen::VectorXd x = paper_start();
    x.segment<2>(6) = Eigen::Vector2d(-1.0, -1.0).normalized() * (1.45 - 1e-9);
    EXPECT_GE(nf.value(x), 1 - 1e-9);
  }
  for (const auto& c : all_cases()) {
    SCOPED_TRACE(c.name);
    const auto& team = c.nf.team();
    Eigen::VectorXd x = c.nf.goal();
    // Exact contact of robots 1 and 2, overlap, outside the workspace, NaN.
    Eigen::VectorXd contact = x;
    contact.segment<2>(2) =
        contact.segment<2>(0) + Eigen::Vector2d((team.radii[0] + team.radii[1]) * (1 - 1e-15), 0);
    Eigen::VectorXd overlap = x;
    overlap.segment<2>(2) = overlap.segment<2>(0) + Eigen::Vector2d(0.01, 0);
    Eigen::VectorXd outside = x;
    outside.segment<2>(0) = c.nf.workspace().centre + Eigen::Vector2d(c.nf.workspace().radius, 0);
    Eigen::VectorXd nan = x;
    nan(1) = std::nan("");
    for (const Eigen::VectorXd& bad : {contact, overlap, outside, nan}) {
      const NavEval e = c.nf.evaluate(bad);
      EXPECT_FALSE(e.feasible);
      EXPECT_EQ(e.phi, 1.0);
      EXPECT_EQ(e.grad.norm(), 0.0);
      EXPECT_EQ(c.nf.value(bad), 1.0);
    }
  }
}

TEST(NavigationFunction, GradientMatchesFiniteDifferencesAndDual) {
  std::mt19937_64 rng(2);
  double worst_fd = 0, worst_dual = 0;
  for (const auto& c : all_cases()) {
    SCOPED_TRACE(c.name);
    for (int s = 0; s < 12; ++s) {
      const Eigen::VectorXd x = random_free(c.nf, rng, 1e-2);
      const NavEval e = c.nf.evaluate(x);
      const double fd_log = rel_err(e.grad, log_gradient(c.nf, x, false));
      const double du_log = rel_err(e.grad, log_gradient(c.nf, x, true));
      EXPECT_LT(fd_log, 1e-6);
      EXPECT_LT(du_log, 1e-12);
      worst_fd = std::max(worst_fd, fd_log);
      worst_dual = std::max(worst_dual, du_log);
      if (1 - e.phi > 1e-3) {  // well conditioned: differentiate φ itself too
        const double fd = rel_err(e.grad, fd_gradient(c.nf, x, 1e-6));
        const double du = rel_err(e.grad, dual_gradient(c.nf, x));
        EXPECT_LT(fd, 1e-6);
        EXPECT_LT(du, 1e-10);
        worst_fd = std::max(worst_fd, fd);
        worst_dual = std::max(worst_dual, du);
      }
    }
  }
  RecordProperty("worst_fd", std::to_string(worst_fd));
  RecordProperty("worst_dual", std::to_string(worst_dual));
}

TEST(NavigationFunction, GradientNearSaturationKneeAndContact) {
  for (NavKind kind : {NavKind::Normalised, NavKind::Pairwise, NavKind::Printed}) {
    SCOPED_TRACE(to_string(kind));
    const NavigationFunction nf(paper_team(), paper_workspace(), paper_params(kind));
    // Centre distances around d_s = 0.15 (the knee z = 1) and near contact 0.1.
    for (double d : {0.15 - 1e-4, 0.15 - 1e-7, 0.15 + 1e-4, 0.1 + 1e-3, 0.1 + 1e-5}) {
      Eigen::VectorXd x = paper_start();
      x.segment<2>(2) = x.segment<2>(0) + d * Eigen::Vector2d(0.6, 0.8);
      const NavEval e = nf.evaluate(x);
      ASSERT_TRUE(e.feasible);
      const double h = std::min(1e-6, (d - 0.1) * 1e-4);
      EXPECT_LT(rel_err(e.grad, log_gradient(nf, x, false, h)), 1e-6) << d;
      EXPECT_LT(rel_err(e.grad, log_gradient(nf, x, true)), 1e-12) << d;
      if (1 - e.phi > 1e-3) {
        EXPECT_LT(rel_err(e.grad, fd_gradient(nf, x, h)), 1e-6) << d;
        EXPECT_LT(rel_err(e.grad, dual_gradient(nf, x)), 1e-10) << d;
      }
    }
  }
}

TEST(NavigationFunction, GoalHessian) {
  for (const auto& c : all_cases()) {
    if (c.nf.params().kind == NavKind::Printed) continue;  // γ_ref = 1 there; same formula
    SCOPED_TRACE(c.name);
    const Eigen::VectorXd g = c.nf.goal();
    const double ln_G = c.nf.log_terms(g).ln_G_hat();
    const double k = c.nf.params().k;
    const double expect = 2.0 / c.nf.params().gamma_ref * std::exp(-ln_G / k);
    const auto n = static_cast<Eigen::Index>(c.nf.dimension());
    Eigen::MatrixXd H_fd(n, n), H_dual(n, n);
    const double h = 1e-5;
    for (Eigen::Index j = 0; j < n; ++j) {
      Eigen::VectorXd a = g, b = g;
      a(j) += h;
      b(j) -= h;
      H_fd.col(j) = (c.nf.evaluate(a).grad - c.nf.evaluate(b).grad) / (2 * h);
      const auto xd = seed(g, Eigen::VectorXd::Unit(n, j));
      const auto r = c.nf.evaluate_generic<D>(std::span<const D>(xd), true);
      for (Eigen::Index i = 0; i < n; ++i) H_dual(i, j) = r.grad[static_cast<std::size_t>(i)].d;
    }
    const Eigen::MatrixXd I = expect * Eigen::MatrixXd::Identity(n, n);
    EXPECT_LT((H_fd - I).norm() / I.norm(), 1e-6);
    // For double the runtime takes ln G as the logarithm of a product of the g_R, for dual
    // numbers as a sum of logarithms: two roundings of one value, which agree to about
    // (number of relations)·ε (1023 relations for m = 5).
    EXPECT_LT((H_dual - I).norm() / I.norm(), 5e-12);
  }
  // docs/navigation.md §6.8 quotes eigenvalue 0.24704 for the paper's goal.
  const NavigationFunction nf(paper_team(), paper_workspace(), paper_params());
  const double ln_G = nf.log_terms(nf.goal()).ln_G_hat();
  EXPECT_NEAR(2.0 / 16.0 * std::exp(-ln_G / 4), 0.24704, 5e-5);
}

/// Independent direct evaluation of G = Π_R g_R from β̂ (no logs, pow for B^{1/h}).
double direct_G(const std::vector<double>& bh, double lambda, double h) {
  const std::size_t np = bh.size();
  const std::size_t N = (std::size_t{1} << np) - 1;
  std::vector<double> b(N + 1, 0.0);
  for (std::size_t R = 1; R <= N; ++R) {
    for (std::size_t p = 0; p < np; ++p) {
      if ((R >> p) & 1U) b[R] += bh[p];
    }
  }
  double G = 1.0;
  for (std::size_t R = 1; R <= N; ++R) {
    double B = 1.0;
    for (std::size_t Q = 1; Q <= N; ++Q) {
      if (Q != R && std::popcount(Q) == std::popcount(R)) B *= b[Q];
    }
    const double C = std::pow(B, 1.0 / h);
    G *= b[R] + lambda * b[R] / (b[R] + C);
  }
  return G;
}

std::vector<double> pair_betas(const NavigationFunction& nf, const Eigen::VectorXd& x) {
  std::vector<double> out;
  const auto& t = nf.team();
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (std::size_t j = i + 1; j < t.size(); ++j) {
      const double rr = t.radii[i] + t.radii[j];
      const double beta = (x.segment<2>(static_cast<Eigen::Index>(2 * i)) -
                           x.segment<2>(static_cast<Eigen::Index>(2 * j)))
                              .squaredNorm() -
                          rr * rr;
      if (nf.params().kind == NavKind::Printed) {
        out.push_back(beta);
      } else {
        const double z = std::min(beta / (nf.params().d_s * nf.params().d_s - rr * rr), 1.0);
        out.push_back(1 - std::pow(1 - z, 3));
      }
    }
  }
  return out;
}

TEST(NavigationFunction, RvfBoundsAndLogSpaceAgainstDirectProducts) {
  std::mt19937_64 rng(3);
  NavParams p3 = paper_params(NavKind::Printed);
  std::vector<Case> cs;
  cs.push_back(
      {"normalised-paper", NavigationFunction(paper_team(), paper_workspace(), paper_params())});
  cs.push_back({"printed-3", NavigationFunction(row_team(3), Workspace{{0, 0}, 0.8}, p3)});
  NavParams q = paper_params();
  q.lambda = 3.0;
  q.h = 2.0;
  cs.push_back(
      {"normalised-3-lambda3-h2", NavigationFunction(row_team(3), Workspace{{0, 0}, 0.5}, q)});
  for (const auto& c : cs) {
    SCOPED_TRACE(c.name);
    const double lambda = c.nf.params().lambda;
    for (int s = 0; s < 30; ++s) {
      const Eigen::VectorXd x = random_free(c.nf, rng, 1e-4);
      const auto rel = c.nf.relation_values(x);
      ASSERT_EQ(rel.size(), c.nf.relation_count());
      const auto bh = pair_betas(c.nf, x);
      for (std::size_t R = 1; R <= rel.size(); ++R) {
        const auto [b, g] = rel[R - 1];
        double b_direct = 0;
        for (std::size_t p = 0; p < bh.size(); ++p) {
          if ((R >> p) & 1U) b_direct += bh[p];
        }
        EXPECT_NEAR(b, b_direct, 1e-14 * std::max(1.0, b_direct));
        EXPECT_LE(b, g * (1 + 1e-15));
        EXPECT_LE(g, (b + lambda) * (1 + 1e-15));
      }
      const double G = direct_G(bh, lambda, c.nf.params().h);
      ASSERT_TRUE(std::isfinite(G) && G > 0);
      const double ln_G = c.nf.log_terms(x).ln_G;
      EXPECT_NEAR(std::exp(ln_G - std::log(G)), 1.0, 1e-13);
    }
  }
}

TEST(NavigationFunction, NormalisationFarApart) {
  const NavigationFunction nf(paper_team(), paper_workspace(), paper_params());
  // ln G_far at β̂ ≡ 1 from the closed form: level l has C(6,l) relations with b = l and
  // complement product l^{C(6,l)−1}.
  double expect = 0;
  for (int l = 1; l <= 6; ++l) {
    const double n = std::tgamma(7) / (std::tgamma(l + 1) * std::tgamma(7 - l));
    const double C = n == 1 ? 1.0 : std::pow(l, (n - 1) / 0.5);
    expect += n * std::log(l + 1.0 * l / (l + C));
  }
  EXPECT_NEAR(nf.log_g_far(), expect, 1e-12);
  EXPECT_NEAR(nf.log_g_far(), 67.18, 0.01);  // docs/navigation.md §5.2
  std::mt19937_64 rng(4);
  int checked = 0;
  for (int s = 0; s < 400 && checked < 20; ++s) {
    const Eigen::VectorXd x = random_free(nf, rng);
    if (!std::ranges::all_of(pair_betas(nf, x), [](double b) { return b == 1.0; })) continue;
    ++checked;
    const auto lt = nf.log_terms(x);
    EXPECT_NEAR(lt.ln_G - lt.ln_G_far, 0.0, 1e-12);
  }
  EXPECT_GE(checked, 10);
  const auto lt = nf.log_terms(paper_start());  // spacing 0.2 > d_s
  EXPECT_NEAR(lt.ln_G - lt.ln_G_far, 0.0, 1e-12);
}

TEST(NavigationFunction, PermutationSymmetry) {
  std::mt19937_64 rng(5);
  for (const auto& c : all_cases()) {
    SCOPED_TRACE(c.name);
    const std::size_t m = c.nf.robots();
    Team t = c.nf.team();
    for (std::size_t i = 0; i < m; ++i) t.radii[i] = 0.04 + 0.005 * static_cast<double>(i % 3);
    const NavigationFunction a(t, c.nf.workspace(), c.nf.params());
    std::vector<std::size_t> perm(m);
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    Team tp = t;
    for (std::size_t i = 0; i < m; ++i) {
      tp.radii[i] = t.radii[perm[i]];
      tp.goals[i] = t.goals[perm[i]];
    }
    const NavigationFunction b(tp, c.nf.workspace(), c.nf.params());
    for (int s = 0; s < 10; ++s) {
      const Eigen::VectorXd x = random_free(a, rng);
      Eigen::VectorXd xp(x.size());
      for (std::size_t i = 0; i < m; ++i) {
        xp.segment<2>(static_cast<Eigen::Index>(2 * i)) =
            x.segment<2>(static_cast<Eigen::Index>(2 * perm[i]));
      }
      const NavEval ea = a.evaluate(x), eb = b.evaluate(xp);
      EXPECT_NEAR(ea.phi, eb.phi, 1e-13 * std::max(ea.phi, 1e-300) + 1e-300);
      for (std::size_t i = 0; i < m; ++i) {
        const Eigen::Vector2d ga = ea.grad.segment<2>(static_cast<Eigen::Index>(2 * perm[i]));
        const Eigen::Vector2d gb = eb.grad.segment<2>(static_cast<Eigen::Index>(2 * i));
        EXPECT_LE((ga - gb).norm(), 1e-11 * std::max(ea.grad.norm(), 1e-300));
      }
    }
  }
}

// The workspace and obstacle factors written out directly (docs/navigation.md, "Obstacles",
// "Rectangular workspace"), against the runtime's ln_workspace; for the pairwise form this
// also checks that the grid finds every obstacle within reach.
TEST(NavigationFunction, ObstacleAndRectangleTermsAgainstDirectFormulas) {
  std::mt19937_64 rng(7);
  auto sigma = [](double z) { return z >= 1 ? 1.0 : 1 - std::pow(1 - z, 3); };
  int counted = 0;
  for (const auto& c : all_cases()) {
    const Workspace& ws = c.nf.workspace();
    if (ws.obstacles.empty()) continue;
    SCOPED_TRACE(c.name);
    const bool printed = c.nf.params().kind == NavKind::Printed;
    const double ds = c.nf.params().d_s;
    for (int s = 0; s < 40; ++s) {
      const Eigen::VectorXd x = random_free(c.nf, rng, 1e-3);
      double expect = 0;
      for (std::size_t i = 0; i < c.nf.robots(); ++i) {
        const Eigen::Vector2d p = x.segment<2>(static_cast<Eigen::Index>(2 * i));
        const double r = c.nf.team().radii[i];
        double b0, norm;
        if (ws.rectangle) {
          b0 = (p.x() - ws.lower.x() - r) * (ws.upper.x() - r - p.x()) *
               (p.y() - ws.lower.y() - r) * (ws.upper.y() - r - p.y());
          norm = std::pow(0.5 * (ws.upper.x() - ws.lower.x()) - r, 2) *
                 std::pow(0.5 * (ws.upper.y() - ws.lower.y()) - r, 2);
        } else {
          b0 = std::pow(ws.radius - r, 2) - (p - ws.centre).squaredNorm();
          norm = std::pow(ws.radius - r, 2);
        }
        expect += std::log(printed ? b0 : b0 / norm);
        for (const Obstacle& o : ws.obstacles) {
          const double contact = std::pow(r + o.radius, 2);
          const double beta = (p - o.centre).squaredNorm() - contact;
          const double beta_s = std::pow(r + o.radius + ds, 2) - contact;
          expect += std::log(printed ? beta : sigma(beta / beta_s));
        }
      }
      const auto lt = c.nf.log_terms(x);
      ASSERT_TRUE(lt.feasible);
      EXPECT_NEAR(lt.ln_workspace, expect, 1e-12 * (1 + std::abs(expect)));
      ++counted;
    }
    // Touching an obstacle leaves the free space.
    Eigen::VectorXd x = random_free(c.nf, rng, 1e-3);
    const Obstacle& o = ws.obstacles.front();
    x.segment<2>(0) = o.centre + (o.radius + c.nf.team().radii[0]) * Eigen::Vector2d(0.6, 0.8);
    const NavEval e = c.nf.evaluate(x);
    EXPECT_FALSE(e.feasible);
    EXPECT_EQ(e.phi, 1.0);
  }
  EXPECT_EQ(counted, 6 * 40);
}

// A rectangle is left through any side: each of the four factors vanishes there.
TEST(NavigationFunction, RectangleBoundary) {
  const NavigationFunction nf(row_team(3), obstacle_rectangle(), paper_params(NavKind::Normalised));
  const Eigen::VectorXd g = nf.goal();
  const double r = nf.team().radii[0];
  const Workspace& ws = nf.workspace();
  struct Side {
    Eigen::Vector2d contact, inward;
  };
  const Side sides[] = {{{ws.lower.x() + r, 0.3}, {1, 0}},
                        {{ws.upper.x() - r, 0.3}, {-1, 0}},
                        {{-0.5, ws.lower.y() + r}, {0, 1}},
                        {{-0.2, ws.upper.y() - r}, {0, -1}}};
  for (const Side& sd : sides) {
    SCOPED_TRACE(std::to_string(sd.contact.x()) + ", " + std::to_string(sd.contact.y()));
    Eigen::VectorXd x = g;
    x.segment<2>(0) = sd.contact - 1e-9 * sd.inward;
    EXPECT_FALSE(nf.evaluate(x).feasible);
    EXPECT_EQ(nf.evaluate(x).phi, 1.0);
    // Inside, φ rises towards the side and ∇φ points out of the rectangle.
    x.segment<2>(0) = sd.contact + 1e-6 * sd.inward;
    const NavEval near = nf.evaluate(x);
    x.segment<2>(0) = sd.contact + 1e-2 * sd.inward;
    const NavEval farther = nf.evaluate(x);
    ASSERT_TRUE(near.feasible);
    ASSERT_TRUE(farther.feasible);
    EXPECT_GT(near.phi, farther.phi);
    EXPECT_LT(near.grad.segment<2>(0).dot(sd.inward), 0.0);
  }
}

TEST(NavigationFunction, Validation) {
  EXPECT_THROW(NavigationFunction(row_team(7), Workspace{{0, 0}, 2}, paper_params()),
               InvalidArgument);
  EXPECT_NO_THROW(
      NavigationFunction(row_team(7), Workspace{{0, 0}, 2}, paper_params(NavKind::Pairwise)));
  NavParams p = paper_params();
  p.d_s = 0.1;  // = r_i + r_j
  EXPECT_THROW(NavigationFunction(paper_team(), paper_workspace(), p), InvalidArgument);
  Team t = paper_team();
  t.goals[1] = t.goals[0] + Eigen::Vector2d(0.05, 0);
  EXPECT_THROW(NavigationFunction(t, paper_workspace(), paper_params()), InvalidArgument);
  const NavigationFunction nf(paper_team(), paper_workspace(), paper_params());
  EXPECT_THROW(nf.evaluate(Eigen::VectorXd::Zero(6)), InvalidArgument);
  EXPECT_EQ(nf.relation_count(), 63U);
}

}  // namespace
}  // namespace ltlc::control
