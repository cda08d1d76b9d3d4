// The letter classes (automata/bdd_partition.h, LetterPartition, Note [letter classes] in
// automata/bdd_partition.cpp) against brute force: each letter's cofactor by bdd_restrict.
// The same partition object serves every round, so later rounds also read the memo the
// earlier ones filled.

#include <bdd.h>
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "automata/bdd_partition.h"
#include "random_ltl.h"

namespace {

using ltlc::automata::PropDict;
namespace detail = ltlc::automata::detail;

constexpr int kProps = 5;
constexpr int kScratch = 5;

// A random BDD over the propositions and scratch variables: a disjunction of random
// conjunctions of literals and of smaller random BDDs, the shape of the tableau's
// expansions (letters guarding next-state and promise variables) and of the subset
// construction's relations.
bdd random_bdd(std::mt19937_64& rng, const std::vector<bdd>& a, const std::vector<bdd>& x,
               int depth) {
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  bdd r = bddfalse;
  const int terms = 1 + pick(4);
  for (int t = 0; t < terms; ++t) {
    bdd c = bddtrue;
    const int lits = pick(5);
    for (int l = 0; l < lits; ++l) {
      const bool prop = pick(2) == 0;
      const bdd& v = prop ? a[pick(kProps)] : x[pick(kScratch)];
      c &= pick(3) == 0 ? !v : v;
    }
    if (depth > 0 && pick(3) == 0) c &= random_bdd(rng, a, x, depth - 1);
    r |= c;
  }
  if (pick(10) == 0) r = !r;
  return r;
}

void expect_brute_force(const detail::LetterPartition::Classes& classes, const bdd& e,
                        const std::vector<bdd>& a) {
  bdd all = bddfalse;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    EXPECT_NE(classes[i].first, bddfalse);
    EXPECT_EQ(classes[i].first & all, bddfalse);  // disjoint
    all |= classes[i].first;
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(classes[i].second, classes[j].second);
  }
  EXPECT_EQ(all, bddtrue);  // they cover every letter
  for (unsigned letter = 0; letter < (1u << kProps); ++letter) {
    bdd cube = bddtrue;
    for (int p = 0; p < kProps; ++p) cube &= (letter >> p & 1) ? a[p] : !a[p];
    const bdd cof = bdd_restrict(e, cube);
    int found = 0;
    for (const auto& [g, c] : classes)
      if ((g & cube) != bddfalse) {
        ++found;
        EXPECT_EQ(c, cof);
      }
    EXPECT_EQ(found, 1);
  }
}

TEST(LetterClasses, AgreeWithBruteForce) {
  PropDict dict;
  std::vector<bdd> a, x;
  for (int i = 0; i < kProps; ++i) a.push_back(dict.literal("lc_" + std::to_string(i)));
  for (int i = 0; i < kScratch; ++i) x.push_back(bdd_ithvar(detail::scratch_var(i)));
  std::mt19937_64 rng(ltlc::automata::testing::base_seed(20261218));
  detail::LetterPartition partition;
  int several = 0;
  for (int round = 0; round < 400; ++round) {
    const bdd e = random_bdd(rng, a, x, 2);
    const auto& t = partition.classes(e);
    expect_brute_force(t, e, a);
    if (t.size() > 3) ++several;
  }
  EXPECT_GT(several, 50);  // the random BDDs do have several classes
}

// The shape of fam_kr-n's expansions in context: a disjunction of k terms a_i & x_i under
// a care set allowing one a_i at a time, k + 1 classes (hand-derived: a letter's cofactor
// is the disjunction of the x_i of its true a_i, or false).
TEST(LetterClasses, ExclusiveTermsUnderACareSet) {
  PropDict dict;
  std::vector<bdd> a, x;
  for (int i = 0; i < kProps; ++i) a.push_back(dict.literal("lcx_" + std::to_string(i)));
  for (int i = 0; i < kScratch; ++i) x.push_back(bdd_ithvar(detail::scratch_var(i)));
  bdd care = bddtrue;
  for (int i = 0; i < kProps; ++i)
    for (int j = i + 1; j < kProps; ++j) care &= !(a[i] & a[j]);
  bdd e = bddfalse;
  for (int i = 0; i < kProps; ++i) e |= a[i] & x[i];
  e &= care;
  detail::LetterPartition partition;
  const auto& t = partition.classes(e);
  // kProps classes "a_i alone" with cofactor x_i, and one with cofactor false: no a_i,
  // or letters outside `care`.
  ASSERT_EQ(t.size(), static_cast<std::size_t>(kProps + 1));
  expect_brute_force(t, e, a);
}

}  // namespace
