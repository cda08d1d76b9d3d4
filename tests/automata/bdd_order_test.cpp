// The place of the scratch variables in BuDDy's order (automata/bdd_partition.h,
// scratch_var_base(); Note [scratch variables] in automata/bdd_partition.cpp): below every
// proposition, whether the propositions or the scratch variables were created first.

#include <bdd.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "automata/bdd_partition.h"

namespace {

using ltlc::automata::PropDict;
namespace detail = ltlc::automata::detail;

// The relation of a state with k edges under disjoint guards, as the subset construction
// builds it: R = OR_i (m_i & x_i) with m_i = !a_0 & ... & !a_{i-1} & a_i ("the first true
// proposition is a_i") and x_i the scratch variable of destination i.
bdd chain_relation(const std::vector<bdd>& a, const std::vector<bdd>& x) {
  bdd r = bddfalse, none_before = bddtrue;
  for (std::size_t i = 0; i < a.size(); ++i) {
    r |= none_before & a[i] & x[i];
    none_before &= !a[i];
  }
  return r;
}

// Hand-derived: with every a_i above every x_i the BDD is the chain a_0 -> a_1 -> ... ->
// a_{k-1} (low edges; the last low child is false) whose node a_i has the high child
// "x_i ? true : false": k proposition nodes and k scratch nodes, 2k in all.  With the
// scratch variables above the propositions, the cofactor under an assignment S of
// x_0..x_{j-1} is OR_{i in S} m_i | (the rest), different for every S: 2^j nodes at depth
// j, so more than 2^k in all (4 096 at k = 12).
constexpr int kEdges = 12;

TEST(BddOrder, ScratchCreatedFirstStillBelowThePropositions) {
  std::vector<bdd> x;
  for (int i = 0; i < kEdges; ++i) x.push_back(bdd_ithvar(detail::scratch_var(i)));
  PropDict dict;  // created after the scratch variables
  std::vector<bdd> a;
  int lowest_proposition = -1, highest_scratch = bdd_varnum();
  for (int i = 0; i < kEdges; ++i) {
    a.push_back(dict.literal("first_" + std::to_string(i)));
    lowest_proposition = std::max(lowest_proposition, bdd_var2level(bdd_var(a.back())));
    highest_scratch = std::min(highest_scratch, bdd_var2level(bdd_var(x[i])));
  }
  EXPECT_LT(lowest_proposition, highest_scratch);
  const bdd r = chain_relation(a, x);
  EXPECT_EQ(bdd_nodecount(r), 2 * kEdges);
  // Second opinion, independent of the order: k + 1 letter classes (first true a_i, or
  // none), each with its own cofactor.
  detail::LetterPartition partition;
  EXPECT_EQ(partition.classes(r).size(), static_cast<std::size_t>(kEdges + 1));
}

TEST(BddOrder, ScratchCreatedLaterHasTheSameShape) {
  PropDict dict;
  std::vector<bdd> a;
  for (int i = 0; i < kEdges; ++i) a.push_back(dict.literal("later_" + std::to_string(i)));
  std::vector<bdd> x;
  // Indices past the other test's: variables new to the pool unless an earlier test of
  // this process used them.
  for (int i = 0; i < kEdges; ++i) x.push_back(bdd_ithvar(detail::scratch_var(64 + i)));
  EXPECT_EQ(bdd_nodecount(chain_relation(a, x)), 2 * kEdges);
  for (int i = 0; i < kEdges; ++i) {
    EXPECT_TRUE(detail::is_scratch_var(bdd_var(x[i])));
    EXPECT_FALSE(detail::is_scratch_var(bdd_var(a[i])));
  }
}

}  // namespace
