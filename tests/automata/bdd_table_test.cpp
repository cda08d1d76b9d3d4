// BuDDy's node table starts at the size asked for (automata/automaton.h,
// ensure_bdd_initialized): kInitialBddNodes, or LTLC_BDD_INITIAL_NODES for
// the small-table test (tests/automata/small_bdd_table.sh).  Each check
// needs a process in which nothing used BuDDy yet, as ctest gives every test
// case; in a process where an earlier test initialised BuDDy it is skipped.
#include <bdd.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "automata/automaton.h"
#include "automata/bdd_partition.h"

extern "C" {
extern int* bddrefstack;     // BuDDy's reference stack (kernel.c)
extern int* bddrefstacktop;  // and its top
}

namespace {

// Fills and frees a block of the size of the reference stack bdd_setvarnum allocates for
// `vars` variables with 0x7f bytes: the allocation it is likely to get next.
void seed_next_reference_stack(int vars) {
  const std::size_t bytes = sizeof(int) * (2 * static_cast<std::size_t>(vars) + 4);
  static void* volatile seed;
  seed = std::malloc(bytes);
  std::memset(seed, 0x7f, bytes);
  std::free(seed);
}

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

// Note [reference stack] (automata/automaton.cpp): after the variables are extended, no
// slot of BuDDy's new reference stack may hold a value that is not a node of the table,
// since a collection inside a recursive operation marks from slots not yet written.  The
// memory the new stack is likely to get (the block of its size freed last) is filled with
// 0x7f bytes first, so an uncleared stack would hold 0x7f7f7f7f.
TEST(BddTable, TheReferenceStackHoldsOnlyNodesAfterAnExtension) {
  using namespace ltlc::automata;
  ensure_bdd_initialized();
  int extensions = 0;
  for (int v = detail::allocate_low_var(); extensions < 4; v = detail::allocate_low_var()) {
    const int before = bdd_varnum();
    if (v + 1 < before) continue;  // the next allocation does not extend
    const int after = before + std::max(v + 2 - before, before / 4);
    seed_next_reference_stack(after);
    (void)detail::allocate_low_var();
    ASSERT_EQ(bdd_varnum(), after);
    ++extensions;
    for (int i = 0; i < 2 * after + 4; ++i)
      ASSERT_TRUE(bddrefstack[i] >= 0 && bddrefstack[i] < bdd_getallocnum())
          << "slot " << i << " holds " << bddrefstack[i] << " after extending to " << after;
    // The new variables work as variables.
    const bdd x = bdd_ithvar(after - 1), y = bdd_ithvar(before);
    EXPECT_EQ(bdd_nodecount(x & !y), 2);
  }
}

// The other half of Note [reference stack]: bdd_setvarnum pushes each new variable's node
// around the bdd_makenode that creates it, so a collection in the first of them marks from
// the new stack's first slot before it is written.  With the table exactly full when the
// variables are extended, a collection hook checks that every slot a collection marks
// from is a node of the table (and repairs a bad slot, so that the test fails instead of
// crashing).  Each held conjunction of two variables is exactly one new node.
int bad_slots = 0;
void check_reference_stack(int pre, bddGbcStat*) {
  if (!pre) return;
  for (int* r = bddrefstack; r < bddrefstacktop; ++r)
    if (*r < 0 || *r >= bdd_getallocnum()) {
      ++bad_slots;
      *r = 0;
    }
}

TEST(BddTable, NoCollectionMarksAnUnwrittenSlotWhenAFullTableGetsVariables) {
  using namespace ltlc::automata;
  ensure_bdd_initialized();
  bad_slots = 0;
  const bddgbchandler previous = bdd_gbc_hook(check_reference_stack);
  std::vector<bdd> held;
  int v = detail::allocate_low_var();
  while (v + 1 < bdd_varnum()) v = detail::allocate_low_var();  // the next one extends
  const int before = bdd_varnum();
  const int after = before + std::max(v + 2 - before, before / 4);
  for (int a = 0; a < before && bdd_getallocnum() > bdd_getnodenum(); ++a)
    for (int b = a + 1; b < before && bdd_getallocnum() > bdd_getnodenum(); ++b)
      held.push_back(bdd_ithvar(a) & bdd_ithvar(b));
  ASSERT_EQ(bdd_getallocnum(), bdd_getnodenum()) << "the table is not full";
  seed_next_reference_stack(after);
  (void)detail::allocate_low_var();
  bdd_gbc_hook(previous);
  ASSERT_EQ(bdd_varnum(), after);
  EXPECT_EQ(bad_slots, 0);
  for (std::size_t i = 0; i < held.size(); i += 7) EXPECT_EQ(bdd_nodecount(held[i]), 2) << i;
}

}  // namespace
