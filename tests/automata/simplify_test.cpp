// Unit tests of the simplifications, determinization and degeneralization on
// hand-built automata with known results.
#include "automata/simplify.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include "automata/degeneralize.h"
#include "automata/determinize.h"
#include "automata/emptiness.h"
#include "automata/translate.h"
#include "frontend/diagnostic.h"
#include "frontend/formula_print.h"
#include "random_ltl.h"

namespace ltlc::automata {

// The relation behind reduce_direct_simulation and reduce_backward_simulation
// (simplify.cpp): sim[s][t] iff t simulates s (backward: s <= t); nullopt over its budget.
std::optional<std::vector<std::vector<char>>> greatest_simulation(const Automaton& aut,
                                                                  bool backward);

namespace {

struct Fixture {
  std::shared_ptr<PropDict> dict = std::make_shared<PropDict>();
  bdd a, b;
  Fixture() {
    a = dict->literal("a");
    b = dict->literal("b");
  }
  Automaton make(std::size_t states, unsigned sets) {
    Automaton aut(dict);
    aut.add_ap("a");
    aut.add_ap("b");
    aut.new_states(states);
    aut.set_initial(0);
    aut.set_num_acc_sets(sets);
    return aut;
  }
};

TEST(Prune, RemovesStatesThatCannotReachAcceptingCycles) {
  Fixture fx;
  Automaton aut = fx.make(4, 1);
  aut.new_edge(0, 1, fx.a);  // 1: dead end
  aut.new_edge(0, 2, fx.b);  // 2: rejecting loop only
  aut.new_edge(2, 2, bddtrue);
  aut.new_edge(0, 3, !fx.a);  // 3: accepting loop
  aut.new_edge(3, 3, fx.a, 1);
  aut.new_edge(3, 3, !fx.a, 0);
  Automaton p = prune(aut);
  EXPECT_EQ(p.num_states(), 2u);
  EXPECT_EQ(p.num_acc_sets(), 1u);
  // The edge 0 -> 3 is between SCCs: its marks are cleared.
  EXPECT_EQ(p.edge(p.out(0)[0]).acc, 0u);
}

TEST(Prune, EmptyLanguageGivesOneStateWithoutEdges) {
  Fixture fx;
  Automaton aut = fx.make(2, 1);
  aut.new_edge(0, 1, fx.a, 1);
  aut.new_edge(1, 1, fx.a);
  Automaton p = prune(aut);
  EXPECT_EQ(p.num_states(), 1u);
  EXPECT_EQ(p.num_edges(), 0u);
  EXPECT_TRUE(is_empty(p));
}

TEST(Prune, DropsUselessAndDuplicateSets) {
  Fixture fx;
  Automaton aut = fx.make(1, 3);
  // Set 0 on every edge (useless), sets 1 and 2 identical (duplicate).
  aut.new_edge(0, 0, fx.a, 0b111);
  aut.new_edge(0, 0, !fx.a, 0b001);
  Automaton p = prune(aut);
  EXPECT_EQ(p.num_acc_sets(), 1u);
  // No rejecting SCC and the only set is on every edge: 0 sets would
  // accept !a forever, so one set must stay.
  EXPECT_TRUE(accepts_lasso(p, ltl::Lasso{{"a"}, {}, {{true}}}));
  EXPECT_FALSE(accepts_lasso(p, ltl::Lasso{{"a"}, {}, {{false}}}));
  // With all cycles accepting, every set goes.
  Automaton all = fx.make(1, 2);
  all.new_edge(0, 0, bddtrue, 0b11);
  EXPECT_EQ(prune(all).num_acc_sets(), 0u);
}

// Note [implied sets in an SCC]: set 0's edges all carry set 1, so set 1
// can go everywhere in the SCC, and then away.
TEST(Prune, SetImpliedByAnotherInItsSccGoes) {
  Fixture fx;
  Automaton aut = fx.make(1, 2);
  aut.new_edge(0, 0, fx.a & fx.b, 0b11);
  aut.new_edge(0, 0, fx.a & !fx.b, 0b10);
  aut.new_edge(0, 0, !fx.a, 0b00);
  Automaton p = prune(aut);
  EXPECT_EQ(p.num_acc_sets(), 1u);
  // The language: infinitely many a & b (hand-derived from the marks).
  EXPECT_TRUE(accepts_lasso(p, ltl::Lasso{{"a", "b"}, {}, {{true, true}}}));
  EXPECT_TRUE(accepts_lasso(p, ltl::Lasso{{"a", "b"}, {}, {{true, true}, {false, false}}}));
  EXPECT_FALSE(accepts_lasso(p, ltl::Lasso{{"a", "b"}, {}, {{true, false}}}));
  EXPECT_FALSE(accepts_lasso(p, ltl::Lasso{{"a", "b"}, {}, {{true, false}, {false, true}}}));
  // Two sets on the same edges imply each other: only one may go.
  Automaton twins = fx.make(1, 2);
  twins.new_edge(0, 0, fx.a, 0b11);
  twins.new_edge(0, 0, !fx.a, 0b00);
  Automaton q = prune(twins);
  EXPECT_EQ(q.num_acc_sets(), 1u);
  EXPECT_TRUE(accepts_lasso(q, ltl::Lasso{{"a"}, {}, {{true}}}));
  EXPECT_FALSE(accepts_lasso(q, ltl::Lasso{{"a"}, {}, {{false}}}));
}

// Note [sets renamed per SCC]: each SCC needs one set, a different one:
// renamed, both use set 0 and set 1 goes.
TEST(Prune, SetsAreRenamedPerScc) {
  Fixture fx;
  Automaton aut = fx.make(3, 2);
  aut.new_edge(0, 1, fx.a);
  aut.new_edge(0, 2, !fx.a);
  // SCC {1}: set 1 everywhere, set 0 on a & b: infinitely many a & b.
  aut.new_edge(1, 1, fx.a & fx.b, 0b11);
  aut.new_edge(1, 1, !(fx.a & fx.b), 0b10);
  // SCC {2}: set 0 everywhere, set 1 on b: infinitely many b.
  aut.new_edge(2, 2, fx.b, 0b11);
  aut.new_edge(2, 2, !fx.b, 0b01);
  Automaton p = prune(aut);
  EXPECT_EQ(p.num_acc_sets(), 1u);
  using L = ltl::Lasso;
  const std::vector<std::string> ab{"a", "b"};
  // Hand-derived: a first, then infinitely many a & b; or !a first, then
  // infinitely many b.
  EXPECT_TRUE(accepts_lasso(p, L{ab, {{true, false}}, {{true, true}, {false, false}}}));
  EXPECT_FALSE(accepts_lasso(p, L{ab, {{true, false}}, {{false, true}}}));
  EXPECT_TRUE(accepts_lasso(p, L{ab, {{false, false}}, {{false, true}}}));
  EXPECT_FALSE(accepts_lasso(p, L{ab, {{false, false}}, {{true, false}}}));
  for (const L& w :
       {L{ab, {{true, false}}, {{true, true}, {false, false}}},
        L{ab, {{true, false}}, {{false, true}}}, L{ab, {{false, false}}, {{false, true}}},
        L{ab, {{false, false}}, {{true, false}}}, L{ab, {}, {{true, true}}}})
    EXPECT_EQ(accepts_lasso(p, w), accepts_lasso(aut, w)) << ltl::to_string(w);
}

TEST(Bisimulation, MergesEquivalentStatesAndKeepsMarks) {
  Fixture fx;
  Automaton aut = fx.make(3, 1);
  aut.new_edge(0, 1, fx.a, 1);
  aut.new_edge(0, 2, !fx.a);
  aut.new_edge(1, 1, fx.a, 1);
  aut.new_edge(1, 2, !fx.a);
  aut.new_edge(2, 1, fx.a, 1);
  aut.new_edge(2, 2, !fx.a);
  Automaton m = merge_bisimilar(aut);
  EXPECT_EQ(m.num_states(), 1u);
  EXPECT_EQ(m.num_edges(), 2u);
  // Different marks prevent merging.
  Automaton d = fx.make(2, 1);
  d.new_edge(0, 1, bddtrue, 1);
  d.new_edge(1, 0, bddtrue, 0);
  EXPECT_EQ(merge_bisimilar(d).num_states(), 2u);
}

TEST(DirectSimulation, MergesSimulationEquivalentAndPrunesLittleBrothers) {
  Fixture fx;
  // 1 and 2 both loop forever; 2's loop is accepting, 1's is not, so 2
  // simulates 1 but not conversely: the edge 0 -a-> 1 is a little brother
  // of 0 -a-> 2 and goes.  3 and 4 simulate each other (same loop, marks)
  // and merge.
  Automaton aut = fx.make(5, 1);
  aut.new_edge(0, 1, fx.a);
  aut.new_edge(0, 2, fx.a);
  aut.new_edge(0, 3, fx.b);
  aut.new_edge(0, 4, fx.b);
  aut.new_edge(1, 1, bddtrue);
  aut.new_edge(2, 2, bddtrue, 1);
  aut.new_edge(3, 4, fx.a, 1);
  aut.new_edge(4, 3, fx.a, 1);
  Automaton r = reduce_direct_simulation(aut);
  EXPECT_EQ(r.num_states(), 4u);  // {0}, {1}, {2}, {3,4}
  std::size_t from0 = 0;
  for (EdgeId e : r.out(r.initial())) {
    ++from0;
    EXPECT_NE(r.edge(e).dst, 1u) << "the edge to the little brother must go";
  }
  EXPECT_EQ(from0, 2u);  // a -> {2}, b -> {3,4} (the two parallel edges merged)
  EXPECT_EQ(simplify(aut).num_states(), 3u);
  // The languages agree on words that distinguish the states.
  for (auto w : {ltl::Lasso{{"a", "b"}, {}, {{true, false}}},
                 ltl::Lasso{{"a", "b"}, {{false, true}}, {{true, false}}},
                 ltl::Lasso{{"a", "b"}, {{false, true}}, {{false, true}}},
                 ltl::Lasso{{"a", "b"}, {{true, false}}, {{false, false}}}})
    EXPECT_EQ(accepts_lasso(r, w), accepts_lasso(aut, w)) << ltl::to_string(w);
  // Marks decide: with the accepting loop on 1 instead, nothing is pruned.
  Automaton sym = fx.make(3, 1);
  sym.new_edge(0, 1, fx.a);
  sym.new_edge(0, 2, fx.a);
  sym.new_edge(1, 1, fx.a, 1);
  sym.new_edge(2, 2, fx.b, 1);
  EXPECT_EQ(reduce_direct_simulation(sym).num_edges(), 4u);
}

TEST(MergeParallelEdges, OrsGuardsWithSameDestinationAndMarks) {
  Fixture fx;
  Automaton aut = fx.make(2, 1);
  aut.new_edge(0, 1, fx.a);
  aut.new_edge(0, 1, fx.b);
  aut.new_edge(0, 1, !fx.a, 1);
  aut.new_edge(1, 1, bddtrue, 1);
  Automaton m = merge_parallel_edges(aut);
  EXPECT_EQ(m.num_edges(), 3u);
  EXPECT_EQ(m.edge(m.out(0)[0]).cond, fx.a | fx.b);
}

TEST(Determinize, SafetySubsetConstructionIsMinimal) {
  Fixture fx;
  // Nondeterministic "G a | X G b"-like automaton with redundant states.
  Automaton aut = fx.make(4, 0);
  aut.new_edge(0, 1, fx.a);
  aut.new_edge(0, 2, bddtrue);
  aut.new_edge(1, 1, fx.a);
  aut.new_edge(2, 3, fx.b);
  aut.new_edge(3, 3, fx.b);
  auto det = determinize_safety(aut, 100);
  ASSERT_TRUE(det);
  EXPECT_TRUE(det->is_deterministic());
  // Residuals: L, G a | G b (after one a&... letter), G a, G b.
  EXPECT_EQ(det->num_states(), 4u);
  EXPECT_THROW(determinize_safety(fx.make(1, 1), 10), InvalidArgument);
  EXPECT_FALSE(determinize_safety(aut, 2).has_value());  // max_states
}

TEST(Determinize, WdbaOfFaIsTwoStates) {
  Fixture fx;
  Automaton aut = fx.make(2, 1);  // F a, nondeterministically
  aut.new_edge(0, 0, bddtrue);
  aut.new_edge(0, 1, fx.a);
  aut.new_edge(1, 1, bddtrue, 1);
  auto w = minimize_wdba(aut, 100);
  ASSERT_TRUE(w);
  EXPECT_TRUE(w->is_deterministic());
  EXPECT_EQ(w->num_states(), 2u);
  EXPECT_TRUE(is_weak(*w));
  EXPECT_TRUE(is_empty(product(aut, complement_deterministic_weak(*w))));
}

TEST(Degeneralize, TwoSetsNeedTwoLevels) {
  Fixture fx;
  Automaton aut = fx.make(1, 2);  // G F a & G F b
  aut.new_edge(0, 0, fx.a & fx.b, 0b11);
  aut.new_edge(0, 0, fx.a & !fx.b, 0b01);
  aut.new_edge(0, 0, (!fx.a) & fx.b, 0b10);
  aut.new_edge(0, 0, (!fx.a) & !fx.b, 0);
  Automaton ba = degeneralize(aut);
  EXPECT_TRUE(ba.is_state_based());
  EXPECT_TRUE(ba.prefer_state_acc);
  EXPECT_EQ(ba.num_acc_sets(), 1u);
  EXPECT_TRUE(ba.is_deterministic());
  EXPECT_EQ(merge_bisimilar(ba).num_states(), 3u);
  ltl::Lasso both{{"a", "b"}, {}, {{true, false}, {false, true}}};
  ltl::Lasso only_a{{"a", "b"}, {}, {{true, false}}};
  EXPECT_TRUE(accepts_lasso(ba, both));
  EXPECT_FALSE(accepts_lasso(ba, only_a));
}

TEST(Canonical, IndependentOfInsertionOrder) {
  Fixture fx;
  Automaton x = fx.make(2, 0), y = fx.make(2, 0);
  x.new_edge(0, 1, fx.a);
  x.new_edge(0, 0, !fx.a);
  x.new_edge(1, 1, bddtrue);
  y.new_edge(0, 0, !fx.a);
  y.new_edge(0, 1, fx.a);
  y.new_edge(1, 1, bddtrue);
  Automaton cx = canonical(x), cy = canonical(y);
  ASSERT_EQ(cx.num_edges(), cy.num_edges());
  for (EdgeId e = 0; e < cx.num_edges(); ++e) {
    EXPECT_EQ(cx.edge(e).src, cy.edge(e).src);
    EXPECT_EQ(cx.edge(e).dst, cy.edge(e).dst);
    EXPECT_EQ(cx.edge(e).cond, cy.edge(e).cond);
  }
}

// The greatest direct simulation (forward: rel[s][t] iff t simulates s; backward: s <= t)
// as the textbook fixpoint on pairs of states, letter by letter.
std::vector<std::vector<char>> pair_fixpoint(const Automaton& aut, const PropDict& dict,
                                             bool backward) {
  const std::size_t n = aut.num_states();
  std::vector<bdd> letters{bddtrue};
  for (std::size_t ap : aut.aps()) {
    std::vector<bdd> next;
    for (const bdd& l : letters) {
      next.push_back(l & dict.literal(ap));
      next.push_back(l & !dict.literal(ap));
    }
    letters = std::move(next);
  }
  std::vector<bool> initial(n, false);
  for (StateId s : aut.initial_states()) initial[s] = true;
  // Moves of each state: (letter, other end, marks), outgoing or incoming.
  std::vector<std::vector<std::tuple<std::size_t, StateId, AccMarks>>> moves(n);
  for (const Edge& e : aut.edges())
    for (std::size_t l = 0; l < letters.size(); ++l)
      if ((e.cond & letters[l]) != bddfalse) {
        if (backward)
          moves[e.dst].emplace_back(l, e.src, e.acc);
        else
          moves[e.src].emplace_back(l, e.dst, e.acc);
      }
  std::vector<std::vector<char>> rel(n, std::vector<char>(n, 1));
  if (backward)
    for (StateId s = 0; s < n; ++s)
      for (StateId t = 0; t < n; ++t)
        if (initial[s] && !initial[t]) rel[s][t] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (StateId s = 0; s < n; ++s)
      for (StateId t = 0; t < n; ++t) {
        if (!rel[s][t]) continue;
        const bool matched = std::all_of(moves[s].begin(), moves[s].end(), [&](const auto& m) {
          return std::any_of(moves[t].begin(), moves[t].end(), [&](const auto& o) {
            return std::get<0>(o) == std::get<0>(m) && (std::get<2>(m) & ~std::get<2>(o)) == 0 &&
                   rel[std::get<1>(m)][std::get<1>(o)];
          });
        });
        if (!matched) {
          rel[s][t] = 0;
          changed = true;
        }
      }
  }
  return rel;
}

// The greatest direct simulation (forward and backward) by signatures, with its shortcuts
// (Note [implication prefilter], Note [incremental rounds] in simplify.cpp), against the
// textbook fixpoint on pairs, on the tableaux of random formulas.
TEST(Simulation, SignaturesAgreeWithThePairFixpoint) {
  std::mt19937_64 rng(testing::base_seed(20261218));
  int compared = 0;
  for (int i = 0; i < 150; ++i) {
    auto dict = std::make_shared<PropDict>();
    const ltl::Formula f = testing::random_formula(rng, 4 + i % 10, 3);
    std::optional<Automaton> tab = translate_tableau(f, dict);
    if (!tab || tab->num_states() > 40) continue;
    const Automaton aut = prune(*tab, false);
    for (bool backward : {false, true}) {
      auto sim = greatest_simulation(aut, backward);
      if (!sim) continue;
      EXPECT_EQ(*sim, pair_fixpoint(aut, *dict, backward))
          << (backward ? "backward: " : "forward: ") << ltl::to_string(f);
      ++compared;
    }
  }
  EXPECT_GT(compared, 150);
}

// simplify()'s `backward_pruned` (what Note [variants without pruning] in translate.cpp
// relies on): when a backward simulation with pruning removed no letter, the result is
// the one computed without pruning, here computed separately; and reduce_backward_
// simulation's `pruned` likewise, on the tableaux of random formulas.
TEST(Simplify, BackwardPrunedFlagsEveryDifference) {
  std::mt19937_64 rng(testing::base_seed(20261219));
  int unpruned = 0, pruned = 0, differ = 0;
  for (int i = 0; i < 300; ++i) {
    auto dict = std::make_shared<PropDict>();
    const ltl::Formula f = testing::random_formula(rng, 5 + i % 14, 3);
    std::optional<Automaton> tab = translate_tableau(f, dict);
    if (!tab || tab->num_states() > 60) continue;
    bool flag = false;
    const Automaton with = simplify(*tab, true, &flag);
    const Automaton without = simplify(*tab, false);
    if (!flag) {
      EXPECT_TRUE(same_automaton(with, without)) << ltl::to_string(f);
      ++unpruned;
    } else {
      ++pruned;
      if (!same_automaton(with, without)) ++differ;
    }
    bool step_flag = false;
    const Automaton step = reduce_backward_simulation(*tab, 2048, true, &step_flag);
    if (!step_flag) {
      EXPECT_TRUE(same_automaton(step, reduce_backward_simulation(*tab, 2048, false)))
          << ltl::to_string(f);
    }
  }
  // Both cases occur.
  EXPECT_GT(unpruned, 50);
  EXPECT_GT(pruned, 5);
  EXPECT_GT(differ, 0);
}

// The simulation memo (Note [simulation memo] in simplify.cpp): within a scope, the
// simplification of a random formula's tableau, again of the same tableau, and of the
// tableau without its state names (the memo's key leaves them out) give what the
// simplification without any memo gives, and the second and third reuse relations.
TEST(Simplify, SimulationMemoChangesNoResult) {
  std::mt19937_64 rng(testing::base_seed(20261220));
  std::size_t compared = 0, hits = 0;
  for (int i = 0; i < 200; ++i) {
    auto dict = std::make_shared<PropDict>();
    const ltl::Formula f = testing::random_formula(rng, 5 + i % 14, 3);
    std::optional<Automaton> tab = translate_tableau(f, dict);
    if (!tab || tab->num_states() > 60) continue;
    Automaton unnamed = *tab;
    unnamed.state_names.clear();
    for (bool pruning : {true, false}) {
      const Automaton fresh = simplify(*tab, pruning);
      const Automaton fresh_unnamed = simplify(unnamed, pruning);
      const SimulationMemoScope memo;
      EXPECT_TRUE(same_automaton(simplify(*tab, pruning), fresh)) << ltl::to_string(f);
      const std::size_t before = memo.hits();
      EXPECT_TRUE(same_automaton(simplify(*tab, pruning), fresh)) << ltl::to_string(f);
      EXPECT_TRUE(same_automaton(simplify(unnamed, pruning), fresh_unnamed)) << ltl::to_string(f);
      hits += memo.hits() - before;
      ++compared;
    }
  }
  EXPECT_GT(compared, 200u);
  EXPECT_GT(hits, 200u);
}

// The same on random automata: sparse edges with random guards and marks over three
// propositions, whose simulations take many rounds, some splitting classes and some
// only shrinking the relation between the same classes (Note [incremental rounds]).
TEST(Simulation, SignaturesAgreeWithThePairFixpointOnRandomAutomata) {
  std::mt19937_64 rng(testing::base_seed(20261219));
  int compared = 0, relations_with_pairs = 0;
  for (int i = 0; i < 200; ++i) {
    auto dict = std::make_shared<PropDict>();
    const bdd p[3] = {dict->literal("p"), dict->literal("q"), dict->literal("r")};
    Automaton aut(dict);
    for (const char* ap : {"p", "q", "r"}) aut.add_ap(ap);
    const std::size_t n = 3 + rng() % 28;
    const unsigned sets = static_cast<unsigned>(rng() % 3);
    aut.new_states(n);
    aut.set_num_acc_sets(sets);
    aut.set_initial(0);
    if (rng() % 3 == 0) aut.add_initial(static_cast<StateId>(rng() % n));
    const std::size_t edges = n + rng() % (2 * n);
    for (std::size_t e = 0; e < edges; ++e) {
      bdd g = bddtrue;
      for (const bdd& v : p) switch (rng() % 4) {
          case 0:
            g &= v;
            break;
          case 1:
            g &= !v;
            break;
          default:
            break;
        }
      if (rng() % 4 == 0) g |= p[rng() % 3];
      const StateId src = static_cast<StateId>(rng() % n);
      // Mostly to the next states: long chains need many rounds to be told apart.
      const StateId dst = static_cast<StateId>(rng() % 3 == 0 ? rng() % n : (src + 1) % n);
      aut.new_edge(src, dst, g, sets == 0 ? 0 : rng() % (AccMarks{1} << sets));
    }
    for (bool backward : {false, true}) {
      auto sim = greatest_simulation(aut, backward);
      if (!sim) continue;
      const auto expected = pair_fixpoint(aut, *dict, backward);
      EXPECT_EQ(*sim, expected) << (backward ? "backward" : "forward") << ", automaton " << i;
      ++compared;
      std::size_t pairs = 0;
      for (StateId s = 0; s < n; ++s)
        for (StateId t = 0; t < n; ++t) pairs += s != t && expected[s][t];
      if (pairs > 0) ++relations_with_pairs;
    }
  }
  EXPECT_EQ(compared, 400);
  EXPECT_GT(relations_with_pairs, 100);  // not only identities
}

// The words of at most 2 letters over {a, b} (21), for lassos u v^ω of short automata.
std::vector<std::vector<ltl::Valuation>> words_over_ab_up_to_2() {
  std::vector<ltl::Valuation> letters;
  for (int i = 0; i < 4; ++i) letters.push_back({(i & 1) != 0, (i & 2) != 0});
  std::vector<std::vector<ltl::Valuation>> words{{}};
  for (const auto& x : letters) {
    words.push_back({x});
    for (const auto& y : letters) words.push_back({x, y});
  }
  return words;
}

// Note [simulation order] (simplify.cpp): the fixpoint of simplify() depends on which
// simulation runs first in each round.  The automaton (0 sets: every infinite run
// accepts) is
//   0: true -> 4, !a&!b -> 2, a&!b -> 1     1: !a&!b -> 3, a&b -> 0
//   2: b -> 4                              3: !a&!b -> 2, b -> 4
//   4: !a&!b -> 2, !b -> 4, !b -> 3
// Direct first: 3 simulates 2 (3 has 2's only edge, b -> 4), so 4 -!a&!b-> 2 is a little
// brother of 4 -!b-> 3 and goes; then backward: 1 <= 4 (1's only incoming edge,
// 0 -a&!b-> 1, is matched by 0 -true-> 4), so 1 -!a&!b-> 3 is a backward little brother of
// 4 -!b-> 3 and goes too.  What is left, 3 = {!a&!b -> 2, b -> 4} and 2 = {b -> 4}, is a
// fixpoint of both simulations: 5 states.  Backward first: 1 <= 4 as before, so
// 1 -!a&!b-> 3 goes; 3's only incoming edge is then 4 -!b-> 3, matched by 4's self-loop,
// so 3 <= 4, and 3 -!a&!b-> 2 is a backward little brother of 4 -!a&!b-> 2 and goes.  Now
// 2 and 3 both have the single edge b -> 4 and merge: 4 states.
TEST(Simplify, SimulationOrderDecidesTheFixpoint) {
  Fixture fx;
  const bdd a = fx.a, b = fx.b;
  Automaton aut = fx.make(5, 0);
  aut.new_edge(0, 4, bddtrue);
  aut.new_edge(0, 2, (!a) & (!b));
  aut.new_edge(0, 1, a & (!b));
  aut.new_edge(1, 3, (!a) & (!b));
  aut.new_edge(1, 0, a & b);
  aut.new_edge(2, 4, b);
  aut.new_edge(3, 2, (!a) & (!b));
  aut.new_edge(3, 4, b);
  aut.new_edge(4, 2, (!a) & (!b));
  aut.new_edge(4, 4, !b);
  aut.new_edge(4, 3, !b);
  const Automaton direct_first = simplify(aut);
  const Automaton backward_first = simplify(aut, true, nullptr, true);
  EXPECT_EQ(direct_first.num_states(), 5u);
  EXPECT_EQ(backward_first.num_states(), 4u);
  // Both keep the language: every lasso with a prefix of at most 2 letters and a cycle
  // of 1 or 2 letters (420 words).
  const std::vector<std::vector<ltl::Valuation>> words = words_over_ab_up_to_2();
  int checked = 0;
  for (const auto& u : words)
    if (u.size() <= 2)
      for (const auto& v : words) {
        if (v.empty()) continue;
        const ltl::Lasso w{{"a", "b"}, u, v};
        const bool expected = accepts_lasso(aut, w);
        EXPECT_EQ(accepts_lasso(direct_first, w), expected) << ltl::to_string(w);
        EXPECT_EQ(accepts_lasso(backward_first, w), expected) << ltl::to_string(w);
        ++checked;
      }
  EXPECT_EQ(checked, 420);
}

// Both orders on random formulas' tableaux (with the merge of transient states by
// simulation in each): the results agree with the evaluator on random lassos, and the
// backward-first one is never larger than the bisimulation quotient.
TEST(Simplify, BackwardFirstAgreesWithTheEvaluator) {
  std::mt19937_64 rng(testing::base_seed(20261220));
  int differ = 0, checked = 0;
  for (int i = 0; i < 300; ++i) {
    auto dict = std::make_shared<PropDict>();
    const ltl::Formula f = testing::random_formula(rng, 5 + i % 14, 3);
    std::optional<Automaton> tab = translate_tableau(f, dict);
    if (!tab || tab->num_states() > 60) continue;
    const Automaton bf = simplify(*tab, true, nullptr, true);
    const Automaton df = simplify(*tab);
    EXPECT_LE(bf.num_states(), merge_bisimilar(prune(*tab)).num_states()) << ltl::to_string(f);
    if (!same_automaton(bf, df)) ++differ;
    for (int k = 0; k < 12; ++k) {
      const ltl::Lasso w = testing::random_lasso(rng, 3);
      const bool expected = ltl::holds(f, w);
      EXPECT_EQ(accepts_lasso(bf, w), expected) << ltl::to_string(f) << " on " << ltl::to_string(w);
      EXPECT_EQ(accepts_lasso(df, w), expected) << ltl::to_string(f) << " on " << ltl::to_string(w);
      ++checked;
    }
  }
  EXPECT_GT(checked, 2000);
  EXPECT_GT(differ, 0);  // the order matters on some of them
}

// Every lasso u v^ω with |u| <= 2 and 1 <= |v| <= 2 over {a, b} (420 words): the same
// answer from both automata, and some accepted.
void expect_same_short_lassos(const Automaton& before, const Automaton& after) {
  const std::vector<std::vector<ltl::Valuation>> words = words_over_ab_up_to_2();
  int accepted = 0;
  for (const auto& u : words)
    for (const auto& v : words) {
      if (v.empty()) continue;
      const ltl::Lasso w{{"a", "b"}, u, v};
      const bool expected = accepts_lasso(before, w);
      EXPECT_EQ(accepts_lasso(after, w), expected) << ltl::to_string(w);
      accepted += expected;
    }
  EXPECT_GT(accepted, 0);
}

// Note [transient states by simulation] (simplify.cpp), on the tableau of
// X F(G a M b) & (!a R b) (1 set):
//   0 (initial, on no cycle): !a&b -> 1, a&b -> 2
//   1 = F(b & G a):           a&b -> 3, true -> 1
//   2 = F(b & G a) & (!a R b): !a&b -> 1, a&b -> 2, a&b -> 4
//   3 = G a:                  a -> 3 {0}
//   4 = G(a & b):             a&b -> 4 {0}
// No two states simulate each other (2 -a&b-> 4 carries no mark, so 2 does not simulate
// 4), but with the marks of 3 and 4 on their incoming edges 2 simulates 4, and then 0 has
// 2's language: 2 simulates 0, and 2's edges are covered by 0's (2 -a&b-> 4 by
// 0 -a&b-> 2).  So 2 becomes initial and 0 goes: 4 states (Spot's ltl2tgba: 4).  The
// languages are compared on every lasso with a prefix of at most 2 letters and a cycle
// of 1 or 2.
TEST(Simplify, TransientStateWithTheLanguageOfACyclicOneGoes) {
  Fixture fx;
  const bdd a = fx.a, b = fx.b;
  Automaton aut = fx.make(5, 1);
  aut.new_edge(0, 1, (!a) & b);
  aut.new_edge(0, 2, a & b);
  aut.new_edge(1, 3, a & b);
  aut.new_edge(1, 1, bddtrue);
  aut.new_edge(2, 1, (!a) & b);
  aut.new_edge(2, 2, a & b);
  aut.new_edge(2, 4, a & b);
  aut.new_edge(3, 3, a, 1);
  aut.new_edge(4, 4, a & b, 1);
  EXPECT_EQ(reduce_direct_simulation(aut).num_states(), 5u);
  const Automaton r = simplify(aut);
  EXPECT_EQ(r.num_states(), 4u);
  EXPECT_EQ(r.num_edges(), 7u);
  expect_same_short_lassos(aut, r);
}

// Note [transient states by backward simulation] (simplify.cpp), on the shape of the
// tableau of F a R (d U X X e):
//   0: b -> 0, a -> 1, a -{0}-> 2     1: b -> 3     2: b -{0}-> 0     3: a -{0}-> 3
// 1 (on no cycle) and 2 (on the cycle 0 -> 2 -> 0) are entered by the same letters from
// the same state, so they have the same pasts, but 0 -a-> 1 leaves an SCC and has no
// mark while 0 -a-> 2 has {0}: the backward simulation with marks does not merge them,
// and neither does the direct one (b (a & !b)^ω is in L(1) but not in L(2) = b L(0):
// every path from 0 reads b within its first two letters).  Moving 1's edge b -> 3 to 2 keeps the language (a run takes it
// at most once: 3 does not reach 2): 3 states.
TEST(Simplify, TransientStateWithThePastOfACyclicOneGoes) {
  Fixture fx;
  const bdd a = fx.a, b = fx.b;
  Automaton aut = fx.make(4, 1);
  aut.new_edge(0, 0, b);
  aut.new_edge(0, 1, a);
  aut.new_edge(0, 2, a, 1);
  aut.new_edge(1, 3, b);
  aut.new_edge(2, 0, b, 1);
  aut.new_edge(3, 3, a, 1);
  EXPECT_EQ(reduce_backward_simulation(prune(aut)).num_states(), 4u);
  EXPECT_EQ(reduce_direct_simulation(prune(aut)).num_states(), 4u);
  const Automaton r = simplify(aut);
  EXPECT_EQ(r.num_states(), 3u);
  expect_same_short_lassos(aut, r);
}

// Note [transient states by simulation] for a state on a cycle, on the shape of
// G !e & ((!c U G !e) W (!a & !e)) next to G !e:
//   0: b -> 1, a & !b -> 3     1: !a & b -{0}-> 1, !a & !b -> 2     2: !a -{0}-> 2
//   3: a -> 3, !a -{0}-> 3
// L(1) = L(2) = (!a)^ω, but the edge 1 -> 2 leaves an SCC and has no mark, so 1 does not
// simulate 2.  2's SCC has the smaller id and 2 does not reach 1: the edges into 1 go to
// 2 (each taken at most once), 3 states.
TEST(Simplify, CyclicStateWithTheLanguageOfALowerOneGoes) {
  Fixture fx;
  const bdd a = fx.a, b = fx.b;
  Automaton aut = fx.make(4, 1);
  aut.new_edge(0, 1, b);
  aut.new_edge(0, 3, a & (!b));
  aut.new_edge(1, 1, (!a) & b, 1);
  aut.new_edge(1, 2, (!a) & (!b));
  aut.new_edge(2, 2, !a, 1);
  aut.new_edge(3, 3, a);
  aut.new_edge(3, 3, !a, 1);
  EXPECT_EQ(reduce_backward_simulation(prune(aut)).num_states(), 4u);
  EXPECT_EQ(reduce_direct_simulation(prune(aut)).num_states(), 4u);
  const Automaton r = simplify(aut);
  EXPECT_EQ(r.num_states(), 3u);
  expect_same_short_lassos(aut, r);
}

}  // namespace
}  // namespace ltlc::automata
