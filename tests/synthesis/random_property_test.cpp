// Second opinions on random automata: every check below evaluates guards as
// explicit DNFs over enumerated valuations, never through BDD quantification.
#include <gtest/gtest.h>

#include <bit>
#include <functional>
#include <map>
#include <random>
#include <set>

#include "synthesis/delta_table.h"
#include "synthesis/nonblocking.h"
#include "tests/synthesis/test_util.h"

namespace ltlc::synthesis {
namespace {

using testing::eval_dnf;
using testing::RandomAut;
using testing::random_automaton;
using testing::valuation;

std::uint32_t nvals(std::size_t n) { return std::uint32_t{1} << n; }

bool enabled(const RandomAut& r, EdgeId e, std::uint32_t o, std::uint32_t c) {
  return eval_dnf(r.guard[e], valuation(r, o, c));
}

bool satisfiable(const RandomAut& r, EdgeId e) {
  for (std::uint32_t o = 0; o < nvals(r.obs.size()); ++o)
    for (std::uint32_t c = 0; c < nvals(r.ctrl.size()); ++c)
      if (enabled(r, e, o, c)) return true;
  return false;
}

// Paper mode by explicit enumeration: alternate "reach an accepting SCC"
// (transitive closure) and "∀O ∃C some edge into the set" until stable.
std::vector<bool> brute_paper(const RandomAut& r) {
  const auto& a = r.aut;
  std::size_t n = a.num_states();
  std::vector<bool> usable(a.num_edges());
  for (EdgeId e = 0; e < a.num_edges(); ++e) usable[e] = satisfiable(r, e);
  std::vector<bool> alive(n, true);
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::vector<bool>> R(n, std::vector<bool>(n, false));
    for (std::size_t s = 0; s < n; ++s) R[s][s] = alive[s];
    for (EdgeId e = 0; e < a.num_edges(); ++e) {
      const auto& ed = a.edge(e);
      if (usable[e] && alive[ed.src] && alive[ed.dst]) R[ed.src][ed.dst] = true;
    }
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
          if (R[i][k] && R[k][j]) R[i][j] = true;
    std::vector<bool> good(n, false);
    for (std::size_t t = 0; t < n; ++t) {
      if (!alive[t]) continue;
      automata::AccMarks m = 0;
      bool cyc = false;
      for (EdgeId e = 0; e < a.num_edges(); ++e) {
        const auto& ed = a.edge(e);
        if (!usable[e] || !alive[ed.src] || !alive[ed.dst]) continue;
        if (R[t][ed.src] && R[ed.src][t] && R[t][ed.dst] && R[ed.dst][t]) {
          cyc = true;
          m |= ed.acc;
        }
      }
      good[t] = cyc && (m & a.all_acc()) == a.all_acc();
    }
    for (std::size_t s = 0; s < n; ++s) {
      if (!alive[s]) continue;
      bool reach = false;
      for (std::size_t t = 0; t < n; ++t) reach = reach || (R[s][t] && good[t]);
      if (!reach) {
        alive[s] = false;
        changed = true;
      }
    }
    for (std::size_t s = 0; s < n; ++s) {
      if (!alive[s]) continue;
      for (std::uint32_t o = 0; o < nvals(r.obs.size()) && alive[s]; ++o) {
        bool some = false;
        for (std::uint32_t c = 0; c < nvals(r.ctrl.size()) && !some; ++c)
          for (EdgeId e : a.out(static_cast<StateId>(s)))
            if (alive[a.edge(e).dst] && enabled(r, e, o, c)) some = true;
        if (!some) {
          alive[s] = false;
          changed = true;
        }
      }
    }
  }
  return alive;
}

// Generalized Büchi game by explicit enumeration:
// νZ. ∩_i μY. ∀O ∃C ∃e: (i ∈ acc(e) ∧ Z(dst)) ∨ Y(dst).
std::vector<bool> brute_game(const RandomAut& r) {
  const auto& a = r.aut;
  std::size_t n = a.num_states();
  unsigned nsets = std::max(1u, a.num_acc_sets());
  auto in_set = [&](EdgeId e, unsigned i) {
    return a.num_acc_sets() == 0 || (a.edge(e).acc >> i & 1u);
  };
  std::vector<bool> z(n, true);
  for (;;) {
    std::vector<bool> nz(n, true);
    for (unsigned i = 0; i < nsets; ++i) {
      std::vector<bool> y(n, false);
      for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t s = 0; s < n; ++s) {
          if (y[s]) continue;
          bool all_o = true;
          for (std::uint32_t o = 0; o < nvals(r.obs.size()) && all_o; ++o) {
            bool some = false;
            for (std::uint32_t c = 0; c < nvals(r.ctrl.size()) && !some; ++c)
              for (EdgeId e : a.out(static_cast<StateId>(s))) {
                StateId d = a.edge(e).dst;
                if (((in_set(e, i) && z[d]) || y[d]) && enabled(r, e, o, c)) some = true;
              }
            all_o = some;
          }
          if (all_o) {
            y[s] = true;
            changed = true;
          }
        }
      }
      for (std::size_t s = 0; s < n; ++s) nz[s] = nz[s] && y[s];
    }
    if (nz == z) return z;
    z = nz;
  }
}

// The input edge behind each edge of nb.automaton (restrict_states keeps the
// edges between kept states in source order).
std::vector<EdgeId> kept_edge_origin(const automata::Automaton& in, const NonBlocking& nb) {
  std::vector<EdgeId> res;
  for (StateId s = 0; s < nb.automaton.num_states(); ++s)
    for (EdgeId e : in.out(nb.original_state[s]))
      if (nb.kept[in.edge(e).dst]) res.push_back(e);
  return res;
}

TEST(RandomProperty, PaperPruningEqualsBruteForce) {
  std::mt19937 rng(12345);
  for (int iter = 0; iter < 400; ++iter) {
    RandomAut r = random_automaton(rng, 7, 2);
    NonBlocking nb = prune(r.aut);
    std::vector<bool> want = brute_paper(r);
    ASSERT_EQ(nb.kept, want) << "iteration " << iter;
    bool init_kept = want[0];
    EXPECT_EQ(nb.status == Realizability::Realizable, init_kept);
  }
}

TEST(RandomProperty, DeltaEntriesAreMinimalAndKeepCurrentVector) {
  std::mt19937 rng(777);
  int checked = 0;
  for (int iter = 0; iter < 300; ++iter) {
    RandomAut r = random_automaton(rng, 6, 2);
    NonBlocking nb = prune(r.aut);
    std::vector<EdgeId> origin = kept_edge_origin(r.aut, nb);
    DeltaTable t = build_delta(nb);
    for (StateId s = 0; s < nb.automaton.num_states(); ++s) {
      StateId os = nb.original_state[s];
      for (std::uint32_t o = 0; o < nvals(r.obs.size()); ++o) {
        // Brute force: the vectors enabling some edge into K, and the minimum popcount.
        std::vector<bool> enables(nvals(r.ctrl.size()), false);
        int min_pop = 99;
        for (std::uint32_t c = 0; c < nvals(r.ctrl.size()); ++c)
          for (EdgeId e : r.aut.out(os))
            if (nb.kept[r.aut.edge(e).dst] && enabled(r, e, o, c)) {
              enables[c] = true;
              min_pop = std::min(min_pop, std::popcount(c));
            }
        ASSERT_LT(min_pop, 99) << "a kept state blocks";
        for (std::uint32_t cur = 0; cur < nvals(r.ctrl.size()); ++cur) {
          StepResult res = step(t, s, o, cur);
          ASSERT_EQ(res.status, StepStatus::Ok);
          EdgeId oe = origin[res.edge];
          ASSERT_EQ(r.aut.edge(oe).src, os);
          ASSERT_EQ(nb.original_state[res.next], r.aut.edge(oe).dst);
          ASSERT_TRUE(enabled(r, oe, o, static_cast<std::uint32_t>(res.controllers)))
              << "Δ entry does not enable its edge";
          ASSERT_EQ(std::popcount(static_cast<std::uint32_t>(res.controllers)), min_pop)
              << "more controllers than needed";
          if (enables[cur] && std::popcount(cur) == min_pop) {
            ASSERT_EQ(res.controllers, cur) << "l_active rule: the current vector must be kept";
          }
          // Free controllers are jointly free: every assignment keeps the edge enabled.
          for (std::uint32_t f = static_cast<std::uint32_t>(res.free);;
               f = (f - 1) & static_cast<std::uint32_t>(res.free)) {
            ASSERT_TRUE(enabled(r, oe, o, static_cast<std::uint32_t>(res.controllers) ^ f));
            if (f == 0) break;
          }
          ASSERT_EQ(res.controllers & res.free, 0u) << "free controllers are applied as off";
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(RandomProperty, StickyKeepsAnyEnablingVector) {
  std::mt19937 rng(4242);
  for (int iter = 0; iter < 200; ++iter) {
    RandomAut r = random_automaton(rng, 5, 1);
    NonBlocking nb = prune(r.aut);
    std::vector<EdgeId> origin = kept_edge_origin(r.aut, nb);
    DeltaTable t = build_delta(nb, {.policy = Policy::Sticky});
    for (StateId s = 0; s < nb.automaton.num_states(); ++s)
      for (std::uint32_t o = 0; o < nvals(r.obs.size()); ++o)
        for (std::uint32_t cur = 0; cur < nvals(r.ctrl.size()); ++cur) {
          bool cur_ok = false;
          for (EdgeId e : r.aut.out(nb.original_state[s]))
            cur_ok = cur_ok || (nb.kept[r.aut.edge(e).dst] && enabled(r, e, o, cur));
          StepResult res = step(t, s, o, cur);
          ASSERT_EQ(res.status, StepStatus::Ok);
          ASSERT_TRUE(enabled(r, origin[res.edge], o, static_cast<std::uint32_t>(res.controllers)));
          if (cur_ok) {
            ASSERT_EQ(res.controllers, cur);
          }
        }
  }
}

TEST(RandomProperty, GameWinningRegionEqualsBruteForce) {
  std::mt19937 rng(99);
  for (int iter = 0; iter < 300; ++iter) {
    RandomAut r = random_automaton(rng, 6, 3);
    for (StateId s = 1; s < r.aut.num_states(); ++s) r.aut.add_initial(s);
    NonBlocking nb = prune(r.aut, {.mode = Mode::Game});
    ASSERT_EQ(nb.kept, brute_game(r)) << "iteration " << iter << ", " << r.aut.num_acc_sets()
                                      << " acceptance sets";
  }
}

TEST(RandomProperty, SafetyModesAgree) {
  std::mt19937 rng(2024);
  int n = 0;
  while (n < 200) {
    RandomAut r = random_automaton(rng, 7, 0);
    ++n;
    NonBlocking p = prune(r.aut);
    NonBlocking g = prune(r.aut, {.mode = Mode::Game});
    ASSERT_EQ(p.kept, g.kept);
    ASSERT_EQ(p.status, g.status);
    DeltaTable tp = build_delta(p), tg = build_delta(g);
    ASSERT_EQ(tp.num_states(), tg.num_states());
    for (StateId s = 0; s < tp.num_states(); ++s)
      for (std::uint32_t o = 0; o < nvals(r.obs.size()); ++o)
        ASSERT_EQ(step(tp, s, o, 0).controllers, step(tg, s, o, 0).controllers);
  }
}

// The game-mode Δ guarantees acceptance: in the closed loop over
// (state, current vector), no cycle avoids accepting edges, whatever the
// environment plays.
TEST(RandomProperty, GameDeltaGuaranteesAcceptance) {
  std::mt19937 rng(31337);
  int nontrivial = 0;
  for (int iter = 0; iter < 300; ++iter) {
    RandomAut r = random_automaton(rng, 5, 2);
    NonBlocking nb = prune(r.aut, {.mode = Mode::Game});
    if (nb.automaton.num_states() == 0) continue;
    DeltaTable t = build_delta(nb);
    const auto& a = nb.automaton;
    std::uint32_t nv = nvals(r.ctrl.size());
    auto id = [&](StateId s, std::uint32_t v) { return s * nv + v; };
    std::size_t nn = a.num_states() * nv;
    std::vector<std::vector<std::size_t>> succ(nn);  // non-accepting transitions only
    for (StateId s = 0; s < a.num_states(); ++s)
      for (std::uint32_t v = 0; v < nv; ++v)
        for (std::uint32_t o = 0; o < nvals(r.obs.size()); ++o) {
          StepResult res = step(t, s, o, v);
          ASSERT_EQ(res.status, StepStatus::Ok);
          bool acc = a.num_acc_sets() == 0 || (a.edge(res.edge).acc & 1u);
          if (!acc)
            succ[id(s, v)].push_back(id(res.next, static_cast<std::uint32_t>(res.controllers)));
        }
    if (a.num_acc_sets() > 0) ++nontrivial;
    // Cycle detection (colouring DFS).
    std::vector<int> color(nn, 0);
    std::function<bool(std::size_t)> has_cycle = [&](std::size_t u) {
      color[u] = 1;
      for (std::size_t w : succ[u]) {
        if (color[w] == 1) return true;
        if (color[w] == 0 && has_cycle(w)) return true;
      }
      color[u] = 2;
      return false;
    };
    for (std::size_t u = 0; u < nn; ++u)
      ASSERT_FALSE(color[u] == 0 && has_cycle(u)) << "iteration " << iter;
  }
  EXPECT_GT(nontrivial, 20);
}

// Explanations are consistent: each step's answer enables its edge, a final
// block really blocks, and a game lasso's cycle closes without acceptance.
TEST(RandomProperty, ExplanationsAreConsistent) {
  std::mt19937 rng(5);
  int paper_seen = 0, game_seen = 0;
  for (int iter = 0; iter < 400; ++iter) {
    RandomAut r = random_automaton(rng, 6, 2);
    for (Mode m : {Mode::Paper, Mode::Game}) {
      NonBlocking nb = prune(r.aut, {.mode = m});
      if (nb.status == Realizability::Realizable) continue;
      ASSERT_TRUE(nb.explanation);
      const Explanation& ex = *nb.explanation;
      (m == Mode::Paper ? paper_seen : game_seen)++;
      std::vector<ForcingStep> play = ex.prefix;
      play.insert(play.end(), ex.cycle.begin(), ex.cycle.end());
      for (std::size_t k = 0; k < play.size(); ++k) {
        const ForcingStep& st = play[k];
        if (st.edge) {
          ASSERT_EQ(r.aut.edge(*st.edge).src, st.state);
          ASSERT_TRUE(enabled(r, *st.edge, static_cast<std::uint32_t>(st.observation),
                              static_cast<std::uint32_t>(st.controllers)));
          if (k + 1 < play.size()) {
            ASSERT_EQ(play[k + 1].state, r.aut.edge(*st.edge).dst);
          }
        } else {
          ASSERT_EQ(k + 1, play.size());
          for (std::uint32_t c = 0; c < nvals(r.ctrl.size()); ++c)
            for (EdgeId e : r.aut.out(st.state)) {
              ASSERT_FALSE(enabled(r, e, static_cast<std::uint32_t>(st.observation), c));
            }
        }
      }
      if (m == Mode::Paper && !play.empty()) {
        EXPECT_EQ(play.size(), ex.forcing_depth);
      }
      if (!ex.cycle.empty()) {
        unsigned n = r.aut.num_acc_sets();
        ASSERT_GT(n, 0u);
        for (const ForcingStep& st : ex.cycle) {
          automata::AccMarks acc = r.aut.edge(*st.edge).acc;
          unsigned j = n >= 2 ? st.level : 0;
          while (j < n && (acc >> j & 1u)) ++j;
          ASSERT_LT(j, n) << "the counter-strategy's cycle accepts";
        }
        const ForcingStep& last = ex.cycle.back();
        ASSERT_EQ(r.aut.edge(*last.edge).dst, ex.cycle.front().state);
      }
    }
  }
  EXPECT_GT(paper_seen, 20);
  EXPECT_GT(game_seen, 20);
}

}  // namespace
}  // namespace ltlc::synthesis
