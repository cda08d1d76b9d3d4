// BuDDy's node table starts at the size asked for (automata/automaton.h,
// ensure_bdd_initialized): kInitialBddNodes, or LTLC_BDD_INITIAL_NODES for
// the small-table test (tests/automata/small_bdd_table.sh).  Each check
// needs a process in which nothing used BuDDy yet, as ctest gives every test
// case; in a process where an earlier test initialised BuDDy it is skipped.
#include <bdd.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "automata/automaton.h"

namespace {

TEST(BddTable, StartsAtTheSizeAskedFor) {
  const char* env = std::getenv("LTLC_BDD_INITIAL_NODES");
  if (env == nullptr) GTEST_SKIP() << "LTLC_BDD_INITIAL_NODES is not set";
  if (bdd_isrunning()) GTEST_SKIP() << "BuDDy was initialised by an earlier test";
  ltlc::automata::ensure_bdd_initialized();
  EXPECT_EQ(bdd_getallocnum(), std::atoi(env));  // a prime: BuDDy keeps it
}

TEST(BddTable, StartsAtTheDefaultSize) {
  if (std::getenv("LTLC_BDD_INITIAL_NODES") != nullptr) GTEST_SKIP() << "a size is asked for";
  if (bdd_isrunning()) GTEST_SKIP() << "BuDDy was initialised by an earlier test";
  ltlc::automata::ensure_bdd_initialized();
  EXPECT_EQ(bdd_getallocnum(), ltlc::automata::kInitialBddNodes);
  // A proposition takes its variable after the reserved block: the table
  // holds the block's literals without growing past a few doublings.
  ltlc::automata::PropDict dict;
  dict.intern("p");
  EXPECT_GE(bdd_varnum(), ltlc::automata::kStateVarBlock + 1);
  EXPECT_LE(bdd_getallocnum(), 4 * ltlc::automata::kInitialBddNodes);
}

}  // namespace
