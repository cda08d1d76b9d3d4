// Language preservation through HOA: translate random formulas, write HOA,
// read it back into a fresh dictionary (other BDD variables), and check
// that (1) writing again gives the same bytes, (2) the re-read automaton
// accepts exactly the lassos on which the independent LTL evaluator
// (frontend/lasso.h) says the formula holds, and (3) accepts_word on the
// lasso written in Spot word syntax agrees with accepts_lasso.
#include <gtest/gtest.h>

#include "automata/emptiness.h"
#include "automata/hoa.h"
#include "automata/translate.h"
#include "automata/word.h"
#include "frontend/formula_print.h"
#include "frontend/lasso.h"
#include "random_ltl.h"

namespace ltlc::automata {
namespace {

TEST(HoaLanguage, RoundTripPreservesLanguageOfTranslatedFormulas) {
  const std::uint64_t seed = testing::base_seed(777);
  std::mt19937_64 rng(seed);
  int words = 0, accepted = 0;
  for (int i = 0; i < 150; ++i) {
    const int num_aps = 1 + static_cast<int>(rng() % 4);
    ltl::Formula f = testing::random_formula(rng, 1 + static_cast<int>(rng() % 12), num_aps);
    SCOPED_TRACE("seed " + std::to_string(seed) + " formula #" + std::to_string(i) + ": " +
                 ltl::to_string(f));
    auto dict = std::make_shared<PropDict>();
    TranslateOptions opt;
    opt.buchi = (i % 3 == 0);
    if (i % 2) opt.determinism = Determinism::Nondeterministic;
    TranslateResult r = translate(f, dict, opt);
    ASSERT_TRUE(r.ok()) << render_text(r.diagnostics);
    std::string hoa = to_hoa(*r.automaton);
    auto fresh = std::make_shared<PropDict>();
    fresh->intern("zz");  // shift the BDD variables
    Automaton back = parse_hoa_or_throw(hoa, fresh);
    ASSERT_EQ(to_hoa(back), hoa);
    for (int k = 0; k < 12; ++k) {
      ltl::Lasso w = testing::random_lasso(rng, num_aps);
      bool expected = ltl::holds(f, w);
      SCOPED_TRACE("word " + ltl::to_string(w));
      EXPECT_EQ(accepts_lasso(back, w), expected);
      EXPECT_EQ(accepts_word(back, ltl::parse_word_or_throw(ltl::to_string(w))), expected);
      ++words;
      accepted += expected;
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(accepted, words / 10);
  EXPECT_LT(accepted, words - words / 10);
}

}  // namespace
}  // namespace ltlc::automata
