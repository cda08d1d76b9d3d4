// Second opinions for the temporal verdicts.
//
// LTL3 (Bauer, Leucker & Schallhart 2011): a prefix u is bad iff no infinite
// extension satisfies φ, good iff every extension does.  Two independent
// oracles:
//  1. Exact, automaton-based but independent of the monitor: u is bad iff
//     the product of the *unsimplified tableau* of φ (translate_tableau: no
//     simplification, no determinization, no trimming) with an automaton for
//     u·Σ^ω is empty (emptiness.h); good iff the same holds for ¬φ.
//  2. Bounded, automaton-free: enumerate lasso extensions u·w·v^ω with
//     |w| ≤ 2, 1 ≤ |v| ≤ 2 and evaluate φ on each with the naive lasso
//     semantics of tests/frontend/random_formula.h.  A found satisfying
//     (violating) extension proves "not bad" ("not good"), so the monitor
//     must never say ⊥ (⊤) then.  The converse needs longer extensions in
//     general (a non-empty TGBA with n states and k sets has an accepted
//     lasso with stem ≤ n−1 and cycle ≤ (k+1)·n, which can exceed the
//     bound), so only this sound direction is asserted.
// LTLf: the streaming progression engine against the backward dynamic
// program ltlf_holds (both in verify/ltlf.h), and through the Checker.
// Lassos: the Checker's exact verdict (frontend lasso evaluator, or the
// automaton via accepts_lasso) against the naive test evaluator.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "automata/emptiness.h"
#include "automata/translate.h"
#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "tests/frontend/random_formula.h"
#include "verify/check.h"
#include "verify/ltlf.h"
#include "verify/monitor.h"

namespace ltlc::verify {
namespace {

using automata::Automaton;
using automata::PropDict;

const std::vector<std::string> kAps = {"p0", "p1"};

std::vector<Letter> random_trace(std::mt19937_64& rng, std::size_t n) {
  std::vector<Letter> t(n);
  for (auto& a : t) a = rng() & 3;
  return t;
}

bdd letter_bdd(PropDict& dict, Letter a) {
  bdd c = bddtrue;
  for (std::size_t i = 0; i < kAps.size(); ++i) {
    bdd lit = dict.literal(kAps[i]);
    c &= ((a >> i) & 1) ? lit : !lit;
  }
  return c;
}

// u·Σ^ω as an automaton (no acceptance sets: every run accepts).
Automaton prefix_automaton(const std::shared_ptr<PropDict>& dict, const std::vector<Letter>& u) {
  Automaton a(dict);
  for (const std::string& p : kAps) a.add_ap(p);
  automata::StateId first = a.new_states(u.size() + 1);
  for (std::size_t i = 0; i < u.size(); ++i) {
    a.new_edge(first + static_cast<automata::StateId>(i),
               first + static_cast<automata::StateId>(i + 1), letter_bdd(*dict, u[i]));
  }
  a.new_edge(first + static_cast<automata::StateId>(u.size()),
             first + static_cast<automata::StateId>(u.size()), bddtrue);
  a.set_initial(first);
  return a;
}

Ltl3 oracle_ltl3(const Automaton& tab_pos, const Automaton& tab_neg,
                 const std::shared_ptr<PropDict>& dict, const std::vector<Letter>& u) {
  Automaton pre = prefix_automaton(dict, u);
  if (automata::is_empty(automata::product(pre, tab_pos))) return Ltl3::Bottom;
  if (automata::is_empty(automata::product(pre, tab_neg))) return Ltl3::Top;
  return Ltl3::Unknown;
}

testing::Lasso make_lasso(const std::vector<Letter>& letters, std::size_t loop) {
  testing::Lasso w;
  for (Letter a : letters)
    w.letters.push_back({static_cast<bool>(a & 1), static_cast<bool>(a & 2)});
  w.loop_start = loop;
  return w;
}

TEST(Ltl3, MonitorAgreesWithTableauEmptinessOnEveryPrefix) {
  std::mt19937_64 rng(7);
  int compared = 0, decided = 0;
  for (int iter = 0; iter < 250; ++iter) {
    ltl::Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 7), 2);
    auto dict = std::make_shared<PropDict>();
    for (const auto& p : kAps) dict->intern(p);
    auto pos = automata::translate(f, dict);
    auto neg = automata::translate(ltl::Formula::Not(f), dict);
    auto tpos = automata::translate_tableau(f, dict, 2000);
    auto tneg = automata::translate_tableau(ltl::Formula::Not(f), dict, 2000);
    if (!pos.ok() || !neg.ok() || !tpos || !tneg) continue;
    Ltl3Monitor mon(*pos.automaton, &*neg.automaton, kAps);
    std::vector<Letter> trace = random_trace(rng, 6);
    Ltl3Monitor::MacroId m = mon.initial();
    for (std::size_t j = 0; j <= trace.size(); ++j) {
      std::vector<Letter> u(trace.begin(), trace.begin() + static_cast<std::ptrdiff_t>(j));
      Ltl3 expected = oracle_ltl3(*tpos, *tneg, dict, u);
      ASSERT_EQ(mon.verdict(m), expected) << ltl::to_string(f) << " prefix length " << j;
      ++compared;
      decided += expected != Ltl3::Unknown;
      if (j < trace.size()) m = mon.step(m, trace[j]);
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(decided, 200);  // the test exercises ⊥ and ⊤, not only ?
}

TEST(Ltl3, MonitorNeverContradictsAFoundLassoExtension) {
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int iter = 0; iter < 60; ++iter) {
    ltl::Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 6), 2);
    auto dict = std::make_shared<PropDict>();
    auto pos = automata::translate(f, dict);
    auto neg = automata::translate(ltl::Formula::Not(f), dict);
    if (!pos.ok() || !neg.ok()) continue;
    Ltl3Monitor mon(*pos.automaton, &*neg.automaton, kAps);
    std::vector<Letter> trace = random_trace(rng, 3);
    Ltl3Monitor::MacroId m = mon.initial();
    for (std::size_t j = 0; j <= trace.size(); ++j) {
      std::vector<Letter> u(trace.begin(), trace.begin() + static_cast<std::ptrdiff_t>(j));
      bool some_sat = false, some_viol = false;
      // All w of length 0..2 and v of length 1..2 over 4 letters.
      for (int wl = 0; wl <= 2 && !(some_sat && some_viol); ++wl) {
        for (int vl = 1; vl <= 2 && !(some_sat && some_viol); ++vl) {
          int total = wl + vl;
          for (int code = 0; code < (1 << (2 * total)); ++code) {
            std::vector<Letter> word = u;
            for (int k = 0; k < total; ++k)
              word.push_back(static_cast<Letter>((code >> (2 * k)) & 3));
            bool h =
                testing::holds(f, make_lasso(word, u.size() + static_cast<std::size_t>(wl)), 0);
            (h ? some_sat : some_viol) = true;
            if (some_sat && some_viol) break;
          }
        }
      }
      Ltl3 v = mon.verdict(m);
      if (some_sat) {
        ASSERT_NE(v, Ltl3::Bottom) << ltl::to_string(f) << " prefix " << j;
      }
      if (some_viol) {
        ASSERT_NE(v, Ltl3::Top) << ltl::to_string(f) << " prefix " << j;
      }
      ++checked;
      if (j < trace.size()) m = mon.step(m, trace[j]);
    }
  }
  EXPECT_GT(checked, 150);
}

TEST(Ltlf, ProgressionAgreesWithTheDynamicProgram) {
  std::mt19937_64 rng(3);
  int sat = 0, total = 0;
  for (int iter = 0; iter < 1500; ++iter) {
    ltl::Formula f = testing::random_formula(rng, 1 + static_cast<int>(rng() % 9), 2);
    std::vector<Letter> trace = random_trace(rng, 1 + rng() % 6);
    Progressor pr(f, kAps);
    ltl::Formula psi = pr.initial();
    for (std::size_t k = 0; k + 1 < trace.size(); ++k) psi = pr.progress(psi, trace[k]);
    bool streamed = pr.holds_at_last(psi, trace.back());
    bool reference = ltlf_holds(f, kAps, trace);
    ASSERT_EQ(streamed, reference) << ltl::to_string(f) << " on " << trace.size() << " letters";
    sat += reference;
    ++total;
  }
  EXPECT_GT(sat, total / 10);
  EXPECT_LT(sat, total - total / 10);
}

TEST(Ltlf, DynamicProgramOnKnownCases) {
  auto P = [](const char* s) { return ltl::parse_formula_or_throw(s); };
  // p0 at positions: 1 0 1
  std::vector<Letter> t{1, 0, 1};
  EXPECT_TRUE(ltlf_holds(P("F p0"), kAps, t));
  EXPECT_FALSE(ltlf_holds(P("G p0"), kAps, t));
  EXPECT_TRUE(ltlf_holds(P("X !p0"), kAps, t));
  EXPECT_FALSE(ltlf_holds(P("X X X p0"), kAps, t));  // strong next at the end
  EXPECT_TRUE(ltlf_holds(P("!X X X p0"), kAps, t));  // its negation: weak next
  EXPECT_TRUE(ltlf_holds(P("p1 W p0"), kAps, t));
  EXPECT_FALSE(ltlf_holds(P("p1 U p1"), kAps, t));
  EXPECT_TRUE(ltlf_holds(P("G F p0"), kAps, t));  // the last position has p0
}

std::string csv_of(const std::vector<Letter>& trace) {
  std::string s = "t,p0,p1\n";
  for (std::size_t i = 0; i < trace.size(); ++i) {
    s += std::to_string(i) + "," + std::to_string(static_cast<unsigned>(trace[i] & 1)) + "," +
         std::to_string(static_cast<unsigned>((trace[i] >> 1) & 1)) + "\n";
  }
  return s;
}

PropertyResult check_text(const ltl::Formula& f, const std::string& text, TraceFormat fmt,
                          Semantics sem, bool via_automaton = false) {
  CheckConfig cfg;
  cfg.semantics = sem;
  TemporalSpec t;
  t.name = "ltl";
  if (via_automaton) {
    auto dict = std::make_shared<PropDict>();
    auto r = automata::translate(f, dict);
    EXPECT_TRUE(r.ok());
    t.automaton = std::make_shared<const Automaton>(std::move(*r.automaton));
  } else {
    t.formula = f;
  }
  cfg.temporal.push_back(t);
  Diagnostics d;
  Checker checker(cfg, d);
  auto reader = open_trace_text("trace", text, fmt, d);
  EXPECT_TRUE(reader) << ltl::to_string(f);
  TraceResult r = checker.check(*reader);
  EXPECT_FALSE(r.diagnostics.has_errors());
  return r.properties.at(0);
}

TEST(Checker, Ltl3VerdictAndStepMatchTheOracle) {
  std::mt19937_64 rng(5);
  int violated = 0;
  for (int iter = 0; iter < 120; ++iter) {
    ltl::Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 7), 2);
    auto dict = std::make_shared<PropDict>();
    for (const auto& p : kAps) dict->intern(p);
    auto tpos = automata::translate_tableau(f, dict, 2000);
    auto tneg = automata::translate_tableau(ltl::Formula::Not(f), dict, 2000);
    if (!tpos || !tneg) continue;
    std::vector<Letter> trace = random_trace(rng, 8);
    // The first prefix length with a final verdict.
    Ltl3 final_v = Ltl3::Unknown;
    std::size_t at = 0;
    for (std::size_t j = 0; j <= trace.size(); ++j) {
      std::vector<Letter> u(trace.begin(), trace.begin() + static_cast<std::ptrdiff_t>(j));
      Ltl3 v = oracle_ltl3(*tpos, *tneg, dict, u);
      if (v != Ltl3::Unknown) {
        final_v = v;
        at = j;
        break;
      }
    }
    PropertyResult r = check_text(f, csv_of(trace), TraceFormat::Csv, Semantics::Ltl3);
    std::string ctx = ltl::to_string(f) + " on " + csv_of(trace);
    if (final_v == Ltl3::Unknown) {
      EXPECT_EQ(r.verdict, Verdict::Inconclusive) << ctx;
      EXPECT_FALSE(r.pending.empty());
    } else if (at == 0) {
      EXPECT_EQ(r.verdict, final_v == Ltl3::Bottom ? Verdict::Violated : Verdict::Satisfied) << ctx;
      EXPECT_FALSE(r.decided_at.has_value());
    } else {
      EXPECT_EQ(r.verdict, final_v == Ltl3::Bottom ? Verdict::Violated : Verdict::Satisfied) << ctx;
      ASSERT_TRUE(r.decided_at) << ctx;
      EXPECT_EQ(*r.decided_at, at - 1) << ctx;  // the step whose letter completed the prefix
      if (final_v == Ltl3::Bottom) {
        ++violated;
        ASSERT_TRUE(r.witness);
        EXPECT_EQ(r.witness->step, at - 1);
        EXPECT_EQ(r.witness->valuation.size(), f.atomic_propositions().size());
      }
    }
  }
  EXPECT_GT(violated, 10);
}

TEST(Checker, LtlfVerdictMatchesTheDynamicProgram) {
  std::mt19937_64 rng(9);
  for (int iter = 0; iter < 150; ++iter) {
    ltl::Formula f = testing::random_formula(rng, 1 + static_cast<int>(rng() % 8), 2);
    std::vector<Letter> trace = random_trace(rng, 1 + rng() % 6);
    PropertyResult r = check_text(f, csv_of(trace), TraceFormat::Csv, Semantics::Ltlf);
    bool expected = ltlf_holds(f, kAps, trace);
    ASSERT_EQ(r.verdict, expected ? Verdict::Satisfied : Verdict::Violated)
        << ltl::to_string(f) << "\n"
        << csv_of(trace) << r.summary;
  }
}

// RV-LTL (Bauer, Leucker & Schallhart 2010): the LTL3 verdict when it is
// final, else presumably satisfied iff the finite trace satisfies φ in FLTL
// (= LTLf, strong X).  Oracles: the tableau emptiness check above for LTL3
// and the backward dynamic program ltlf_holds for the finite-trace part.
TEST(Checker, RvVerdictIsLtl3RefinedByTheFiniteTraceVerdict) {
  std::mt19937_64 rng(17);
  int presumed_true = 0, presumed_false = 0;
  for (int iter = 0; iter < 400; ++iter) {
    ltl::Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 7), 2);
    auto dict = std::make_shared<PropDict>();
    for (const auto& p : kAps) dict->intern(p);
    auto tpos = automata::translate_tableau(f, dict, 2000);
    auto tneg = automata::translate_tableau(ltl::Formula::Not(f), dict, 2000);
    if (!tpos || !tneg) continue;
    std::vector<Letter> trace = random_trace(rng, 1 + rng() % 7);
    Ltl3 final_v = Ltl3::Unknown;
    for (std::size_t j = 0; j <= trace.size() && final_v == Ltl3::Unknown; ++j)
      final_v = oracle_ltl3(
          *tpos, *tneg, dict,
          std::vector<Letter>(trace.begin(), trace.begin() + static_cast<std::ptrdiff_t>(j)));
    PropertyResult r = check_text(f, csv_of(trace), TraceFormat::Csv, Semantics::Rv);
    std::string ctx = ltl::to_string(f) + " on " + csv_of(trace);
    if (final_v == Ltl3::Bottom) {
      EXPECT_EQ(r.verdict, Verdict::Violated) << ctx;
    } else if (final_v == Ltl3::Top) {
      EXPECT_EQ(r.verdict, Verdict::Satisfied) << ctx;
    } else if (ltlf_holds(f, kAps, trace)) {
      EXPECT_EQ(r.verdict, Verdict::PresumablySatisfied) << ctx;
      EXPECT_TRUE(r.pending.empty()) << ctx;
      ++presumed_true;
    } else {
      EXPECT_EQ(r.verdict, Verdict::PresumablyViolated) << ctx;
      EXPECT_FALSE(r.pending.empty()) << ctx;
      ++presumed_false;
    }
  }
  EXPECT_GT(presumed_true, 15);
  EXPECT_GT(presumed_false, 20);
}

// Whether some run of `aut` on `trace` through states with a non-empty
// language ends with an edge carrying every acceptance set, by explicit
// enumeration of the runs (the monitor tracks subsets instead).
bool some_run_ends_accepting(const Automaton& aut, const std::vector<Letter>& trace,
                             const std::shared_ptr<PropDict>& dict) {
  std::vector<bool> live(aut.num_states());
  for (automata::StateId q = 0; q < aut.num_states(); ++q) {
    Automaton from = aut;
    from.set_initial(q);
    live[q] = !automata::is_empty(from);
  }
  std::function<bool(automata::StateId, std::size_t)> run = [&](automata::StateId q,
                                                                std::size_t k) {
    for (automata::EdgeId e : aut.out(q)) {
      const automata::Edge& ed = aut.edge(e);
      if (!live[ed.dst] || (ed.cond & letter_bdd(*dict, trace[k])) == bddfalse) continue;
      if (k + 1 == trace.size()) {
        if ((ed.acc & aut.all_acc()) == aut.all_acc()) return true;
      } else if (run(ed.dst, k + 1)) {
        return true;
      }
    }
    return false;
  };
  for (automata::StateId q0 : aut.initial_states())
    if (live[q0] && run(q0, 0)) return true;
  return false;
}

TEST(Checker, RvVerdictOfAnAutomatonMatchesRunEnumeration) {
  std::mt19937_64 rng(23);
  int presumed = 0;
  for (int iter = 0; iter < 120; ++iter) {
    ltl::Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 6), 2);
    auto dict = std::make_shared<PropDict>();
    for (const auto& p : kAps) dict->intern(p);
    auto tr = automata::translate(f, dict);
    auto tpos = automata::translate_tableau(f, dict, 2000);
    auto tneg = automata::translate_tableau(ltl::Formula::Not(f), dict, 2000);
    if (!tr.ok() || !tpos || !tneg) continue;
    std::vector<Letter> trace = random_trace(rng, 1 + rng() % 6);
    Ltl3 final_v = Ltl3::Unknown;
    for (std::size_t j = 0; j <= trace.size() && final_v == Ltl3::Unknown; ++j)
      final_v = oracle_ltl3(
          *tpos, *tneg, dict,
          std::vector<Letter>(trace.begin(), trace.begin() + static_cast<std::ptrdiff_t>(j)));
    PropertyResult r = check_text(f, csv_of(trace), TraceFormat::Csv, Semantics::Rv, true);
    std::string ctx = ltl::to_string(f) + " on " + csv_of(trace);
    if (final_v == Ltl3::Bottom) {
      EXPECT_EQ(r.verdict, Verdict::Violated) << ctx;
      continue;
    }
    // Without the automaton of ¬φ, ⊤ is only detected for safety automata.
    if (final_v == Ltl3::Top && r.verdict == Verdict::Satisfied) continue;
    bool expected = some_run_ends_accepting(*tr.automaton, trace, dict);
    EXPECT_EQ(r.verdict, expected ? Verdict::PresumablySatisfied : Verdict::PresumablyViolated)
        << ctx;
    ++presumed;
  }
  EXPECT_GT(presumed, 40);
}

std::string word_of(const std::vector<Letter>& letters, std::size_t loop) {
  std::string s;
  auto letter = [](Letter a) {
    return std::string((a & 1) ? "p0" : "!p0") + " & " + ((a & 2) ? "p1" : "!p1");
  };
  for (std::size_t i = 0; i < loop; ++i) s += letter(letters[i]) + ";";
  s += "cycle{";
  for (std::size_t i = loop; i < letters.size(); ++i)
    s += (i > loop ? ";" : "") + letter(letters[i]);
  return s + "}";
}

TEST(Checker, LassoVerdictMatchesTheNaiveEvaluator) {
  std::mt19937_64 rng(13);
  int sat = 0, total = 0;
  for (int iter = 0; iter < 200; ++iter) {
    ltl::Formula f = testing::random_formula(rng, 2 + static_cast<int>(rng() % 8), 2);
    std::size_t u = rng() % 3, v = 1 + rng() % 3;
    std::vector<Letter> letters = random_trace(rng, u + v);
    bool expected = testing::holds(f, make_lasso(letters, u), 0);
    std::string w = word_of(letters, u);
    for (bool via_automaton : {false, true}) {
      PropertyResult r = check_text(f, w, TraceFormat::Word, Semantics::Ltl3, via_automaton);
      ASSERT_EQ(r.verdict, expected ? Verdict::Satisfied : Verdict::Violated)
          << ltl::to_string(f) << " on " << w << (via_automaton ? " (automaton)" : " (formula)");
      if (!expected && r.decided_at) {
        // A reported bad prefix is bad: no lasso continuation of it satisfies f
        // among those that repeat the word itself (the word is one of them).
        EXPECT_TRUE(r.witness);
      }
    }
    sat += expected;
    ++total;
  }
  EXPECT_GT(sat, 20);
  EXPECT_LT(sat, total - 20);
}

}  // namespace
}  // namespace ltlc::verify
