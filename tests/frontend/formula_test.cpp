// Unit and property tests of the formula type, parser and printer.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "frontend/formula.h"
#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "random_formula.h"

namespace ltlc::ltl {
namespace {

Formula P(std::string_view s) { return parse_formula_or_throw(s); }
std::string S(const Formula& f) { return to_string(f); }
Formula a() { return Formula::ap("a"); }
Formula b() { return Formula::ap("b"); }

std::uint64_t seed_from_env(std::uint64_t fallback) {
  const char* s = std::getenv("LTLC_SEED");
  return s ? std::strtoull(s, nullptr, 10) : fallback;
}

TEST(Formula, HashConsingMakesEqualStructureTheSameNode) {
  Formula f1 = Formula::U(a(), Formula::X(b()));
  Formula f2 = Formula::U(Formula::ap("a"), Formula::X(Formula::ap("b")));
  EXPECT_EQ(f1, f2);
  EXPECT_EQ(f1.id(), f2.id());
  EXPECT_NE(f1, Formula::U(Formula::X(b()), a()));
  // Commutative operators are canonical: b & a is a & b.
  EXPECT_EQ(Formula::And({b(), a()}), Formula::And({a(), b()}));
  EXPECT_EQ(S(P("b & a")), "a & b");
}

TEST(Formula, NodesAreFreedWithTheLastHandle) {
  // The constants are pinned for the process's lifetime; create them first.
  Formula pinned[] = {Formula::tt(), Formula::ff()};
  (void)pinned;
  std::size_t before = Formula::live_nodes();
  {
    Formula f = P("G(zz_unique1 -> F zz_unique2) U X zz_unique3");
    EXPECT_GT(Formula::live_nodes(), before);
  }
  EXPECT_EQ(Formula::live_nodes(), before);
}

TEST(Formula, TrivialIdentitiesOnConstruction) {
  Formula t = Formula::tt(), f = Formula::ff();
  EXPECT_EQ(Formula::Not(Formula::Not(a())), a());
  EXPECT_EQ(Formula::X(t), t);
  EXPECT_EQ(Formula::F(Formula::F(a())), Formula::F(a()));
  EXPECT_EQ(Formula::G(Formula::G(a())), Formula::G(a()));
  EXPECT_EQ(Formula::And({a(), t}), a());
  EXPECT_EQ(Formula::And({a(), f}), f);
  EXPECT_EQ(Formula::And({a(), Formula::Not(a())}), f);
  EXPECT_EQ(Formula::Or({a(), Formula::Not(a())}), t);
  EXPECT_EQ(Formula::And({a(), a()}), a());
  EXPECT_EQ(Formula::And({}), t);
  EXPECT_EQ(Formula::Or({}), f);
  EXPECT_EQ(Formula::U(a(), t), t);
  EXPECT_EQ(Formula::U(t, a()), Formula::F(a()));
  EXPECT_EQ(Formula::U(f, a()), a());
  EXPECT_EQ(Formula::W(a(), f), Formula::G(a()));  // the paper's □φ = φ 𝒰 false
  EXPECT_EQ(Formula::W(t, a()), t);
  EXPECT_EQ(Formula::R(f, a()), Formula::G(a()));
  EXPECT_EQ(Formula::M(a(), t), Formula::F(a()));
  EXPECT_EQ(Formula::M(f, a()), f);
  EXPECT_EQ(Formula::Implies(a(), f), Formula::Not(a()));
  EXPECT_EQ(Formula::Equiv(a(), a()), t);
  EXPECT_EQ(Formula::Xor(a(), t), Formula::Not(a()));
  // Flattening.
  Formula n = Formula::And({a(), Formula::And({b(), Formula::ap("c")})});
  EXPECT_EQ(n.arity(), 3u);
}

TEST(Formula, SyntacticClassesHandDerived) {
  EXPECT_EQ(P("a & !b").syntactic_class(), FormulaClass::Boolean);
  EXPECT_EQ(P("G g & ((pf1 & pst4) W (pd14 & X G pf2))").syntactic_class(), FormulaClass::Safety);
  EXPECT_EQ(P("G g & (t21 W (e2 & X(st1 W (rt31 & X G t31))))").syntactic_class(),
            FormulaClass::Safety);
  EXPECT_EQ(P("a U b").syntactic_class(), FormulaClass::Guarantee);
  EXPECT_EQ(P("F a").syntactic_class(), FormulaClass::Guarantee);
  EXPECT_EQ(P("!(a W b)").syntactic_class(), FormulaClass::Guarantee);
  EXPECT_EQ(P("!(a U b)").syntactic_class(), FormulaClass::Safety);
  EXPECT_EQ(P("G a | F b").syntactic_class(), FormulaClass::Obligation);
  EXPECT_EQ(P("F a -> G b").syntactic_class(), FormulaClass::Safety);
  EXPECT_EQ(P("G a -> F b").syntactic_class(), FormulaClass::Guarantee);
  EXPECT_EQ(P("a <-> F b").syntactic_class(), FormulaClass::Obligation);
  EXPECT_EQ(P("G F a").syntactic_class(), FormulaClass::Recurrence);
  EXPECT_EQ(P("F G a").syntactic_class(), FormulaClass::Persistence);
  EXPECT_EQ(P("G F a -> G F b").syntactic_class(), FormulaClass::Reactivity);
  EXPECT_EQ(P("a W b").syntactic_class(), FormulaClass::Safety);
  EXPECT_EQ(P("a R b").syntactic_class(), FormulaClass::Safety);
  EXPECT_EQ(P("a M b").syntactic_class(), FormulaClass::Guarantee);
  EXPECT_TRUE(P("G a").is_syntactic_obligation());
  EXPECT_FALSE(P("F G a").is_syntactic_recurrence());
}

TEST(Parser, SpotPrecedenceAndAssociativity) {
  // Unary operators bind tighter than U, which binds tighter than &.
  EXPECT_EQ(P("F a U b"), Formula::U(Formula::F(a()), b()));
  EXPECT_EQ(P("!a U b"), Formula::U(Formula::Not(a()), b()));
  EXPECT_EQ(P("a & b U c"), Formula::And({a(), Formula::U(b(), Formula::ap("c"))}));
  EXPECT_EQ(P("a U b U c"), Formula::U(a(), Formula::U(b(), Formula::ap("c"))));
  EXPECT_EQ(P("a -> b -> c"), Formula::Implies(a(), Formula::Implies(b(), Formula::ap("c"))));
  EXPECT_EQ(P("a | b & c"), Formula::Or({a(), Formula::And({b(), Formula::ap("c")})}));
  EXPECT_EQ(P("a xor b | c"), Formula::Or({Formula::Xor(a(), b()), Formula::ap("c")}));
  EXPECT_EQ(P("a & b xor c"), Formula::Xor(Formula::And({a(), b()}), Formula::ap("c")));
  EXPECT_EQ(P("a | b -> c"), Formula::Implies(Formula::Or({a(), b()}), Formula::ap("c")));
  EXPECT_EQ(P("X X a"), Formula::X(Formula::X(a())));
}

TEST(Parser, SynonymsUnicodeAndSpotShorthands) {
  Formula eq8 = P("G g & ((pf1 & pst4) W (pd14 & X G pf2))");
  EXPECT_EQ(P("□ g ∧ ((pf1 ∧ pst4) 𝒰 (pd14 ∧ ○ □ pf2))"), eq8);
  EXPECT_EQ(P("[] g && ((pf1 /\\ pst4) W (pd14 && () [] pf2))"), eq8);
  EXPECT_EQ(P("¬a ∨ b"), P("a -> b") == P("!a | b") ? P("!a | b") : P("!a | b"));
  EXPECT_EQ(P("a → b"), P("a -> b"));
  EXPECT_EQ(P("a => b"), P("a -> b"));
  EXPECT_EQ(P("a <=> b"), P("a <-> b"));
  EXPECT_EQ(P("a ↔ b"), P("a <-> b"));
  EXPECT_EQ(P("<> a"), P("F a"));
  EXPECT_EQ(P("◇ a"), P("F a"));
  EXPECT_EQ(P("a ^ b"), P("a xor b"));
  EXPECT_EQ(P("a V b"), P("a R b"));
  EXPECT_EQ(P("1"), Formula::tt());
  EXPECT_EQ(P("0 | ⊥"), Formula::ff());
  EXPECT_EQ(P("GFp0"), P("G F p0"));
  EXPECT_EQ(P("XXXGc"), P("X X X G c"));
  EXPECT_EQ(P("XF(a)"), P("X F a"));
  EXPECT_EQ(P("GF!p1"), P("G F !p1"));
  EXPECT_EQ(P("Foo"), Formula::F(Formula::ap("oo")));  // Spot's rule: F glued to a name
  EXPECT_EQ(P("FOO"), Formula::F(Formula::ap("OO")));  // whatever follows (Spot: FINISHED)
  EXPECT_EQ(P("Ftrue"), Formula::tt());                // a constant after the letter
  EXPECT_EQ(P("X0"), Formula::ap("X0"));               // a digit after the letter: a name
  EXPECT_EQ(P("\"a b\" & \"q\\\"x\""), Formula::And({Formula::ap("a b"), Formula::ap("q\"x")}));
}

TEST(Printer, ParenthesisesOperandsOfBinaryOperators) {
  EXPECT_EQ(S(P("G g & ((pf1 & pst4) W (pd14 & X G pf2))")),
            "G g & ((pf1 & pst4) W (pd14 & X G pf2))");
  EXPECT_EQ(S(P("a | b & c")), "a | (b & c)");
  EXPECT_EQ(S(P("!(a & b)")), "!(a & b)");
  EXPECT_EQ(S(P("G(a -> F b)")), "G(a -> F b)");
  EXPECT_EQ(S(P("!X a")), "!X a");
  EXPECT_EQ(S(Formula::ap("Fa")), "\"Fa\"");  // would re-lex as F a
  EXPECT_EQ(S(Formula::ap("G")), "\"G\"");
  EXPECT_EQ(S(Formula::ap("true")), "\"true\"");
  EXPECT_EQ(to_string(P("G g & (a W X G b)"), Syntax::Unicode), "□ g ∧ (a W ○ □ b)");
  EXPECT_EQ(to_string(P("a W b"), Syntax::Spin), "[] a || (a U b)");
  EXPECT_EQ(to_string(P("G(a -> X b)"), Syntax::Lbt), "G i a X b");
}

TEST(Parser, DiagnosticsPointAtTheProblem) {
  auto diag_of = [](std::string text) {
    auto file = std::make_shared<const SourceFile>("f.ltl", std::move(text));
    Diagnostics d;
    ParsedFormula p = parse_formula(file, d);
    EXPECT_FALSE(p.ok());
    EXPECT_EQ(d.error_count(), 1u);
    return d.items().empty() ? Diagnostic{} : d.items()[0];
  };
  Diagnostic d1 = diag_of("a & & b");
  EXPECT_EQ(d1.code, "missing-operand");
  EXPECT_EQ(render_text(d1),
            "f.ltl:1:5: error: expected a formula after '&', found '&' [missing-operand]\n"
            "  a & & b\n"
            "      ^\n");
  Diagnostic d2 = diag_of("(a U b");
  EXPECT_EQ(d2.code, "unbalanced-paren");
  ASSERT_EQ(d2.notes.size(), 1u);
  EXPECT_EQ(diag_of("a b").code, "unexpected-token");
  EXPECT_EQ(diag_of("").code, "empty-formula");
  EXPECT_EQ(diag_of("a )").code, "unbalanced-paren");
  EXPECT_EQ(diag_of("a $ b").code, "bad-token");
  EXPECT_EQ(diag_of("\"abc").code, "bad-token");
  EXPECT_EQ(diag_of("{a;b}").code, "bad-token");
  // Ranges underline the whole token.
  Diagnostic d3 = diag_of("a U foo bar");
  EXPECT_EQ(render_text(d3).substr(render_text(d3).rfind('\n', render_text(d3).size() - 2) + 1),
            "          ^~~\n");
  // Columns count code points, not bytes.
  Diagnostic d4 = diag_of("□ ∧ a");
  EXPECT_NE(render_text(d4).find("f.ltl:1:3:"), std::string::npos);
}

// The spans recorded for every operand: hand-derived byte ranges.
TEST(Parser, SpansLocateEveryOperand) {
  const std::string text = "G F a & (b U c) & X d";
  auto file = std::make_shared<const SourceFile>("f", text);
  Diagnostics d;
  ParsedFormula pf = parse_formula(file, d);
  ASSERT_TRUE(pf.ok());
  auto text_of = [&](std::string_view f) {
    SourceRange r = pf.range_of(parse_formula_or_throw(f), {});
    return r.valid() ? text.substr(r.begin, r.end - r.begin) : std::string("<none>");
  };
  EXPECT_EQ(text_of("G F a"), "G F a");
  EXPECT_EQ(text_of("b U c"), "(b U c)");
  EXPECT_EQ(text_of("c"), "c");
  EXPECT_EQ(text_of("X d"), "X d");
  EXPECT_EQ(text_of(text), text);
  EXPECT_EQ(text_of("F G z"), "<none>");
}

TEST(Parser, DeepNestingIsAnErrorNotAStackOverflow) {
  for (std::string unit : {"(", "!", "X ", "a U "}) {
    std::string text;
    for (int i = 0; i < 200000; ++i) text += unit;
    text += "a";
    auto file = std::make_shared<const SourceFile>("deep", text);
    Diagnostics d;
    ParsedFormula p = parse_formula(file, d);
    EXPECT_FALSE(p.ok());
    ASSERT_FALSE(d.items().empty());
    EXPECT_EQ(d.items()[0].code, "nesting-too-deep") << unit;
  }
}

TEST(Formula, NnfOfNestedXorStaysLinearAsADag) {
  // Regression (fuzz_formula timeout): the NNF tree of nested xor doubles at
  // every level; memoisation keeps the DAG linear.
  Formula f = a();
  for (int i = 0; i < 60; ++i) f = Formula::Xor(Formula::ap("x" + std::to_string(i)), f);
  std::size_t before = Formula::live_nodes();
  Formula n = to_nnf(f);
  EXPECT_TRUE(n.is_nnf());
  EXPECT_LT(Formula::live_nodes() - before, 1000u);
  EXPECT_GT(n.tree_size(), std::size_t{1} << 40);  // the tree would be astronomically large
}

TEST(Parser, LongFlatChainsAreLinear) {
  std::string text = "p0";
  for (int i = 1; i < 200000; ++i) text += " & p" + std::to_string(i % 5000);
  Formula f = P(text);
  EXPECT_EQ(f.arity(), 5000u);
}

TEST(Parser, EveryBenchmarkFormulaParsesAndRoundTrips) {
  std::filesystem::path dir = std::filesystem::path(LTLC_SOURCE_DIR) / "bench" / "formulas";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".ltl") continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      Formula f = P(line);
      EXPECT_EQ(P(S(f)), f) << line;
      ++count;
    }
  }
  EXPECT_GE(count, 200);
}

// Reads the expected column of parse_corpus.txt: a prefix term such as
// (U "a" (X t)), written without the parser under test.
class TermReader {
 public:
  explicit TermReader(std::string_view s) : s_(s) {}
  Formula read() {
    skip();
    if (pos_ >= s_.size()) throw InvalidArgument("term: unexpected end");
    char c = s_[pos_];
    if (c == '"') return Formula::ap(quoted());
    if (c == 't' || c == 'f') {
      ++pos_;
      return Formula::constant(c == 't');
    }
    if (c != '(') throw InvalidArgument("term: unexpected '" + std::string(1, c) + "'");
    ++pos_;
    std::size_t b = pos_;
    while (pos_ < s_.size() && s_[pos_] != ' ') ++pos_;
    std::string op(s_.substr(b, pos_ - b));
    std::vector<Formula> args;
    for (skip(); pos_ < s_.size() && s_[pos_] != ')'; skip()) args.push_back(read());
    ++pos_;
    auto bin = [&](Op o) {
      if (args.size() != 2) throw InvalidArgument("term: " + op + " takes two operands");
      return Formula::binop(o, args[0], args[1]);
    };
    if (op == "!") return Formula::Not(args.at(0));
    if (op == "X") return Formula::X(args.at(0));
    if (op == "F") return Formula::F(args.at(0));
    if (op == "G") return Formula::G(args.at(0));
    if (op == "&") return Formula::And(args);
    if (op == "|") return Formula::Or(args);
    if (op == "^") return bin(Op::Xor);
    if (op == "->") return bin(Op::Implies);
    if (op == "<->") return bin(Op::Equiv);
    if (op == "U") return bin(Op::Until);
    if (op == "W") return bin(Op::WeakUntil);
    if (op == "R") return bin(Op::Release);
    if (op == "M") return bin(Op::StrongRelease);
    throw InvalidArgument("term: unknown operator " + op);
  }
  bool at_end() {
    skip();
    return pos_ >= s_.size();
  }

 private:
  void skip() {
    while (pos_ < s_.size() && s_[pos_] == ' ') ++pos_;
  }
  std::string quoted() {
    std::string out;
    for (++pos_; pos_ < s_.size() && s_[pos_] != '"'; ++pos_) {
      if (s_[pos_] == '\\') ++pos_;
      out += s_[pos_];
    }
    ++pos_;
    return out;
  }
  std::string_view s_;
  std::size_t pos_ = 0;
};

// The corpus's input column escapes tab, newline and carriage return.
std::string unescape(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\' || i + 1 == s.size()) {
      out += s[i];
      continue;
    }
    char c = s[++i];
    out += c == 't' ? '\t' : c == 'n' ? '\n' : c == 'r' ? '\r' : c;
  }
  return out;
}

TEST(Parser, CorpusParsesAsExpected) {
  std::ifstream in(std::string(LTLC_SOURCE_DIR) + "/tests/frontend/parse_corpus.txt");
  ASSERT_TRUE(in) << "tests/frontend/parse_corpus.txt";
  std::string line;
  int count = 0, lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    auto tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << "line " << lineno;
    std::string input = unescape(std::string_view(line).substr(0, tab));
    TermReader reader(std::string_view(line).substr(tab + 1));
    Formula expected = reader.read();
    ASSERT_TRUE(reader.at_end()) << "line " << lineno;
    Diagnostics d;
    auto file = std::make_shared<const SourceFile>("<corpus>", input);
    ParsedFormula p = parse_formula(file, d);
    ASSERT_TRUE(p.ok()) << "line " << lineno << ": " << input << "\n" << render_text(d);
    EXPECT_EQ(p.formula, expected) << "line " << lineno << ": " << input << "\n  parsed as   "
                                   << S(p.formula) << "\n  expected    " << S(expected);
    // The printer's output re-parses to the same formula, in both syntaxes.
    EXPECT_EQ(P(S(p.formula)), p.formula) << "line " << lineno << ": " << S(p.formula);
    EXPECT_EQ(P(to_string(p.formula, Syntax::Unicode)), p.formula) << "line " << lineno;
    ++count;
  }
  EXPECT_GE(count, 500);
}

TEST(Parser, BoundedOperatorErrorsAreLocated) {
  auto diag_of = [](std::string_view text) {
    Diagnostics d;
    auto file = std::make_shared<const SourceFile>("f.ltl", std::string(text));
    EXPECT_FALSE(parse_formula(file, d).ok()) << text;
    return d.items().empty() ? Diagnostic{} : d.items()[0];
  };
  Diagnostic big = diag_of("X[1000000000]a");
  EXPECT_EQ(big.code, "bound-too-large");
  EXPECT_EQ(big.range.begin, 2u);
  EXPECT_EQ(big.range.end, 12u);
  Diagnostic order = diag_of("F[5..2]a");
  EXPECT_EQ(order.code, "bad-bound");
  EXPECT_EQ(order.range.begin, 2u);
  EXPECT_EQ(diag_of("F[3]a").code, "bad-bound");     // F needs a range
  EXPECT_EQ(diag_of("X[1..2]a").code, "bad-bound");  // X takes one bound
  EXPECT_EQ(diag_of("G[1..x]a").code, "bad-bound");
  EXPECT_EQ(diag_of("X[2a").code, "bad-bound");
  EXPECT_EQ(diag_of("X[2]").code, "missing-operand");
  EXPECT_EQ(diag_of("X[99999999999999999999999]a").code, "bound-too-large");
  // F[0..254] three times would be 254^3 copies of a.
  EXPECT_EQ(diag_of("F[0..200]F[0..200]F[0..200]a").code, "formula-too-large");
  // X[254] four times nests deeper than the 1000 levels allowed.
  EXPECT_EQ(diag_of("X[254]X[254]X[254]X[254]a").code, "nesting-too-deep");
  EXPECT_EQ(diag_of("a /* open").code, "bad-token");
  EXPECT_EQ(diag_of("{a;b}[*]").code, "bad-token");
  EXPECT_EQ(diag_of("a |-> b").code, "bad-token");
  EXPECT_EQ(diag_of("(a)=0").code, "unexpected-token");  // =0 only after a proposition
}

TEST(Property, PrintThenParseIsIdentity) {
  std::uint64_t seed = seed_from_env(20261212);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 5000; ++i) {
    Formula f = testing::random_formula(rng, 1 + static_cast<int>(rng() % 20), 4);
    for (Syntax syn : {Syntax::Spot, Syntax::Unicode}) {
      std::string text = to_string(f, syn);
      Diagnostics d;
      auto file = std::make_shared<const SourceFile>("<rt>", text);
      ParsedFormula p = parse_formula(file, d);
      ASSERT_TRUE(p.ok()) << "seed " << seed << " iteration " << i << ": " << text << "\n"
                          << render_text(d);
      ASSERT_EQ(p.formula, f) << "seed " << seed << ": " << text << " reparsed as "
                              << to_string(p.formula);
    }
  }
}

TEST(Property, NnfPreservesMeaningOnRandomLassos) {
  std::uint64_t seed = seed_from_env(7);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 3000; ++i) {
    Formula f = testing::random_formula(rng, 1 + static_cast<int>(rng() % 14), 3);
    Formula n = to_nnf(f);
    ASSERT_TRUE(n.is_nnf()) << to_string(f) << " -> " << to_string(n);
    // NNF may simplify further (e.g. p xor !p becomes true), so its class
    // can only be more specific.
    EXPECT_TRUE(!f.is_syntactic_safety() || n.is_syntactic_safety()) << to_string(f);
    EXPECT_TRUE(!f.is_syntactic_guarantee() || n.is_syntactic_guarantee()) << to_string(f);
    EXPECT_TRUE(!f.is_syntactic_obligation() || n.is_syntactic_obligation()) << to_string(f);
    EXPECT_TRUE(!f.is_syntactic_recurrence() || n.is_syntactic_recurrence()) << to_string(f);
    EXPECT_TRUE(!f.is_syntactic_persistence() || n.is_syntactic_persistence()) << to_string(f);
    for (int k = 0; k < 8; ++k) {
      testing::Lasso w = testing::random_lasso(rng, 3);
      ASSERT_EQ(testing::holds(f, w, 0), testing::holds(n, w, 0))
          << "seed " << seed << ": " << to_string(f) << " vs nnf " << to_string(n);
    }
  }
}

TEST(Property, IdentitiesPreserveMeaning) {
  // Build formulas through the factories (identities applied) and evaluate
  // them against the same operator applied literally by the evaluator.
  std::mt19937_64 rng(seed_from_env(99));
  for (int i = 0; i < 2000; ++i) {
    Formula x = testing::random_formula(rng, 1 + static_cast<int>(rng() % 4), 2);
    Formula y = testing::random_formula(rng, 1 + static_cast<int>(rng() % 4), 2);
    for (Op op : {Op::Until, Op::WeakUntil, Op::Release, Op::StrongRelease, Op::Implies, Op::Equiv,
                  Op::Xor}) {
      Formula built = Formula::binop(op, x, y);
      // Evaluate op(x, y) by hand on the lasso.
      for (int k = 0; k < 4; ++k) {
        testing::Lasso w = testing::random_lasso(rng, 2);
        bool expected;
        bool xv = testing::holds(x, w, 0), yv = testing::holds(y, w, 0);
        switch (op) {
          case Op::Implies:
            expected = !xv || yv;
            break;
          case Op::Equiv:
            expected = xv == yv;
            break;
          case Op::Xor:
            expected = xv != yv;
            break;
          default: {
            // Path semantics, written out once more.
            std::size_t pos = 0;
            bool until = op == Op::Until || op == Op::WeakUntil;
            bool decided = false;
            expected = false;
            for (std::size_t s = 0; s <= w.letters.size() && !decided; ++s) {
              bool a = testing::holds(x, w, pos), b = testing::holds(y, w, pos);
              if (until) {
                if (b) {
                  expected = true;
                  decided = true;
                } else if (!a) {
                  expected = false;
                  decided = true;
                }
              } else {
                if (!b) {
                  expected = false;
                  decided = true;
                } else if (a) {
                  expected = true;
                  decided = true;
                }
              }
              pos = w.successor(pos);
            }
            if (!decided) expected = (op == Op::WeakUntil || op == Op::Release);
          }
        }
        ASSERT_EQ(testing::holds(built, w, 0), expected)
            << op_symbol(op) << "(" << to_string(x) << ", " << to_string(y) << ") built as "
            << to_string(built);
      }
    }
  }
}

}  // namespace
}  // namespace ltlc::ltl
