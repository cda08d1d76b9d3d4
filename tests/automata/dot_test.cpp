// Tests for automata/dot.h: exact output for a small automaton (state-based
// and transition-based acceptance), escaping and determinism.
#include "automata/dot.h"

#include <gtest/gtest.h>

#include "automata/hoa.h"

namespace ltlc::automata {
namespace {

const char* kGaFb =
    "HOA: v1 name: \"G(a -> Fb)\" States: 2 Start: 0 AP: 2 \"a\" \"b\" acc-name: Buchi\n"
    "Acceptance: 1 Inf(0) properties: state-acc --BODY--\n"
    "State: 0 \"ok\" {0} [!0 | 1] 0 [0&!1] 1 State: 1 [1] 0 [!1] 1 --END--";

TEST(Dot, StateBasedBuchi) {
  auto dict = std::make_shared<PropDict>();
  Automaton a = parse_hoa_or_throw(kGaFb, dict);
  EXPECT_EQ(to_dot(a),
            "digraph \"G(a -> Fb)\" {\n"
            "  rankdir=LR\n"
            "  label=\"G(a -> Fb)\\nacceptance: Inf(0)\"\n"
            "  labelloc=\"t\"\n"
            "  node [shape=\"circle\"]\n"
            "  I0 [label=\"\", style=invis, width=0]\n"
            "  I0 -> 0\n"
            "  0 [label=\"0\\nok\", peripheries=2]\n"
            "  1 [label=\"1\"]\n"
            "  0 -> 0 [label=\"!a | a & b\"]\n"
            "  0 -> 1 [label=\"a & !b\"]\n"
            "  1 -> 0 [label=\"b\"]\n"
            "  1 -> 1 [label=\"!b\"]\n"
            "}\n");
}

TEST(Dot, TransitionMarksAndEscaping) {
  auto dict = std::make_shared<PropDict>();
  Automaton a = parse_hoa_or_throw(
      "HOA: v1 name: \"say \\\"hi\\\"\" States: 1 Start: 0 AP: 2 \"a\" \"b\"\n"
      "Acceptance: 2 Inf(0)&Inf(1) --BODY-- State: 0 [0] 0 {0 1} [!0] 0 --END--",
      dict);
  std::string dot = to_dot(a);
  EXPECT_NE(dot.find("digraph \"say \\\"hi\\\"\" {\n"), std::string::npos) << dot;
  EXPECT_NE(dot.find("  0 -> 0 [label=\"a {0,1}\"]\n"), std::string::npos) << dot;
  EXPECT_NE(dot.find("  0 -> 0 [label=\"!a\"]\n"), std::string::npos) << dot;
  EXPECT_NE(dot.find("acceptance: Inf(0) & Inf(1)"), std::string::npos);
  EXPECT_EQ(dot.find("peripheries"), std::string::npos);
  // Same automaton, same bytes.
  EXPECT_EQ(to_dot(parse_hoa_or_throw(to_hoa(a), dict)), dot);
}

}  // namespace
}  // namespace ltlc::automata
