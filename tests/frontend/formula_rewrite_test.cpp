// reduce_basics: each rule on a hand-written instance, and the second
// opinion: the rewritten formula agrees with the original on random lassos
// (the naive evaluator of random_formula.h).
#include "frontend/formula_rewrite.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "random_formula.h"

namespace ltlc::ltl {
namespace {

Formula P(std::string_view s) { return to_nnf(parse_formula_or_throw(s)); }

std::string rw(std::string_view s) { return to_string(reduce_basics(P(s))); }

TEST(ReduceBasics, EachRule) {
  EXPECT_EQ(rw("F a | F b"), to_string(P("F(a | b)")));
  EXPECT_EQ(rw("G a & G b"), to_string(P("G(a & b)")));
  EXPECT_EQ(rw("X a | X b"), to_string(P("X(a | b)")));
  EXPECT_EQ(rw("X a & X b"), to_string(P("X(a & b)")));
  EXPECT_EQ(rw("G F a | G F b"), to_string(P("G F(a | b)")));
  EXPECT_EQ(rw("F G a & F G b"), to_string(P("F G(a & b)")));
  EXPECT_EQ(rw("(a U b) | (a U c)"), to_string(P("a U (b | c)")));
  EXPECT_EQ(rw("(a U c) & (b U c)"), to_string(P("(a & b) U c")));
  EXPECT_EQ(rw("(a W b) | (a W c)"), to_string(P("a W (b | c)")));
  EXPECT_EQ(rw("(a W c) & (b W c)"), to_string(P("(a & b) W c")));
  EXPECT_EQ(rw("(a R c) | (b R c)"), to_string(P("(a | b) R c")));
  EXPECT_EQ(rw("(a R b) & (a R c)"), to_string(P("a R (b & c)")));
  EXPECT_EQ(rw("(a M c) | (b M c)"), to_string(P("(a | b) M c")));
}

TEST(ReduceBasics, NestedAndUnchanged) {
  // Merged operands are rewritten again: F(F a | F b) style nesting.
  EXPECT_EQ(rw("F(X a | X b) | F c"), to_string(P("F(X(a | b) | c)")));
  EXPECT_EQ(rw("FGp1 | FGp2 | FGp3"), to_string(P("F(Gp1 | Gp2 | Gp3)")));
  // Nothing to group.
  EXPECT_EQ(rw("a U b | c U d"), to_string(P("a U b | c U d")));
  EXPECT_EQ(rw("F a & F b"), to_string(P("F a & F b")));
  EXPECT_EQ(rw("G a | G b"), to_string(P("G a | G b")));
  EXPECT_THROW(reduce_basics(parse_formula_or_throw("!(a U b)")), std::invalid_argument);
}

TEST(ReduceBasics, PreservesMeaningOnRandomLassos) {
  std::uint64_t seed = 4242;
  if (const char* s = std::getenv("LTLC_SEED")) seed = std::strtoull(s, nullptr, 10);
  std::mt19937_64 rng(seed);
  int changed = 0;
  for (int i = 0; i < 12000; ++i) {
    Formula f = to_nnf(testing::random_formula(rng, 2 + static_cast<int>(rng() % 16), 3));
    Formula r = reduce_basics(f);
    ASSERT_TRUE(r.is_nnf()) << to_string(f);
    if (r != f) ++changed;
    for (int k = 0; k < 10; ++k) {
      testing::Lasso w = testing::random_lasso(rng, 3);
      ASSERT_EQ(testing::holds(f, w, 0), testing::holds(r, w, 0))
          << "seed " << seed << ": " << to_string(f) << " rewritten to " << to_string(r);
    }
  }
  // The test exercises the rules, not only the identity.
  EXPECT_GT(changed, 250);
}

}  // namespace
}  // namespace ltlc::ltl
