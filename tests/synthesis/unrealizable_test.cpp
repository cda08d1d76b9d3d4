// Specifications that must be refined, each with its expected explanation.
#include <gtest/gtest.h>

#include "synthesis/delta_table.h"
#include "synthesis/nonblocking.h"
#include "tests/synthesis/test_util.h"

namespace ltlc::synthesis {
namespace {

using automata::ApRole;
using automata::Automaton;
using automata::PropDict;

struct Props {
  std::shared_ptr<PropDict> d = std::make_shared<PropDict>();
  Automaton a{d};
  bdd add(const std::string& n, ApRole r) {
    a.add_ap(d->intern(n, r));
    return d->literal(n);
  }
};

// G (obs -> ctrl) & G (obs -> !ctrl): the only edge excludes obs.
TEST(Unrealizable, ObservationForcesContradiction) {
  Props p;
  bdd o = p.add("obs", ApRole::Observation);
  bdd c = p.add("ctrl", ApRole::Controller);
  p.a.new_state();
  p.a.set_initial(0);
  p.a.new_edge(0, 0, ((!o) | c) & ((!o) | (!c)));
  NonBlocking nb = prune(p.a);
  EXPECT_EQ(nb.status, Realizability::MustRefine);
  EXPECT_EQ(nb.automaton.num_states(), 0u);
  ASSERT_EQ(nb.removed.size(), 1u);
  EXPECT_EQ(nb.removed[0].reason, RemovalReason::Blocked);
  EXPECT_EQ(nb.removed[0].round, 1u);
  EXPECT_EQ(nb.removed[0].blocking_observation, std::optional<ObservationBits>(1));
  ASSERT_TRUE(nb.explanation);
  EXPECT_EQ(nb.explanation->forcing_depth, 1u);
  ASSERT_EQ(nb.explanation->prefix.size(), 1u);
  EXPECT_EQ(nb.explanation->prefix[0].observation, 1u);
  EXPECT_FALSE(nb.explanation->prefix[0].edge);
  EXPECT_EQ(nb.explanation->ends_in, RemovalReason::Blocked);
  std::string text = explain(p.a, nb);
  EXPECT_NE(text.find("must be refined"), std::string::npos);
  EXPECT_NE(text.find("blocked under obs"), std::string::npos) << text;
  // Game mode agrees (a safety automaton).
  NonBlocking g = prune(p.a, {.mode = Mode::Game});
  EXPECT_EQ(g.status, Realizability::MustRefine);
  ASSERT_TRUE(g.explanation);
  EXPECT_EQ(g.explanation->ends_in, RemovalReason::Blocked);
  EXPECT_EQ(g.explanation->prefix.back().observation, 1u);
}

// G (c <-> X o): ltlc would have to predict the next observation.  The
// environment needs two observations: any first one, then the opposite of c.
Automaton predict_next(Props& p) {
  bdd o = p.add("o", ApRole::Observation);
  bdd c = p.add("c", ApRole::Controller);
  p.a.new_states(3);
  p.a.state_names = {"I", "P", "N"};  // P: o must hold now, N: o must not
  p.a.set_initial(0);
  p.a.new_edge(0, 1, c);
  p.a.new_edge(0, 2, (!c));
  p.a.new_edge(1, 1, o & c);
  p.a.new_edge(1, 2, o & (!c));
  p.a.new_edge(2, 1, (!o) & c);
  p.a.new_edge(2, 2, (!o) & (!c));
  return p.a;
}

TEST(Unrealizable, PredictingTheNextObservation) {
  Props p;
  Automaton a = predict_next(p);
  for (Mode m : {Mode::Paper, Mode::Game}) {
    NonBlocking nb = prune(a, {.mode = m});
    EXPECT_EQ(nb.status, Realizability::MustRefine) << to_string(m);
    ASSERT_TRUE(nb.explanation);
    const Explanation& ex = *nb.explanation;
    ASSERT_EQ(ex.prefix.size(), 2u) << to_string(m);
    EXPECT_EQ(ex.prefix[0].state, 0u);
    ASSERT_TRUE(ex.prefix[0].edge);
    StateId mid = a.edge(*ex.prefix[0].edge).dst;
    EXPECT_EQ(ex.prefix[1].state, mid);
    // The environment plays the opposite of what c promised.
    EXPECT_EQ(ex.prefix[1].observation, mid == 1 ? 0u : 1u);
    EXPECT_FALSE(ex.prefix[1].edge);
    EXPECT_EQ(ex.ends_in, RemovalReason::Blocked);
    if (m == Mode::Paper) {
      EXPECT_EQ(ex.forcing_depth, 2u);
      // P and N fall in round 1, then I.
      ASSERT_EQ(nb.removed.size(), 3u);
      EXPECT_EQ(nb.removed.back().state, 0u);
    }
  }
}

// G F (o & c): paper mode keeps the state (an accepting cycle exists and
// nothing blocks), but the environment wins the game by keeping o false.
TEST(Unrealizable, LivenessBlockedByEnvironmentOnlyInGameMode) {
  Props p;
  bdd o = p.add("o", ApRole::Observation);
  bdd c = p.add("c", ApRole::Controller);
  p.a.new_state();
  p.a.set_initial(0);
  p.a.set_num_acc_sets(1);
  p.a.new_edge(0, 0, o & c, 1);
  p.a.new_edge(0, 0, !(o & c), 0);
  NonBlocking paper = prune(p.a);
  EXPECT_EQ(paper.status, Realizability::Realizable);
  NonBlocking game = prune(p.a, {.mode = Mode::Game});
  EXPECT_EQ(game.status, Realizability::MustRefine);
  ASSERT_TRUE(game.explanation);
  const Explanation& ex = *game.explanation;
  EXPECT_EQ(ex.ends_in, RemovalReason::Losing);
  EXPECT_TRUE(ex.prefix.empty());
  ASSERT_EQ(ex.cycle.size(), 1u);
  EXPECT_EQ(ex.cycle[0].observation, 0u);  // o stays false forever
  ASSERT_EQ(game.removed.size(), 1u);
  EXPECT_EQ(game.removed[0].reason, RemovalReason::Losing);
  EXPECT_NE(explain(p.a, game).find("then forever"), std::string::npos);
}

// G F c: realizable in both modes, but only the game-mode Δ reaches
// acceptance; the paper-mode Δ keeps c off (fewest controllers).
TEST(GameMode, StrategyRestrictsDeltaToAcceptingEdges) {
  Props p;
  bdd c = p.add("c", ApRole::Controller);
  p.add("o", ApRole::Observation);
  p.a.new_state();
  p.a.set_initial(0);
  p.a.set_num_acc_sets(1);
  p.a.new_edge(0, 0, c, 1);
  p.a.new_edge(0, 0, (!c), 0);
  DeltaTable tp = build_delta(prune(p.a));
  DeltaTable tg = build_delta(prune(p.a, {.mode = Mode::Game}));
  EXPECT_EQ(tp.best(0, 0)[0].controllers, 0u);
  EXPECT_EQ(tg.best(0, 0)[0].controllers, 1u);
}

// A state whose only cycle does not accept is removed in round 0.
TEST(Unrealizable, NoAcceptingCycle) {
  Props p;
  bdd c = p.add("c", ApRole::Controller);
  p.a.new_states(2);
  p.a.set_initial(0);
  p.a.set_num_acc_sets(1);
  p.a.new_edge(0, 1, c, 1);
  p.a.new_edge(1, 1, bddtrue, 0);
  NonBlocking nb = prune(p.a);
  EXPECT_EQ(nb.status, Realizability::MustRefine);
  ASSERT_EQ(nb.removed.size(), 2u);
  for (const Removal& r : nb.removed) {
    EXPECT_EQ(r.reason, RemovalReason::CannotReachAcceptance);
    EXPECT_EQ(r.round, 0u);
  }
  ASSERT_TRUE(nb.explanation);
  EXPECT_EQ(nb.explanation->ends_in, RemovalReason::CannotReachAcceptance);
  EXPECT_TRUE(nb.explanation->prefix.empty());
}

// Pruning alternates: blocking removes the accepting state, after which the
// remaining state cannot reach acceptance (round 2).
TEST(Unrealizable, RoundsAlternate) {
  Props p;
  bdd o = p.add("o", ApRole::Observation);
  bdd c = p.add("c", ApRole::Controller);
  p.a.new_states(2);
  p.a.set_initial(0);
  p.a.set_num_acc_sets(1);
  p.a.new_edge(0, 0, bddtrue, 0);  // non-accepting loop, never blocks
  p.a.new_edge(0, 1, c, 0);
  p.a.new_edge(1, 1, (!o), 1);  // accepting, but blocked under o
  p.a.new_edge(1, 0, (!o), 0);
  NonBlocking nb = prune(p.a);
  EXPECT_EQ(nb.status, Realizability::MustRefine);
  ASSERT_EQ(nb.removed.size(), 2u);
  EXPECT_EQ(nb.removed[0].state, 1u);
  EXPECT_EQ(nb.removed[0].reason, RemovalReason::Blocked);
  EXPECT_EQ(nb.removed[0].round, 1u);
  EXPECT_EQ(nb.removed[1].state, 0u);
  EXPECT_EQ(nb.removed[1].reason, RemovalReason::CannotReachAcceptance);
  EXPECT_EQ(nb.removed[1].round, 2u);
  (void)o;
}

// An initial state removed while others survive still means "refine".
TEST(Unrealizable, InitialRemovedButOthersKept) {
  Props p;
  bdd o = p.add("o", ApRole::Observation);
  p.a.new_states(2);
  p.a.set_initial(0);
  p.a.new_edge(0, 1, o);
  p.a.new_edge(1, 1, bddtrue);
  NonBlocking nb = prune(p.a);
  EXPECT_EQ(nb.status, Realizability::MustRefine);
  EXPECT_EQ(nb.automaton.num_states(), 1u);
  ASSERT_TRUE(nb.explanation);
  EXPECT_EQ(nb.explanation->prefix.size(), 1u);
  EXPECT_EQ(nb.explanation->prefix[0].observation, 0u);  // !o blocks
}

TEST(InitialState, FirstQualifyingInitialState) {
  Props p;
  bdd o = p.add("o", ApRole::Observation);
  bdd c = p.add("c", ApRole::Controller);
  p.a.new_states(3);
  p.a.add_initial(0);
  p.a.add_initial(1);
  p.a.new_edge(0, 2, o);  // blocked under (!o): removed
  p.a.new_edge(1, 2, c);
  p.a.new_edge(2, 2, bddtrue);
  NonBlocking nb = prune(p.a);
  EXPECT_EQ(nb.status, Realizability::Realizable);
  DeltaTable t = build_delta(nb);
  auto s0 = choose_initial(nb, t, 0);
  ASSERT_TRUE(s0);
  EXPECT_EQ(nb.original_state[*s0], 1u);
  EXPECT_EQ(t.best(*s0, 0)[0].controllers, 1u);
}

TEST(Warnings, NeverActivatedUnreadUnreachable) {
  Props p;
  bdd o = p.add("o", ApRole::Observation);
  bdd c1 = p.add("c1", ApRole::Controller);
  p.add("c2", ApRole::Controller);
  p.add("o2", ApRole::Observation);
  p.a.new_states(3);
  p.a.set_initial(0);
  p.a.new_edge(0, 0, (!o) | c1);
  p.a.new_edge(1, 1, bddtrue);  // unreachable
  p.a.new_edge(2, 0, bddtrue);  // kept but never entered
  NonBlocking nb = prune(p.a);
  DeltaTable t = build_delta(nb);
  auto w = delta_warnings(p.a, nb, t, choose_initial(nb, t, 0));
  std::vector<std::string> codes;
  for (const Diagnostic& d : w) codes.push_back(d.code);
  EXPECT_EQ(codes, (std::vector<std::string>{"controller-never-activated", "observation-never-read",
                                             "state-unreachable", "state-unreachable-under-delta"}));
  EXPECT_NE(w.items()[0].message.find("c2"), std::string::npos);
  EXPECT_NE(w.items()[1].message.find("o2"), std::string::npos);
}

TEST(Signature, UnspecifiedAreObservationsByDefault) {
  Props p;
  bdd u = p.add("u", ApRole::Unspecified);
  bdd c = p.add("c", ApRole::Controller);
  p.a.new_state();
  p.a.set_initial(0);
  p.a.new_edge(0, 0, u & c);  // blocked under (!u) if u is the environment's
  EXPECT_EQ(prune(p.a).status, Realizability::MustRefine);
  EXPECT_EQ(prune(p.a, {.unspecified_as = ApRole::Controller}).status, Realizability::Realizable);
  EXPECT_THROW(signature_of(p.a, ApRole::Global), InvalidArgument);
}

TEST(Policy, StickyKeepsCurrentVectorFewestFirstDoesNot) {
  // Language-exact flavour of the paper's W: A may loop under pd14 too.
  Props p;
  bdd pd = p.add("pd14", ApRole::Observation);
  bdd f1 = p.add("pf1", ApRole::Controller);
  bdd s4 = p.add("pst4", ApRole::Controller);
  bdd f2 = p.add("pf2", ApRole::Controller);
  p.a.new_states(2);
  p.a.state_names = {"A", "C"};
  p.a.set_initial(0);
  p.a.new_edge(0, 0, f1 & s4);
  p.a.new_edge(0, 1, pd & !(f1 & s4));
  p.a.new_edge(1, 1, f2);
  NonBlocking nb = prune(p.a);
  DeltaTable fewest = build_delta(nb);
  DeltaTable sticky = build_delta(nb, {.policy = Policy::Sticky});
  StepResult a = step(fewest, 0, 1, 0b011);
  StepResult b = step(sticky, 0, 1, 0b011);
  EXPECT_EQ(a.next, 1u);
  EXPECT_EQ(a.controllers, 0u);
  EXPECT_EQ(b.next, 0u);  // never leaves the triangle
  EXPECT_EQ(b.controllers, 0b011u);
  // Sticky falls back to fewest-first when the current vector enables nothing.
  StepResult c = step(sticky, 1, 0, 0b011);
  EXPECT_EQ(c.controllers, 0b100u);
}

}  // namespace
}  // namespace ltlc::synthesis
