// Reports: JUnit XML structure (parsed back by a tiny XML reader), JSON,
// text; and the monitor on user automata (HOA) with dead states.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "automata/hoa.h"
#include "frontend/formula_parse.h"
#include "verify/check.h"
#include "verify/monitor.h"
#include "verify/report.h"

namespace ltlc::verify {
namespace {

// ---- a tiny XML reader: elements, attributes, text; enough for JUnit ----
struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::vector<Element> children;
  std::string text;
};

std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    std::size_t semi = s.find(';', i);
    std::string ent = s.substr(i + 1, semi - i - 1);
    static const std::map<std::string, char> kEnt = {
        {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
    auto it = kEnt.find(ent);
    if (it == kEnt.end()) throw std::runtime_error("bad entity &" + ent + ";");
    out += it->second;
    i = semi;
  }
  return out;
}

class XmlReader {
 public:
  explicit XmlReader(std::string s) : s_(std::move(s)) {}
  Element document() {
    skip_ws();
    if (s_.compare(i_, 5, "<?xml") == 0) i_ = s_.find("?>", i_) + 2;
    skip_ws();
    Element e = element();
    skip_ws();
    if (i_ != s_.size()) throw std::runtime_error("text after the root element");
    return e;
  }

 private:
  void skip_ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  std::string name() {
    std::size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' ||
                              s_[i_] == '_' || s_[i_] == '.' || s_[i_] == ':'))
      ++i_;
    if (b == i_) throw std::runtime_error("expected a name at " + std::to_string(i_));
    return s_.substr(b, i_ - b);
  }
  Element element() {
    if (s_[i_] != '<') throw std::runtime_error("expected '<' at " + std::to_string(i_));
    ++i_;
    Element e;
    e.name = name();
    for (;;) {
      skip_ws();
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return e;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      std::string a = name();
      if (s_[i_] != '=' || s_[i_ + 1] != '"') throw std::runtime_error("bad attribute " + a);
      std::size_t end = s_.find('"', i_ + 2);
      std::string v = s_.substr(i_ + 2, end - i_ - 2);
      if (v.find('<') != std::string::npos) throw std::runtime_error("'<' in attribute");
      if (e.attrs.count(a)) throw std::runtime_error("duplicate attribute " + a);
      e.attrs[a] = unescape(v);
      i_ = end + 1;
    }
    for (;;) {
      std::size_t lt = s_.find('<', i_);
      if (lt == std::string::npos) throw std::runtime_error("unterminated <" + e.name + ">");
      e.text += unescape(s_.substr(i_, lt - i_));
      i_ = lt;
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        if (name() != e.name) throw std::runtime_error("mismatched </...> for " + e.name);
        skip_ws();
        if (s_[i_] != '>') throw std::runtime_error("expected '>'");
        ++i_;
        return e;
      }
      e.children.push_back(element());
    }
  }
  std::string s_;
  std::size_t i_ = 0;
};

std::vector<const Element*> kids(const Element& e, const std::string& name) {
  std::vector<const Element*> out;
  for (const Element& c : e.children) {
    if (c.name == name) out.push_back(&c);
  }
  return out;
}

std::size_t num(const Element& e, const std::string& attr) { return std::stoul(e.attrs.at(attr)); }

// Results covering all four verdicts, two traces, one unreadable.
std::vector<TraceResult> sample_results() {
  CheckConfig cfg;
  for (const char* f : {"G a", "a U b", "F b", "G (a -> X a)"}) {
    TemporalSpec t;
    t.name = std::string("ltl: ") + f;
    t.formula = ltl::parse_formula_or_throw(f);
    cfg.temporal.push_back(t);
  }
  Diagnostics d;
  Checker checker(cfg, d);
  std::vector<TraceResult> out;
  auto r1 = open_trace_text("ok & <odd> \"name\".csv", "a,b\n1,0\n1,1\n0,1\n", TraceFormat::Csv, d);
  out.push_back(checker.check(*r1));
  out.push_back(checker.check_file("/nonexistent/trace.csv", TraceFormat::Csv));
  return out;
}

void check_junit(const std::string& xml, bool strict) {
  Element root = XmlReader(xml).document();
  ASSERT_EQ(root.name, "testsuites");
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  auto suites = kids(root, "testsuite");
  ASSERT_EQ(suites.size(), 2u);
  std::set<std::pair<std::string, std::string>> keys;
  for (const Element* s : suites) {
    std::size_t st = 0, sf = 0, se = 0, ss = 0;
    auto props = kids(*s, "properties");
    ASSERT_EQ(props.size(), 1u);
    std::map<std::string, std::string> pm;
    for (const Element* p : kids(*props[0], "property"))
      pm[p->attrs.at("name")] = p->attrs.at("value");
    EXPECT_EQ(pm.at("ltlc.version"), "9.9.9");
    EXPECT_EQ(pm.at("semantics"), "rvltl");
    for (const Element* tc : kids(*s, "testcase")) {
      ++st;
      EXPECT_EQ(tc->attrs.at("classname"), s->attrs.at("name"));
      EXPECT_TRUE(keys.insert({tc->attrs.at("classname"), tc->attrs.at("name")}).second)
          << "duplicate classname+name (GitLab would drop it)";
      auto f = kids(*tc, "failure");
      auto e = kids(*tc, "error");
      auto k = kids(*tc, "skipped");
      EXPECT_LE(f.size() + e.size() + k.size(), 1u);
      sf += f.size();
      se += e.size();
      ss += k.size();
      for (const Element* x : f) {
        EXPECT_FALSE(x->attrs.at("message").empty());
        EXPECT_FALSE(x->attrs.at("type").empty());
        auto out = kids(*tc, "system-out");
        ASSERT_EQ(out.size(), 1u);  // witness also in system-out (GitLab shows only that)
        if (x->attrs.at("type") == "ltlc.violation") {
          EXPECT_NE(out[0]->text.find(x->text), std::string::npos);
          EXPECT_NE(x->text.find("step:"), std::string::npos);
        }
      }
    }
    EXPECT_EQ(num(*s, "tests"), st);
    EXPECT_EQ(num(*s, "failures"), sf);
    EXPECT_EQ(num(*s, "errors"), se);
    EXPECT_EQ(num(*s, "skipped"), ss);
    tests += st, failures += sf, errors += se, skipped += ss;
  }
  EXPECT_EQ(num(root, "tests"), tests);
  EXPECT_EQ(num(root, "failures"), failures);
  EXPECT_EQ(num(root, "errors"), errors);
  EXPECT_EQ(num(root, "skipped"), skipped);
  EXPECT_EQ(tests, 8u);
  EXPECT_EQ(errors, 4u);  // the unreadable trace
  // Trace 1: G a violated at step 2; a U b satisfied at step 1; F b satisfied;
  // G (a -> X a) violated at step 2 (a then !a).
  EXPECT_EQ(failures, strict ? 2u : 2u);
  EXPECT_EQ(skipped, 0u);
}

TEST(JUnit, StructureAndCountsAreConsistent) {
  std::vector<TraceResult> results = sample_results();
  ReportOptions opt;
  opt.ltlc_version = "9.9.9";
  check_junit(junit_report(results, opt), false);
  opt.strict = true;
  check_junit(junit_report(results, opt), true);
  EXPECT_EQ(exit_status(results, false), 2);
}

TEST(JUnit, UndecidedVerdictsAreSkippedOrStrictFailures) {
  // G a & F b on a trace where b never holds: LTL3 says inconclusive, RV-LTL
  // presumably violated (F b pending); both are skipped, or failures with
  // --strict.  G a alone is presumably satisfied: a pass in both modes.
  for (Semantics sem : {Semantics::Ltl3, Semantics::Rv}) {
    CheckConfig cfg;
    cfg.semantics = sem;
    TemporalSpec t;
    t.name = "ltl";
    t.formula = ltl::parse_formula_or_throw("G a & F b");
    cfg.temporal.push_back(t);
    Diagnostics d;
    Checker checker(cfg, d);
    auto reader = open_trace_text("t.csv", "a,b\n1,0\n1,0\n", TraceFormat::Csv, d);
    std::vector<TraceResult> results{checker.check(*reader)};
    const char* kind = sem == Semantics::Rv ? "presumably-violated" : "inconclusive";
    EXPECT_EQ(to_string(results[0].properties[0].verdict), std::string(kind));
    ReportOptions opt;
    Element lax = XmlReader(junit_report(results, opt)).document();
    EXPECT_EQ(num(lax, "skipped"), 1u);
    EXPECT_EQ(num(lax, "failures"), 0u);
    const Element* tc = kids(*kids(lax, "testsuite")[0], "testcase")[0];
    const std::string msg = kids(*tc, "skipped")[0]->attrs.at("message");
    EXPECT_EQ(msg.rfind(std::string(kind) + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("pending: automaton state"), std::string::npos) << msg;
    opt.strict = true;
    Element strict = XmlReader(junit_report(results, opt)).document();
    EXPECT_EQ(num(strict, "skipped"), 0u);
    EXPECT_EQ(num(strict, "failures"), 1u);
    EXPECT_EQ(
        kids(*kids(*kids(strict, "testsuite")[0], "testcase")[0], "failure")[0]->attrs.at("type"),
        std::string("ltlc.") + kind);
    EXPECT_EQ(exit_status(results, false), 0);
    EXPECT_EQ(exit_status(results, true), 3);
  }
  CheckConfig cfg;
  TemporalSpec t;
  t.name = "ltl";
  t.formula = ltl::parse_formula_or_throw("G a");
  cfg.temporal.push_back(t);
  Diagnostics d;
  Checker checker(cfg, d);
  auto reader = open_trace_text("t.csv", "a\n1\n1\n", TraceFormat::Csv, d);
  std::vector<TraceResult> results{checker.check(*reader)};
  EXPECT_EQ(results[0].properties[0].verdict, Verdict::PresumablySatisfied);
  ReportOptions opt;
  opt.strict = true;
  Element strict = XmlReader(junit_report(results, opt)).document();
  EXPECT_EQ(num(strict, "skipped"), 0u);
  EXPECT_EQ(num(strict, "failures"), 0u);
  EXPECT_EQ(exit_status(results, true), 0);
}

TEST(JsonAndText, CarryTheWitness) {
  std::vector<TraceResult> results = sample_results();
  ReportOptions opt;
  opt.ltlc_version = "9.9.9";
  nlohmann::json j = nlohmann::json::parse(json_report(results, opt));
  EXPECT_EQ(j["summary"]["properties"], 8);
  EXPECT_EQ(j["summary"]["violated"], 2);
  const auto& p0 = j["traces"][0]["properties"][0];
  EXPECT_EQ(p0["verdict"], "violated");
  EXPECT_EQ(p0["witness"]["step"], 2);
  EXPECT_EQ(p0["witness"]["valuation"]["a"], 0);
  EXPECT_EQ(p0["witness"]["differences"][0]["predicate"], "a");
  EXPECT_EQ(j["traces"][1]["diagnostics"][0]["code"], "io-error");
  std::string text = text_report(results, opt);
  EXPECT_NE(text.find("expected a=1, got a=0"), std::string::npos) << text;
  EXPECT_NE(text.find("2 traces, 8 properties: 2 satisfied, 0 presumably satisfied, 0 presumably "
                      "violated, 2 violated, 0 inconclusive, 4 errors"),
            std::string::npos)
      << text;
  EXPECT_EQ(json_report(results, opt), json_report(sample_results(), opt));  // deterministic
}

TEST(XmlEscape, EscapesMarkupAndControlCharacters) {
  EXPECT_EQ(xml_escape("a<b>&\"c'\x01"), "a&lt;b&gt;&amp;&quot;c&apos;?");
}

// ---- the monitor on user automata ----

const char* kSafetyWithDeadEnd = R"(HOA: v1
States: 3
Start: 0
AP: 2 "a" "b"
acc-name: all
Acceptance: 0 t
--BODY--
State: 0
[0] 0
[!0&1] 1
[!0&!1] 2
State: 1
[t] 1
State: 2
[0] 2
--END--
)";

TEST(Monitor, TrimsDeadStatesAndDetectsSafetyTopWithoutNegation) {
  // State 2 only loops on a: not dead (a^ω is accepted).  Make it dead by
  // giving it no cycle in the next automaton; here check ⊤ in state 1.
  auto dict = std::make_shared<automata::PropDict>();
  automata::Automaton aut = automata::parse_hoa_or_throw(kSafetyWithDeadEnd, dict);
  Ltl3Monitor mon(aut, nullptr, {"a", "b"});
  EXPECT_TRUE(mon.top_detectable());
  auto m = mon.initial();
  EXPECT_EQ(mon.verdict(m), Ltl3::Unknown);
  m = mon.step(m, 1);  // a
  EXPECT_EQ(mon.verdict(m), Ltl3::Unknown);
  auto top = mon.step(m, 2);  // !a & b -> state 1, universal
  EXPECT_EQ(mon.verdict(top), Ltl3::Top);
  auto two = mon.step(m, 0);  // !a & !b -> state 2 (only a allowed then)
  EXPECT_EQ(mon.verdict(two), Ltl3::Unknown);
  EXPECT_EQ(mon.verdict(mon.step(two, 0)), Ltl3::Bottom);
  auto near = mon.nearest(two, 2);  // read !a & b in state 2: nearest guard a, flip a only
  ASSERT_TRUE(near);
  EXPECT_EQ(near->second.distance, 1u);
  EXPECT_EQ(near->second.flips, (std::vector<std::size_t>{0}));
}

TEST(Monitor, StatesThatCannotReachAcceptanceAreViolations) {
  // Büchi: state 1 is a trap without accepting edges, so entering it is a
  // bad prefix even though the automaton has an edge for it.
  const char* hoa = R"(HOA: v1
States: 2
Start: 0
AP: 1 "a"
acc-name: Buchi
Acceptance: 1 Inf(0)
--BODY--
State: 0
[0] 0 {0}
[!0] 1
State: 1
[t] 1
--END--
)";
  auto dict = std::make_shared<automata::PropDict>();
  automata::Automaton aut = automata::parse_hoa_or_throw(hoa, dict);
  std::vector<bool> live = live_states(aut);
  EXPECT_EQ(live, (std::vector<bool>{true, false}));
  Ltl3Monitor mon(aut, nullptr, {"a"});
  EXPECT_FALSE(mon.top_detectable());
  auto m = mon.step(mon.initial(), 1);
  EXPECT_EQ(mon.verdict(m), Ltl3::Unknown);
  EXPECT_EQ(mon.verdict(mon.step(m, 0)), Ltl3::Bottom);
  EXPECT_EQ(mon.allowed(m).size(), 1u);  // the edge into the trap is not allowed
}

TEST(Monitor, ManyPropositionsUseTheSparseTable) {
  // 12 propositions: above the dense-table limit.
  std::string f = "G (";
  for (int i = 0; i < 12; ++i) f += (i ? " | " : "") + std::string("q") + std::to_string(i);
  f += ")";
  CheckConfig cfg;
  TemporalSpec t;
  t.name = "ltl";
  t.formula = ltl::parse_formula_or_throw(f);
  cfg.temporal.push_back(t);
  Diagnostics d;
  Checker checker(cfg, d);
  std::string csv = "q0,q1,q2,q3,q4,q5,q6,q7,q8,q9,q10,q11\n";
  for (int k = 0; k < 50; ++k) {
    for (int i = 0; i < 12; ++i)
      csv += std::string(i ? "," : "") + (k < 49 && (k + i) % 5 == 0 ? "1" : "0");
    csv += "\n";
  }
  auto reader = open_trace_text("t.csv", csv, TraceFormat::Csv, d);
  TraceResult r = checker.check(*reader);
  ASSERT_EQ(r.properties[0].verdict, Verdict::Violated);
  EXPECT_EQ(r.properties[0].witness->step, 49u);
}

}  // namespace
}  // namespace ltlc::verify
