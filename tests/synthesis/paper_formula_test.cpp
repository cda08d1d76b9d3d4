// The paper's example from its formula (eq. 8), through automata::translate.
#include <gtest/gtest.h>

#include "automata/translate.h"
#include "frontend/formula_parse.h"
#include "synthesis/delta_io.h"
#include "synthesis/delta_table.h"
#include "synthesis/nonblocking.h"

namespace ltlc::synthesis {
namespace {

using automata::ApRole;

automata::Automaton paper_from_formula() {
  auto dict = std::make_shared<automata::PropDict>();
  dict->intern("g", ApRole::Global);
  dict->intern("pd14", ApRole::Observation);
  dict->intern("pf1", ApRole::Controller);
  dict->intern("pst4", ApRole::Controller);
  dict->intern("pf2", ApRole::Controller);
  ltl::Formula f = ltl::parse_formula_or_throw("G g & ((pf1 & pst4) W (pd14 & X G pf2))");
  auto res = automata::translate(f, dict);
  EXPECT_TRUE(res.ok());
  EXPECT_TRUE(res.automaton->is_deterministic());
  return std::move(*res.automaton);
}

// Controller index by name (the bit order follows the automaton's AP order).
ControllerBits bits(const Signature& sig, std::initializer_list<const char*> on) {
  ControllerBits b = 0;
  for (const char* n : on)
    for (std::size_t i = 0; i < sig.controller_names.size(); ++i)
      if (sig.controller_names[i] == n) b |= ControllerBits{1} << i;
  return b;
}

TEST(PaperFormula, DeltaTableAndRunOfFig4f) {
  automata::Automaton a = paper_from_formula();
  NonBlocking nb = prune(a);
  ASSERT_EQ(nb.status, Realizability::Realizable);
  DeltaTable t = build_delta(nb);
  const Signature& sig = t.signature;
  ASSERT_EQ(sig.observation_names, (std::vector<std::string>{"pd14"}));
  auto s0 = choose_initial(nb, t, 0);
  ASSERT_TRUE(s0);
  // Δ(A, ¬pd14) = {1,1,0}, Δ(A, pd14) = ∅ (no controller required).  The
  // language-exact automaton's edge to □pf2 reads ¬(pf1 ∧ pst4), so only
  // pf2 (and pst4 once pf1 is off) are left free.
  EXPECT_EQ(t.best(*s0, 0)[0].controllers, bits(sig, {"pf1", "pst4"}));
  EXPECT_EQ(t.best(*s0, 1)[0].controllers, 0u);
  EXPECT_EQ(t.best(*s0, 1)[0].free & bits(sig, {"pf2"}), bits(sig, {"pf2"}));
  // Fig. 4.f: pd14 = F,F,T,F,T,F: A, A, then the □pf2 part with {0,0,1}.
  const bool pd14[] = {false, false, true, false, true, false};
  StateId s = *s0;
  ControllerBits cur = 0;
  std::vector<StateId> states;
  std::vector<ControllerBits> applied;
  for (bool p : pd14) {
    StepResult r = step(t, s, p ? 1u : 0u, cur);
    ASSERT_EQ(r.status, StepStatus::Ok);
    applied.push_back(apply_lookahead(t, r, p ? 1u : 0u));
    s = r.next;
    cur = r.controllers;
    states.push_back(s);
  }
  EXPECT_EQ(states[0], *s0);
  EXPECT_EQ(states[1], *s0);
  EXPECT_NE(states[2], *s0);
  EXPECT_EQ(states[3], states[4]);
  EXPECT_EQ(states[4], states[5]);
  ControllerBits f110 = bits(sig, {"pf1", "pst4"}), f001 = bits(sig, {"pf2"});
  EXPECT_EQ(applied, (std::vector<ControllerBits>{f110, f110, f001, f001, f001, f001}))
      << [&] {
           std::string out;
           for (const ControllerBits& v : applied) out += controllers_to_string(sig, v);
           return out;
         }();
  // The □pf2 part applies {0,0,1} for every observation.  (The automaton's
  // third state, "W-formula or □pf2", is never entered under Δ.)
  for (ObservationBits o : {0u, 1u}) EXPECT_EQ(t.best(states[3], o)[0].controllers, f001);
  auto w = delta_warnings(a, nb, t, s0);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w.items()[0].code, "state-unreachable-under-delta");
}

TEST(PaperFormula, StickyNeverLeavesTheLoop) {
  automata::Automaton a = paper_from_formula();
  NonBlocking nb = prune(a);
  DeltaTable t = build_delta(nb, {.policy = Policy::Sticky});
  auto s0 = choose_initial(nb, t, 0);
  ASSERT_TRUE(s0);
  // docs/synthesis.md, "Why fewest-first": with the current vector {1,1,0} kept first, the
  // language-exact automaton never moves to □pf2 (W allows staying).
  const Signature& sig = t.signature;
  StateId s = *s0;
  ControllerBits cur = 0;
  for (bool p : {false, false, true, false, true, false}) {
    StepResult r = step(t, s, p ? 1u : 0u, cur);
    ASSERT_EQ(r.status, StepStatus::Ok);
    EXPECT_EQ(r.controllers, bits(sig, {"pf1", "pst4"}));
    s = r.next;
    cur = r.controllers;
  }
  // The fewest-first table on the same run switches to {0,0,1}.
  DeltaTable f = build_delta(nb);
  StepResult r = step(f, *s0, 1, bits(sig, {"pf1", "pst4"}));
  EXPECT_EQ(step(f, r.next, 0, r.controllers).controllers, bits(sig, {"pf2"}));
}

TEST(PaperFormula, JsonAndMarkdownAreDeterministic) {
  std::string j1, j2, m1, m2;
  for (int k = 0; k < 2; ++k) {
    automata::Automaton a = paper_from_formula();
    NonBlocking nb = prune(a);
    DeltaTable t = build_delta(nb);
    t.initial = choose_initial(nb, t, 0);
    (k ? j2 : j1) = delta_to_json(nb, t, delta_warnings(a, nb, t, t.initial));
    (k ? m2 : m1) = delta_to_markdown(nb, t);
  }
  EXPECT_EQ(j1, j2);
  EXPECT_EQ(m1, m2);
  EXPECT_NE(j1.find("\"schema\": \"ltlc-delta/2\""), std::string::npos);
}

}  // namespace
}  // namespace ltlc::synthesis
