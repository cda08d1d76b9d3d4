// nf_measure: the measurements behind docs/navigation.md ("Why the printed form fails",
// "A limit of the normalised form"). Not a test and not a benchmark of speed; run it by hand:
//   cmake --preset bench && cmake --build --preset bench --target nf_measure
//   build/bench/bench/nf_measure
// Prints (1) φ and ‖∇φ‖ ranges at random free configurations of the paper's 4-robot
// setup, (2) pure-gradient-flow success counts from 40 random starts (fixed seed),
// (3) ln Ĝ with one pair at 0.7·d_s for m = 2..6 (the relation form's growth with m).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "control/simulate.h"
#include "tests/control/paper_setup.h"

using namespace ltlc::control;

namespace {

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void ranges(const char* label, const NavigationFunction& nf) {
  std::mt19937_64 rng(7);
  std::vector<double> phi, grad;
  int tiny = 0, one = 0;
  for (int s = 0; s < 2000; ++s) {
    const Eigen::VectorXd x = testing::random_free(nf, rng);
    const NavEval e = nf.evaluate(x);
    phi.push_back(e.phi);
    grad.push_back(e.grad.norm());
    tiny += e.phi < 1e-8;
    one += 1 - e.phi < 1e-12;
  }
  std::printf("| %-22s | %9.2e | %9.2e | %9.2e | %9.2e | %9.2e | %9.2e | %5.1f%% | %5.1f%% |\n",
              label, quantile(phi, 0), quantile(phi, 0.5), quantile(phi, 1), quantile(grad, 0),
              quantile(grad, 0.5), quantile(grad, 1), 100.0 * tiny / 2000, 100.0 * one / 2000);
}

void flows(const char* label, const NavigationFunction& nf, int starts = 40) {
  std::mt19937_64 rng(40);
  SimulationParams sp;
  sp.sample_period = 0.1;
  sp.horizon = 100;
  sp.goal_tolerance = 1e-3;
  sp.abs_tol = 1e-8;
  sp.rel_tol = 1e-6;
  int ok = 0, errors = 0;
  double worst_final = 0, min_clear = 1e9, t_sum = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < starts; ++s) {
    const Eigen::VectorXd x0 = testing::random_free(nf, rng, 0.02);
    const Trace tr = simulate(nf, BlendParams{}, SecondaryBank(nf.robots()), {}, nullptr, x0, sp);
    if (!tr.ok()) ++errors;
    if (tr.reason == StopReason::Converged) {
      ++ok;
      t_sum += tr.converged_at;
    }
    const Eigen::VectorXd& xe = tr.samples.back().x;
    double err = 0;
    for (std::size_t i = 0; i < nf.robots(); ++i) {
      err = std::max(err, (xe.segment<2>(static_cast<Eigen::Index>(2 * i)) - nf.team().goals[i]).norm());
    }
    if (tr.reason != StopReason::Converged) worst_final = std::max(worst_final, err);
    min_clear = std::min(min_clear, tr.min_pair_clearance);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("| %-22s | %2d/%d | %6s | %9.3g | %6.4f | %d | %5.1f s |\n", label, ok, starts,
              ok ? std::to_string(static_cast<int>(t_sum / ok + 0.5)).c_str() : "-", worst_final,
              min_clear, errors, wall);
}

}  // namespace

int main() {
  const Team team = testing::paper_team();
  const Workspace ws = testing::paper_workspace();
  auto make = [&](NavKind kind, double k) {
    NavParams p = testing::paper_params(kind);
    p.k = k;
    return NavigationFunction(team, ws, p);
  };
  std::printf("## phi and |grad phi| at 2000 random free configurations (paper setup, R_W = 1.5)\n\n");
  std::printf("| form | phi min | phi median | phi max | |grad| min | |grad| median | |grad| max | phi<1e-8 | 1-phi<1e-12 |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  ranges("printed k=2", make(NavKind::Printed, 2));
  ranges("printed k=6", make(NavKind::Printed, 6));
  ranges("normalised k=4", make(NavKind::Normalised, 4));
  ranges("pairwise k=4", make(NavKind::Pairwise, 4));
  std::printf("\n## pure gradient flow x' = -2 grad phi from 40 random starts (seed 40), horizon 100\n\n");
  std::printf("| form | reached (err<1e-3) | mean t | worst final err (failures) | min clearance | errors | wall |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  flows("printed k=2", make(NavKind::Printed, 2));
  flows("printed k=6", make(NavKind::Printed, 6));
  flows("normalised k=2", make(NavKind::Normalised, 2));
  flows("normalised k=4", make(NavKind::Normalised, 4));
  flows("normalised k=8", make(NavKind::Normalised, 8));
  flows("pairwise k=4", make(NavKind::Pairwise, 4));
  std::printf("\n## ln G_hat - ln w with robots 1, 2 at distance 0.7 d_s, the others far (m robots)\n\n");
  std::printf("| m | relations | normalised | pairwise |\n|---|---|---|---|\n");
  for (std::size_t m = 2; m <= 6; ++m) {
    Team t;
    Eigen::VectorXd x(static_cast<Eigen::Index>(2 * m));
    for (std::size_t i = 0; i < m; ++i) {
      t.radii.push_back(0.05);
      t.goals.emplace_back(0.3 * static_cast<double>(i) - 0.75, 0.5);
      x.segment<2>(static_cast<Eigen::Index>(2 * i)) = Eigen::Vector2d(0.3 * static_cast<double>(i) - 0.75, -0.2);
    }
    x.segment<2>(2) = x.segment<2>(0) + Eigen::Vector2d(0.7 * 0.15, 0);
    NavParams p = testing::paper_params();
    const NavigationFunction a(t, ws, p);
    p.kind = NavKind::Pairwise;
    const NavigationFunction b(t, ws, p);
    const auto la = a.log_terms(x), lb = b.log_terms(x);
    std::printf("| %zu | %zu | %.2f | %.2f |\n", m, a.relation_count(), la.ln_G - la.ln_G_far,
                lb.ln_G - lb.ln_G_far);
  }
  std::printf("\n## pure gradient flow, m = 5 (goals (-0.4..0.4, 0.4) spacing 0.2, gamma_ref 10), 10 starts\n\n");
  std::printf("| form | reached (err<1e-3) | mean t | worst final err (failures) | min clearance | errors | wall |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  {
    Team t5;
    for (int i = 0; i < 5; ++i) {
      t5.radii.push_back(0.05);
      t5.goals.emplace_back(-0.4 + 0.2 * i, 0.4);
    }
    NavParams p = testing::paper_params();
    p.gamma_ref = 10;
    flows("normalised m=5 k=4", NavigationFunction(t5, ws, p), 10);
    p.kind = NavKind::Pairwise;
    flows("pairwise m=5 k=4", NavigationFunction(t5, ws, p), 10);
  }
  return 0;
}
