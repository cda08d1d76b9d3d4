// detail::support_vars (automata/bdd_partition.h) against BuDDy's own bdd_support, on
// random BDDs small and large (its seen set changes representation at 64 nodes).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "automata/automaton.h"
#include "automata/bdd_partition.h"

namespace ltlc::automata {
namespace {

std::vector<int> buddy_support(const bdd& f) {
  std::vector<int> vars;
  for (bdd s = bdd_support(f); s != bddtrue && s != bddfalse; s = bdd_high(s))
    vars.push_back(bdd_var(s));
  std::sort(vars.begin(), vars.end());
  return vars;
}

TEST(SupportVars, SameAsBuddySupport) {
  auto d = std::make_shared<PropDict>();
  std::vector<bdd> lits;
  for (int i = 0; i < 14; ++i) lits.push_back(d->literal(d->intern("s" + std::to_string(i))));
  std::mt19937 rng(77);
  std::size_t large = 0;
  for (int round = 0; round < 600; ++round) {
    bdd f = rng() % 2 ? bddtrue : bddfalse;
    const int terms = 1 + static_cast<int>(rng() % 12);
    for (int t = 0; t < terms; ++t) {
      bdd cube = bddtrue;
      for (int k = 0; k < 1 + static_cast<int>(rng() % 5); ++k) {
        const bdd& l = lits[rng() % lits.size()];
        cube &= rng() % 2 ? l : !l;
      }
      f = rng() % 3 == 0 ? (f ^ cube) : (f | cube);
    }
    if (bdd_nodecount(f) > 64) ++large;
    EXPECT_EQ(detail::support_vars(f), buddy_support(f)) << "round " << round;
  }
  EXPECT_GT(large, 20u);
}

}  // namespace
}  // namespace ltlc::automata
