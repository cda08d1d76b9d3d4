// The translation's syntactic implication (automata/translate.cpp, used to drop implied
// conjuncts and by Note [dominated moves]) with Note [conjunct shortcut] against the same
// rules without it, on conjunctions that share conjuncts the way the tableau's successor
// states do.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "automata/translate.h"
#include "frontend/formula.h"
#include "frontend/formula_print.h"
#include "random_ltl.h"

namespace {

using ltlc::ltl::Formula;
namespace detail = ltlc::automata::detail;

TEST(Implies, ConjunctShortcutAgreesWithTheRules) {
  std::mt19937_64 rng(ltlc::automata::testing::base_seed(1812));
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  int implied = 0, shortcut_cases = 0;
  for (int round = 0; round < 300; ++round) {
    std::vector<Formula> pool;
    for (int i = 0; i < 8; ++i)
      pool.push_back(ltlc::ltl::to_nnf(ltlc::automata::testing::random_formula(rng, 1 + pick(6), 3)));
    auto conjunction = [&] {
      std::vector<Formula> parts;
      const int k = 1 + pick(5);
      for (int i = 0; i < k; ++i) parts.push_back(pool[pick(8)]);
      // Nested shapes too: a conjunct that is itself a G, X or F of a conjunction.
      if (pick(4) == 0) parts.push_back(Formula::G(Formula::And({pool[pick(8)], pool[pick(8)]})));
      return Formula::And(std::move(parts));
    };
    for (int t = 0; t < 10; ++t) {
      const Formula x = conjunction();
      const Formula y = pick(3) == 0 ? pool[pick(8)] : conjunction();
      for (bool eventual : {false, true}) {
        const bool with = detail::implies_for_testing(x, y, eventual, true);
        const bool without = detail::implies_for_testing(x, y, eventual, false);
        EXPECT_EQ(with, without) << ltlc::ltl::to_string(x) << " => " << ltlc::ltl::to_string(y)
                                 << (eventual ? " (eventual)" : "");
        implied += with;
        if (x.is(ltlc::ltl::Op::And) && y.is(ltlc::ltl::Op::And)) ++shortcut_cases;
      }
    }
  }
  // The random cases include both answers and conjunctions on both sides.
  EXPECT_GT(implied, 500);
  EXPECT_LT(implied, 5500);
  EXPECT_GT(shortcut_cases, 1000);
}

}  // namespace
