// Tests for automata/hoa.h: the writer's exact form, the reader on every
// part of the format (hand-written inputs following the HOA v1 spec and the
// shape of Spot's `ltl2tgba -H` output), diagnostics, and random round trips.
#include "automata/hoa.h"

#include <gtest/gtest.h>

#include <random>

// BuDDy's operator! on bdd reads naturally in guards (`!a & b`).
#pragma GCC diagnostic ignored "-Wparentheses"

namespace ltlc::automata {
namespace {

std::vector<Automaton> read_all(const std::string& text, const std::shared_ptr<PropDict>& dict,
                                Diagnostics& diags) {
  auto file = std::make_shared<const SourceFile>("t.hoa", text);
  return parse_hoa(file, dict, diags);
}

// The single error of reading `text`, rendered.
std::string error_of(const std::string& text, std::string* code = nullptr) {
  auto dict = std::make_shared<PropDict>();
  Diagnostics diags;
  auto auts = read_all(text, dict, diags);
  EXPECT_TRUE(auts.empty());
  EXPECT_TRUE(diags.has_errors());
  if (!diags.has_errors()) return "";
  for (const Diagnostic& d : diags)
    if (d.severity == Severity::Error) {
      if (code) *code = d.code;
      return render_text(d);
    }
  return "";
}

Automaton gfa_and_gfb(const std::shared_ptr<PropDict>& dict) {
  Automaton a(dict);
  a.add_ap("a");
  a.add_ap("b");
  bdd pa = dict->literal("a"), pb = dict->literal("b");
  a.new_state();
  a.set_initial(0);
  a.set_num_acc_sets(2);
  a.new_edge(0, 0, !pa & !pb);
  a.new_edge(0, 0, pa & !pb, 1);
  a.new_edge(0, 0, !pa & pb, 2);
  a.new_edge(0, 0, pa & pb, 3);
  a.name = "GFa & GFb";
  return a;
}

TEST(HoaWrite, GeneralizedBuchiExactText) {
  auto dict = std::make_shared<PropDict>();
  EXPECT_EQ(to_hoa(gfa_and_gfb(dict)),
            "HOA: v1\n"
            "name: \"GFa & GFb\"\n"
            "States: 1\n"
            "Start: 0\n"
            "AP: 2 \"a\" \"b\"\n"
            "acc-name: generalized-Buchi 2\n"
            "Acceptance: 2 Inf(0)&Inf(1)\n"
            "properties: trans-labels explicit-labels trans-acc complete deterministic\n"
            "--BODY--\n"
            "State: 0\n"
            "[!0&!1] 0\n"
            "[0&!1] 0 {0}\n"
            "[!0&1] 0 {1}\n"
            "[0&1] 0 {0 1}\n"
            "--END--\n");
}

TEST(HoaWrite, StateAccControllableAndIsopLabels) {
  auto dict = std::make_shared<PropDict>();
  dict->intern("c", ApRole::Controller);
  Automaton a(dict);
  a.add_ap("o");
  a.add_ap("c");
  bdd o = dict->literal("o"), c = dict->literal("c");
  a.new_states(2);
  a.set_initial(0);
  a.set_num_acc_sets(1);
  a.new_edge(0, 0, o | c, 1);
  a.new_edge(0, 1, !o & !c, 1);
  a.new_edge(1, 1, bddtrue);
  a.prefer_state_acc = true;
  a.state_names = {"init \"q\"", ""};
  EXPECT_EQ(to_hoa(a),
            "HOA: v1\n"
            "States: 2\n"
            "Start: 0\n"
            "AP: 2 \"o\" \"c\"\n"
            "controllable-AP: 1\n"
            "acc-name: Buchi\n"
            "Acceptance: 1 Inf(0)\n"
            "properties: trans-labels explicit-labels state-acc complete deterministic\n"
            "--BODY--\n"
            "State: 0 \"init \\\"q\\\"\" {0}\n"
            "[0 | 1] 0\n"
            "[!0&!1] 1\n"
            "State: 1\n"
            "[t] 1\n"
            "--END--\n");
  // Not state-based any more: marks go on the edges.
  a.edge(0).acc = 0;
  std::string out = to_hoa(a);
  EXPECT_NE(out.find("trans-acc"), std::string::npos);
  EXPECT_NE(out.find("[!0&!1] 1 {0}\n"), std::string::npos);
}

TEST(HoaWrite, SafetyAutomatonUsesAllAcceptance) {
  auto dict = std::make_shared<PropDict>();
  Automaton a(dict);
  a.add_ap("p");
  a.new_state();
  a.set_initial(0);
  a.new_edge(0, 0, dict->literal("p"));
  std::string out = to_hoa(a);
  EXPECT_NE(out.find("acc-name: all\nAcceptance: 0 t\n"), std::string::npos);
  EXPECT_NE(out.find("properties: trans-labels explicit-labels state-acc deterministic\n"),
            std::string::npos);
  EXPECT_NE(out.find("[0] 0\n"), std::string::npos);
}

TEST(HoaWrite, ForeignPropositionIsApiMisuse) {
  auto dict = std::make_shared<PropDict>();
  Automaton a(dict);
  a.add_ap("p");
  a.new_state();
  a.set_initial(0);
  a.new_edge(0, 0, dict->literal("q"));  // q is not in aps()
  EXPECT_THROW((void)to_hoa(a), InvalidArgument);
}

// Spot's `ltl2tgba -H 'G(a -> Fb)'` output shape: state-based Büchi, two
// `properties:` lines, ISOP labels.
const char* kSpotGaFb =
    "HOA: v1\n"
    "name: \"G(a -> Fb)\"\n"
    "States: 2\n"
    "Start: 0\n"
    "AP: 2 \"a\" \"b\"\n"
    "acc-name: Buchi\n"
    "Acceptance: 1 Inf(0)\n"
    "properties: trans-labels explicit-labels state-acc complete\n"
    "properties: deterministic stutter-invariant\n"
    "--BODY--\n"
    "State: 0 {0}\n"
    "[!0 | 1] 0\n"
    "[0&!1] 1\n"
    "State: 1\n"
    "[1] 0\n"
    "[!1] 1\n"
    "--END--\n";

TEST(HoaRead, SpotStateBasedBuchi) {
  auto dict = std::make_shared<PropDict>();
  Automaton a = parse_hoa_or_throw(kSpotGaFb, dict);
  EXPECT_EQ(a.name, "G(a -> Fb)");
  ASSERT_EQ(a.num_states(), 2u);
  ASSERT_EQ(a.num_edges(), 4u);
  EXPECT_EQ(a.num_acc_sets(), 1u);
  EXPECT_TRUE(a.prefer_state_acc);
  EXPECT_TRUE(a.is_deterministic());
  EXPECT_TRUE(a.is_complete());
  bdd pa = dict->literal("a"), pb = dict->literal("b");
  EXPECT_TRUE(a.edge(0).cond == (!pa | pb));
  EXPECT_EQ(a.edge(0).acc, 1u);  // state acceptance moved onto the edges
  EXPECT_EQ(a.edge(1).acc, 1u);
  EXPECT_EQ(a.edge(2).acc, 0u);
  EXPECT_TRUE(a.edge(3).cond == !pb);
  // Our writer gives back the same text apart from the property lines.
  std::string out = to_hoa(a);
  EXPECT_NE(out.find("State: 0 {0}\n[!0 | 1] 0\n[0&!1] 1\nState: 1\n[1] 0\n[!1] 1\n"),
            std::string::npos)
      << out;
}

TEST(HoaRead, ImplicitLabelsFollowTheSpecBitOrder) {
  // HOA spec example "TGBA with implicit labels": edge i reads the letter
  // whose bit j is AP j.
  auto dict = std::make_shared<PropDict>();
  Automaton a = parse_hoa_or_throw(
      "HOA: v1 name: \"GFa & GFb\" States: 1 Start: 0 acc-name: generalized-Buchi 2\n"
      "Acceptance: 2 (Inf(0) & Inf(1)) AP: 2 \"a\" \"b\" --BODY--\n"
      "State: 0 0 /* !a & !b */ 0 {0} /* a & !b */ 0 {1} 0 {0 1} --END--",
      dict);
  Automaton expected = gfa_and_gfb(dict);
  ASSERT_EQ(a.num_edges(), 4u);
  for (EdgeId e = 0; e < 4; ++e) {
    EXPECT_TRUE(a.edge(e).cond == expected.edge(e).cond) << e;
    EXPECT_EQ(a.edge(e).acc, expected.edge(e).acc) << e;
  }
  EXPECT_EQ(to_hoa(a), to_hoa(expected));
}

TEST(HoaRead, StateLabelsAndMultipleInitialStates) {
  // HOA spec example "Non-deterministic State-based Büchi automaton (à la Wring)".
  auto dict = std::make_shared<PropDict>();
  Automaton a = parse_hoa_or_throw(
      "HOA: v1\nname: \"GFa\"\nStates: 2\nStart: 0\nStart: 1\nacc-name: Buchi\n"
      "Acceptance: 1 Inf(0)\nAP: 1 \"a\"\n--BODY--\n"
      "State: [0] 0 {0}\n  0 1\nState: [!0] 1\n  0 1\n--END--\n",
      dict);
  bdd pa = dict->literal("a");
  EXPECT_EQ(a.initial_states(), (std::vector<StateId>{0, 1}));
  ASSERT_EQ(a.num_edges(), 4u);
  EXPECT_TRUE(a.edge(0).cond == pa);
  EXPECT_TRUE(a.edge(1).cond == pa);
  EXPECT_TRUE(a.edge(2).cond == !pa);
  EXPECT_EQ(a.edge(0).acc, 1u);
  EXPECT_EQ(a.edge(2).acc, 0u);
  EXPECT_FALSE(a.is_deterministic());
}

TEST(HoaRead, AliasesMixedAccAndComments) {
  auto dict = std::make_shared<PropDict>();
  Automaton a = parse_hoa_or_throw(
      "HOA: v1 /* nested /* comment */ here */\n"
      "Alias: @a 0\n"  // an alias may precede AP:
      "AP: 3 \"a\" \"b\" \"c\"\n"
      "Alias: @bc 1 & 2\n"
      "Start: 0 Acceptance: 2 Inf(0)&Inf(1) tool: \"x\" \"1.0\" my-header: 1 t \"s\" id\n"
      "--BODY--\n"
      "State: 1 {1}\n[@a] 0\n[!@a & @bc] 1 {0}\n"
      "State: 0 \"zero\"\n[!@a & !@bc | f] 0\n[t] 1\n"
      "--END--\n",
      dict);
  ASSERT_EQ(a.num_states(), 2u);
  bdd pa = dict->literal("a"), pb = dict->literal("b"), pc = dict->literal("c");
  // Edges are stored per state in the order the states are listed.
  ASSERT_EQ(a.out(1).size(), 2u);
  EXPECT_TRUE(a.edge(a.out(1)[0]).cond == pa);
  EXPECT_EQ(a.edge(a.out(1)[0]).acc, 2u);
  EXPECT_TRUE(a.edge(a.out(1)[1]).cond == (!pa & pb & pc));
  EXPECT_EQ(a.edge(a.out(1)[1]).acc, 3u);  // state {1} plus edge {0}
  EXPECT_TRUE(a.edge(a.out(0)[0]).cond == (!pa & !(pb & pc)));
  EXPECT_EQ(a.state_names, (std::vector<std::string>{"zero", ""}));
  EXPECT_FALSE(a.prefer_state_acc);  // edges carry their own marks too
}

TEST(HoaRead, ControllableApSetsRole) {
  auto dict = std::make_shared<PropDict>();
  Automaton a = parse_hoa_or_throw(
      "HOA: v1 States: 1 Start: 0 AP: 2 \"obs\" \"ctl\" controllable-AP: 1\n"
      "acc-name: all Acceptance: 0 t --BODY-- State: 0 [0 | 1] 0 --END--",
      dict);
  EXPECT_EQ(dict->role(*dict->find("ctl")), ApRole::Controller);
  EXPECT_EQ(dict->role(*dict->find("obs")), ApRole::Unspecified);
  EXPECT_NE(to_hoa(a).find("controllable-AP: 1\n"), std::string::npos);
}

TEST(HoaRead, AcceptanceConditionsEquivalentToGeneralizedBuchi) {
  auto dict = std::make_shared<PropDict>();
  auto read = [&](const std::string& acc, const std::string& body) {
    return parse_hoa_or_throw("HOA: v1 States: 1 Start: 0 AP: 1 \"p\" Acceptance: " + acc +
                                  " --BODY-- State: 0 " + body + " --END--",
                              dict);
  };
  // Disjunction of Inf: one set, the union.
  Automaton u = read("2 Inf(0) | Inf(1)", "[0] 0 {0} [!0] 0 {1}");
  EXPECT_EQ(u.num_acc_sets(), 1u);
  EXPECT_EQ(u.edge(0).acc, 1u);
  EXPECT_EQ(u.edge(1).acc, 1u);
  // Complemented set.
  Automaton c = read("1 Inf(!0)", "[0] 0 {0} [!0] 0");
  EXPECT_EQ(c.num_acc_sets(), 1u);
  EXPECT_EQ(c.edge(0).acc, 0u);
  EXPECT_EQ(c.edge(1).acc, 1u);
  // f: one set that no edge is in (empty language); t: no set.
  Automaton f = read("0 f", "[t] 0");
  EXPECT_EQ(f.num_acc_sets(), 1u);
  EXPECT_EQ(f.edge(0).acc, 0u);
  EXPECT_EQ(read("0 t", "[t] 0").num_acc_sets(), 0u);
  // Fin of an unused set is t; distributivity gives CNF clauses.
  Automaton d = read("3 (Inf(0) & Inf(1)) | Inf(2) | Fin(2)", "[0] 0 {0 1} [!0] 0");
  // Fin(2) with set 2 unused is t, so the whole condition is t.
  EXPECT_EQ(d.num_acc_sets(), 0u);
  Automaton e = read("3 (Inf(0) & Inf(1)) | Inf(2)", "[0] 0 {0 1} [!0] 0 {2}");
  ASSERT_EQ(e.num_acc_sets(), 2u);  // (Inf0|Inf2) & (Inf1|Inf2)
  EXPECT_EQ(e.edge(0).acc, 3u);
  EXPECT_EQ(e.edge(1).acc, 3u);
}

TEST(HoaRead, StreamWithAbortAndSeveralAutomata) {
  auto dict = std::make_shared<PropDict>();
  Diagnostics diags;
  std::string two = std::string(kSpotGaFb) +
                    "HOA: v1 States: 3 Start: 0 AP: 0 --ABORT--\n" + to_hoa(gfa_and_gfb(dict));
  auto auts = read_all(two, dict, diags);
  EXPECT_FALSE(diags.has_errors()) << render_text(diags);
  ASSERT_EQ(auts.size(), 2u);
  ASSERT_EQ(diags.size(), 1u);
  EXPECT_EQ(diags.items()[0].code, "hoa-aborted");
  EXPECT_EQ(auts[1].num_acc_sets(), 2u);
  // Both automata share the dictionary: "a" is the same variable.
  EXPECT_EQ(dict->size(), 2u);
}

TEST(HoaRead, ErrorInOneAutomatonDoesNotHideTheNext) {
  auto dict = std::make_shared<PropDict>();
  Diagnostics diags;
  auto auts = read_all(
      "HOA: v1 States: 1 Start: 0 Acceptance: 0 t --BODY-- State: 0 [0] 0 --END--\n" +
          std::string(kSpotGaFb),
      dict, diags);
  EXPECT_EQ(diags.error_count(), 1u);
  EXPECT_EQ(diags.items()[0].code, "hoa-bad-ap");
  EXPECT_EQ(auts.size(), 1u);
}

TEST(HoaRead, DiagnosticsPointAtTheProblem) {
  std::string code;
  EXPECT_EQ(error_of("HOA: v1\nStates: 2\nStart: 0&1\nAcceptance: 0 t\n--BODY--\n--END--\n", &code),
            "t.hoa:3:8: error: alternation not supported: initial conjunction of states "
            "[unsupported-alternation]\n"
            "  Start: 0&1\n"
            "         ^~~\n");
  EXPECT_EQ(code, "unsupported-alternation");
  std::string msg = error_of(
      "HOA: v1\nStates: 1\nStart: 0\nAcceptance: 1 Fin(0)\n--BODY--\nState: 0\n[t] 0 {0}\n--END--\n",
      &code);
  EXPECT_EQ(code, "unsupported-acceptance");
  EXPECT_NE(msg.find("t.hoa:4:15:"), std::string::npos) << msg;
  // Fin is fine when the set is not used.
  auto dict = std::make_shared<PropDict>();
  EXPECT_NO_THROW(parse_hoa_or_throw(
      "HOA: v1 States: 1 Start: 0 Acceptance: 1 Fin(0) --BODY-- State: 0 [t] 0 --END--", dict));

  struct Case {
    const char* text;
    const char* code;
    const char* where;
  };
  const Case cases[] = {
      {"HOA: v2 Acceptance: 0 t --BODY-- --END--", "hoa-bad-version", "1:6"},
      {"HOA: v1 States: 1 --BODY-- --END--", "hoa-missing-acceptance", "1:19"},
      {"HOA: v1 States: 1 States: 1 Acceptance: 0 t --BODY-- --END--", "hoa-duplicate-header",
       "1:19"},
      {"HOA: v1 Foo: 1 Acceptance: 0 t --BODY-- --END--", "hoa-unknown-header", "1:9"},
      {"HOA: v1 AP: 2 \"a\" Acceptance: 0 t --BODY-- --END--", "hoa-bad-ap", "1:9"},
      {"HOA: v1 AP: 2 \"a\" \"a\" Acceptance: 0 t --BODY-- --END--", "hoa-bad-ap", "1:19"},
      {"HOA: v1 States: 1 AP: 1 \"a\" Acceptance: 0 t --BODY-- State: 0 [@x] 0 --END--",
       "hoa-bad-alias", "1:64"},
      {"HOA: v1 States: 1 Acceptance: 0 t --BODY-- State: 0 [t] 1 --END--", "hoa-bad-state",
       "1:57"},
      {"HOA: v1 States: 1 Acceptance: 0 t --BODY-- State: 0 State: 0 --END--",
       "hoa-duplicate-state", "1:60"},
      {"HOA: v1 States: 1 Acceptance: 1 Inf(0) --BODY-- State: 0 [t] 0 {1} --END--",
       "hoa-bad-acc-set", "1:65"},
      {"HOA: v1 States: 1 AP: 1 \"a\" Acceptance: 0 t --BODY-- State: 0 [0] 0 0 --END--",
       "hoa-mixed-labels", "1:69"},
      {"HOA: v1 States: 1 AP: 1 \"a\" Acceptance: 0 t --BODY-- State: 0 0 0 0 --END--",
       "hoa-implicit-labels", "1:54"},
      {"HOA: v1 States: 2 Acceptance: 0 t --BODY-- State: 0 [t] 0&1 --END--",
       "unsupported-alternation", "1:57"},
      {"HOA: v1 Acceptance: 0 t --BODY-- State: 0 [t 0 --END--", "hoa-syntax", "1:46"},
      {"HOA: v1 Acceptance: 1 Foo(0) --BODY-- --END--", "hoa-syntax", "1:23"},
      {"HOA: v1 Acceptance: 0 t --BODY-- State: 007 --END--", "hoa-syntax", "1:41"},
      {"HOA: v1 name: \"unterminated", "hoa-syntax", "1:15"},
      {"", "hoa-syntax", "1:1"},
      {"States: 1", "hoa-syntax", "1:1"},
  };
  for (const Case& c : cases) {
    std::string got_code;
    std::string text = error_of(c.text, &got_code);
    EXPECT_EQ(got_code, c.code) << c.text << "\n" << text;
    EXPECT_NE(text.find(std::string("t.hoa:") + c.where + ":"), std::string::npos)
        << c.text << "\n" << text;
  }
}

TEST(HoaRead, WarningsForInconsistentHints) {
  auto dict = std::make_shared<PropDict>();
  Diagnostics diags;
  auto auts = read_all(
      "HOA: v1 States: 1 Start: 0 AP: 1 \"a\" acc-name: Buchi Acceptance: 2 Inf(0)&Inf(1)\n"
      "properties: deterministic complete --BODY-- State: 0 [0] 0 {0 1} [0] 0 --END--",
      dict, diags);
  ASSERT_EQ(auts.size(), 1u);
  std::vector<std::string> codes;
  for (const Diagnostic& d : diags) codes.push_back(d.code);
  EXPECT_EQ(codes, (std::vector<std::string>{"hoa-acc-name-mismatch", "hoa-property-mismatch",
                                             "hoa-property-mismatch"}));
}

// ---- random round trips ----

Automaton random_automaton(std::mt19937& rng, const std::shared_ptr<PropDict>& dict,
                           const std::vector<std::string>& names) {
  Automaton a(dict);
  for (const std::string& n : names) a.add_ap(n);
  std::uniform_int_distribution<int> nstates(1, 6), nacc(0, 3), coin(0, 1);
  std::size_t n = static_cast<std::size_t>(nstates(rng));
  a.new_states(n);
  a.set_num_acc_sets(static_cast<unsigned>(nacc(rng)));
  std::uniform_int_distribution<StateId> st(0, static_cast<StateId>(n - 1));
  a.set_initial(st(rng));
  if (coin(rng) && coin(rng)) a.add_initial(st(rng));
  std::vector<bdd> lits;
  for (const std::string& nm : names) lits.push_back(dict->literal(nm));
  std::uniform_int_distribution<std::size_t> lit(0, lits.size() - 1);
  auto random_guard = [&] {
    bdd g = bddfalse;
    int cubes = 1 + coin(rng) + coin(rng);
    for (int c = 0; c < cubes; ++c) {
      bdd cube = bddtrue;
      int len = coin(rng) + coin(rng);
      for (int l = 0; l < len; ++l) cube &= coin(rng) ? lits[lit(rng)] : !lits[lit(rng)];
      g |= cube;
    }
    return g;
  };
  for (StateId s = 0; s < n; ++s) {
    int k = coin(rng) + coin(rng) + coin(rng);
    AccMarks state_marks = static_cast<AccMarks>(rng()) & a.all_acc();
    for (int i = 0; i < k; ++i) {
      AccMarks m = coin(rng) ? state_marks : (static_cast<AccMarks>(rng()) & a.all_acc());
      a.new_edge(s, st(rng), random_guard(), m);
    }
  }
  a.prefer_state_acc = coin(rng);
  if (coin(rng)) {
    for (StateId s = 0; s < n; ++s) a.state_names.push_back(coin(rng) ? "s" + std::to_string(s) : "");
  }
  return a;
}

TEST(HoaRoundTrip, RandomAutomataAreByteIdenticalAndStructurallyEqual) {
  std::mt19937 rng(12345);
  for (int iter = 0; iter < 300; ++iter) {
    SCOPED_TRACE("iteration " + std::to_string(iter));
    auto dict = std::make_shared<PropDict>();
    Automaton a = random_automaton(rng, dict, {"p", "q", "r"});
    std::string first = to_hoa(a);
    // Same dictionary: the very same BDDs come back.
    Automaton b = parse_hoa_or_throw(first, dict);
    ASSERT_EQ(b.num_states(), a.num_states());
    ASSERT_EQ(b.num_edges(), a.num_edges());
    EXPECT_EQ(b.initial_states(), a.initial_states());
    EXPECT_EQ(b.num_acc_sets(), a.num_acc_sets());
    for (EdgeId e = 0; e < a.num_edges(); ++e) {
      EXPECT_EQ(b.edge(e).src, a.edge(e).src);
      EXPECT_EQ(b.edge(e).dst, a.edge(e).dst);
      EXPECT_TRUE(b.edge(e).cond == a.edge(e).cond);
      EXPECT_EQ(b.edge(e).acc, a.edge(e).acc);
    }
    EXPECT_EQ(to_hoa(b), first);
    // Fresh dictionary whose variables are allocated in another order: the
    // text does not depend on BDD variable numbers.
    auto other = std::make_shared<PropDict>();
    other->intern("r");
    other->intern("unused");
    other->intern("q");
    EXPECT_EQ(to_hoa(parse_hoa_or_throw(first, other)), first);
  }
}

}  // namespace
}  // namespace ltlc::automata
