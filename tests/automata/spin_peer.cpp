// Opt-in peer test (ctest label `peer`; configure with -DLTLC_PEER_TESTS=ON,
// registered only when `spin` is found): compares ltlc's automata with spin's never claims on
// random lasso words.  spin is a fully independent LTL→Büchi translator
// (Gerth, Peled, Vardi & Wolper 1995 with Spin's own optimizations), so
// agreement is a real second opinion.  Debian's spin is built without the
// X operator, so the formulas here have none.
//
// The never claim parser below reads the subset `spin -f` prints:
//
//   never { /* comment */
//   T0_init:
//     do | if
//     :: (guard) -> goto label
//     od; | fi;
//   accept_all:
//     skip
//   }
//
// Labels are states (the first is initial); labels starting with `accept`
// are accepting states (state-based Büchi, moved onto outgoing edges);
// `skip` is a true self-loop; `false;` or no option means no successor.
// Guards use Promela expression syntax (&& || ! 1 0 true false), which the
// LTL parser accepts.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <map>
#include <regex>
#include <sstream>

#include "automata/emptiness.h"
#include "automata/translate.h"
#include "automata/word.h"
#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "frontend/lasso.h"
#include "random_ltl.h"

namespace ltlc::automata {
namespace {

std::string run_spin(const std::string& formula) {
  std::string quoted = "'";
  for (char c : formula) {
    if (c == '\'') quoted += "'\\''";
    else quoted += c;
  }
  quoted += "'";
  // spin's translation is exponential on some nested <-> formulas: give up
  // after a few seconds (the caller skips such formulas).
  std::string cmd = "timeout 5 " + std::string(LTLC_SPIN) + " -f " + quoted + " 2>&1";
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  ::pclose(p);
  return out;
}

// Parses a never claim into a state-based Büchi automaton over `dict`.
std::optional<Automaton> parse_never_claim(const std::string& text,
                                           const std::shared_ptr<PropDict>& dict,
                                           std::string& error) {
  std::size_t open = text.find("never");
  if (open == std::string::npos || text.find('{', open) == std::string::npos) {
    error = "no never claim in: " + text;
    return std::nullopt;
  }
  std::string body = text.substr(text.find('{', open) + 1);
  // Drop comments.
  body = std::regex_replace(body, std::regex(R"(/\*[^*]*\*+(?:[^/*][^*]*\*+)*/)"), " ");
  struct Option {
    std::string guard, target;
  };
  std::vector<std::string> labels;
  std::map<std::string, std::vector<Option>> options;
  std::map<std::string, bool> skips;
  std::istringstream in(body);
  std::string line, current;
  bool just_labelled = false;
  std::map<std::string, std::string> alias;
  std::map<std::string, bool> accepting_alias;
  static const std::regex kLabel(R"(^\s*([A-Za-z_][A-Za-z0-9_]*)\s*:\s*(.*)$)");
  static const std::regex kOption(R"(^\s*::\s*(.*?)\s*->\s*goto\s+([A-Za-z_][A-Za-z0-9_]*)\s*;?\s*$)");
  // `:: atomic { (g) -> assert(!(g)) }`: the claim is matched as soon as g
  // holds, i.e. an edge to the accepting sink accept_all.
  static const std::regex kAssert(R"(^\s*::\s*atomic\s*\{\s*(.*?)\s*->\s*assert\(.*\)\s*\}\s*;?\s*$)");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, kLabel) && line.find("::") == std::string::npos) {
      std::string label = m[1];
      if (just_labelled) {
        // `accept_init:` directly followed by `T0_init:` names one state.
        alias[label] = current;
        if (label.rfind("accept", 0) == 0) accepting_alias[current] = true;
      } else {
        current = label;
        labels.push_back(current);
        options[current];
      }
      just_labelled = true;
      line = m[2];
      if (line.find_first_not_of(" \t") == std::string::npos) continue;
    }
    just_labelled = false;
    if (std::regex_match(line, m, kOption)) {
      options[current].push_back({m[1], m[2]});
    } else if (std::regex_match(line, m, kAssert)) {
      options[current].push_back({m[1], "accept_all"});
      if (!options.count("accept_all")) {
        labels.push_back("accept_all");
        options["accept_all"];
        skips["accept_all"] = true;
      }
    } else if (line.find("skip") != std::string::npos) {
      skips[current] = true;
    }
  }
  if (labels.empty()) {
    error = "never claim without states: " + text;
    return std::nullopt;
  }
  Automaton a(dict);
  std::map<std::string, StateId> id;
  std::vector<std::string> unique_labels;
  for (const std::string& l : labels)
    if (!id.count(l)) {
      id[l] = a.new_state();
      unique_labels.push_back(l);
    }
  labels = unique_labels;
  a.set_initial(0);
  a.set_num_acc_sets(1);
  a.prefer_state_acc = true;
  for (const std::string& l : labels) {
    AccMarks acc = (l.rfind("accept", 0) == 0 || accepting_alias[l]) ? 1 : 0;
    if (skips[l]) a.new_edge(id[l], id[l], bddtrue, acc);
    for (const Option& o : options[l]) {
      const std::string& target = alias.count(o.target) ? alias[o.target] : o.target;
      if (!id.count(target)) {
        error = "goto to unknown label " + o.target;
        return std::nullopt;
      }
      ltl::Formula g = ltl::parse_formula_or_throw(o.guard);
      for (const std::string& ap : g.atomic_propositions()) a.add_ap(dict->intern(ap));
      a.new_edge(id[l], id[target], letter_bdd(g, *dict), acc);
    }
  }
  return a;
}

TEST(SpinPeer, NeverClaimParserOnAKnownClaim) {
  auto dict = std::make_shared<PropDict>();
  std::string error;
  // Verbatim `spin -f '[] (a -> <> b)'` (Spin 6.5).
  auto a = parse_never_claim(
      "never  {    /* [] (a -> <> b) */\nT0_init:\n\tdo\n\t:: ((! ((a)) || (b))) -> goto accept_S20\n"
      "\t:: (1) -> goto T0_S27\n\tod;\naccept_S20:\n\tdo\n\t:: ((! ((a)) || (b))) -> goto T0_init\n"
      "\t:: (1) -> goto T0_S27\n\tod;\naccept_S27:\n\tdo\n\t:: ((b)) -> goto T0_init\n"
      "\t:: (1) -> goto T0_S27\n\tod;\nT0_S27:\n\tdo\n\t:: ((b)) -> goto accept_S20\n"
      "\t:: (1) -> goto T0_S27\n\t:: ((b)) -> goto accept_S27\n\tod;\n}\n",
      dict, error);
  ASSERT_TRUE(a.has_value()) << error;
  EXPECT_EQ(a->num_states(), 4u);
  EXPECT_EQ(a->num_edges(), 9u);
  EXPECT_EQ(a->edge(2).acc, 1u);
  // The atomic/assert shortcut becomes an edge into an accepting sink.
  auto b = parse_never_claim(
      "never {\nT0_init:\n\tdo\n\t:: atomic { ((p)) -> assert(!((p))) }\n"
      "\t:: (1) -> goto T0_init\n\tod;\naccept_all:\n\tskip\n}\n",
      dict, error);
  ASSERT_TRUE(b.has_value()) << error;
  EXPECT_EQ(b->num_states(), 2u);
  EXPECT_TRUE(accepts_word(*b, ltl::parse_word_or_throw("!p;p;cycle{!p}")));
  EXPECT_FALSE(accepts_word(*b, ltl::parse_word_or_throw("cycle{!p}")));
  EXPECT_TRUE(accepts_word(*a, ltl::parse_word_or_throw("cycle{a;b}")));
  EXPECT_FALSE(accepts_word(*a, ltl::parse_word_or_throw("a & !b;cycle{!b}")));
}

TEST(SpinPeer, LanguagesAgreeWithSpinOnRandomLassos) {
  const std::uint64_t seed = testing::base_seed(4242);
  std::mt19937_64 rng(seed);
  int compared = 0, words = 0, skipped = 0;
  for (int i = 0; compared < 60 && i < 1000; ++i) {
    const int num_aps = 1 + static_cast<int>(rng() % 3);
    ltl::Formula f = testing::random_formula(rng, 1 + static_cast<int>(rng() % 9), num_aps);
    std::string spin_text = ltl::to_string(f, ltl::Syntax::Spin);
    if (spin_text.find('X') != std::string::npos) continue;  // no X in Debian's spin
    SCOPED_TRACE("seed " + std::to_string(seed) + ": " + ltl::to_string(f) + "  (spin: " +
                 spin_text + ")");
    auto dict = std::make_shared<PropDict>();
    std::string error;
    std::string claim = run_spin(spin_text);
    if (claim.find("never") == std::string::npos && claim.find("tl_spin") == std::string::npos) {
      ++skipped;  // timed out
      continue;
    }
    auto theirs = parse_never_claim(claim, dict, error);
    ASSERT_TRUE(theirs.has_value()) << error;
    TranslateResult ours = translate(f, dict);
    ASSERT_TRUE(ours.ok());
    for (int k = 0; k < 20; ++k) {
      ltl::Lasso w = testing::random_lasso(rng, num_aps);
      SCOPED_TRACE("word " + ltl::to_string(w));
      bool expected = ltl::holds(f, w);
      EXPECT_EQ(accepts_lasso(*theirs, w), expected) << "spin disagrees with the evaluator";
      EXPECT_EQ(accepts_lasso(*ours.automaton, w), expected) << "ltlc disagrees";
      ++words;
    }
    ++compared;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_EQ(compared, 60);
  EXPECT_LT(skipped, 10);
  RecordProperty("words", words);
  RecordProperty("skipped", skipped);
}

}  // namespace
}  // namespace ltlc::automata
