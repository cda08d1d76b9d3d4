// Tests for frontend/word.h (Spot word syntax) and automata/word.h
// (acceptance of a word by an automaton).  The second opinion for
// accepts_word is a deliberately naive check written here: explicit product
// graph, transitive closure by Floyd–Warshall, and "some reachable product
// edge lies on a cycle that covers all sets" tested set by set.
#include "automata/word.h"

#include <gtest/gtest.h>

#include <random>

#include "automata/hoa.h"
#include "frontend/formula_parse.h"

#pragma GCC diagnostic ignored "-Wparentheses"

namespace ltlc {
namespace {

using automata::Automaton;
using automata::PropDict;
using ltl::Formula;

std::string error_of(const std::string& text, std::string* code = nullptr) {
  auto file = std::make_shared<const SourceFile>("<word>", text);
  Diagnostics diags;
  ltl::ParsedWord p = ltl::parse_word(file, diags);
  EXPECT_FALSE(p.ok) << text;
  if (diags.items().empty()) return "";
  if (code) *code = diags.items()[0].code;
  return render_text(diags.items()[0]);
}

TEST(WordParse, PrefixAndCycle) {
  ltl::Word w = ltl::parse_word_or_throw("a&!b;b;cycle{a;!a}");
  ASSERT_EQ(w.prefix.size(), 2u);
  ASSERT_EQ(w.cycle.size(), 2u);
  EXPECT_EQ(w.prefix[0], ltl::parse_formula_or_throw("a & !b"));
  EXPECT_EQ(w.cycle[1], ltl::parse_formula_or_throw("!a"));
  EXPECT_EQ(ltl::to_string(w), "a & !b;b;cycle{a;!a}");
  EXPECT_EQ(ltl::to_string(ltl::parse_word_or_throw(ltl::to_string(w))), ltl::to_string(w));
}

TEST(WordParse, SpacesParenthesesSynonymsAndQuotedNames) {
  ltl::Word w = ltl::parse_word_or_throw("  (a | b) ; true ;\n cycle { a && \"x;y}\" ; 1 }  ");
  ASSERT_EQ(w.prefix.size(), 2u);
  EXPECT_TRUE(w.prefix[1].is_true());
  ASSERT_EQ(w.cycle.size(), 2u);
  EXPECT_EQ(w.cycle[0].atomic_propositions(), (std::vector<std::string>{"a", "x;y}"}));
  // No prefix; `cycle` not followed by `{` is a proposition.
  EXPECT_TRUE(ltl::parse_word_or_throw("cycle{a}").prefix.empty());
  ltl::Word c = ltl::parse_word_or_throw("cycle & a;cycle{cycle}");
  EXPECT_EQ(c.prefix[0].atomic_propositions(), (std::vector<std::string>{"a", "cycle"}));
}

TEST(WordParse, DiagnosticsPointAtTheLetter) {
  std::string code;
  EXPECT_EQ(error_of("a;b;cycle{a;X b}", &code),
            "<word>:1:13: error: a letter must be a Boolean formula (no X, F, G, U, W, R, M) "
            "[word-temporal-letter]\n"
            "  a;b;cycle{a;X b}\n"
            "              ^~~\n");
  EXPECT_EQ(code, "word-temporal-letter");
  // A malformed letter gets the formula parser's diagnostic at its column.
  std::string msg = error_of("a;b &;cycle{a}", &code);
  EXPECT_NE(msg.find("<word>:1:6:"), std::string::npos) << msg;
  struct Case {
    const char* text;
    const char* code;
  };
  for (const Case& c : {Case{"a;b", "word-missing-cycle"}, Case{"", "word-missing-cycle"},
                        Case{"a;", "word-missing-cycle"}, Case{"cycle{}", "word-empty-cycle"},
                        Case{"a;;cycle{b}", "word-empty-letter"},
                        Case{"cycle{a;}", "word-empty-letter"}, Case{"cycle{a", "word-syntax"},
                        Case{"cycle{a};b", "word-syntax"}, Case{"a{b};cycle{a}", "word-syntax"},
                        Case{"cycle{a{}", "word-syntax"}}) {
    std::string got;
    error_of(c.text, &got);
    EXPECT_EQ(got, c.code) << c.text;
  }
}

TEST(WordParse, SubRangeKeepsFileColumns) {
  auto file = std::make_shared<const SourceFile>("trace.txt", "word: a;cycle{F a}\n");
  Diagnostics diags;
  ltl::ParsedWord p = ltl::parse_word(file, 6, 18, diags);
  EXPECT_FALSE(p.ok);
  ASSERT_EQ(diags.size(), 1u);
  EXPECT_EQ(file->position(diags.items()[0].range.begin).column, 15u);
}

// ---- acceptance ----

// Naive second opinion: is there a reachable product edge on a cycle that,
// for each acceptance set, passes through an edge of that set?
bool naive_accepts(const Automaton& aut, const ltl::Word& w) {
  std::size_t n = w.prefix.size() + w.cycle.size();
  auto letter = [&](std::size_t i) {
    return automata::letter_bdd(i < w.prefix.size() ? w.prefix[i] : w.cycle[i - w.prefix.size()],
                                aut.props());
  };
  auto next = [&](std::size_t i) { return i + 1 < n ? i + 1 : w.prefix.size(); };
  std::size_t q = aut.num_states(), N = q * n;
  auto id = [&](std::size_t s, std::size_t i) { return s * n + i; };
  struct PEdge {
    std::size_t from, to;
    automata::AccMarks acc;
  };
  std::vector<PEdge> edges;
  for (const automata::Edge& e : aut.edges())
    for (std::size_t i = 0; i < n; ++i)
      if ((e.cond & letter(i)) != bddfalse) edges.push_back({id(e.src, i), id(e.dst, next(i)), e.acc});
  // reach[x][y]: path of length >= 1 from x to y.
  std::vector<std::vector<bool>> reach(N, std::vector<bool>(N, false));
  for (const PEdge& e : edges) reach[e.from][e.to] = true;
  for (std::size_t k = 0; k < N; ++k)
    for (std::size_t x = 0; x < N; ++x)
      if (reach[x][k])
        for (std::size_t y = 0; y < N; ++y)
          if (reach[k][y]) reach[x][y] = true;
  auto reachable = [&](std::size_t x) {
    for (automata::StateId s0 : aut.initial_states())
      if (id(s0, 0) == x || reach[id(s0, 0)][x]) return true;
    return false;
  };
  // A product state x on an accepting cycle: for every set k, some edge of
  // set k lies on a cycle through x (x ->* from, to ->* x).
  for (std::size_t x = 0; x < N; ++x) {
    if (!reachable(x) || !reach[x][x]) continue;
    bool all = true;
    for (unsigned k = 0; k < aut.num_acc_sets() && all; ++k) {
      bool found = false;
      for (const PEdge& e : edges) {
        if (!((e.acc >> k) & 1)) continue;
        bool to_from = e.from == x || reach[x][e.from];
        bool back = e.to == x || reach[e.to][x];
        if (to_from && back) found = true;
      }
      all = found;
    }
    if (all) return true;
  }
  return false;
}

const char* kGFaGFb =
    "HOA: v1 States: 1 Start: 0 AP: 2 \"a\" \"b\" Acceptance: 2 Inf(0)&Inf(1) --BODY--\n"
    "State: 0 [!0&!1] 0 [0&!1] 0 {0} [!0&1] 0 {1} [0&1] 0 {0 1} --END--";

TEST(AcceptsWord, HandPickedCases) {
  auto dict = std::make_shared<PropDict>();
  Automaton gfab = automata::parse_hoa_or_throw(kGFaGFb, dict);
  auto acc = [&](const Automaton& a, const char* w) {
    return automata::accepts_word(a, ltl::parse_word_or_throw(w));
  };
  EXPECT_TRUE(acc(gfab, "cycle{a;b}"));
  EXPECT_TRUE(acc(gfab, "!a;!b;cycle{a&b}"));
  EXPECT_FALSE(acc(gfab, "cycle{a&!b}"));
  EXPECT_FALSE(acc(gfab, "a&b;cycle{!a}"));
  // Letters are sets of valuations: `1` can be b, so some concretization
  // visits both sets.
  EXPECT_TRUE(acc(gfab, "cycle{a;1}"));
  // Unknown propositions are free; a contradiction stays a contradiction.
  EXPECT_TRUE(acc(gfab, "cycle{a & c;b & !c}"));
  EXPECT_FALSE(acc(gfab, "c & !c;cycle{a;b}"));
  // A safety automaton (0 sets): `G a`.
  Automaton ga = automata::parse_hoa_or_throw(
      "HOA: v1 States: 1 Start: 0 AP: 1 \"a\" Acceptance: 0 t --BODY-- State: 0 [0] 0 --END--",
      dict);
  EXPECT_TRUE(acc(ga, "a;cycle{a}"));
  EXPECT_FALSE(acc(ga, "a;!a;cycle{a}"));
  EXPECT_TRUE(acc(ga, "cycle{b}"));  // some concretization has a
  EXPECT_FALSE(acc(ga, "cycle{!a | b & !b}"));
}

TEST(AcceptsWord, AgreesWithNaiveCheckOnRandomAutomataAndWords) {
  std::mt19937 rng(2024);
  auto dict = std::make_shared<PropDict>();
  std::vector<std::string> names = {"a", "b", "c"};
  std::vector<bdd> lits;
  for (const std::string& n : names) lits.push_back(dict->literal(n));
  std::uniform_int_distribution<int> coin(0, 1), lit(0, 2);
  auto random_guard = [&] {
    bdd g = bddfalse;
    for (int c = 0; c < 1 + coin(rng); ++c) {
      bdd cube = bddtrue;
      for (int l = 0; l < coin(rng) + coin(rng); ++l)
        cube &= coin(rng) ? lits[lit(rng)] : !lits[lit(rng)];
      g |= cube;
    }
    return g;
  };
  auto random_letter = [&] {
    // Mostly full valuations, sometimes partial or with an unknown prop.
    std::vector<Formula> conj;
    for (const std::string& n : names)
      if (coin(rng) || coin(rng))
        conj.push_back(coin(rng) ? Formula::ap(n) : Formula::Not(Formula::ap(n)));
    if (!coin(rng) && !coin(rng)) conj.push_back(Formula::ap("zz"));
    return Formula::And(conj);
  };
  int accepted = 0, total = 0;
  for (int iter = 0; iter < 200; ++iter) {
    Automaton a(dict);
    for (const std::string& n : names) a.add_ap(n);
    std::size_t n = 1 + rng() % 4;
    a.new_states(n);
    a.set_initial(0);
    a.set_num_acc_sets(static_cast<unsigned>(rng() % 3));
    for (automata::StateId s = 0; s < n; ++s)
      for (int k = 0; k < 1 + coin(rng) + coin(rng); ++k)
        a.new_edge(s, static_cast<automata::StateId>(rng() % n), random_guard(),
                   static_cast<automata::AccMarks>(rng()) & a.all_acc());
    for (int j = 0; j < 10; ++j) {
      ltl::Word w;
      for (int i = 0, len = static_cast<int>(rng() % 3); i < len; ++i) w.prefix.push_back(random_letter());
      for (int i = 0, len = 1 + static_cast<int>(rng() % 3); i < len; ++i) w.cycle.push_back(random_letter());
      bool fast = automata::accepts_word(a, w);
      ASSERT_EQ(fast, naive_accepts(a, w)) << ltl::to_string(w) << "\n" << automata::to_hoa(a);
      accepted += fast;
      ++total;
    }
  }
  // Both outcomes occur (the test is not vacuous).
  EXPECT_GT(accepted, total / 10);
  EXPECT_LT(accepted, total - total / 10);
}

TEST(AcceptsWord, WordAutomatonShape) {
  auto dict = std::make_shared<PropDict>();
  dict->intern("a");
  Automaton w = automata::word_automaton(ltl::parse_word_or_throw("a;!a;cycle{1;a}"), dict);
  ASSERT_EQ(w.num_states(), 4u);
  EXPECT_EQ(w.edge(3).dst, 2u);
  EXPECT_TRUE(w.edge(2).cond == bddtrue);
  EXPECT_TRUE(w.is_deterministic());
  EXPECT_THROW((void)automata::word_automaton(ltl::Word{}, dict), InvalidArgument);
}

}  // namespace
}  // namespace ltlc
