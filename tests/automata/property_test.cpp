// Property tests of the translation against the independent lasso evaluator
// (frontend/lasso.h) and of the automata against each other by product
// emptiness.  Fixed seeds; on failure the seed, formula and word are printed;
// LTLC_SEED=<n> replays with another base seed.
#include <gtest/gtest.h>

#include <chrono>

#include "automata/determinize.h"
#include "automata/emptiness.h"
#include "automata/simplify.h"
#include "automata/translate.h"
#include "frontend/formula_print.h"
#include "random_ltl.h"

namespace ltlc::automata {
namespace {

#ifdef NDEBUG
constexpr int kFormulas = 1500;
constexpr int kWords = 24;
#else
constexpr int kFormulas = 150;
constexpr int kWords = 10;
#endif

Automaton must_translate(const ltl::Formula& f, const std::shared_ptr<PropDict>& dict,
                         Determinism d, bool buchi = false) {
  TranslateOptions opt;
  opt.determinism = d;
  opt.buchi = buchi;
  auto r = translate(f, dict, opt);
  if (!r.ok()) throw std::runtime_error("translation failed: " + ltl::to_string(f));
  return *r.automaton;
}

Automaton with_initial(const Automaton& a, StateId s) {
  Automaton b = a;
  b.set_initial(s);
  return b;
}

TEST(Property, AutomataAgreeWithEvaluatorAndWithEachOther) {
  const std::uint64_t seed = testing::base_seed(20261212);
  std::mt19937_64 rng(seed);
  int checked_words = 0, deterministic = 0;
  for (int i = 0; i < kFormulas; ++i) {
    const int num_aps = 1 + static_cast<int>(rng() % 5);
    const int size = 1 + static_cast<int>(rng() % 15);
    ltl::Formula f = testing::random_formula(rng, size, num_aps);
    ltl::Formula nf = ltl::Formula::Not(f);
    SCOPED_TRACE("seed " + std::to_string(seed) + " formula #" + std::to_string(i) + ": " +
                 ltl::to_string(f));
    auto dict = std::make_shared<PropDict>();
    Automaton nd = must_translate(f, dict, Determinism::Nondeterministic);
    Automaton au = must_translate(f, dict, Determinism::Auto);
    Automaton ba = must_translate(f, dict, Determinism::Nondeterministic, true);
    Automaton neg = must_translate(nf, dict, Determinism::Nondeterministic);
    Automaton neg_au = must_translate(nf, dict, Determinism::Auto);
    Automaton sm = must_translate(f, dict, Determinism::Small);
    // Small is the smaller of the deterministic and the simplified automaton.
    EXPECT_EQ(sm.num_states(), std::min(au.num_states(), nd.num_states()));
    TranslateOptions det_opt;
    det_opt.determinism = Determinism::Deterministic;
    TranslateResult det = translate(f, dict, det_opt);
    if (det.ok()) {
      EXPECT_TRUE(det.automaton->is_deterministic());
    } else {
      // Only the honest negative answer is allowed, with the TGBA attached;
      // it is never given for obligation formulas.
      EXPECT_EQ(det.status, TranslateStatus::NoDeterministic);
      EXPECT_FALSE(f.is_syntactic_obligation());
      EXPECT_TRUE(det.automaton.has_value());
    }
    TranslateOptions raw_opt;
    raw_opt.simplify = false;
    raw_opt.determinism = Determinism::Nondeterministic;
    Automaton raw = *translate(f, dict, raw_opt).automaton;
    auto tab = translate_tableau(f, dict);
    ASSERT_TRUE(tab.has_value());
    EXPECT_TRUE(ba.is_state_based());
    EXPECT_EQ(ba.num_acc_sets(), 1u);
    if (f.is_syntactic_safety()) {
      EXPECT_TRUE(au.is_deterministic());
      EXPECT_EQ(au.num_acc_sets(), 0u);
    }
    if (f.is_syntactic_obligation()) {
      EXPECT_TRUE(au.is_deterministic());
    }
    if (au.is_deterministic()) ++deterministic;
    // Languages by product emptiness: phi and !phi are disjoint, and each
    // automaton of phi is disjoint from each of !phi.
    EXPECT_TRUE(is_empty(product(nd, neg)));
    EXPECT_TRUE(is_empty(product(au, neg)));
    EXPECT_TRUE(is_empty(product(nd, neg_au)));
    EXPECT_TRUE(is_empty(product(ba, neg)));
    EXPECT_TRUE(is_empty(product(au, neg_au)));
    EXPECT_TRUE(is_empty(product(sm, neg_au)));
    // The deterministic automaton accepts at least what nd accepts.
    if (au.is_deterministic() && is_weak(au)) {
      EXPECT_TRUE(is_empty(product(nd, complement_deterministic_weak(au))));
    }
    for (int k = 0; k < kWords; ++k) {
      ltl::Lasso w = testing::random_lasso(rng, num_aps);
      const bool expected = ltl::holds(f, w);
      SCOPED_TRACE("word " + ltl::to_string(w) + (expected ? " (holds)" : " (fails)"));
      EXPECT_EQ(accepts_lasso(nd, w), expected);
      EXPECT_EQ(accepts_lasso(au, w), expected);
      EXPECT_EQ(accepts_lasso(sm, w), expected);
      EXPECT_EQ(accepts_lasso(ba, w), expected);
      EXPECT_EQ(accepts_lasso(neg, w), !expected);
      if (k < 4) {
        EXPECT_EQ(accepts_lasso(*tab, w), expected);
        EXPECT_EQ(accepts_lasso(raw, w), expected);
        if (det.ok()) {
          EXPECT_EQ(accepts_lasso(*det.automaton, w), expected);
        }
      }
      ++checked_words;
    }
    if (::testing::Test::HasFailure()) break;  // one counterexample is enough
  }
  RecordProperty("words", checked_words);
  RecordProperty("deterministic", deterministic);
}

// Direct simulation against the tableau it reduces: the same language (by
// products with the automaton of the negation, and on random words) and
// never more states than the bisimulation quotient.
TEST(Property, DirectSimulationPreservesLanguage) {
  const std::uint64_t seed = testing::base_seed(4711);
  std::mt19937_64 rng(seed);
  int reduced = 0;
  for (int i = 0; i < kFormulas / 2; ++i) {
    const int num_aps = 1 + static_cast<int>(rng() % 3);
    ltl::Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 14), num_aps);
    SCOPED_TRACE("seed " + std::to_string(seed) + " formula: " + ltl::to_string(f));
    auto dict = std::make_shared<PropDict>();
    auto tab = translate_tableau(f, dict);
    ASSERT_TRUE(tab.has_value());
    Automaton pruned = prune(*tab);
    Automaton sim = reduce_direct_simulation(pruned);
    Automaton bis = merge_bisimilar(pruned);
    EXPECT_LE(sim.num_states(), bis.num_states());
    if (sim.num_states() < bis.num_states()) ++reduced;
    Automaton neg = must_translate(ltl::Formula::Not(f), dict, Determinism::Nondeterministic);
    EXPECT_TRUE(is_empty(product(sim, neg)));
    for (int k = 0; k < kWords; ++k) {
      ltl::Lasso w = testing::random_lasso(rng, num_aps);
      EXPECT_EQ(accepts_lasso(sim, w), ltl::holds(f, w)) << ltl::to_string(w);
    }
    if (::testing::Test::HasFailure()) break;
  }
  // The sample above is small in Debug builds; look further (same seed
  // stream) for a formula the simulation reduces below bisimulation, so the
  // comparison is never vacuous, and check that one's language too.
  for (int i = 0; reduced == 0 && i < 3000 && !::testing::Test::HasFailure(); ++i) {
    const int num_aps = 1 + static_cast<int>(rng() % 3);
    ltl::Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 14), num_aps);
    SCOPED_TRACE("seed " + std::to_string(seed) + " formula: " + ltl::to_string(f));
    auto dict = std::make_shared<PropDict>();
    auto tab = translate_tableau(f, dict);
    ASSERT_TRUE(tab.has_value());
    Automaton pruned = prune(*tab);
    Automaton sim = reduce_direct_simulation(pruned);
    if (sim.num_states() >= merge_bisimilar(pruned).num_states()) continue;
    ++reduced;
    Automaton neg = must_translate(ltl::Formula::Not(f), dict, Determinism::Nondeterministic);
    EXPECT_TRUE(is_empty(product(sim, neg)));
  }
  RecordProperty("reduced_below_bisimulation", reduced);
  EXPECT_GT(reduced, 0);
}

// Note [promises per goal] (translate.cpp): every candidate's tableau with one promise
// per goal instead of per eventuality, the translation and the raw tableau against the
// lasso evaluator, and the translation against the automaton of the negation built
// with promises per eventuality.  Small random formulas over few propositions, where
// eventualities often share a goal; the count of tableaux with fewer acceptance sets
// than with promises per eventuality shows that the sample is not vacuous.
TEST(Property, GoalPromisesAgreeWithEvaluator) {
  const std::uint64_t seed = testing::base_seed(20261218);
  std::mt19937_64 rng(seed);
  int fewer_sets = 0;
  for (int i = 0; i < kFormulas / 3; ++i) {
    const int num_aps = 1 + static_cast<int>(rng() % 3);
    ltl::Formula f = testing::random_formula(rng, 4 + static_cast<int>(rng() % 14), num_aps);
    SCOPED_TRACE("seed " + std::to_string(seed) + " formula #" + std::to_string(i) + ": " +
                 ltl::to_string(f));
    auto dict = std::make_shared<PropDict>();
    Automaton neg = must_translate(ltl::Formula::Not(f), dict, Determinism::Nondeterministic);
    auto per_eventuality = translate_tableau(f, dict);
    detail::set_goal_promises_everywhere(true);
    Automaton nd = must_translate(f, dict, Determinism::Nondeterministic);
    auto tab = translate_tableau(f, dict);
    detail::set_goal_promises_everywhere(false);
    ASSERT_TRUE(tab.has_value());
    ASSERT_TRUE(per_eventuality.has_value());
    if (tab->num_acc_sets() < per_eventuality->num_acc_sets()) ++fewer_sets;
    EXPECT_TRUE(is_empty(product(nd, neg)));
    for (int k = 0; k < kWords; ++k) {
      ltl::Lasso w = testing::random_lasso(rng, num_aps);
      const bool expected = ltl::holds(f, w);
      SCOPED_TRACE("word " + ltl::to_string(w) + (expected ? " (holds)" : " (fails)"));
      EXPECT_EQ(accepts_lasso(nd, w), expected);
      EXPECT_EQ(accepts_lasso(*tab, w), expected);
    }
    if (::testing::Test::HasFailure()) break;
  }
  RecordProperty("fewer_sets", fewer_sets);
  EXPECT_GT(fewer_sets, 0);
}

// Minimality of the deterministic results, checked independently of the
// partition refinement: every two states of a minimal deterministic automaton
// have different languages (checked by products with complements).
TEST(Property, DeterministicResultsHavePairwiseDistinctStates) {
  const std::uint64_t seed = testing::base_seed(777);
  std::mt19937_64 rng(seed);
  int checked = 0;
  for (int i = 0; i < kFormulas / 5; ++i) {
    const int num_aps = 1 + static_cast<int>(rng() % 3);
    ltl::Formula f = testing::random_formula(rng, 1 + static_cast<int>(rng() % 12), num_aps);
    SCOPED_TRACE("seed " + std::to_string(seed) + " formula: " + ltl::to_string(f));
    auto dict = std::make_shared<PropDict>();
    TranslateOptions opt;
    auto r = translate(f, dict, opt);
    ASSERT_TRUE(r.ok());
    if (!r.minimal_deterministic) continue;
    const Automaton& a = *r.automaton;
    ASSERT_TRUE(a.is_deterministic());
    ASSERT_TRUE(is_weak(a));
    if (a.num_states() > 12) continue;
    for (StateId s = 0; s < a.num_states(); ++s)
      for (StateId t = s + 1; t < a.num_states(); ++t) {
        Automaton as = with_initial(a, s), at = with_initial(a, t);
        bool s_in_t = is_empty(product(as, complement_deterministic_weak(at)));
        bool t_in_s = is_empty(product(at, complement_deterministic_weak(as)));
        EXPECT_FALSE(s_in_t && t_in_s) << "states " << s << " and " << t << " are equivalent";
      }
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

// The evaluator itself: unrolling the cycle once, or shifting by one letter
// (X), must not change the answers.
TEST(Property, LassoEvaluatorIsConsistentUnderUnrollingAndShift) {
  const std::uint64_t seed = testing::base_seed(4242);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < kFormulas; ++i) {
    const int num_aps = 1 + static_cast<int>(rng() % 4);
    ltl::Formula f = testing::random_formula(rng, 1 + static_cast<int>(rng() % 15), num_aps);
    ltl::Lasso w = testing::random_lasso(rng, num_aps);
    SCOPED_TRACE(ltl::to_string(f) + " on " + ltl::to_string(w));
    ltl::Lasso unrolled = w;
    unrolled.prefix.insert(unrolled.prefix.end(), w.cycle.begin(), w.cycle.end());
    std::rotate(unrolled.cycle.begin(), unrolled.cycle.begin() + 1, unrolled.cycle.end());
    unrolled.prefix.push_back(w.cycle.front());
    ltl::Lasso shifted = w;
    if (!shifted.prefix.empty()) {
      shifted.prefix.erase(shifted.prefix.begin());
    } else {
      std::rotate(shifted.cycle.begin(), shifted.cycle.begin() + 1, shifted.cycle.end());
    }
    const bool v = ltl::holds(f, w);
    EXPECT_EQ(ltl::holds(f, unrolled), v);
    EXPECT_EQ(ltl::holds(ltl::Formula::X(f), w), ltl::holds(f, shifted));
    EXPECT_EQ(ltl::holds(ltl::Formula::Not(f), w), !v);
    if (::testing::Test::HasFailure()) break;
  }
}

}  // namespace
}  // namespace ltlc::automata
