// Control benchmarks (docs/benchmarks.md, "Control"): φ + ∇φ evaluation cost for the
// relation forms (m = 2…6) and the pairwise form (m = 4…256), φ alone, and the whole
// closed-loop simulation of the paper's example. Build: cmake --preset bench &&
// cmake --build --preset bench --target control_bench; run build/bench/bench/control_bench.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "control/simulate.h"

using namespace ltlc::control;

namespace {

/// m robots (r = 0.05) with goals on a square lattice of spacing 0.2; the configuration is
/// the lattice shrunk to spacing 0.17, jittered by ±0.03 and shifted by (−0.3, −0.2): a
/// mid-run state in which about a third of the neighbours are closer than d_s = 0.15.
struct Setup {
  Team team;
  Workspace ws;
  Eigen::VectorXd x;
};

Setup make_setup(std::size_t m) {
  Setup s;
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(m))));
  const double half = 0.1 * static_cast<double>(side);
  s.ws.radius = 1.5 * half + 1.0;
  s.x.resize(static_cast<Eigen::Index>(2 * m));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d g(0.2 * static_cast<double>(i % side) - half,
                            0.2 * static_cast<double>(i / side) - half);
    s.team.radii.push_back(0.05);
    s.team.goals.push_back(g);
    s.x.segment<2>(static_cast<Eigen::Index>(2 * i)) =
        0.85 * g + Eigen::Vector2d(-0.3 + jitter(rng), -0.2 + jitter(rng));
  }
  return s;
}

NavigationFunction make_nf(const Setup& s, NavKind kind) {
  NavParams p;
  p.kind = kind;
  p.gamma_ref = goal_distance_squared(s.team, s.x);
  return NavigationFunction(s.team, s.ws, p);
}

void BM_Evaluate(benchmark::State& state, NavKind kind, bool gradient) {
  const Setup s = make_setup(static_cast<std::size_t>(state.range(0)));
  const NavigationFunction nf = make_nf(s, kind);
  for (auto _ : state) {
    if (gradient) {
      benchmark::DoNotOptimize(nf.evaluate(s.x));
    } else {
      benchmark::DoNotOptimize(nf.value(s.x));
    }
  }
  const auto r = nf.evaluate_generic<double>(
      std::span<const double>(s.x.data(), static_cast<std::size_t>(s.x.size())), false);
  if (!r.feasible) state.SkipWithError("benchmark configuration is not free");
  state.counters["relations"] = static_cast<double>(nf.relation_count());
  state.counters["close_pairs"] = r.close_pairs;
  state.SetComplexityN(state.range(0));
}

void BM_NormalisedGrad(benchmark::State& st) { BM_Evaluate(st, NavKind::Normalised, true); }
void BM_NormalisedValue(benchmark::State& st) { BM_Evaluate(st, NavKind::Normalised, false); }
void BM_PrintedGrad(benchmark::State& st) { BM_Evaluate(st, NavKind::Printed, true); }
void BM_PairwiseGrad(benchmark::State& st) { BM_Evaluate(st, NavKind::Pairwise, true); }

BENCHMARK(BM_NormalisedGrad)->DenseRange(2, 6)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NormalisedValue)->DenseRange(2, 6)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PrintedGrad)->DenseRange(2, 6)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PairwiseGrad)->RangeMultiplier(2)->Range(4, 4096)->Unit(benchmark::kMicrosecond)
    ->Complexity();

/// The paper's example (Sec. V, the parameters of docs/navigation.md §9) end to end, Δ
/// hand-coded as in tests/control/simulate_test.cpp.
void BM_PaperSimulation(benchmark::State& state) {
  Team team;
  team.radii = {0.05, 0.05, 0.05, 0.05};
  team.goals = {{0.9, 0.1}, {1.1, 0.1}, {0.9, -0.1}, {1.1, -0.1}};
  Eigen::VectorXd x0(8);
  x0 << -1.1, 0.1, -0.9, 0.1, -1.1, -0.1, -0.9, -0.1;
  NavParams np;
  np.gamma_ref = 16;
  const NavigationFunction nf(team, Workspace{}, np);
  Eigen::MatrixXd At(8, 8), Ad(8, 8);
  At << 1, 0, -1, 0, 0, 0, 0, 0, 0, 1, 0, -1, 0, 0, 0, 0, 0, 0, 1, 0, -1, 0, 0, 0, 0, 0, 0, 1,
      0, -1, 0, 0, -1, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0,
      0, 0, 0, 0, 0, 0, 1;
  Ad << 1, 0, -1, 0, 0, 0, 0, 0, 0, 1, 0, -1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, -1, 0, 0, 0, 0, 1,
      0, 0, 0, -1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 0, 0, 0, 0, 1, 0, -1, -1, 0, 0, 0, 0, 0, 1, 0, 0,
      -1, 0, 0, 0, 0, 0, 1;
  Eigen::VectorXd Bt(8), Bd(8);
  Bt << -1, 1, 0, -2, 1, 1, 0, 0;
  Bd << 1, -1, 1, 1, 1, -1, -2, 0;
  SecondaryBank bank(4);
  bank.add_linear(make_linear_controller("pf1&pst4", At, Bt, 6.0, 0.1));
  bank.add_linear(make_linear_controller("pf2", Ad, Bd, 6.0, 0.1));
  std::vector<Observer> obs{{"pd14", [](const Eigen::VectorXd& x) { return x(0) - x(6) >= 0.3; }}};
  double t_conv = 0;
  for (auto _ : state) {
    int s = 0;
    Supervisor sup = [&s](std::uint32_t k, const Eigen::VectorXd&, ObservationBits o) {
      if (k > 0 && s == 0 && (o & 1U)) s = 1;
      else if (k > 0 && s == 1) s = 2;
      return SupervisorOutput{(s == 0 && !(o & 1U)) ? 1U : 2U, s};
    };
    const Trace tr = simulate(nf, BlendParams{}, bank, obs, sup, x0, SimulationParams{});
    t_conv = tr.converged_at;
    state.counters["rhs_evals"] = static_cast<double>(tr.rhs_evaluations);
  }
  state.counters["t_conv"] = t_conv;
}
BENCHMARK(BM_PaperSimulation)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
