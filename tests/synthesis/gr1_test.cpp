// The GR(1) solver (synthesis/gr1.h) against a brute-force explicit solver
// on random games: a random task automaton (guards as explicit DNFs) and
// random deterministic assumption monitors given as explicit successor
// tables over the letters.  The brute force enumerates letters and product
// states and computes the textbook fixpoint
//   νZ. ∧_j μY. ∨_i νX. CPre((J^s_j ∧ Z') ∨ Y' ∨ (¬J^e_i ∧ X'))
// with X started from all states; it never touches a BDD quantifier.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <functional>
#include <map>
#include <random>
#include <set>

#include "synthesis/delta_table.h"
#include "synthesis/gr1.h"
#include "synthesis/nonblocking.h"
#include "tests/support/random_arena.h"
#include "tests/synthesis/test_util.h"

namespace ltlc::synthesis {
namespace {

using testing::eval_dnf;
using testing::random_automaton;
using testing::RandomAut;
using testing::valuation;

// A deterministic monitor as an explicit table: succ[state][letter] is the
// successor (or -1: the letter violates the assumption) and marks[state][letter]
// the justice sets of that move.  `aut` is the same monitor as an automaton.
struct Monitor {
  std::vector<std::vector<int>> succ;
  std::vector<std::vector<unsigned>> marks;
  unsigned nsets = 0;
  automata::Automaton aut;
};

std::uint32_t letter(std::uint32_t o, std::uint32_t c, std::size_t nobs) { return o | (c << nobs); }

Monitor random_monitor(std::mt19937& rng, const RandomAut& r) {
  const std::size_t nobs = r.obs.size(), nctrl = r.ctrl.size();
  const std::uint32_t nl = std::uint32_t{1} << (nobs + nctrl);
  Monitor m{{}, {}, static_cast<unsigned>(rng() % 2), automata::Automaton(r.aut.dict())};
  const unsigned n = 1 + rng() % 3;
  m.succ.assign(n, std::vector<int>(nl, -1));
  m.marks.assign(n, std::vector<unsigned>(nl, 0));
  for (unsigned s = 0; s < n; ++s)
    for (std::uint32_t l = 0; l < nl; ++l) {
      if (rng() % 8 == 0) continue;  // a violation
      m.succ[s][l] = static_cast<int>(rng() % n);
      m.marks[s][l] = m.nsets ? static_cast<unsigned>(rng() % 2) : 0u;
    }
  for (std::size_t p : r.props) m.aut.add_ap(p);
  m.aut.new_states(n);
  m.aut.set_initial(0);
  m.aut.set_num_acc_sets(m.nsets);
  m.aut.name = "monitor";
  auto& d = r.aut.props();
  for (unsigned s = 0; s < n; ++s) {
    std::map<std::pair<int, unsigned>, bdd> group;  // (dst, marks) -> letters
    for (std::uint32_t l = 0; l < nl; ++l) {
      if (m.succ[s][l] < 0) continue;
      bdd cube = bddtrue;
      for (std::size_t i = 0; i < nobs; ++i)
        cube &= ((l >> i) & 1u) ? d.literal(r.props[r.obs[i]]) : !d.literal(r.props[r.obs[i]]);
      for (std::size_t i = 0; i < nctrl; ++i)
        cube &= ((l >> (nobs + i)) & 1u) ? d.literal(r.props[r.ctrl[i]])
                                         : !d.literal(r.props[r.ctrl[i]]);
      auto [it, fresh] = group.emplace(std::make_pair(m.succ[s][l], m.marks[s][l]), bddfalse);
      it->second |= cube;
    }
    for (const auto& [k, g] : group) m.aut.new_edge(s, static_cast<StateId>(k.first), g, k.second);
  }
  return m;
}

// The game by explicit enumeration.
struct Brute {
  const RandomAut& r;
  const std::vector<Monitor>& ms;
  std::size_t nobs, nctrl;
  std::uint32_t nl;
  std::vector<std::vector<StateId>> tuples;  // all product states
  std::map<std::vector<StateId>, std::size_t> index;
  std::vector<bool> alive;  // the monitors' part can still meet the assumptions

  Brute(const RandomAut& ra, const std::vector<Monitor>& mons)
      : r(ra),
        ms(mons),
        nobs(ra.obs.size()),
        nctrl(ra.ctrl.size()),
        nl(std::uint32_t{1} << (nobs + nctrl)) {
    std::vector<StateId> t(1 + ms.size(), 0);
    std::function<void(std::size_t)> gen = [&](std::size_t k) {
      if (k == t.size()) {
        index[t] = tuples.size();
        tuples.push_back(t);
        return;
      }
      std::size_t n = k == 0 ? r.aut.num_states() : ms[k - 1].succ.size();
      for (StateId s = 0; s < n; ++s) {
        t[k] = s;
        gen(k + 1);
      }
    };
    gen(0);
    // Monitor part alive: greatest set with some letter into it.
    alive.assign(tuples.size(), true);
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t s = 0; s < tuples.size(); ++s) {
        if (!alive[s]) continue;
        bool some = false;
        for (std::uint32_t l = 0; l < nl && !some; ++l) {
          auto d = mon_next(tuples[s], l);
          if (d && alive[index.at(*d)]) some = true;
        }
        if (!some) {
          // the guarantee component does not matter: clear all with this monitor part
          for (std::size_t x = 0; x < tuples.size(); ++x)
            if (std::equal(tuples[x].begin() + 1, tuples[x].end(), tuples[s].begin() + 1))
              if (alive[x]) alive[x] = false;
          changed = true;
        }
      }
    }
  }

  // Monitors' successor tuple (guarantee component copied) or nullopt.
  std::optional<std::vector<StateId>> mon_next(const std::vector<StateId>& t,
                                               std::uint32_t l) const {
    std::vector<StateId> d = t;
    for (std::size_t k = 0; k < ms.size(); ++k) {
      int x = ms[k].succ[t[k + 1]][l];
      if (x < 0) return std::nullopt;
      d[k + 1] = static_cast<StateId>(x);
    }
    return d;
  }
  bool legal(const std::vector<StateId>& t, std::uint32_t l) const {
    auto d = mon_next(t, l);
    return d && alive[index.at(*d)];
  }
  std::uint64_t env_marks(const std::vector<StateId>& t, std::uint32_t l) const {
    std::uint64_t m = 0;
    std::size_t q = 0;
    for (std::size_t k = 0; k < ms.size(); ++k) {
      for (unsigned x = 0; x < ms[k].nsets; ++x)
        if ((ms[k].marks[t[k + 1]][l] >> x) & 1u) m |= std::uint64_t{1} << (q + x);
      q += ms[k].nsets;
    }
    return m;
  }
  std::size_t num_env_justice() const {
    std::size_t q = 0;
    for (const Monitor& m : ms) q += m.nsets;
    return q;
  }
  bool enabled(EdgeId e, std::uint32_t l) const {
    return eval_dnf(r.guard[e], valuation(r, l & ((1u << nobs) - 1), l >> nobs));
  }

  // CPre of an edge predicate ok(s, letter, guarantee edge, dst index).
  template <typename Ok>
  std::vector<bool> cpre(Ok ok) const {
    std::vector<bool> out(tuples.size(), false);
    for (std::size_t s = 0; s < tuples.size(); ++s) {
      if (!alive[s]) continue;
      const auto& t = tuples[s];
      bool all = true;
      for (std::uint32_t o = 0; o < (1u << nobs) && all; ++o) {
        bool any_legal = false, good = false;
        for (std::uint32_t c = 0; c < (1u << nctrl) && !good; ++c) {
          std::uint32_t l = letter(o, c, nobs);
          if (!legal(t, l)) continue;
          any_legal = true;
          auto mt = *mon_next(t, l);
          for (EdgeId e : r.aut.out(t[0])) {
            if (!enabled(e, l)) continue;
            std::vector<StateId> d = mt;
            d[0] = r.aut.edge(e).dst;
            if (ok(t, l, e, index.at(d))) {
              good = true;
              break;
            }
          }
        }
        if (any_legal && !good) all = false;
      }
      out[s] = all;
    }
    return out;
  }

  std::vector<bool> solve() const {
    const std::size_t n = tuples.size();
    const unsigned ng = r.aut.num_acc_sets();
    const std::size_t nj = std::max(1u, ng), ne = num_env_justice(),
                      m = std::max<std::size_t>(1, ne);
    std::vector<bool> z = alive;
    for (;;) {
      std::vector<bool> znew = z;
      for (std::size_t j = 0; j < nj; ++j) {
        std::vector<bool> y(n, false);
        for (;;) {
          std::vector<bool> ynew(n, false);
          for (std::size_t i = 0; i < m; ++i) {
            std::vector<bool> x(n, true);
            for (;;) {
              std::vector<bool> xn = cpre(
                  [&](const std::vector<StateId>& t, std::uint32_t l, EdgeId e, std::size_t d) {
                    bool js = ng == 0 || ((r.aut.edge(e).acc >> j) & 1u);
                    bool je = ne == 0 || ((env_marks(t, l) >> i) & 1u);
                    return (js && z[d]) || y[d] || (!je && x[d]);
                  });
              if (xn == x) break;
              x = xn;
            }
            for (std::size_t s = 0; s < n; ++s) ynew[s] = ynew[s] || x[s];
          }
          if (ynew == y) break;
          y = ynew;
        }
        for (std::size_t s = 0; s < n; ++s) znew[s] = znew[s] && y[s];
      }
      if (znew == z) return z;
      z = znew;
    }
  }
};

struct Game {
  RandomAut r;
  std::vector<Monitor> ms;
  std::vector<const automata::Automaton*> ptrs;
};

Game random_game(std::mt19937& rng) {
  Game g{random_automaton(rng, 4, 2, false), {}, {}};
  const unsigned nm = rng() % 3;
  for (unsigned k = 0; k < nm; ++k) g.ms.push_back(random_monitor(rng, g.r));
  for (const Monitor& m : g.ms) g.ptrs.push_back(&m.aut);
  return g;
}

TEST(Gr1, WinningRegionEqualsBruteForceOnRandomGames) {
  std::mt19937 rng(2006);
  int realizable = 0, unrealizable = 0, with_justice = 0;
  for (int iter = 0; iter < 2400; ++iter) {
    Game g = random_game(rng);
    Brute b(g.r, g.ms);
    std::vector<bool> w = b.solve();
    NonBlocking nb = prune(g.r.aut, {.mode = Mode::Game, .assumptions = g.ptrs});
    std::vector<StateId> init(1 + g.ms.size(), 0);
    const bool win0 = w[b.index.at(init)];
    ASSERT_EQ(nb.status == Realizability::Realizable, win0) << "iteration " << iter;
    (win0 ? realizable : unrealizable)++;
    if (b.num_env_justice() > 0) ++with_justice;
    // The kept states are the winning states reachable from the initial one
    // through edges into winning states (all winning states without monitors
    // and with at most one acceptance set).
    std::set<std::vector<StateId>> want;
    if (g.ms.empty() && g.r.aut.num_acc_sets() <= 1) {
      for (std::size_t s = 0; s < b.tuples.size(); ++s)
        if (w[s]) want.insert(b.tuples[s]);
    } else if (win0) {
      std::vector<std::vector<StateId>> stack{init};
      want.insert(init);
      while (!stack.empty()) {
        auto t = stack.back();
        stack.pop_back();
        for (std::uint32_t l = 0; l < b.nl; ++l) {
          if (!b.legal(t, l)) continue;
          for (EdgeId e : g.r.aut.out(t[0])) {
            if (!b.enabled(e, l)) continue;
            auto d = *b.mon_next(t, l);
            d[0] = g.r.aut.edge(e).dst;
            if (w[b.index.at(d)] && want.insert(d).second) stack.push_back(d);
          }
        }
      }
    }
    std::set<std::vector<StateId>> got;
    for (StateId s = 0; s < nb.automaton.num_states(); ++s) {
      std::vector<StateId> t{nb.original_state[s]};
      t.insert(t.end(), nb.monitor_state[s].begin(), nb.monitor_state[s].end());
      got.insert(t);
    }
    ASSERT_EQ(got, want) << "iteration " << iter;
  }
  EXPECT_GT(realizable, 300);
  EXPECT_GT(unrealizable, 300);
  EXPECT_GT(with_justice, 500);
}

// Whatever the environment plays within its assumptions, a Δ over the
// strategy's edges meets every acceptance set infinitely often unless the
// environment stops meeting one of its justice conditions: the closed loop
// over (state, current vector) has no cycle that carries every environment
// justice condition and misses an acceptance set of the task.  For both
// policies (any choice among strategy edges is winning).
TEST(Gr1, DeltaWinsAgainstEveryFairEnvironment) {
  std::mt19937 rng(7);
  int checked = 0;
  for (int iter = 0; iter < 600; ++iter) {
    Game g = random_game(rng);
    NonBlocking nb = prune(g.r.aut, {.mode = Mode::Game, .assumptions = g.ptrs});
    if (nb.status != Realizability::Realizable) continue;
    Brute b(g.r, g.ms);
    for (Policy pol : {Policy::FewestFirst, Policy::Sticky}) {
      DeltaTable t = build_delta(nb, {.policy = pol});
      const std::uint32_t nv = std::uint32_t{1} << b.nctrl;
      struct Arc {
        std::size_t to;
        automata::AccMarks g;
        std::uint64_t e;
      };
      std::map<std::pair<StateId, std::uint32_t>, std::size_t> node;
      std::vector<std::pair<StateId, std::uint32_t>> nodes;
      std::vector<std::vector<Arc>> arcs;
      std::vector<std::size_t> stack;
      auto get = [&](StateId s, std::uint32_t v) {
        auto [it, fresh] = node.emplace(std::make_pair(s, v), nodes.size());
        if (fresh) {
          nodes.emplace_back(s, v);
          arcs.emplace_back();
          stack.push_back(it->second);
        }
        return it->second;
      };
      for (StateId s0 : nb.automaton.initial_states()) get(s0, 0);
      while (!stack.empty()) {
        std::size_t u = stack.back();
        stack.pop_back();
        auto [s, v] = nodes[u];
        std::vector<StateId> tuple{nb.original_state[s]};
        tuple.insert(tuple.end(), nb.monitor_state[s].begin(), nb.monitor_state[s].end());
        for (std::uint32_t o = 0; o < (1u << b.nobs); ++o) {
          bool env_legal = false;
          for (std::uint32_t c = 0; c < nv; ++c)
            env_legal = env_legal || b.legal(tuple, letter(o, c, b.nobs));
          StepResult res = step(t, s, o, v);
          if (!env_legal) continue;  // the environment broke an assumption
          ASSERT_EQ(res.status, StepStatus::Ok) << "iteration " << iter << ": Δ blocks";
          const std::uint32_t l = letter(o, static_cast<std::uint32_t>(res.controllers), b.nobs);
          ASSERT_TRUE(b.legal(tuple, l)) << "Δ breaks an assumption itself";
          EdgeId oe = nb.original_edge[res.edge];
          ASSERT_TRUE(b.enabled(oe, l));
          std::size_t to = get(res.next, static_cast<std::uint32_t>(res.controllers));
          arcs[u].push_back({to, g.r.aut.edge(oe).acc, b.env_marks(tuple, l)});
        }
      }
      // A fair cycle missing set j: an SCC (of the arcs without j) whose
      // internal arcs carry every environment justice condition.
      const unsigned ng = g.r.aut.num_acc_sets();
      const std::size_t ne = b.num_env_justice();
      for (unsigned j = 0; j < ng; ++j) {
        const std::size_t n = nodes.size();
        std::vector<int> idx(n, -1), low(n, 0), comp(n, -1);
        std::vector<bool> on(n, false);
        std::vector<std::size_t> st;
        int counter = 0, ncomp = 0;
        std::function<void(std::size_t)> tarjan = [&](std::size_t u) {
          idx[u] = low[u] = counter++;
          st.push_back(u);
          on[u] = true;
          for (const Arc& a : arcs[u]) {
            if ((a.g >> j) & 1u) continue;
            if (idx[a.to] < 0) {
              tarjan(a.to);
              low[u] = std::min(low[u], low[a.to]);
            } else if (on[a.to]) {
              low[u] = std::min(low[u], idx[a.to]);
            }
          }
          if (low[u] == idx[u]) {
            for (;;) {
              std::size_t w = st.back();
              st.pop_back();
              on[w] = false;
              comp[w] = ncomp;
              if (w == u) break;
            }
            ++ncomp;
          }
        };
        for (std::size_t u = 0; u < n; ++u)
          if (idx[u] < 0) tarjan(u);
        std::vector<std::uint64_t> cover(static_cast<std::size_t>(ncomp), 0);
        std::vector<bool> cyc(static_cast<std::size_t>(ncomp), false);
        for (std::size_t u = 0; u < n; ++u)
          for (const Arc& a : arcs[u])
            if (!((a.g >> j) & 1u) && comp[a.to] == comp[u]) {
              cyc[static_cast<std::size_t>(comp[u])] = true;
              cover[static_cast<std::size_t>(comp[u])] |= a.e;
            }
        const std::uint64_t all = ne >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << ne) - 1;
        for (int c = 0; c < ncomp; ++c)
          ASSERT_FALSE(cyc[static_cast<std::size_t>(c)] &&
                       (cover[static_cast<std::size_t>(c)] & all) == all)
              << "iteration " << iter << ": a fair cycle of the closed loop misses acceptance set "
              << j;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

// During a minimum dwell Δ keeps the vector whenever it enables a strategy
// edge or an edge to a kept state of no worse rank, and never anything else.
TEST(Gr1, DwellKeepsTheVectorOnlyWithoutLosingGround) {
  std::mt19937 rng(13);
  int kept = 0, switched = 0;
  for (int iter = 0; iter < 400; ++iter) {
    Game g = random_game(rng);
    NonBlocking nb = prune(g.r.aut, {.mode = Mode::Game, .assumptions = g.ptrs});
    if (nb.status != Realizability::Realizable) continue;
    Brute b(g.r, g.ms);
    DeltaTable t = build_delta(nb, {.policy = default_policy(nb)});
    for (StateId s = 0; s < nb.automaton.num_states(); ++s) {
      std::vector<StateId> tuple{nb.original_state[s]};
      tuple.insert(tuple.end(), nb.monitor_state[s].begin(), nb.monitor_state[s].end());
      for (std::uint32_t o = 0; o < (1u << b.nobs); ++o)
        for (std::uint32_t v = 0; v < (1u << b.nctrl); ++v) {
          StepResult d = step_dwelling(t, s, o, v);
          StepResult n = step(t, s, o, v);
          ASSERT_EQ(d.status, n.status);
          if (d.status != StepStatus::Ok) continue;
          const std::uint32_t l = letter(o, static_cast<std::uint32_t>(d.controllers), b.nobs);
          ASSERT_TRUE(b.legal(tuple, l));
          ASSERT_TRUE(b.enabled(nb.original_edge[d.edge], l)) << "iteration " << iter;
          ASSERT_EQ(nb.automaton.edge(d.edge).src, s);
          const bool no_worse = nb.strategy_edge[d.edge] || nb.progress[d.edge] <= nb.state_rank[s];
          ASSERT_TRUE(no_worse) << "a dwell step loses ground";
          // Any edge the vector enables into a kept state of no worse rank keeps it.
          bool could_keep = false;
          for (EdgeId e : nb.automaton.out(s))
            if ((nb.strategy_edge[e] || nb.progress[e] <= nb.state_rank[s]) &&
                b.legal(tuple, letter(o, v, b.nobs)) &&
                b.enabled(nb.original_edge[e], letter(o, v, b.nobs))) {
              auto dst = *b.mon_next(tuple, letter(o, v, b.nobs));
              dst[0] = g.r.aut.edge(nb.original_edge[e]).dst;
              std::vector<StateId> kd{nb.original_state[nb.automaton.edge(e).dst]};
              kd.insert(kd.end(), nb.monitor_state[nb.automaton.edge(e).dst].begin(),
                        nb.monitor_state[nb.automaton.edge(e).dst].end());
              if (kd == dst) could_keep = true;
            }
          if (could_keep) {
            ASSERT_EQ(d.controllers, v) << "the dwell switches although it need not";
            ++kept;
          } else {
            ASSERT_EQ(d.controllers, n.controllers);
            ++switched;
          }
        }
    }
  }
  EXPECT_GT(kept, 200);
  EXPECT_GT(switched, 200);
}

// The counter-strategy of a losing task is a play the environment can force:
// every step legal, every answer enabled, the lasso closes, its cycle avoids
// the named acceptance set and meets every assumption's justice.
TEST(Gr1, CounterStrategiesAreFairLassosAvoidingAnAcceptanceSet) {
  std::mt19937 rng(11);
  int lassos = 0, blocks = 0;
  for (int iter = 0; iter < 800; ++iter) {
    Game g = random_game(rng);
    NonBlocking nb = prune(g.r.aut, {.mode = Mode::Game, .assumptions = g.ptrs});
    if (nb.status == Realizability::Realizable) continue;
    ASSERT_TRUE(nb.explanation) << iter;
    Brute b(g.r, g.ms);
    const Explanation& ex = *nb.explanation;
    std::vector<ForcingStep> play = ex.prefix;
    play.insert(play.end(), ex.cycle.begin(), ex.cycle.end());
    ASSERT_FALSE(play.empty());
    EXPECT_EQ(play.front().state, 0u);
    std::vector<std::uint64_t> cycle_marks;
    for (std::size_t k = 0; k < play.size(); ++k) {
      const ForcingStep& st = play[k];
      std::vector<StateId> t{st.state};
      t.insert(t.end(), st.monitors.begin(), st.monitors.end());
      ASSERT_EQ(t.size(), 1 + g.ms.size());
      bool env_legal = false;
      for (std::uint32_t c = 0; c < (1u << b.nctrl); ++c)
        env_legal =
            env_legal || b.legal(t, letter(static_cast<std::uint32_t>(st.observation), c, b.nobs));
      ASSERT_TRUE(env_legal) << "the environment breaks an assumption";
      if (!st.edge) {
        ASSERT_EQ(k + 1, play.size());
        for (std::uint32_t c = 0; c < (1u << b.nctrl); ++c) {
          std::uint32_t l = letter(static_cast<std::uint32_t>(st.observation), c, b.nobs);
          if (!b.legal(t, l)) continue;
          for (EdgeId e : g.r.aut.out(st.state)) ASSERT_FALSE(b.enabled(e, l));
        }
        ++blocks;
        continue;
      }
      const std::uint32_t l = letter(static_cast<std::uint32_t>(st.observation),
                                     static_cast<std::uint32_t>(st.controllers), b.nobs);
      ASSERT_TRUE(b.legal(t, l));
      ASSERT_EQ(g.r.aut.edge(*st.edge).src, st.state);
      ASSERT_TRUE(b.enabled(*st.edge, l));
      auto d = *b.mon_next(t, l);
      d[0] = g.r.aut.edge(*st.edge).dst;
      const ForcingStep& nx = k + 1 < play.size() ? play[k + 1] : ex.cycle.front();
      if (k + 1 < play.size() || !ex.cycle.empty()) {
        std::vector<StateId> nt{nx.state};
        nt.insert(nt.end(), nx.monitors.begin(), nx.monitors.end());
        ASSERT_EQ(d, nt) << "the play does not follow its edges";
      }
      if (k >= ex.prefix.size()) {
        ASSERT_TRUE(ex.avoided_set);
        if (g.r.aut.num_acc_sets() > 0) {
          ASSERT_FALSE((g.r.aut.edge(*st.edge).acc >> *ex.avoided_set) & 1u)
              << "the cycle visits the set it should avoid";
        }
        cycle_marks.push_back(b.env_marks(t, l));
      }
    }
    if (!ex.cycle.empty()) {
      ++lassos;
      std::uint64_t cover = 0;
      for (std::uint64_t m : cycle_marks) cover |= m;
      const std::size_t ne = b.num_env_justice();
      const std::uint64_t all = (std::uint64_t{1} << ne) - 1;
      ASSERT_EQ(cover & all, all) << "the environment's cycle is not fair";
      if (g.r.aut.num_acc_sets() == 0) FAIL() << "a safety task lost by a cycle";
    }
  }
  EXPECT_GT(lassos, 30);
  EXPECT_GT(blocks, 30);
}

// Assumptions the system could break itself do not help it: with
// G !(c & o) assumed (the environment never raises o while c is on), the
// task G F (c & o) stays unrealizable, because ltlc may not answer o with c.
TEST(Gr1, NoWinningByBreakingAnAssumption) {
  auto d = std::make_shared<automata::PropDict>();
  automata::Automaton task(d);
  const std::size_t o = d->intern("gr1_o", automata::ApRole::Observation);
  const std::size_t c = d->intern("gr1_c", automata::ApRole::Controller);
  task.add_ap(o);
  task.add_ap(c);
  task.new_state();
  task.set_initial(0);
  task.set_num_acc_sets(1);
  bdd bo = d->literal(o), bc = d->literal(c);
  task.new_edge(0, 0, bo & bc, 1);
  task.new_edge(0, 0, !(bo & bc), 0);
  automata::Automaton mon(d);
  mon.add_ap(o);
  mon.add_ap(c);
  mon.new_state();
  mon.set_initial(0);
  mon.name = "G !(o & c)";
  mon.new_edge(0, 0, !(bo & bc));
  NonBlocking nb = prune(task, {.mode = Mode::Game, .assumptions = {&mon}});
  EXPECT_EQ(nb.status, Realizability::MustRefine);
  // Without the assumption also unrealizable (the environment keeps o off);
  // with G F o assumed instead, realizable: answer o with c.
  automata::Automaton gfo(d);
  gfo.add_ap(o);
  gfo.new_state();
  gfo.set_initial(0);
  gfo.set_num_acc_sets(1);
  gfo.name = "G F o";
  gfo.new_edge(0, 0, bo, 1);
  gfo.new_edge(0, 0, !bo, 0);
  EXPECT_EQ(prune(task, {.mode = Mode::Game}).status, Realizability::MustRefine);
  NonBlocking fair = prune(task, {.mode = Mode::Game, .assumptions = {&gfo}});
  EXPECT_EQ(fair.status, Realizability::Realizable);
  // Two assumptions the system could make contradictory (c now forces both
  // o and !o next): it may not play c, so G F c is lost.
  automata::Automaton t2(d);
  t2.add_ap(c);
  t2.new_state();
  t2.set_initial(0);
  t2.set_num_acc_sets(1);
  t2.new_edge(0, 0, bc, 1);
  t2.new_edge(0, 0, !bc, 0);
  auto next_is = [&](bool value) {  // G (c -> X o) or G (c -> X !o)
    automata::Automaton m(d);
    m.add_ap(o);
    m.add_ap(c);
    m.new_states(2);
    m.set_initial(0);
    bdd want = value ? bo : !bo;
    m.new_edge(0, 0, !bc);
    m.new_edge(0, 1, bc);
    m.new_edge(1, 0, want & !bc);
    m.new_edge(1, 1, want & bc);
    return m;
  };
  automata::Automaton m1 = next_is(true), m2 = next_is(false);
  EXPECT_EQ(prune(t2, {.mode = Mode::Game}).status, Realizability::Realizable);
  EXPECT_EQ(prune(t2, {.mode = Mode::Game, .assumptions = {&m1, &m2}}).status,
            Realizability::MustRefine);
}

}  // namespace
}  // namespace ltlc::synthesis

namespace ltlc::synthesis {
namespace {

// prune's explicit path for safety games (Note [explicit safety game] in
// synthesis/nonblocking.cpp) against the symbolic solver, field by field, on random
// safety automata: wherever the explicit path answers, it answers what solve_gr1 does.
TEST(Gr1, ExplicitSafetyGameEqualsSymbolic) {
  std::mt19937 rng(1717);
  int compared = 0;
  for (int iter = 0; iter < 400; ++iter) {
    testing::RandomAut r = testing::random_automaton(rng, 6, 0);
    const NonBlocking e = prune(r.aut, {.mode = Mode::Game});
    const NonBlocking g = solve_gr1(r.aut, {});
    ASSERT_EQ(e.mode, g.mode);
    ASSERT_EQ(e.status, g.status) << "iteration " << iter;
    ASSERT_EQ(e.kept, g.kept) << "iteration " << iter;
    ASSERT_EQ(e.original_state, g.original_state) << "iteration " << iter;
    ASSERT_EQ(e.level, g.level) << "iteration " << iter;
    ASSERT_EQ(e.monitor_state, g.monitor_state) << "iteration " << iter;
    ASSERT_EQ(e.state_rank, g.state_rank) << "iteration " << iter;
    ASSERT_EQ(e.original_edge, g.original_edge) << "iteration " << iter;
    ASSERT_EQ(e.strategy_edge, g.strategy_edge) << "iteration " << iter;
    ASSERT_EQ(e.progress, g.progress) << "iteration " << iter;
    ASSERT_EQ(e.removed.size(), g.removed.size()) << "iteration " << iter;
    ASSERT_EQ(e.automaton.num_states(), g.automaton.num_states());
    ASSERT_EQ(e.automaton.num_edges(), g.automaton.num_edges());
    ASSERT_EQ(e.automaton.initial_states(), g.automaton.initial_states());
    for (automata::EdgeId k = 0; k < e.automaton.num_edges(); ++k) {
      ASSERT_EQ(e.automaton.edge(k).src, g.automaton.edge(k).src);
      ASSERT_EQ(e.automaton.edge(k).dst, g.automaton.edge(k).dst);
      ASSERT_TRUE(e.automaton.edge(k).cond == g.automaton.edge(k).cond);
    }
    ASSERT_EQ(e.automaton.state_names, g.automaton.state_names);
    const DeltaTable te = build_delta(e), tg = build_delta(g);
    ASSERT_EQ(te.num_states(), tg.num_states());
    if (e.status == Realizability::Realizable) ++compared;
  }
  EXPECT_GT(compared, 50);
}

}  // namespace
}  // namespace ltlc::synthesis

namespace ltlc::synthesis {
namespace {

// A random arena (tests/support/random_arena.h) with a pool of 64 guards and no blocking
// states, its propositions tagged per call so that each arena gets fresh BuDDy variables.
automata::Automaton random_arena(std::size_t n, std::uint32_t seed) {
  static int counter = 0;
  return test::random_arena(n, {.seed = seed,
                                .guard_pool = 64,
                                .blocking_one_in = 0,
                                .acceptance = true,
                                .tag = "arena" + std::to_string(counter++) + "_"});
}

// A bound on the BDD of the arena's transition relation when the state bits
// (current and next interleaved, B of each) branch before every proposition:
// at the levels of bit k there are at most as many distinct subfunctions as
// edges (each is fixed by the k-bit prefixes of an edge's source and
// target), so the state levels hold at most 2·B·E nodes; below them, with
// source and target fixed, the rest is the disjunction of the guards of the
// edges between the two, with the global predicate true.  With the
// propositions above the state bits instead, the relation branches on every
// letter first and has millions of nodes at 10^3 states (docs/benchmarks.md,
// "The GR(1) solver").
std::size_t relation_bound(const automata::Automaton& a, unsigned bits) {
  const bdd global = a.props().varset(automata::ApRole::Global);
  std::map<std::pair<StateId, StateId>, bdd> between;
  for (const automata::Edge& e : a.edges()) {
    auto [it, fresh] = between.try_emplace({e.src, e.dst}, bddfalse);
    (void)fresh;
    it->second |= bdd_restrict(e.cond, global);
  }
  std::size_t guards = 0;
  for (const auto& [key, g] : between) guards += static_cast<std::size_t>(bdd_nodecount(g));
  return 2 * std::size_t{bits} * a.num_edges() + guards;
}

// The BDD variable order of the state bits does not depend on whether the
// arena's propositions were created before or after the first solve of the
// process (Note [state variables] in synthesis/gr1.cpp): the first arena's
// propositions exist before its solve, the second's are created after two
// solves, and both relations have the same size, within the hand bound.
TEST(Gr1, TransitionRelationSizeDoesNotDependOnCreationOrder) {
  constexpr std::size_t kStates = 128;
  automata::Automaton first = random_arena(kStates, 12);
  Gr1Stats s1;
  const NonBlocking nb1 = solve_gr1(first, {}, {.extract = false}, &s1);
  automata::Automaton second = random_arena(kStates, 12);
  Gr1Stats s2;
  const NonBlocking nb2 = solve_gr1(second, {}, {.extract = false}, &s2);
  EXPECT_EQ(s1.state_bits, 7u);
  EXPECT_EQ(s1.transition_nodes, s2.transition_nodes);
  EXPECT_EQ(s1.winning_nodes, s2.winning_nodes);
  EXPECT_EQ(s1.cpre_calls, s2.cpre_calls);
  EXPECT_EQ(nb1.status, nb2.status);
  EXPECT_LE(s1.transition_nodes, relation_bound(first, s1.state_bits));
  EXPECT_LE(s2.transition_nodes, relation_bound(second, s2.state_bits));
  // With a liveness assumption monitor (G F o0: one state, no state bits).
  automata::Automaton third = random_arena(kStates, 12);
  automata::Automaton gf(third.dict());
  const std::size_t o0 = third.aps()[1];  // g, o0, c0, ...
  gf.add_ap(o0);
  gf.new_states(1);
  gf.set_initial(0);
  gf.set_num_acc_sets(1);
  gf.new_edge(0, 0, third.props().literal(o0), 1u);
  gf.new_edge(0, 0, !third.props().literal(o0), 0u);
  const automata::Automaton* mons[] = {&gf};
  Gr1Stats s3;
  solve_gr1(third, mons, {.extract = false}, &s3);
  EXPECT_EQ(s3.transition_nodes, s1.transition_nodes);
  EXPECT_EQ(s3.assumption_justice, 1u);
}

}  // namespace
}  // namespace ltlc::synthesis

namespace ltlc::synthesis {
namespace {

// The U phase chain (bench/chain_spec.py N --op U): state i keeps c_i or moves
// on under o_i, with one monitor `G F o_i` per phase.  Note [merged monitor
// edges] in synthesis/gr1.cpp: the kept automaton has at most twice the
// task's edges (it had 2^(n-1) per task edge when every combination of the
// monitors' o_i / !o_i edges was a product edge of its own), and Δ reads at
// most the two observations of a state's own edges.
TEST(Gr1, MonitorEdgesAreJoinedPerJusticeCondition) {
  constexpr unsigned n = 14;
  auto d = std::make_shared<automata::PropDict>();
  automata::Automaton task(d);
  task.add_ap(d->intern("uchain_g", automata::ApRole::Global));
  std::vector<bdd> o, c;
  for (unsigned i = 0; i < n; ++i) {
    const std::string ci = "uchain_c" + std::to_string(i), oi = "uchain_o" + std::to_string(i);
    task.add_ap(d->intern(ci, automata::ApRole::Controller));
    c.push_back(d->literal(ci));
    if (i + 1 < n) {
      task.add_ap(d->intern(oi, automata::ApRole::Observation));
      o.push_back(d->literal(oi));
    }
  }
  const bdd g = d->literal("uchain_g");
  task.new_states(n);
  task.set_initial(0);
  task.set_num_acc_sets(1);
  for (unsigned i = 0; i + 1 < n; ++i) {
    task.new_edge(i, i, g & c[i], 0u);
    task.new_edge(i, i + 1, g & o[i], 1u);
  }
  task.new_edge(n - 1, n - 1, g & c[n - 1], 1u);
  std::vector<automata::Automaton> mons;
  for (unsigned i = 0; i + 1 < n; ++i) {
    automata::Automaton m(d);
    m.add_ap(*d->find("uchain_o" + std::to_string(i)));
    m.new_states(1);
    m.set_initial(0);
    m.set_num_acc_sets(1);
    m.new_edge(0, 0, o[i], 1u);
    m.new_edge(0, 0, !o[i], 0u);
    mons.push_back(std::move(m));
  }
  std::vector<const automata::Automaton*> ptrs;
  for (const automata::Automaton& m : mons) ptrs.push_back(&m);
  const NonBlocking nb = solve_gr1(task, ptrs);
  ASSERT_EQ(nb.status, Realizability::Realizable);
  EXPECT_EQ(nb.automaton.num_states(), n);
  EXPECT_LE(nb.automaton.num_edges(), 2 * task.num_edges());
  // Without the assumptions the environment never moves on: must refine.
  EXPECT_EQ(solve_gr1(task, {}).status, Realizability::MustRefine);
  const DeltaTable t = build_delta(nb);
  for (StateId s = 0; s < t.num_states(); ++s)
    EXPECT_LE(runtime::popcount(t.rows[s].reads), 2u) << "state " << s;
}

}  // namespace
}  // namespace ltlc::synthesis
