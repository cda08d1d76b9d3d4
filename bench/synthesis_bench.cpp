// Pruning (paper and game mode) and Δ construction on generated automata of
// 10^4 .. 10^6 states with 8 observations and 8 controllers.
// Build: cmake --preset bench && cmake --build --preset bench --target synthesis_bench
// Run:   build/bench/bench/synthesis_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "synthesis/delta_table.h"
#include "synthesis/gr1.h"
#include "synthesis/nonblocking.h"
#include "tests/support/random_arena.h"

namespace {

using ltlc::automata::ApRole;
using ltlc::automata::Automaton;
using ltlc::automata::PropDict;

// The random arenas of tests/support/random_arena.h: three edges per state, guards from a
// pool of 256 cubes, one state in 50 blocking under one observation, and with acc = true
// one acceptance set on a quarter of the edges.
Automaton generate(std::size_t n, bool acc) {
  return ltlc::test::random_arena(
      n, {.seed = 1, .guard_pool = 256, .blocking_one_in = 50, .acceptance = acc, .tag = ""});
}

void BM_PrunePaper(benchmark::State& st) {
  Automaton a = generate(static_cast<std::size_t>(st.range(0)), true);
  std::size_t kept = 0;
  for (auto _ : st) {
    auto nb = ltlc::synthesis::prune(a);
    kept = nb.automaton.num_states();
    benchmark::DoNotOptimize(kept);
  }
  st.counters["states"] = static_cast<double>(a.num_states());
  st.counters["edges"] = static_cast<double>(a.num_edges());
  st.counters["kept"] = static_cast<double>(kept);
  st.counters["ns/edge"] = benchmark::Counter(
      static_cast<double>(a.num_edges()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_PruneGame(benchmark::State& st) {
  Automaton a = generate(static_cast<std::size_t>(st.range(0)), true);
  std::size_t kept = 0;
  for (auto _ : st) {
    auto nb = ltlc::synthesis::prune(a, {.mode = ltlc::synthesis::Mode::Game});
    kept = nb.automaton.num_states();
    benchmark::DoNotOptimize(kept);
  }
  st.counters["states"] = static_cast<double>(a.num_states());
  st.counters["kept"] = static_cast<double>(kept);
  st.counters["ns/edge"] = benchmark::Counter(
      static_cast<double>(a.num_edges()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The GR(1) solver alone (the symbolic fixpoint, no explicit strategy), with
// and without one liveness assumption monitor (G F o0: a one-state
// deterministic Büchi automaton), and its BDD sizes; BM_PrunePaper on the
// same automata is the baseline of the ratios in docs/benchmarks.md.
void BM_Gr1(benchmark::State& st) {
  Automaton a = generate(static_cast<std::size_t>(st.range(0)), true);
  std::vector<Automaton> monitors;
  if (st.range(1) != 0) {
    Automaton m(a.dict());
    m.add_ap(*a.dict()->find("o0"));
    m.new_states(1);
    m.set_initial(0);
    m.set_num_acc_sets(1);
    const bdd o0 = a.dict()->literal("o0");
    m.new_edge(0, 0, o0, 1u);
    m.new_edge(0, 0, !o0, 0u);
    monitors.push_back(std::move(m));
  }
  std::vector<const Automaton*> ptrs;
  for (const Automaton& m : monitors) ptrs.push_back(&m);
  ltlc::synthesis::Gr1Stats stats;
  for (auto _ : st) {
    stats = {};
    auto nb = ltlc::synthesis::solve_gr1(a, ptrs, {.extract = false}, &stats);
    benchmark::DoNotOptimize(nb.status);
  }
  st.counters["states"] = static_cast<double>(a.num_states());
  st.counters["bits"] = stats.state_bits;
  st.counters["T_nodes"] = static_cast<double>(stats.transition_nodes);
  st.counters["Z_nodes"] = static_cast<double>(stats.winning_nodes);
  st.counters["peak_nodes"] = static_cast<double>(stats.peak_live_nodes);
  st.counters["outer"] = stats.outer_iterations;
  st.counters["cpre"] = stats.cpre_calls;
}

// The GR(1) game of the U variant of the phase chain (bench/chain_spec.py N
// --op U): the task's automaton as ltlc translates it (n states; state i keeps
// c_i on a self-loop or moves to i + 1 under o_i, those moves and the last
// state's loop accepting) and one monitor `G F o_i` per phase (one state, one
// justice set each), so the fixpoint has n − 1 assumption justice conditions
// and up to n layers: its CPre calls grow polynomially in n, not with 2^n.
void BM_Gr1Chain(benchmark::State& st) {
  const auto n = static_cast<unsigned>(st.range(0));
  auto d = std::make_shared<PropDict>();
  Automaton a(d);
  const std::string tag = "chain" + std::to_string(n) + "_";
  a.add_ap(d->intern(tag + "g", ApRole::Global));
  std::vector<bdd> o, c;
  for (unsigned i = 0; i < n; ++i) {
    a.add_ap(d->intern(tag + "c" + std::to_string(i), ApRole::Controller));
    c.push_back(d->literal(tag + "c" + std::to_string(i)));
    if (i + 1 < n) {
      a.add_ap(d->intern(tag + "o" + std::to_string(i), ApRole::Observation));
      o.push_back(d->literal(tag + "o" + std::to_string(i)));
    }
  }
  const bdd g = d->literal(tag + "g");
  a.new_states(n);
  a.set_initial(0);
  a.set_num_acc_sets(1);
  for (unsigned i = 0; i + 1 < n; ++i) {
    a.new_edge(i, i, g & c[i], 0u);
    a.new_edge(i, i + 1, g & o[i], 1u);
  }
  a.new_edge(n - 1, n - 1, g & c[n - 1], 1u);
  std::vector<Automaton> monitors;
  for (unsigned i = 0; i + 1 < n; ++i) {
    Automaton m(d);
    m.add_ap(*d->find(tag + "o" + std::to_string(i)));
    m.new_states(1);
    m.set_initial(0);
    m.set_num_acc_sets(1);
    m.name = "G F o" + std::to_string(i);
    m.new_edge(0, 0, o[i], 1u);
    m.new_edge(0, 0, !o[i], 0u);
    monitors.push_back(std::move(m));
  }
  std::vector<const Automaton*> ptrs;
  for (const Automaton& m : monitors) ptrs.push_back(&m);
  ltlc::synthesis::Gr1Stats stats;
  bool realizable = false;
  for (auto _ : st) {
    stats = {};
    auto nb = ltlc::synthesis::solve_gr1(a, ptrs, {.extract = false}, &stats);
    realizable = nb.status == ltlc::synthesis::Realizability::Realizable;
    benchmark::DoNotOptimize(nb.status);
  }
  if (!realizable) st.SkipWithError("the chain game should be realizable");
  st.counters["bits"] = stats.state_bits;
  st.counters["T_nodes"] = static_cast<double>(stats.transition_nodes);
  st.counters["Z_nodes"] = static_cast<double>(stats.winning_nodes);
  st.counters["peak_nodes"] = static_cast<double>(stats.peak_live_nodes);
  st.counters["outer"] = stats.outer_iterations;
  st.counters["cpre"] = stats.cpre_calls;
}

void BM_BuildDelta(benchmark::State& st) {
  Automaton a = generate(static_cast<std::size_t>(st.range(0)), true);
  auto nb = ltlc::synthesis::prune(a);
  std::size_t cells = 0;
  for (auto _ : st) {
    auto t = ltlc::synthesis::build_delta(nb);
    cells = t.cells.size();
    benchmark::DoNotOptimize(cells);
  }
  st.counters["kept"] = static_cast<double>(nb.automaton.num_states());
  st.counters["cells"] = static_cast<double>(cells);
  st.counters["ns/edge"] = benchmark::Counter(
      static_cast<double>(nb.automaton.num_edges()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Step(benchmark::State& st) {
  Automaton a = generate(10000, false);
  auto nb = ltlc::synthesis::prune(a);
  auto t = ltlc::synthesis::build_delta(nb);
  ltlc::synthesis::StateId s = 0;
  ltlc::synthesis::ControllerBits v = 0;
  std::uint32_t o = 0x5a;
  for (auto _ : st) {
    auto r = ltlc::synthesis::step(t, s, o, v);
    s = r.next;
    v = r.controllers;
    o = o * 1103515245u + 12345u;
    benchmark::DoNotOptimize(r);
  }
}

}  // namespace

BENCHMARK(BM_PrunePaper)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PrunePaper)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PruneGame)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gr1)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gr1Chain)
    ->Arg(4)
    ->Arg(8)
    ->Arg(16)
    ->Arg(20)
    ->Arg(24)
    ->Arg(28)
    ->Arg(32)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildDelta)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step);
BENCHMARK_MAIN();
