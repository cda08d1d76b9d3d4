// Golden tests: the paper's formulas (eq. 8 and the Section II cell-transport
// task) give the minimal deterministic automata whose sizes are derived by
// hand in docs/automata.md ("The paper's automata").
#include <gtest/gtest.h>

#include "automata/emptiness.h"
#include "automata/translate.h"
#include "frontend/formula_parse.h"

namespace ltlc::automata {
namespace {

constexpr const char* kEq8 = "G g & ((pf1 & pst4) W (pd14 & X G pf2))";
constexpr const char* kCellTransport = "G g & (t21 W (e2 & X(st1 W (rt31 & X G t31))))";

// The edge of state s whose guard contains the letter `letter`, if any.
std::optional<StateId> step(const Automaton& a, StateId s, const bdd& letter) {
  for (EdgeId e : a.out(s))
    if ((a.edge(e).cond & letter) != bddfalse) return a.edge(e).dst;
  return std::nullopt;
}

TEST(Paper, Eq8MinimalDeterministicAutomaton) {
  auto dict = std::make_shared<PropDict>();
  auto r = translate(ltl::parse_formula_or_throw(kEq8), dict);
  ASSERT_TRUE(r.ok());
  const Automaton& a = *r.automaton;
  EXPECT_TRUE(r.minimal_deterministic);
  EXPECT_TRUE(a.is_deterministic());
  EXPECT_EQ(a.num_acc_sets(), 0u);
  // Residuals: A = phi, C = G(g & pf2), D = phi | C (hand derivation).
  EXPECT_EQ(a.num_states(), 3u);
  EXPECT_EQ(a.num_edges(), 7u);
  bdd g = dict->literal(*dict->find("g")), pf1 = dict->literal(*dict->find("pf1")),
      pst4 = dict->literal(*dict->find("pst4")), pd14 = dict->literal(*dict->find("pd14")),
      pf2 = dict->literal(*dict->find("pf2"));
  const StateId A = a.initial();
  // A --g & pf1 & pst4 & !pd14--> A (the paper's self-loop).
  EXPECT_EQ(step(a, A, g & pf1 & pst4 & !pd14 & pf2), A);
  EXPECT_EQ(step(a, A, g & pf1 & pst4 & !pd14 & !pf2), A);
  // A --g & pd14 & !(pf1 & pst4)--> C, C loops on g & pf2 only.
  auto C = step(a, A, g & pd14 & !pf1 & pst4 & !pf2);
  ASSERT_TRUE(C);
  EXPECT_NE(*C, A);
  EXPECT_EQ(step(a, *C, g & pf2 & !pf1 & !pst4 & !pd14), *C);
  EXPECT_FALSE(step(a, *C, g & !pf2 & pf1 & pst4 & pd14));
  EXPECT_FALSE(step(a, *C, (!g) & pf2));
  // A --g & pf1 & pst4 & pd14--> D (both readings of W still open).
  auto D = step(a, A, g & pd14 & pf1 & pst4 & !pf2);
  ASSERT_TRUE(D);
  EXPECT_NE(*D, A);
  EXPECT_NE(*D, *C);
  // Without g nothing is allowed (G g).
  EXPECT_FALSE(step(a, A, (!g) & pf1 & pst4 & !pd14));
}

// The paper's Fig. 3 automaton (errata E4), in transition-labelled form:
// A --g&pf1&pst4&!pd14--> A, A --g&pd14--> B, B and C --g&pf2--> C.  B and C
// have the same residual, so a language-exact minimal automaton merges them;
// Fig. 3 is "eager" (its A commits to the second disjunct as soon as pd14
// holds), so its language is strictly contained in that of eq. 8.
TEST(Paper, Fig3IsAStrictSublanguage) {
  auto dict = std::make_shared<PropDict>();
  ltl::Formula phi = ltl::parse_formula_or_throw(kEq8);
  auto neg = translate(ltl::Formula::Not(phi), dict, {Determinism::Nondeterministic});
  auto pos = translate(phi, dict);
  ASSERT_TRUE(neg.ok() && pos.ok());
  Automaton fig3(dict);
  for (const char* n : {"g", "pf1", "pst4", "pd14", "pf2"}) fig3.add_ap(n);
  bdd g = dict->literal("g"), pf1 = dict->literal("pf1"), pst4 = dict->literal("pst4"),
      pd14 = dict->literal("pd14"), pf2 = dict->literal("pf2");
  fig3.new_states(3);
  fig3.set_initial(0);
  fig3.new_edge(0, 0, g & pf1 & pst4 & !pd14);
  fig3.new_edge(0, 1, g & pd14);
  fig3.new_edge(1, 2, g & pf2);
  fig3.new_edge(2, 2, g & pf2);
  EXPECT_TRUE(is_empty(product(fig3, *neg.automaton)));  // L(Fig. 3) ⊆ L(eq. 8)
  // A word of eq. 8 that Fig. 3 rejects: pd14 together with pf1 & pst4, then
  // the W goes on forever without pf2.
  ltl::Lasso w{{"g", "pf1", "pst4", "pd14", "pf2"},
               {{true, true, true, true, false}},
               {{true, true, true, false, false}}};
  EXPECT_TRUE(ltl::holds(phi, w));
  EXPECT_TRUE(accepts_lasso(*pos.automaton, w));
  EXPECT_FALSE(accepts_lasso(fig3, w));
}

TEST(Paper, CellTransportMinimalDeterministicAutomaton) {
  auto dict = std::make_shared<PropDict>();
  auto r = translate(ltl::parse_formula_or_throw(kCellTransport), dict);
  ASSERT_TRUE(r.ok());
  const Automaton& a = *r.automaton;
  EXPECT_TRUE(r.minimal_deterministic);
  EXPECT_TRUE(a.is_deterministic());
  EXPECT_EQ(a.num_acc_sets(), 0u);
  // Residuals: the non-empty unions of A = psi, B = G g & (st1 W (rt31 & X G t31)),
  // C = G(g & t31) reachable from A: {A},{B},{C},{A,B},{B,C},{A,C},{A,B,C}.
  EXPECT_EQ(a.num_states(), 7u);
  EXPECT_EQ(a.num_edges(), 31u);
}

TEST(Paper, NondeterministicTgbaSizes) {
  auto dict = std::make_shared<PropDict>();
  TranslateOptions nd{Determinism::Nondeterministic};
  auto r = translate(ltl::parse_formula_or_throw(kEq8), dict, nd);
  ASSERT_TRUE(r.ok());
  // phi and G(g & pf2); the nondeterministic TGBA needs no D = phi | C.
  EXPECT_EQ(r.automaton->num_states(), 2u);
  EXPECT_FALSE(r.automaton->is_deterministic());
  auto r2 = translate(ltl::parse_formula_or_throw(kCellTransport), dict, nd);
  ASSERT_TRUE(r2.ok());
  // psi, B and C of the test above.
  EXPECT_EQ(r2.automaton->num_states(), 3u);
}

}  // namespace
}  // namespace ltlc::automata
