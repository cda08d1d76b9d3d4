// Tests of automata/emptiness.h: product, SCC emptiness, accepting runs,
// lasso acceptance.  Second opinion: hand-built automata with known languages
// and the independent lasso evaluator (frontend/lasso.h).
#include "automata/emptiness.h"

#include <gtest/gtest.h>

#include <random>

#include "frontend/formula_parse.h"
#include "frontend/lasso.h"

namespace ltlc::automata {
namespace {

using ltl::Lasso;

// Checks that `run` is a genuine accepting lasso of `aut`.
void expect_valid_run(const Automaton& aut, const AcceptingRun& run) {
  ASSERT_FALSE(run.cycle.empty());
  StateId cur = aut.edge(run.cycle.front()).src;
  if (!run.prefix.empty()) {
    StateId s = aut.edge(run.prefix.front()).src;
    EXPECT_NE(std::find(aut.initial_states().begin(), aut.initial_states().end(), s),
              aut.initial_states().end());
    for (EdgeId e : run.prefix) {
      EXPECT_EQ(aut.edge(e).src, s);
      s = aut.edge(e).dst;
    }
    EXPECT_EQ(s, cur);
  } else {
    EXPECT_NE(std::find(aut.initial_states().begin(), aut.initial_states().end(), cur),
              aut.initial_states().end());
  }
  StateId start = cur;
  AccMarks seen = 0;
  for (EdgeId e : run.cycle) {
    EXPECT_EQ(aut.edge(e).src, cur);
    EXPECT_NE(aut.edge(e).cond, bddfalse);
    seen |= aut.edge(e).acc;
    cur = aut.edge(e).dst;
  }
  EXPECT_EQ(cur, start);
  EXPECT_EQ(seen & aut.all_acc(), aut.all_acc());
}

// GF a as a one-state TGBA: a-loop in set 0, !a-loop in no set.
Automaton gf_a(const std::shared_ptr<PropDict>& d) {
  Automaton aut(d);
  aut.add_ap("a");
  bdd a = d->literal(d->intern("a"));
  aut.new_state();
  aut.set_initial(0);
  aut.set_num_acc_sets(1);
  aut.new_edge(0, 0, a, 1);
  aut.new_edge(0, 0, !a, 0);
  return aut;
}

TEST(Emptiness, EmptyAutomatonHasNoRun) {
  auto d = std::make_shared<PropDict>();
  Automaton aut(d);
  EXPECT_TRUE(is_empty(aut));
  aut.new_state();
  aut.set_initial(0);
  EXPECT_TRUE(is_empty(aut));  // no cycle
  aut.new_state();
  aut.new_edge(0, 1, bddtrue);
  EXPECT_TRUE(is_empty(aut));
  aut.new_edge(1, 1, bddfalse);  // false guards do not count
  EXPECT_TRUE(is_empty(aut));
  aut.new_edge(1, 1, bddtrue);
  auto run = find_accepting_run(aut);
  ASSERT_TRUE(run);
  expect_valid_run(aut, *run);
  EXPECT_EQ(run->prefix.size(), 1u);
  EXPECT_EQ(run->cycle.size(), 1u);
}

TEST(Emptiness, GeneralizedAcceptanceNeedsAllSetsInOneScc) {
  auto d = std::make_shared<PropDict>();
  Automaton aut(d);
  aut.new_states(4);
  aut.set_initial(0);
  aut.set_num_acc_sets(2);
  // SCC {1}: set 0 only; SCC {2,3}: sets 0 and 1 on different edges.
  aut.new_edge(0, 1, bddtrue);
  aut.new_edge(1, 1, bddtrue, 1);
  aut.new_edge(0, 2, bddtrue);
  aut.new_edge(2, 3, bddtrue, 1);
  aut.new_edge(3, 2, bddtrue, 2);
  auto run = find_accepting_run(aut);
  ASSERT_TRUE(run);
  expect_valid_run(aut, *run);
  EXPECT_EQ(run->cycle.size(), 2u);
  // Removing set 1 from the big SCC makes the language empty.
  aut.edge(4).acc = 0;
  EXPECT_TRUE(is_empty(aut));
}

TEST(Emptiness, UnreachableAcceptingSccIsIgnored) {
  auto d = std::make_shared<PropDict>();
  Automaton aut(d);
  aut.new_states(2);
  aut.set_initial(0);
  aut.set_num_acc_sets(1);
  aut.new_edge(1, 1, bddtrue, 1);
  aut.new_edge(1, 0, bddtrue, 1);
  EXPECT_TRUE(is_empty(aut));
}

TEST(Product, IntersectsLanguages) {
  auto d = std::make_shared<PropDict>();
  Automaton g = gf_a(d);
  // G !a: one state, !a loop, no acceptance sets.
  Automaton never(d);
  bdd a = d->literal(d->intern("a"));
  never.add_ap("a");
  never.new_state();
  never.set_initial(0);
  never.new_edge(0, 0, !a);
  Automaton p = product(g, never);
  EXPECT_EQ(p.num_acc_sets(), 1u);
  EXPECT_EQ(p.num_states(), 1u);
  EXPECT_TRUE(is_empty(p));
  Automaton p2 = product(g, g);
  EXPECT_EQ(p2.num_acc_sets(), 2u);
  auto run = find_accepting_run(p2);
  ASSERT_TRUE(run);
  expect_valid_run(p2, *run);
  auto other = std::make_shared<PropDict>();
  EXPECT_THROW(product(g, Automaton(other)), InvalidArgument);
}

TEST(AcceptsLasso, GFaOnWords) {
  auto d = std::make_shared<PropDict>();
  Automaton g = gf_a(d);
  Lasso w1{{"a"}, {{true}, {true}}, {{false}}};
  EXPECT_FALSE(accepts_lasso(g, w1));
  Lasso w2{{"a"}, {}, {{false}, {false}, {true}}};
  EXPECT_TRUE(accepts_lasso(g, w2));
  Lasso w3{{"b"}, {}, {{true}}};  // a absent: false everywhere
  EXPECT_FALSE(accepts_lasso(g, w3));
}

TEST(Lasso, EvaluatorBasics) {
  using ltl::parse_formula_or_throw;
  Lasso w{{"a", "b"}, {{true, false}, {true, false}}, {{false, true}, {false, false}}};
  EXPECT_TRUE(ltl::holds(parse_formula_or_throw("a U b"), w));
  EXPECT_TRUE(ltl::holds(parse_formula_or_throw("a U X b"), w));  // X b holds at 1
  EXPECT_FALSE(ltl::holds(parse_formula_or_throw("a U (b & X b)"), w));
  EXPECT_TRUE(ltl::holds(parse_formula_or_throw("G F b"), w));
  EXPECT_FALSE(ltl::holds(parse_formula_or_throw("F G b"), w));
  EXPECT_TRUE(ltl::holds(parse_formula_or_throw("F G !a"), w));
  EXPECT_FALSE(ltl::holds(parse_formula_or_throw("a W false"), w));
  EXPECT_TRUE(ltl::holds(parse_formula_or_throw("a W b"), w));
  EXPECT_TRUE(ltl::holds(parse_formula_or_throw("X X G(b -> X !b)"), w));
  EXPECT_FALSE(ltl::holds(parse_formula_or_throw("G a"), w));
  EXPECT_TRUE(ltl::holds(parse_formula_or_throw("b R !false"), w));
  EXPECT_TRUE(ltl::holds(parse_formula_or_throw("a M a"), w));
  EXPECT_FALSE(ltl::holds(parse_formula_or_throw("b M a"), w));
  EXPECT_TRUE(ltl::holds(parse_formula_or_throw("(a xor b) & (a -> !b) & !(a <-> b)"), w));
  EXPECT_EQ(ltl::to_string(w), "a&!b;a&!b;cycle{!a&b;!a&!b}");
  auto pos = ltl::evaluate_positions(parse_formula_or_throw("X b"), w);
  EXPECT_EQ(pos, (std::vector<bool>{false, true, false, true}));
  EXPECT_THROW(ltl::holds(parse_formula_or_throw("a"), Lasso{{"a"}, {}, {}}), InvalidArgument);
}

}  // namespace
}  // namespace ltlc::automata

namespace ltlc::automata {
namespace {

// A random TGBA over a and b with `sets` acceptance sets and one or two initial states.
Automaton random_tgba(const std::shared_ptr<PropDict>& d, std::mt19937& rng, unsigned sets) {
  Automaton aut(d);
  aut.add_ap("a");
  aut.add_ap("b");
  const bdd a = d->literal(d->intern("a")), b = d->literal(d->intern("b"));
  const bdd guards[] = {bddtrue, a, !a, b, !b, a & b, a & !b, (!a) | b, bddfalse};
  const std::size_t n = 1 + rng() % 7;
  aut.new_states(n);
  aut.set_initial(static_cast<StateId>(rng() % n));
  if (rng() % 3 == 0) aut.add_initial(static_cast<StateId>(rng() % n));
  aut.set_num_acc_sets(sets);
  const std::size_t m = rng() % (3 * n + 2);
  for (std::size_t i = 0; i < m; ++i)
    aut.new_edge(static_cast<StateId>(rng() % n), static_cast<StateId>(rng() % n),
                 guards[rng() % 9], sets == 0 ? 0 : rng() % (AccMarks{1} << sets));
  return aut;
}

// Note [product emptiness]: the on-the-fly check against the emptiness of the built
// product (the SCC analysis of automata/scc.h), on random pairs; both answers occur.
TEST(Emptiness, ProductOnTheFlyAgreesWithTheBuiltProduct) {
  auto d = std::make_shared<PropDict>();
  std::mt19937 rng(1812);
  std::size_t empty = 0, nonempty = 0;
  for (int round = 0; round < 4000; ++round) {
    const Automaton x = random_tgba(d, rng, rng() % 3);
    const Automaton y = random_tgba(d, rng, rng() % 3);
    const bool expected = is_empty(product(x, y));
    ASSERT_EQ(is_empty_product(x, y), expected) << "round " << round;
    (expected ? empty : nonempty)++;
  }
  EXPECT_GT(empty, 400u);
  EXPECT_GT(nonempty, 400u);
}

}  // namespace
}  // namespace ltlc::automata
