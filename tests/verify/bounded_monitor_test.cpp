// The checker's monitor on bounded automata (docs/check.md, "Cost"): the automaton of φ
// with its determinisation bounded, the automaton of ¬φ within a budget or absent.  Second
// opinions:
//  1. the monitor as it was built before, on the unbounded translations of φ and ¬φ
//     (minimal deterministic where the class allows), and ltlf_holds for the presumptive
//     verdict: the Checker's RV-LTL verdict must be the same on random formulas and traces;
//  2. without A_¬φ the verdicts are those with it, except that ⊤ may become ?;
//  3. a phase chain of 20 phases (41 propositions, more than 32; its deterministic automaton
//     has 2^20 − 1 states): a trace through the phases in order is presumably satisfied, a
//     trace that skips a phase is violated at that step, and so is a sample with its
//     controller off.
#include <gtest/gtest.h>

#include <random>

#include "automata/translate.h"
#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "tests/frontend/random_formula.h"
#include "verify/check.h"
#include "verify/ltlf.h"
#include "verify/monitor.h"

namespace ltlc::verify {
namespace {

using automata::PropDict;

std::string csv_of(const std::vector<std::string>& aps, const std::vector<Letter>& trace) {
  std::string s = "t";
  for (const std::string& p : aps) s += "," + p;
  s += "\n";
  for (std::size_t i = 0; i < trace.size(); ++i) {
    s += std::to_string(i);
    for (std::size_t b = 0; b < aps.size(); ++b) s += ((trace[i] >> b) & 1) != 0 ? ",1" : ",0";
    s += "\n";
  }
  return s;
}

PropertyResult check_csv(const ltl::Formula& f, const std::string& text) {
  CheckConfig cfg;
  TemporalSpec t;
  t.name = "ltl";
  t.formula = f;
  cfg.temporal.push_back(t);
  Diagnostics d;
  Checker checker(cfg, d);
  auto reader = open_trace_text("trace.csv", text, TraceFormat::Csv, d);
  EXPECT_TRUE(reader) << render_text(d);
  TraceResult r = checker.check(*reader);
  EXPECT_FALSE(r.diagnostics.has_errors()) << render_text(r.diagnostics);
  return r.properties.at(0);
}

TEST(BoundedMonitor, CheckerAgreesWithTheMonitorOnUnboundedAutomata) {
  const std::vector<std::string> aps = {"p0", "p1", "p2"};
  std::mt19937_64 rng(23);
  int compared = 0, top = 0, bottom = 0;
  for (int iter = 0; iter < 300; ++iter) {
    ltl::Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 8), 3);
    std::vector<std::string> faps = f.atomic_propositions();
    auto dict = std::make_shared<PropDict>();
    auto pos = automata::translate(f, dict);
    auto neg = automata::translate(ltl::Formula::Not(f), dict);
    if (!pos.ok() || !neg.ok() || faps.empty()) continue;
    Ltl3Monitor old(*pos.automaton, &*neg.automaton, faps);
    std::vector<Letter> trace(1 + rng() % 8);
    for (Letter& a : trace) a = rng() & ((Letter{1} << faps.size()) - 1);
    Ltl3Monitor::MacroId m = old.initial();
    for (Letter a : trace) m = old.step(m, a);
    Verdict want;
    switch (old.verdict(m)) {
      case Ltl3::Top:
        want = Verdict::Satisfied, ++top;
        break;
      case Ltl3::Bottom:
        want = Verdict::Violated, ++bottom;
        break;
      default:
        want =
            ltlf_holds(f, faps, trace) ? Verdict::PresumablySatisfied : Verdict::PresumablyViolated;
    }
    const PropertyResult r = check_csv(f, csv_of(faps, trace));
    ASSERT_EQ(r.verdict, want) << ltl::to_string(f) << "\n" << csv_of(faps, trace);
    ++compared;
  }
  EXPECT_GT(compared, 250);
  EXPECT_GT(top, 10);
  EXPECT_GT(bottom, 10);
}

TEST(BoundedMonitor, WithoutTheNegationOnlyTopBecomesUnknown) {
  std::mt19937_64 rng(29);
  int compared = 0, lost_top = 0;
  for (int iter = 0; iter < 300; ++iter) {
    ltl::Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 8), 3);
    std::vector<std::string> faps = f.atomic_propositions();
    auto dict = std::make_shared<PropDict>();
    automata::TranslateOptions bounded;
    bounded.bound_determinization = automata::TranslateOptions::DeterminizationBound{};
    auto pos = automata::translate(f, dict);
    auto bpos = automata::translate(f, dict, bounded);
    auto neg = automata::translate(ltl::Formula::Not(f), dict);
    if (!pos.ok() || !bpos.ok() || !neg.ok() || faps.empty()) continue;
    Ltl3Monitor full(*pos.automaton, &*neg.automaton, faps);
    Ltl3Monitor alone(*bpos.automaton, nullptr, faps);
    Ltl3Monitor::MacroId a = full.initial(), b = alone.initial();
    for (int k = 0; k < 8; ++k) {
      const Ltl3 x = full.verdict(a), y = alone.verdict(b);
      if (x == Ltl3::Top && y == Ltl3::Unknown)
        ++lost_top;
      else
        ASSERT_EQ(x, y) << ltl::to_string(f) << " after " << k << " letters";
      ++compared;
      const Letter l = rng() & ((Letter{1} << faps.size()) - 1);
      a = full.step(a, l);
      b = alone.step(b, l);
    }
  }
  EXPECT_GT(compared, 2000);
  EXPECT_GT(lost_top, 0);  // the second opinion sees the difference it allows
}

// G g & (c0 W (o0 & X(c1 W (o1 & X( ... G c_{n-1})))))
ltl::Formula chain_formula(int n) {
  std::string f = "G c" + std::to_string(n - 1);
  for (int i = n - 2; i >= 0; --i)
    f = "c" + std::to_string(i) + " W (o" + std::to_string(i) + " & X(" + f + "))";
  Diagnostics d;
  auto p =
      ltl::parse_formula(std::make_shared<const SourceFile>("<chain>", "G g & (" + f + ")"), d);
  EXPECT_TRUE(p.ok()) << render_text(d);
  return p.formula;
}

TEST(BoundedMonitor, ChainOfTwentyPhasesIsCheckedOnItsLinearAutomaton) {
  constexpr int n = 20;
  const ltl::Formula f = chain_formula(n);
  std::vector<std::string> aps = {"g"};
  for (int i = 0; i < n; ++i) aps.push_back("c" + std::to_string(i));
  for (int i = 0; i + 1 < n; ++i) aps.push_back("o" + std::to_string(i));
  ASSERT_GT(aps.size(), 32u);
  auto bit = [&](const std::string& name) {
    for (std::size_t b = 0; b < aps.size(); ++b)
      if (aps[b] == name) return Letter{1} << b;
    ADD_FAILURE() << name;
    return Letter{0};
  };
  // Phase i for three samples, o_i on its last one; then phase i + 1.
  auto run = [&](int skip, int early) {
    std::vector<Letter> t;
    for (int i = 0; i < n; ++i) {
      if (i == skip) continue;
      for (int k = 0; k < 3; ++k) {
        Letter a = bit("g") | bit("c" + std::to_string(i));
        if (i + 1 < n && (k == 2 || (i == early && k == 0))) a |= bit("o" + std::to_string(i));
        t.push_back(a);
        if (i == early && k == 0) break;
      }
    }
    return t;
  };
  const std::vector<Letter> good = run(-1, -1);
  PropertyResult r = check_csv(f, csv_of(aps, good));
  EXPECT_EQ(r.verdict, Verdict::PresumablySatisfied) << r.summary;
  // Phase 7 skipped: c8 at the sample where c7 was due (o6 was seen just before).
  r = check_csv(f, csv_of(aps, run(7, -1)));
  EXPECT_EQ(r.verdict, Verdict::Violated);
  ASSERT_TRUE(r.decided_at);
  EXPECT_EQ(*r.decided_at, 7u * 3u);
  // A phase with c_i off: violated at once.
  std::vector<Letter> bad = good;
  bad[10] &= ~bit("c3");
  r = check_csv(f, csv_of(aps, bad));
  EXPECT_EQ(r.verdict, Verdict::Violated);
  ASSERT_TRUE(r.decided_at);
  EXPECT_EQ(*r.decided_at, 10u);
}

}  // namespace
}  // namespace ltlc::verify
