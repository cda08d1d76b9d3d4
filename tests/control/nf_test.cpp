// Properties of the navigation functions (docs/navigation.md §10.1-10.7) for all three kinds, with
// second opinions: central finite differences, a Dual-number instantiation of the same
// template, and independent brute-force products written here.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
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

// A trial step of the integrator may put robots arbitrarily far out (finite): every form
// reports such a state infeasible, and the pairwise form's cell grid does not overflow
// there (the ASan+UBSan build checks the latter).
TEST(NavigationFunction, FarOutStatesAreInfeasible) {
  for (const auto& c : all_cases()) {
    SCOPED_TRACE(c.name);
    for (double far : {1e12, -1e200, 1e300}) {
      Eigen::VectorXd x = c.nf.goal();
      x(0) = far;
      x(x.size() - 1) = -far;
      const NavEval e = c.nf.evaluate(x);
      EXPECT_FALSE(e.feasible);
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

// ---------------------------------------------------------------------------------------
// The rational evaluation of the relation term (docs/navigation.md, "The rational
// evaluation") against the straightforward per-relation formula.

using RtPair = runtime::NavPair<std::uint32_t>;

/// The relation tables of |P| = np pairs, built here from their definitions (level |R|,
/// lowest pair of R, C(np, l) per level).
struct RelationTables {
  std::vector<std::uint8_t> level, low;
  std::vector<std::uint32_t> size;
  explicit RelationTables(std::size_t np) : level(std::size_t{1} << np), low(level.size()) {
    size.assign(np + 1, 0U);
    for (std::size_t R = 1; R < level.size(); ++R) {
      level[R] = static_cast<std::uint8_t>(std::popcount(R));
      low[R] = static_cast<std::uint8_t>(std::countr_zero(R));
      ++size[level[R]];
    }
  }
};

/// The brute-force ln G in long double, one relation at a time from its definition:
/// b_R = Σ_{p∈R} β̂_p, C_R = (Π_{R'≠R, |R'|=|R|} b_{R'})^{1/h} (1 on a single-relation
/// level), g_R = b_R + λ b_R/(b_R + C_R).
long double brute_ln_G(const std::vector<double>& bh, double lambda, double h) {
  const std::size_t np = bh.size(), N = (std::size_t{1} << np) - 1;
  std::vector<long double> b(N + 1, 0.0L), lnb(N + 1, 0.0L), S(np + 1, 0.0L);
  std::vector<std::size_t> count(np + 1, 0);
  for (std::size_t R = 1; R <= N; ++R) {
    for (std::size_t p = 0; p < np; ++p) {
      if ((R >> p) & 1U) b[R] += bh[p];
    }
    lnb[R] = std::log(b[R]);
    S[std::popcount(R)] += lnb[R];
    ++count[std::popcount(R)];
  }
  long double ln_G = 0.0L;
  for (std::size_t R = 1; R <= N; ++R) {
    const int l = std::popcount(R);
    // ρ = b/(b + C) = 1/(1 + e^{ln C − ln b}), the complement's logarithm summed directly.
    const long double ln_C = count[l] == 1 ? 0.0L : (S[l] - lnb[R]) / h;
    const long double rho = 1.0L / (1.0L + std::exp(ln_C - lnb[R]));
    ln_G += std::log(b[R] + lambda * rho);
  }
  return ln_G;
}

/// Random proximities: saturated (exactly 1), near contact (10^−12 … 10^−3) or anywhere in
/// (0, 1), in proportions that depend on `mix`.
std::vector<double> random_proximities(std::size_t np, std::mt19937_64& rng, int mix) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> bh(np);
  for (double& v : bh) {
    const double r = u(rng);
    if (mix == 0 || (mix == 1 && r < 0.5) || (mix == 2 && r < 0.2)) {
      v = 1.0;
    } else if (r < 0.75 && mix != 3) {
      v = u(rng) * 0.999 + 1e-3;
    } else {
      v = std::pow(10.0, -3.0 - 9.0 * u(rng));
    }
  }
  return bh;
}

TEST(NavigationFunction, RationalRelationTermAgainstPerRelationFormula) {
  std::mt19937_64 rng(14);
  struct Setting {
    double lambda, h;
  };
  // h = 0.5 is the default (n = 2); h = 1 and 0.25 are n = 1 and n = 4; h = 2 (1/h = 0.5) is
  // outside the rational form and checks the fallback.
  const Setting settings[] = {{1.0, 0.5}, {3.0, 1.0}, {0.1, 0.25}, {1.0, 2.0}};
  int grouped_used = 0, rational_used = 0, rational_used_big = 0;
  for (const std::size_t np : {std::size_t{1}, std::size_t{3}, std::size_t{6}, std::size_t{10},
                               std::size_t{15}}) {  // m = 2 … 6 robots
    const RelationTables t(np);
    const std::size_t nrel = (std::size_t{1} << np) - 1;
    const int samples = np >= 10 ? 3 : 25;
    for (const Setting& st : settings) {
      runtime::NavModel<RtPair> m{};
      m.kind = runtime::NavKind::Normalised;
      m.lambda = st.lambda;
      m.inv_h = 1.0 / st.h;
      m.num_pairs = np;
      m.relation_level = t.level.data();
      m.relation_low = t.low.data();
      m.level_size = t.size.data();
      m.num_relations = nrel;
      for (int s = 0; s < samples; ++s) {
        for (int mix = 0; mix < 4; ++mix) {
          SCOPED_TRACE(::testing::Message() << "np=" << np << " h=" << st.h << " mix=" << mix);
          const std::vector<double> bh = random_proximities(np, rng, mix);
          // Weights are wanted (dbh ≠ 0) for every pair except saturated ones marked with
          // ∇β̂ = 0: all of them for even s, only the first for odd s (the others, β̂ = 1 with
          // a slope, as just below the knee).  The rational forms set those weights to 0.
          std::vector<double> b1(np + 1), dbh(np + 1, 1.0);
          std::copy(bh.begin(), bh.end(), b1.begin());
          std::vector<bool> skipped(np, false);
          for (std::size_t p = 0; p < np; ++p) {
            if (bh[p] == 1.0 &&
                (s % 2 == 0 || std::find(skipped.begin(), skipped.end(), true) == skipped.end())) {
              skipped[p] = true;
              dbh[p] = 0.0;
            }
          }
          struct Result {
            bool ok = false;
            double ln_G = 0.0;
            std::vector<double> weight, g;
          };
          // form 0: grouped, 1: rational per relation, 2: the dispatcher.
          Result r[3];
          for (int form = 0; form < 3; ++form) {
            std::vector<double> weight(np + 1), level_sum(np + 1), kappa(np + 1), rb(nrel + 1),
                part(nrel + 1), g_out(nrel + 1);
            const runtime::NavWork<double> w{
                nullptr,      nullptr,   nullptr,       b1.data(), dbh.data(),
                nullptr,      nullptr,   weight.data(), nullptr,   level_sum.data(),
                kappa.data(), rb.data(), part.data(),   nullptr,   nullptr};
            if (form == 0) {
              r[0].ok = runtime::relation_obstacle_grouped(m, w, true, r[0].ln_G);
            } else if (form == 1) {
              r[1].ok = runtime::relation_obstacle_rational(m, w, true, g_out.data(), r[1].ln_G);
            } else {
              r[2].ok = true;
              r[2].ln_G = runtime::relation_obstacle<double>(m, w, true, nullptr);
            }
            r[form].weight = weight;
            r[form].g = g_out;
          }
          const long double brute = brute_ln_G(bh, st.lambda, st.h);
          if (st.h == 2.0) {
            EXPECT_FALSE(r[0].ok);
            EXPECT_FALSE(r[1].ok);
          }
          if (r[0].ok) ++grouped_used;
          if (r[1].ok) ++rational_used;
          if (r[1].ok && np >= 10) ++rational_used_big;
          // The weights W_p = ∂ln G/∂β̂_p by Dual numbers through the logarithmic form.
          std::vector<double> dual_w(np);
          for (std::size_t p = 0; p < np; ++p) {
            std::vector<D> bd(np + 1), wd(np + 1), ld(np + 1), kd(np + 1), rbd(nrel + 1),
                pd(nrel + 1), dd(np + 1, D(1.0));
            for (std::size_t q = 0; q < np; ++q) bd[q] = D(bh[q], q == p ? 1.0 : 0.0);
            const runtime::NavWork<D> wdv{nullptr,   nullptr,    nullptr,   bd.data(), dd.data(),
                                          nullptr,   nullptr,    wd.data(), nullptr,   ld.data(),
                                          kd.data(), rbd.data(), pd.data(), nullptr,   nullptr};
            dual_w[p] = runtime::relation_obstacle_logs<D>(m, wdv, false, nullptr).d;
          }
          for (int form = 0; form < 3; ++form) {
            if (!r[form].ok) continue;
            SCOPED_TRACE(::testing::Message() << "form " << form);
            EXPECT_NEAR(r[form].ln_G, static_cast<double>(brute),
                        1e-12 * std::max(1.0L, std::fabs(brute)));
            for (std::size_t p = 0; p < np; ++p) {
              if (skipped[p] && form < 2) {
                EXPECT_EQ(r[form].weight[p], 0.0);
              } else if (!skipped[p]) {
                EXPECT_NEAR(r[form].weight[p], dual_w[p],
                            1e-9 * std::max(1.0, std::fabs(dual_w[p])))
                    << "pair " << p;
              }
            }
          }
          // Each g_R of the rational form within the RVF's bounds b_R ≤ g_R ≤ b_R + λ.
          if (r[1].ok) {
            for (std::size_t R = 1; R <= nrel; ++R) {
              double b = 0;
              for (std::size_t p = 0; p < np; ++p) {
                if ((R >> p) & 1U) b += bh[p];
              }
              ASSERT_LE(b, r[1].g[R] * (1 + 1e-14));
              ASSERT_LE(r[1].g[R], (b + st.lambda) * (1 + 1e-14));
            }
          }
        }
      }
    }
  }
  EXPECT_GE(grouped_used, 200);
  EXPECT_GE(rational_used, 200);
  EXPECT_GE(rational_used_big, 5);
}

/// φ and ∇φ of the double evaluation (rational relation term, saturation shortcut) against
/// the Dual-number evaluation (logarithmic form): random teams of 2 … 6 robots, some
/// clustered so that pairs are near contact or inside d_s, others spread out (saturated).
TEST(NavigationFunction, DoubleEvaluationAgainstDualOnRandomTeams) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t m = 2; m <= 6; ++m) {
    NavParams p = paper_params(NavKind::Normalised);
    p.gamma_ref = 2.0;
    const NavigationFunction nf(row_team(m), Workspace{{0, 0}, 1.2}, p);
    const int samples = m == 6 ? 4 : 30;
    int near = 0, saturated = 0;
    for (int s = 0; s < samples; ++s) {
      SCOPED_TRACE(::testing::Message() << "m=" << m << " sample " << s);
      Eigen::VectorXd x = random_free(nf, rng, 1e-3);
      if (s % 3 != 0) {
        // Pull robot 0 within a clearance of 10^−9 … 0.05 of robot 1 (and, every third
        // time, robot 2 next to robot 1 as well).
        const double clear = std::pow(10.0, -9.0 + 7.7 * (0.5 + 0.5 * u(rng)));
        const double a = 3.14159 * u(rng);
        const Eigen::Vector2d c = x.segment<2>(2);
        x.segment<2>(0) = c + (0.1 + clear) * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (m >= 3 && s % 3 == 2) {
          x.segment<2>(4) = c - (0.1 + 0.01) * Eigen::Vector2d(std::cos(a), std::sin(a));
        }
      }
      const auto e = nf.evaluate(x);
      if (!e.feasible) continue;
      const auto bh = pair_betas(nf, x);
      if (std::ranges::all_of(bh, [](double b) { return b == 1.0; })) ++saturated;
      if (std::ranges::any_of(bh, [](double b) { return b < 0.1; })) ++near;
      const auto xd = seed(x, Eigen::VectorXd::Zero(x.size()));
      const D phi = nf.evaluate_generic<D>(std::span<const D>(xd), false).phi;
      // ln G is a sum of up to 32767 terms (about 10^4 for six robots): its rounding.
      const double ln_G_scale = 1.0 + std::fabs(nf.log_terms(x).ln_G);
      EXPECT_NEAR(e.phi, phi.v, 1e-14 * ln_G_scale);
      // ∇ln Ĝ is what the relation term changes; compare it through the log form of ∇φ
      // (the Dual derivative of φ itself cancels where φ is close to 1).
      const Eigen::VectorXd gd = log_gradient(nf, x, true);
      EXPECT_LE(rel_err(e.grad, gd), 1e-9) << e.grad.transpose() << "\n" << gd.transpose();
      const auto lt = nf.log_terms(x);
      const auto ltd = nf.log_terms_generic<D>(std::span<const D>(xd));
      EXPECT_NEAR(lt.ln_G, ltd.ln_G.v, 1e-12 * std::max(1.0, std::fabs(lt.ln_G)));
    }
    EXPECT_GE(near, m == 6 ? 1 : 5);  // pairs inside d_s, some near contact
    if (m <= 3) {
      EXPECT_GE(saturated, 1);
    }
  }
}

}  // namespace
}  // namespace ltlc::control
