// simplify_ltl: hand-derived rewrites of single rules, and two second
// opinions on random formulas: the independent lasso evaluator
// (frontend/lasso.h), and product emptiness of the translation of the
// simplified formula with the translation of the original's negation.
#include "automata/ltl_simplify.h"

#include <gtest/gtest.h>

#include "automata/emptiness.h"
#include "automata/translate.h"
#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "random_ltl.h"

namespace ltlc::automata {
namespace {

using ltl::Formula;

std::string simp(std::string_view s) {
  auto dict = std::make_shared<PropDict>();
  return ltl::to_string(simplify_ltl(ltl::parse_formula_or_throw(s), dict));
}
std::string nnf(std::string_view s) {
  return ltl::to_string(ltl::to_nnf(ltl::parse_formula_or_throw(s)));
}

TEST(SimplifyLtl, BasicRules) {
  EXPECT_EQ(simp("F(a U b)"), nnf("F b"));
  EXPECT_EQ(simp("F(a M b)"), nnf("F(a & b)"));
  EXPECT_EQ(simp("G(a R b)"), nnf("G b"));
  EXPECT_EQ(simp("G(a W b)"), nnf("G(a | b)"));
  EXPECT_EQ(simp("F X a"), nnf("X F a"));
  EXPECT_EQ(simp("G X a"), nnf("X G a"));
  EXPECT_EQ(simp("G F(a | X b)"), nnf("G F(a | b)"));
  EXPECT_EQ(simp("F G(a & X b)"), nnf("F G(a & b)"));
  EXPECT_EQ(simp("F G(a & F b)"), nnf("G(F b & F G a)"));  // FG a & GF b, then G(e) & q = G(e & q)
  EXPECT_EQ(simp("X a U X b"), nnf("X(a U b)"));
  EXPECT_EQ(simp("a U G a"), nnf("G a"));
  EXPECT_EQ(simp("a U (b | G a)"), nnf("a W b"));
  EXPECT_EQ(simp("a U (b & a)"), nnf("b M a"));
  EXPECT_EQ(simp("a R (b | a)"), nnf("b W a"));
  EXPECT_EQ(simp("F b & (a U b)"), nnf("a U b"));
  EXPECT_EQ(simp("G a | (a U b)"), nnf("a W b"));
  EXPECT_EQ(simp("a & X G a"), nnf("G a"));
  EXPECT_EQ(simp("a | X F a"), nnf("F a"));
  EXPECT_EQ(simp("F a | F b"), nnf("F(a | b)"));
  EXPECT_EQ(simp("G a & G b"), nnf("G(a & b)"));
}

TEST(SimplifyLtl, EventualAndUniversalRules) {
  EXPECT_EQ(simp("X G F a"), nnf("G F a"));
  EXPECT_EQ(simp("F G F a"), nnf("G F a"));
  EXPECT_EQ(simp("a U F b"), nnf("F b"));
  EXPECT_EQ(simp("G a W b"), nnf("G a | b"));
  EXPECT_EQ(simp("a R G b"), nnf("G b"));
  // The suspendable family G(p0 & X F(p1 & X F p2)): one state with three sets.
  EXPECT_EQ(simp("G(p0 & X F(p1 & X F p2))"), nnf("G(p0 & F p1 & F p2)"));
  EXPECT_EQ(simp("G(p0 & XF(p1 & XF(p2 & XF p3)))"), nnf("G(p0 & F p1 & F p2 & F p3)"));
  EXPECT_EQ(simp("G(a | G F b)"), nnf("G a | G F b"));
}

// Note [parity folding] and the rules for F(f & q), GF(f & e), FG(f | u)
// (docs/automata.md, "Formula rewriting"), derived by hand.
TEST(SimplifyLtl, ParityAndSuspensionRules) {
  // a xor (!a xor X b) = true xor X b = X !b; (a xor !a) <-> f = true <-> f = f.
  EXPECT_EQ(simp("a xor (!a xor X b)"), nnf("X !b"));
  EXPECT_EQ(simp("(a xor !a) <-> F b"), nnf("F b"));
  EXPECT_EQ(simp("!((a | !a) xor G b)"), nnf("G b"));
  EXPECT_EQ(simp("F b xor (c xor F b)"), nnf("c"));
  // Chains whose Boolean part is not constant stay as the normal form has them.
  EXPECT_EQ(simp("a xor X b"), nnf("a xor X b"));
  // F(f & q) = F f & q; here F a & G F a, then G F a => F a.
  EXPECT_EQ(simp("F(a & G F a)"), nnf("G F a"));
  EXPECT_EQ(simp("F(a & G F b)"), nnf("F a & G F b"));
  // GF(f & e) for a pure eventuality e that is not an F: GF(a & X X F b) = G(F a & F b).
  EXPECT_EQ(simp("G F(a & X X F b)"), nnf("G(F a & F b)"));
  EXPECT_EQ(simp("G F(X X F !b & (!b | X F c))"), nnf("G F !b"));
  // FG(f | u) = F(G f | u) for a purely universal u that is not a G.
  EXPECT_EQ(simp("F G(a | X G b)"), nnf("F(G a | G b)"));
}

// Note [suspendable operands of binary operators] and the implication rules
// for an R, M, U or W right operand, derived by hand.
TEST(SimplifyLtl, OperandRules) {
  EXPECT_EQ(simp("a R (b | G F c)"), nnf("G F c | (a R b)"));
  EXPECT_EQ(simp("a U (b & G F c)"), nnf("G F c & (a U b)"));
  EXPECT_EQ(simp("a M (b & F G c)"), nnf("F G c & (a M b)"));
  EXPECT_EQ(simp("a W (b | F G c)"), nnf("F G c | (a W b)"));
  // Not for M with |, nor W with &.
  EXPECT_EQ(simp("a M (b | G F c)"), nnf("a M (b | G F c)"));
  EXPECT_EQ(simp("a W (b & G F c)"), nnf("a W (b & G F c)"));
  // f W (g R h) = g R h if f => h, and the others of that family.
  EXPECT_EQ(simp("(a & b) W (c R a)"), nnf("c R a"));
  EXPECT_EQ(simp("(a & b) U (c M a)"), nnf("c M a"));
  EXPECT_EQ(simp("a R (c U (a & b))"), nnf("c U (a & b)"));
  EXPECT_EQ(simp("a M (c U (a & b))"), nnf("c U (a & b)"));
  // G !a | F(a & e) = !a W (a & e) for a pure eventuality e; not for others.
  EXPECT_EQ(simp("G !a | F(a & F b)"), nnf("!a W (a & F b)"));
  EXPECT_EQ(simp("G !a | F(a & b)"), nnf("G !a | F(a & b)"));
}

// f R b = b when b => G b (and its dual f U b = b when F b => b): rules
// that ask the containment oracle (here: emptiness of the product of the unrewritten
// translations of f and !g, as translate() asks).
TEST(SimplifyLtl, ContainmentOfInvariantAndEventualOperands) {
  TranslateOptions raw;
  raw.determinism = Determinism::Nondeterministic;
  raw.rewrite = false;
  auto with_oracle = [&](std::string_view s) {
    auto dict = std::make_shared<PropDict>();
    LtlSimplifyOptions o;
    o.contained = [&](const Formula& a, const Formula& b) {
      auto ta = translate(a, dict, raw);
      auto tnb = translate(Formula::Not(b), dict, raw);
      return ta.ok() && tnb.ok() && is_empty(product(*ta.automaton, *tnb.automaton));
    };
    return ltl::to_string(simplify_ltl(ltl::parse_formula_or_throw(s), dict, o));
  };
  // X(X G c M (a | c)) holds at one position iff at all: the R disappears.
  EXPECT_EQ(with_oracle("X F(F d R b) R X((false R X G c) M (a | c))"),
            nnf("X((a | c) & X((a | c) U G c))"));
  // Without the oracle, the rule does not apply.
  EXPECT_EQ(simp("X F(F d R b) R X((false R X G c) M (a | c))"),
            nnf("X(F(F d R b) R (X((a | c) U G c) & (a | c)))"));
}

TEST(SimplifyLtl, ImplicationRules) {
  EXPECT_EQ(simp("a & (a | b)"), nnf("a"));
  EXPECT_EQ(simp("G a & F a"), nnf("G a"));
  EXPECT_EQ(simp("a U (a & b)"), nnf("b M a"));
  EXPECT_EQ(simp("(a & b) U a"), nnf("a"));
  EXPECT_EQ(simp("!a U a"), nnf("F a"));
  EXPECT_EQ(simp("a W (b W c)"), nnf("a W (b W c)"));
  EXPECT_EQ(simp("a & !a"), "false");
  EXPECT_EQ(simp("G a & F !a"), "false");
  EXPECT_EQ(simp("G a | F !a"), "true");
  EXPECT_EQ(simp("(a U b) | b"), nnf("a U b"));
  EXPECT_EQ(simp("(a R b) & b"), nnf("a R b"));
}

TEST(SimplifyLtl, PreservesMeaningOnRandomLassos) {
  const std::uint64_t seed = testing::base_seed(20261217);
  std::mt19937_64 rng(seed);
  int changed = 0;
  for (int i = 0; i < 6000; ++i) {
    Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 20), 3);
    auto dict = std::make_shared<PropDict>();
    Formula r = simplify_ltl(f, dict);
    ASSERT_TRUE(r.is_nnf()) << ltl::to_string(f);
    if (r != ltl::to_nnf(f)) ++changed;
    for (int k = 0; k < 12; ++k) {
      ltl::Lasso w = testing::random_lasso(rng, 3);
      ASSERT_EQ(ltl::holds(f, w), ltl::holds(r, w))
          << "seed " << seed << ": " << ltl::to_string(f) << " simplified to " << ltl::to_string(r)
          << " on " << ltl::to_string(w);
    }
  }
  EXPECT_GT(changed, 1500);  // the rules fire, not only the identity
}

// The optional rules, each derived by hand from the one-step expansions
// (docs/automata.md, "Formula rewriting").
TEST(SimplifyLtl, OptionalRules) {
  auto with = [](std::string_view s, const LtlSimplifyOptions& o) {
    auto dict = std::make_shared<PropDict>();
    return ltl::to_string(simplify_ltl(ltl::parse_formula_or_throw(s), dict, o));
  };
  LtlSimplifyOptions def, plain, split;
  plain.lift_next = false;
  plain.join_eventualities = false;
  split.split_weak_until = true;
  EXPECT_EQ(with("(X a) U b", def), nnf("b | X(b M a)"));
  EXPECT_EQ(with("(X a) U b", plain), nnf("X a U b"));
  EXPECT_EQ(with("(X a) R b", def), nnf("b & X(b W a)"));
  // G F a | F b, then F(GF a | b) as F q = q for the suspendable G F a.
  EXPECT_EQ(with("F a W F b", def), nnf("F(b | G F a)"));
  EXPECT_EQ(with("F a W F b", plain), nnf("F a W F b"));
  EXPECT_EQ(with("a W F b", def), nnf("a W F b"));
  EXPECT_EQ(with("a W F b", split), nnf("G a | F b"));
  EXPECT_EQ(with("a M G b", split), nnf("F a & G b"));
  // e R g = (e & g) | G g, u U g = (u | g) & F g (hand-derived: e holds at some
  // position iff at the first; u at the first iff at all).
  LtlSimplifyOptions release = split;
  release.split_release = true;
  EXPECT_EQ(with("F a R (b W c)", release), nnf("(F a & (b W c)) | G(b | c)"));
  EXPECT_EQ(with("G a U (b M c)", release), nnf("(G a | (b M c)) & F(b & c)"));
  EXPECT_EQ(with("F a R (b W c)", split), nnf("F a R (b W c)"));
}

// Every rewriting variant that translate() tries, including the rules
// that ask a containment oracle (here: emptiness of the product of the
// unrewritten translations of f and !g), keeps the meaning.
TEST(SimplifyLtl, VariantsPreserveMeaningOnRandomLassos) {
  const std::uint64_t seed = testing::base_seed(20261218);
  std::mt19937_64 rng(seed);
  TranslateOptions raw;
  raw.determinism = Determinism::Nondeterministic;
  raw.rewrite = false;
  int by_oracle = 0;
  for (int i = 0; i < 1500; ++i) {
    Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 14), 3);
    auto dict = std::make_shared<PropDict>();
    LtlSimplifyOptions plain, split, oracle, release;
    plain.lift_next = false;
    plain.join_eventualities = false;
    split.split_weak_until = true;
    release.split_weak_until = true;
    release.split_release = true;
    oracle.contained = [&](const Formula& a, const Formula& b) {
      auto ta = translate(a, dict, raw);
      auto tnb = translate(Formula::Not(b), dict, raw);
      return ta.ok() && tnb.ok() && is_empty(product(*ta.automaton, *tnb.automaton));
    };
    const Formula without = simplify_ltl(f, dict);
    std::vector<Formula> variants = {simplify_ltl(f, dict, release), simplify_ltl(f, dict, plain),
                                     simplify_ltl(f, dict, split), simplify_ltl(f, dict, oracle)};
    if (variants.back() != without) ++by_oracle;
    for (const Formula& r : variants) {
      ASSERT_TRUE(r.is_nnf()) << ltl::to_string(f);
      for (int k = 0; k < 12; ++k) {
        ltl::Lasso w = testing::random_lasso(rng, 3);
        ASSERT_EQ(ltl::holds(f, w), ltl::holds(r, w))
            << "seed " << seed << ": " << ltl::to_string(f) << " rewritten to " << ltl::to_string(r)
            << " on " << ltl::to_string(w);
      }
    }
  }
  EXPECT_GT(by_oracle, 10);  // the containment rules fire
}

TEST(SimplifyLtl, SimplifiedTimesNegationIsEmpty) {
  const std::uint64_t seed = testing::base_seed(1217);
  std::mt19937_64 rng(seed);
  TranslateOptions raw;
  raw.determinism = Determinism::Nondeterministic;
  raw.rewrite = false;
  for (int i = 0; i < 400; ++i) {
    Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 14), 3);
    auto dict = std::make_shared<PropDict>();
    Formula r = simplify_ltl(f, dict);
    auto a = translate(r, dict, raw);
    auto na = translate(Formula::Not(f), dict, raw);
    ASSERT_TRUE(a.ok() && na.ok()) << ltl::to_string(f);
    EXPECT_TRUE(is_empty(product(*a.automaton, *na.automaton)))
        << "seed " << seed << ": " << ltl::to_string(f) << " -> " << ltl::to_string(r);
    // And the other way: the negation of the simplified formula excludes f.
    auto nr = translate(Formula::Not(r), dict, raw);
    auto fa = translate(f, dict, raw);
    ASSERT_TRUE(nr.ok() && fa.ok());
    EXPECT_TRUE(is_empty(product(*fa.automaton, *nr.automaton)))
        << "seed " << seed << ": " << ltl::to_string(f) << " -> " << ltl::to_string(r);
  }
}

// Note [split rules met]: a rewriting that met no rule decided by split_weak_until or
// split_release returns what the rewritings with them return (and one that met no rule
// of the plain rewriting's options, what the plain rewriting returns), checked by running
// them (without a containment oracle, and with one that decides containment by the
// emptiness of a product of tableaux, as translate()'s does); and the predictions hold
// often enough to matter.
TEST(SimplifyLtl, SplitRulesNotMetMeanSameSplitRewritings) {
  std::mt19937_64 rng(testing::base_seed(20261221));
  int predicted = 0, differed = 0, plain_predicted = 0, plain_differed = 0;
  for (int i = 0; i < 3000; ++i) {
    Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 20), 3);
    auto dict = std::make_shared<PropDict>();
    LtlSimplifyOptions opt;
    if (i % 2 == 1)
      opt.contained = [dict](const Formula& a, const Formula& b) {
        auto ta = translate_tableau(a, dict, 64, false);
        auto tb = translate_tableau(ltl::to_nnf(Formula::Not(b)), dict, 64, false);
        return ta && tb && ta->num_acc_sets() + tb->num_acc_sets() <= 32 &&
               is_empty_product(*ta, *tb);
      };
    LtlSimplifier full(dict, opt);
    const Formula r = full.simplify(f);
    LtlSimplifyOptions split = opt;
    split.split_weak_until = true;
    LtlSimplifyOptions split_release = split;
    split_release.split_release = true;
    const Formula rs = LtlSimplifier(dict, split).simplify(f);
    const Formula rr = LtlSimplifier(dict, split_release).simplify(f);
    if (!full.met_split_rule()) {
      ++predicted;
      EXPECT_EQ(rs, r) << ltl::to_string(f);
      EXPECT_EQ(rr, r) << ltl::to_string(f);
    }
    if (rs != r || rr != r) ++differed;
    // Likewise the plain rewriting of translate() (Note [rewriting variants]).
    LtlSimplifyOptions plain;
    plain.lift_next = false;
    plain.join_eventualities = false;
    const Formula rp = LtlSimplifier(dict, plain).simplify(f);
    if (!full.met_plain_rule()) {
      ++plain_predicted;
      EXPECT_EQ(rp, r) << ltl::to_string(f);
    }
    if (rp != r) ++plain_differed;
  }
  EXPECT_GT(plain_predicted, 1000);
  EXPECT_GT(plain_differed, 100);
  EXPECT_GT(predicted, 1500);
  EXPECT_GT(differed, 100);  // the split rules fire on the others
}

}  // namespace
}  // namespace ltlc::automata
