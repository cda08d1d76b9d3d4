// The paper's example (Sec. V, eq. 8): Δ table and the run of Fig. 4.f.
#include <gtest/gtest.h>

#include "synthesis/delta_io.h"
#include "synthesis/delta_table.h"
#include "synthesis/nonblocking.h"
#include "tests/synthesis/test_util.h"

namespace ltlc::synthesis {
namespace {

using testing::paper_automaton;

constexpr ControllerBits vec(int f1, int st4, int f2) {
  return static_cast<ControllerBits>(f1 | st4 << 1 | f2 << 2);
}

TEST(PaperExample, SignatureFollowsRoles) {
  auto a = paper_automaton();
  Signature sig = signature_of(a);
  EXPECT_EQ(sig.observation_names, (std::vector<std::string>{"pd14"}));
  EXPECT_EQ(sig.controller_names, (std::vector<std::string>{"pf1", "pst4", "pf2"}));
  EXPECT_EQ(sig.globals.size(), 1u);
}

TEST(PaperExample, AllStatesKept) {
  auto a = paper_automaton();
  NonBlocking nb = prune(a);
  EXPECT_EQ(nb.status, Realizability::Realizable);
  EXPECT_EQ(nb.automaton.num_states(), 3u);
  EXPECT_TRUE(nb.removed.empty());
}

TEST(PaperExample, DeltaTableMatchesPaper) {
  auto a = paper_automaton();
  NonBlocking nb = prune(a);
  DeltaTable t = build_delta(nb);
  const ObservationBits pd = 1, npd = 0;
  // A, ¬pd14: {1,1,0} staying in A; pf2 is left free by the label.
  ASSERT_EQ(t.best(0, npd).size(), 1u);
  EXPECT_EQ(t.best(0, npd)[0].controllers, vec(1, 1, 0));
  EXPECT_EQ(t.best(0, npd)[0].free, vec(0, 0, 1));
  EXPECT_EQ(t.best(0, npd)[0].successor, 0u);
  // A, pd14: ∅ — no controller required, to B.
  ASSERT_EQ(t.best(0, pd).size(), 1u);
  EXPECT_EQ(t.best(0, pd)[0].controllers, 0u);
  EXPECT_EQ(t.best(0, pd)[0].free, vec(1, 1, 1));
  EXPECT_EQ(t.best(0, pd)[0].successor, 1u);
  // B and C: {0,0,1} for every observation, to C.
  for (StateId s : {1u, 2u})
    for (ObservationBits o : {pd, npd}) {
      ASSERT_EQ(t.best(s, o).size(), 1u);
      EXPECT_EQ(t.best(s, o)[0].controllers, vec(0, 0, 1));
      EXPECT_EQ(t.best(s, o)[0].successor, 2u);
    }
  // B and C read no observation.
  EXPECT_EQ(t.rows[1].reads, 0u);
  EXPECT_EQ(t.rows[0].reads, 1u);
  // S_{0,f}: with ¬pd14 only A, with {1,1,0}.
  EXPECT_EQ(choose_initial(nb, t, npd), std::optional<StateId>(0));
}

TEST(PaperExample, RunOfFig4f) {
  auto a = paper_automaton();
  NonBlocking nb = prune(a);
  DeltaTable t = build_delta(nb);
  const bool pd14[] = {false, false, true, false, true, false};
  const StateId want_state[] = {0, 0, 1, 2, 2, 2};
  const ControllerBits want_raw[] = {vec(1, 1, 0), vec(1, 1, 0), 0, vec(0, 0, 1), vec(0, 0, 1),
                                     vec(0, 0, 1)};
  // docs/errata.md E6 lookahead: the don't-care step already applies Δ(B, ·).
  const ControllerBits want_applied[] = {vec(1, 1, 0), vec(1, 1, 0), vec(0, 0, 1),
                                         vec(0, 0, 1), vec(0, 0, 1), vec(0, 0, 1)};
  StateId s = 0;
  ControllerBits cur = 0;
  for (int k = 0; k < 6; ++k) {
    StepResult r = step(t, s, pd14[k] ? 1u : 0u, cur);
    ASSERT_EQ(r.status, StepStatus::Ok);
    EXPECT_EQ(r.next, want_state[k]) << "k=" << k;
    EXPECT_EQ(r.controllers, want_raw[k]) << "k=" << k;
    EXPECT_EQ(apply_lookahead(t, r, pd14[k] ? 1u : 0u), want_applied[k]) << "k=" << k;
    s = r.next;
    cur = r.controllers;
  }
}

TEST(PaperExample, StepRejectsBadState) {
  auto a = paper_automaton();
  NonBlocking nb = prune(a);
  DeltaTable t = build_delta(nb);
  StepResult r = step(t, 7, 0, vec(1, 0, 1));
  EXPECT_EQ(r.status, StepStatus::InvalidState);
  EXPECT_EQ(r.next, 7u);
  EXPECT_EQ(r.controllers, vec(1, 0, 1));
}

TEST(PaperExample, MarkdownTable) {
  auto a = paper_automaton();
  NonBlocking nb = prune(a);
  DeltaTable t = build_delta(nb);
  t.initial = choose_initial(nb, t, 0);
  std::string md = delta_to_markdown(nb, t);
  EXPECT_NE(md.find("| Δ | ¬pd14 | pd14 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| A | {1,1,0} → A | ∅ → B |"), std::string::npos) << md;
  EXPECT_NE(md.find("| B | {0,0,1} → C | {0,0,1} → C |"), std::string::npos) << md;
  EXPECT_NE(md.find("| C | {0,0,1} → C | {0,0,1} → C |"), std::string::npos) << md;
}

TEST(PaperExample, NoWarningsOnPaperExample) {
  auto a = paper_automaton();
  NonBlocking nb = prune(a);
  DeltaTable t = build_delta(nb);
  Diagnostics w = delta_warnings(a, nb, t, choose_initial(nb, t, 0));
  EXPECT_TRUE(w.empty()) << (w.empty() ? "" : w.items()[0].message);
}

TEST(PaperExample, GameModeAgreesOnSafety) {
  auto a = paper_automaton();
  NonBlocking p = prune(a);
  NonBlocking g = prune(a, {.mode = Mode::Game});
  EXPECT_EQ(p.kept, g.kept);
  DeltaTable tp = build_delta(p), tg = build_delta(g);
  for (StateId s = 0; s < 3; ++s)
    for (ObservationBits o : {0u, 1u}) {
      EXPECT_EQ(tp.best(s, o)[0].controllers, tg.best(s, o)[0].controllers);
      EXPECT_EQ(tp.best(s, o)[0].successor, tg.best(s, o)[0].successor);
    }
}

}  // namespace
}  // namespace ltlc::synthesis
