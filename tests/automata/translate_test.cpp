// Unit tests of the translation and its simplifications: sizes of known
// automata (cross-checked with Spot's ltl2tgba where stated), determinism,
// status codes.
#include "automata/translate.h"

#include <gtest/gtest.h>

#include <fstream>

#include "automata/degeneralize.h"
#include "automata/emptiness.h"
#include "automata/hoa.h"
#include "automata/simplify.h"
#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "frontend/lasso.h"
#include "random_ltl.h"

namespace ltlc::automata {
namespace {

struct Size {
  std::size_t states, edges;
  unsigned acc;
  bool det;
};

Size size_of(const std::string& text, Determinism d = Determinism::Auto) {
  auto dict = std::make_shared<PropDict>();
  TranslateOptions opt;
  opt.determinism = d;
  auto r = translate(ltl::parse_formula_or_throw(text), dict, opt);
  EXPECT_TRUE(r.ok()) << text;
  if (!r.ok()) return {0, 0, 0, false};
  const Automaton& a = *r.automaton;
  return {a.num_states(), a.num_edges(), a.num_acc_sets(), a.is_deterministic()};
}

// The default translation of `text` against the formula's semantics on 600 random
// lassos over p0, p1, ... (the formula's own number of propositions when num_aps is 0),
// renamed to `names` when given; *held counts the lassos the formula holds on.
void expect_agrees_with_evaluator(const char* text, std::mt19937_64& rng, int num_aps = 0,
                                  const std::vector<std::string>& names = {},
                                  int* held = nullptr) {
  SCOPED_TRACE(text);
  auto dict = std::make_shared<PropDict>();
  const ltl::Formula f = ltl::parse_formula_or_throw(text);
  TranslateOptions opt;
  opt.determinism = Determinism::Nondeterministic;
  TranslateResult r = translate(f, dict, opt);
  ASSERT_TRUE(r.ok());
  if (num_aps == 0) num_aps = static_cast<int>(f.atomic_propositions().size());
  for (int i = 0; i < 600; ++i) {
    ltl::Lasso w = testing::random_lasso(rng, num_aps);
    if (!names.empty()) w.aps = names;
    const bool holds = ltl::holds(f, w);
    ASSERT_EQ(accepts_lasso(*r.automaton, w), holds) << ltl::to_string(w);
    if (held != nullptr) *held += holds;
  }
}

// A shortcut behind a test-only switch against the path without it: every one of
// `count` random formulas (seed `seed`) must get the automaton and the method it gets
// with the switch off.
void expect_switch_changes_no_automaton(std::uint64_t seed, int count, void (*set)(bool)) {
  std::mt19937_64 rng(testing::base_seed(seed));
  std::vector<ltl::Formula> fs;
  for (int i = 0; i < count; ++i)
    fs.push_back(testing::random_formula(rng, 8 + i % 18, 3 + i % 3));
  auto result_of = [](const ltl::Formula& f) {
    TranslateResult r = translate(f, std::make_shared<PropDict>(), {});
    return r.ok() ? r.method + "\n" + to_hoa(*r.automaton) : std::string("error");
  };
  set(false);
  std::vector<std::string> full;
  for (const ltl::Formula& f : fs) full.push_back(result_of(f));
  set(true);
  for (std::size_t i = 0; i < fs.size(); ++i)
    EXPECT_EQ(result_of(fs[i]), full[i]) << ltl::to_string(fs[i]);
}

#define EXPECT_SIZE(F, D, S, E, A) \
  do {                             \
    Size z_ = size_of(F, D);       \
    EXPECT_EQ(z_.states, S) << F;  \
    EXPECT_EQ(z_.edges, E) << F;   \
    EXPECT_EQ(z_.acc, A) << F;     \
  } while (0)

constexpr auto kNd = Determinism::Nondeterministic;
constexpr auto kAuto = Determinism::Auto;

TEST(Translate, KnownTgbaSizes) {
  // Sizes as given by Spot 2.x `ltl2tgba` (default options) for these formulas.
  EXPECT_SIZE("a U b", kNd, 2u, 3u, 1u);
  EXPECT_SIZE("G F a", kNd, 1u, 2u, 1u);
  EXPECT_SIZE("F G a", kNd, 2u, 3u, 1u);
  EXPECT_SIZE("G a", kNd, 1u, 1u, 0u);
  EXPECT_SIZE("G F a & G F b", kNd, 1u, 4u, 2u);
  EXPECT_SIZE("true", kNd, 1u, 1u, 0u);
  EXPECT_SIZE("false", kNd, 1u, 0u, 0u);
  EXPECT_SIZE("a", kNd, 2u, 2u, 0u);
  EXPECT_SIZE("X a", kNd, 3u, 3u, 0u);
}

// Note [operand-wise implications]: G p0 implies p1 R p0, so the tableau state reached
// once G p0 is chosen, `G p0 & (p1 R p0)`, is `G p0`.  Hand-derived: F G p0 & (p1 R p0)
// needs a state where p1 R p0 is pending, one where only F G p0 is (after p0 & p1),
// and G p0; 4 states before (the fourth was `G p0 & (p1 R p0)`, with G p0's language).
// The languages are checked against the formula's semantics on random lassos.
TEST(Translate, OperandwiseImplicationsDropImpliedConjuncts) {
  EXPECT_SIZE("F G p0 & (p1 R p0)", kNd, 3u, 6u, 1u);
  EXPECT_SIZE("(p2 U G p0) & (p1 R p0)", kNd, 3u, 6u, 1u);
  EXPECT_SIZE("F G p0 & X(p1 R p0)", kNd, 4u, 7u, 1u);
  std::mt19937_64 rng(testing::base_seed(20261219));
  for (const char* text : {"F G p0 & (p1 R p0)", "(p2 U G p0) & (p1 R p0)", "F G p0 & X(p1 R p0)",
                           "F(p2 & G p0) & (p1 W p0) & X(p2 M p0)", "(p1 U p0) & G F((p2 U p0))",
                           "G(p1 | X p0) & F G X(p1 | p0)"})
    expect_agrees_with_evaluator(text, rng);
}

// Note [simulation order] (simplify.cpp): the full rewriting is also simplified with the
// backward simulation first in each round, and that candidate is kept when strictly
// smaller.  Sizes: Spot 2.12.1's ltl2tgba has 17, 11 and 14 states on these (before this
// candidate ltlc had 19, 11 and 14; the automata are checked equivalent to Spot's by
// ltlcross, docs/automata.md); here the languages are checked against the formulas'
// semantics on random lassos.  The first has 15 states (74 edges) since the merges of
// Note [transient states by backward simulation] and of cyclic states in Note [transient
// states by simulation] (equivalent to Spot's 17-state automaton: autfilt
// --equivalent-to).
TEST(Translate, BackwardFirstCandidateIsKeptWhenSmaller) {
  EXPECT_SIZE("((p4 R F(p1 | p3)) R F p3) M (p0 R F(p0 | X F !G p4))", kNd, 15u, 74u, 2u);
  EXPECT_SIZE("!(F p4 -> G((p4 & G p2) | G(p3 W (!p1 & G F p4))))", kNd, 10u, 32u, 1u);
  EXPECT_SIZE("(p2 & (p4 U F p3)) W (F(!p1 <-> (X p2 M 1)) U G(p3 <-> F p4))", kNd, 13u, 45u, 1u);
  std::mt19937_64 rng(testing::base_seed(20261220));
  for (const char* text : {"((p4 R F(p1 | p3)) R F p3) M (p0 R F(p0 | X F !G p4))",
                           "!(F p4 -> G((p4 & G p2) | G(p3 W (!p1 & G F p4))))",
                           "(p2 & (p4 U F p3)) W (F(!p1 <-> (X p2 M 1)) U G(p3 <-> F p4))"})
    expect_agrees_with_evaluator(text, rng, 5);
}

// Note [promises per goal], the goal read by the dominated moves: `G(X F !b U (d U !b))`
// and `G!(((a <-> b) M (Xb W 0)) R ((b M Gd) R b))` (seed 606 of the random sets) both
// have the language G F !b (whenever b holds, X F !b holds if !b comes again; if b
// holds forever from some point, `d U !b` never does), whose smallest TGBA is one state
// with a b self-loop and a !b self-loop in the one acceptance set: 1 state, 2 edges,
// 1 set (Spot 2.12.1's ltl2tgba too).  They had 3 and 6 states while postponing `d U !b`
// under b was not forced, as postponing `F !b` is.  And the variant with promises per
// goal: `G(F X X c U (b U X c))`, where `(F X X c) U (b U X c)` and `b U X c` promise
// `F X c`, has Spot's size, 5 states, 13 edges and 2 sets (6 states and 3 sets without
// the variant).
TEST(Translate, GoalPromisesShareTheSetsOfOneGoal) {
  EXPECT_SIZE("G(X F !b U (d U !b))", kNd, 1u, 2u, 1u);
  EXPECT_SIZE("G!(((a <-> b) M (Xb W 0)) R ((b M Gd) R b))", kNd, 1u, 2u, 1u);
  EXPECT_SIZE("G(F X X c U (b U X c))", kNd, 5u, 13u, 2u);
}

// The acceptance sets of the unsimplified tableau (one per promise variable created):
// with promises per goal, one per distinct goal (Note [promises per goal]: through U, F,
// M and disjunctions), otherwise one per eventuality.  Hand-counted: the four
// eventualities of the first formula all have the goal a; the three of the second have
// the goals a, b and a | b; `a M b` has the goal a & b, which `F(a & b)` shares.
TEST(Translate, GoalPromisesOnePerGoalInTheTableau) {
  struct Case {
    const char* formula;
    unsigned per_eventuality, per_goal;
  };
  const Case cases[] = {
      {"G(F a & (b U a) & (c U (d U a)))", 4u, 1u},
      {"F a & F b & (c U (a | b))", 3u, 3u},
      {"G((a M b) | F(a & b))", 2u, 1u},
  };
  for (const Case& c : cases) {
    const ltl::Formula f = ltl::parse_formula_or_throw(c.formula);
    auto dict = std::make_shared<PropDict>();
    auto plain = translate_tableau(f, dict, 100000, false);
    detail::set_goal_promises_everywhere(true);
    auto goals = translate_tableau(f, dict, 100000, false);
    detail::set_goal_promises_everywhere(false);
    ASSERT_TRUE(plain && goals) << c.formula;
    EXPECT_EQ(plain->num_acc_sets(), c.per_eventuality) << c.formula;
    EXPECT_EQ(goals->num_acc_sets(), c.per_goal) << c.formula;
  }
}

// The merges of Note [transient states by backward simulation] and of states on a cycle
// in Note [transient states by simulation] (simplify.cpp) on formulas of the seed sets of
// docs/automata.md ("Transient states by backward simulation and cyclic states"): Spot
// 2.12.1's ltl2tgba has the same numbers of states and edges on the first three (9/22,
// 11/28, 11/28) and 8 states on the fourth; ltlc had 13, 14, 15 and 15 states before.
// The languages are checked against the formulas' semantics on random lassos.
TEST(Translate, TransientMergesReachSpotsSizes) {
  EXPECT_SIZE("F a R (d U X X e)", kNd, 9u, 22u, 1u);
  EXPECT_SIZE("X(b | (F a R (d U X X e)))", kNd, 11u, 28u, 1u);
  EXPECT_SIZE("((c R F e) M (!e -> a)) <-> G(c xor G e)", kNd, 11u, 28u, 1u);
  EXPECT_SIZE("((X G c -> a) M 1) R (G d U (X F a | (0 R b)))", kNd, 8u, 14u, 1u);
  std::mt19937_64 rng(testing::base_seed(20261218));
  for (const char* text : {"F a R (d U X X e)", "X(b | (F a R (d U X X e)))",
                           "((c R F e) M (!e -> a)) <-> G(c xor G e)",
                           "((X G c -> a) M 1) R (G d U (X F a | (0 R b)))"}) {
    int held = 0;
    expect_agrees_with_evaluator(text, rng, 5, {"a", "b", "c", "d", "e"}, &held);
    EXPECT_GT(held, 0) << text;
    EXPECT_LT(held, 600) << text;
  }
}

TEST(Translate, SafetyIsDeterministicAndMinimal) {
  EXPECT_SIZE("G a", kAuto, 1u, 1u, 0u);
  EXPECT_SIZE("a W b", kAuto, 2u, 3u, 0u);
  EXPECT_SIZE("G(a -> X b)", kAuto, 2u, 4u, 0u);
  Size z = size_of("G(a | X b) & G(c -> X X !a)");
  EXPECT_TRUE(z.det);
}

TEST(Translate, ObligationGetsMinimalWdba) {
  // F a: 2 states, weak; F a | G b: 3 states.
  Size z = size_of("F a");
  EXPECT_TRUE(z.det);
  EXPECT_EQ(z.states, 2u);
  z = size_of("F a | G b");
  EXPECT_TRUE(z.det);
  EXPECT_EQ(z.states, 3u);
}

TEST(Translate, SmallKeepsTheSmallerAutomaton) {
  constexpr auto kSmall = Determinism::Small;
  // G p1 | ... | G p4: the minimal DFA needs one state per non-empty subset
  // of {p1..p4} still possible (15); the nondeterministic automaton guesses
  // (1 + 4).  Small keeps the latter, Auto (synthesis) the former.
  EXPECT_SIZE("Gp1 | Gp2 | Gp3 | Gp4", kSmall, 5u, 8u, 0u);
  EXPECT_SIZE("Gp1 | Gp2 | Gp3 | Gp4", kAuto, 15u, 65u, 0u);
  EXPECT_FALSE(size_of("Gp1 | Gp2 | Gp3 | Gp4", kSmall).det);
  // Ties go to the deterministic automaton.
  EXPECT_TRUE(size_of("G(a -> X b)", kSmall).det);
  EXPECT_TRUE(size_of("F a | G b", kSmall).det);
  // Formula rewriting: FGp1 | FGp2 | FGp3 = F(Gp1 | Gp2 | Gp3), 1 + 3 states
  // (spin -f: 4; without the rewriting 7).
  EXPECT_SIZE("FGp1 | FGp2 | FGp3", kNd, 4u, 7u, 1u);
  // ((p1 R p2) R p3) R p4: n states, as spin.
  EXPECT_EQ(size_of("((p1 R p2) R p3) R p4", kSmall).states, 4u);
}

TEST(Translate, SmallDoesNotBuildALargerDeterministicAutomaton) {
  // A phase chain with an F-goal per phase (bench/chain_spec.py --goals): the TGBA has
  // 2n - 1 states, the minimal weak deterministic automaton grows exponentially (n = 4:
  // 36 states, n = 6: 324).  Small keeps the TGBA, and its subset construction stops at
  // a few subsets per TGBA state (Note [small determinization budget]), so n = 10 is
  // answered with the linear automaton instead of thousands of subsets.
  auto chain = [](int n) {
    std::string f = "G c" + std::to_string(n - 1);
    for (int i = n - 2; i >= 0; --i) {
      const std::string k = std::to_string(i);
      f = "F o" + k + " & (c" + k + " W (o" + k + " & X(" + f + ")))";
    }
    return "G g & (" + f + ")";
  };
  for (int n : {3, 6, 10}) {
    auto dict = std::make_shared<PropDict>();
    TranslateOptions opt;
    opt.determinism = Determinism::Small;
    auto r = translate(ltl::parse_formula_or_throw(chain(n)), dict, opt);
    ASSERT_TRUE(r.ok()) << n;
    EXPECT_EQ(r.automaton->num_states(), static_cast<std::size_t>(2 * n - 1)) << n;
    EXPECT_FALSE(r.minimal_deterministic) << n;
  }
  // With determinism asked for, the same formula gets its minimal WDBA (n = 4).
  const Size wdba = size_of(chain(4), kAuto);
  EXPECT_EQ(wdba.states, 36u);
  EXPECT_TRUE(wdba.det);
}

TEST(Translate, BuchiSizes) {
  // State-based Büchi automata, sizes as spin -f gives them (hand-checked):
  // a state-based WDBA is kept as is, SCCs with an accepting cycle are
  // entered in the accepting copy.
  auto ba = [](const std::string& f) {
    auto dict = std::make_shared<PropDict>();
    TranslateOptions opt;
    opt.determinism = Determinism::Small;
    opt.buchi = true;
    auto r = translate(ltl::parse_formula_or_throw(f), dict, opt);
    EXPECT_TRUE(r.ok() && r.automaton->is_state_based() && r.automaton->num_acc_sets() == 1) << f;
    return r.ok() ? r.automaton->num_states() : 0;
  };
  EXPECT_EQ(ba("F p"), 2u);
  EXPECT_EQ(ba("p U q"), 2u);
  EXPECT_EQ(ba("F p | G q"), 3u);
  EXPECT_EQ(ba("FGp1 | FGp2 | FGp3"), 4u);
  EXPECT_EQ(ba("Fp1 & Fp2 & Fp3"), 8u);
  EXPECT_EQ(ba("GFp1 | FGp2"), 4u);  // F(G p2 | G F p1): the choice is made in the F loop
}

TEST(Translate, NoDeterministicForFGp) {
  auto dict = std::make_shared<PropDict>();
  TranslateOptions opt;
  opt.determinism = Determinism::Deterministic;
  auto r = translate(ltl::parse_formula_or_throw("F G p"), dict, opt);
  EXPECT_EQ(r.status, TranslateStatus::NoDeterministic);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics.items()[0].code, "no-deterministic-automaton");
  ASSERT_TRUE(r.automaton.has_value());  // the TGBA is still given
  // G F p has a deterministic TGBA.
  auto r2 = translate(ltl::parse_formula_or_throw("G F p"), dict, opt);
  EXPECT_TRUE(r2.ok());
  EXPECT_TRUE(r2.automaton->is_deterministic());
}

TEST(Translate, MaxStatesGuard) {
  auto dict = std::make_shared<PropDict>();
  TranslateOptions opt;
  opt.max_states = 3;
  auto r = translate(ltl::parse_formula_or_throw("X X X X a"), dict, opt);
  EXPECT_EQ(r.status, TranslateStatus::TooManyStates);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics.items()[0].code, "too-many-states");
  EXPECT_FALSE(r.automaton.has_value());
}

// The containment oracle keeps its tableaux and answers across the translations that
// share a PropDict (Note [containment cache] in translate.cpp), replaying what a fresh
// oracle would spend: every formula must get the automaton it gets alone, whether the
// cache is empty, partly filled by the formulas before it, or holds every question.
TEST(Translate, SharedContainmentCacheChangesNoAutomaton) {
  std::mt19937_64 rng(testing::base_seed(20261218));
  std::vector<ltl::Formula> fs;
  for (int i = 0; i < 40; ++i) fs.push_back(testing::random_formula(rng, 20 + i % 16, 4));
  auto sizes_of = [](const std::shared_ptr<PropDict>& dict, const ltl::Formula& f) {
    TranslateResult r = translate(f, dict ? dict : std::make_shared<PropDict>(), {});
    if (!r.ok()) return std::vector<std::size_t>{0};
    const Automaton& a = *r.automaton;
    return std::vector<std::size_t>{a.num_states(), a.num_edges(), a.num_acc_sets(),
                                    a.is_deterministic() ? 1u : 0u};
  };
  std::vector<std::vector<std::size_t>> alone;
  for (const ltl::Formula& f : fs) alone.push_back(sizes_of(nullptr, f));
  auto shared = std::make_shared<PropDict>();
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < fs.size(); ++i)
      EXPECT_EQ(sizes_of(shared, fs[i]), alone[i])
          << "pass " << pass << ": " << ltl::to_string(fs[i]);
}

// The tableaux share one memo of irredundant covers (Note [shared covers] in
// translate.cpp): every formula must get the automaton (HOA text, state names included)
// that tableaux with a memo of their own give, whether the shared memo is empty or
// holds the covers of the formulas before it.
TEST(Translate, SharedCoversChangeNoAutomaton) {
  std::mt19937_64 rng(testing::base_seed(20261219));
  std::vector<ltl::Formula> fs;
  for (int i = 0; i < 60; ++i) fs.push_back(testing::random_formula(rng, 12 + i % 20, 4));
  auto text_of = [](const ltl::Formula& f) {
    TranslateResult r = translate(f, std::make_shared<PropDict>(), {});
    return r.ok() ? to_hoa(*r.automaton) : std::string("error");
  };
  detail::set_shared_covers(false);
  std::vector<std::string> own;
  for (const ltl::Formula& f : fs) own.push_back(text_of(f));
  detail::set_shared_covers(true);
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < fs.size(); ++i)
      EXPECT_EQ(text_of(fs[i]), own[i]) << "pass " << pass << ": " << ltl::to_string(fs[i]);
}

// The rewriting variants of one formula share their tableaux, and a variant whose
// tableau is an earlier one's but for the names is not simplified (Note [variant
// tableaux] in translate.cpp): every formula must get the automaton and the method it
// gets with each variant built in full.  Small formulas, where every variant is tried.
TEST(Translate, SharedVariantTableauxChangeNoAutomaton) {
  expect_switch_changes_no_automaton(20261220, 150, detail::set_shared_variant_tableaux);
}

// The split rewritings are not computed where the full one met no rule they decide
// (Note [split rules met] in translate.cpp): every formula must get the automaton and
// the method it gets with both computed.  Small formulas, where every variant is tried.
TEST(Translate, SplitPredictionChangesNoAutomaton) {
  expect_switch_changes_no_automaton(20261222, 200, detail::set_split_prediction);
}

// fam_kr-n of bench/formulas/fam_kr-n.ltl (Kupferman & Rosenberg's family), as written
// there.
std::string kr_formula(int n) {
  auto ab = [](int i) { return "(a" + std::to_string(i) + " | b" + std::to_string(i) + ")"; };
  // A conjunction of the items, parenthesised when there are several.
  auto conj = [](const std::vector<std::string>& items) {
    if (items.size() == 1) return items[0];
    std::string r;
    for (const std::string& i : items) r += (r.empty() ? "(" : " & (") + i + ")";
    return r;
  };
  std::vector<std::string> chain, excl;
  std::string tries, as, bs;
  for (int i = 1; i <= n; ++i) {
    const std::string a = "a" + std::to_string(i), b = "b" + std::to_string(i);
    if (i < n) chain.push_back(ab(i) + " -> X" + ab(i + 1));
    excl.push_back(a + " -> !" + b);
    tries += (i > 1 ? " | (" : "(") + a + " & F(d & F" + a + ")) | (" + b + " & F(d & F" + b + "))";
    as += (i > 1 ? " | " : "") + a;
    bs += " | " + b;
  }
  std::string f = "c & X(a1 | b1 | d)";
  if (n > 1) f += " & G(" + conj(chain) + ")";
  f += " & G(" + ab(n) + " -> X(c & X(a1 | b1 | d | Gc)))";
  f += " & (!d U (d & X((a1 | b1) & " + std::string(n, 'X') + "Gc)))";
  f += " & F(c & X(!c & ((" + tries + ") U c)))";
  f += " & G((c | d) -> !(" + as + bs + ")) & G(c -> !d) & G(" + conj(excl) + ")";
  return f;
}

// A letter of `guard` over `aps` (each proposition true if the rest allows it).
ltl::Valuation letter_of(const PropDict& dict, const std::vector<std::string>& aps, bdd guard) {
  ltl::Valuation v(aps.size());
  for (std::size_t i = 0; i < aps.size(); ++i) {
    const bdd lit = dict.literal(*dict.find(aps[i]));
    v[i] = (guard & lit) != bddfalse;
    guard &= v[i] ? lit : !lit;
  }
  return v;
}

// On fam_kr-n the tableau of the whole formula gives up on the size of its expansions
// (Note [expansion budget] in translate.cpp) and the part-by-part automaton is the
// answer.  Its language is checked against the tableau of the whole formula built without
// any budget and against the lasso evaluator, on the words of accepting runs of both
// (through random subsets of their edges) and on one-letter mutations of those words.
TEST(Translate, WholeTableauExpansionBudgetKeepsTheLanguage) {
  {
    // The generator writes the bench file's formulas.
    std::ifstream in(std::string(LTLC_SOURCE_DIR) + "/bench/formulas/fam_kr-n.ltl");
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) EXPECT_EQ(kr_formula(n), line) << n;
  }
  std::mt19937_64 rng(testing::base_seed(20261218));
  for (int n : {1, 2, 3}) {
    auto dict = std::make_shared<PropDict>();
    const ltl::Formula f = ltl::parse_formula_or_throw(kr_formula(n));
    SCOPED_TRACE(ltl::to_string(f));
    TranslateOptions opt;
    opt.determinism = Determinism::Nondeterministic;  // (the method names the TGBA's)
    TranslateResult r = translate(f, dict, opt);
    ASSERT_TRUE(r.ok());
    if (n == 3) {
      EXPECT_EQ(r.method, "tableau of each conjunct, product");
    }
    std::optional<Automaton> whole = translate_tableau(f, dict);
    ASSERT_TRUE(whole.has_value());
    const std::vector<std::string> aps = f.atomic_propositions();
    const Automaton* both[2] = {&*r.automaton, &*whole};
    int accepted = 0, mutated = 0;
    for (int round = 0; round < 60; ++round) {
      Automaton a = *both[round % 2];
      a.retain_edges([&](const Edge&) { return rng() % 8 != 0; });
      std::optional<AcceptingRun> run = find_accepting_run(a);
      if (!run) continue;
      ltl::Lasso w;
      w.aps = aps;
      for (EdgeId e : run->prefix) w.prefix.push_back(letter_of(*dict, aps, a.edge(e).cond));
      for (EdgeId e : run->cycle) w.cycle.push_back(letter_of(*dict, aps, a.edge(e).cond));
      SCOPED_TRACE("word " + ltl::to_string(w));
      EXPECT_TRUE(ltl::holds(f, w));
      EXPECT_TRUE(accepts_lasso(*both[0], w));
      EXPECT_TRUE(accepts_lasso(*both[1], w));
      ++accepted;
      for (int k = 0; k < 8; ++k) {
        ltl::Lasso m = w;
        const std::size_t pos = rng() % m.size();
        ltl::Valuation& l = pos < m.prefix.size() ? m.prefix[pos] : m.cycle[pos - m.prefix.size()];
        const std::size_t ap = rng() % aps.size();
        l[ap] = !l[ap];
        const bool expected = ltl::holds(f, m);
        SCOPED_TRACE("mutated " + ltl::to_string(m));
        EXPECT_EQ(accepts_lasso(*both[0], m), expected);
        EXPECT_EQ(accepts_lasso(*both[1], m), expected);
        ++mutated;
      }
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(accepted, 10);
    EXPECT_GT(mutated, 80);
  }
}

}  // namespace
}  // namespace ltlc::automata
