#include "verify/report.h"

#include <nlohmann/json.hpp>

#include "verify/excerpt.h"
#include "verify/format.h"

namespace ltlc::verify {

namespace {

struct Counts {
  std::size_t total = 0, satisfied = 0, presumably_satisfied = 0, presumably_violated = 0,
              violated = 0, inconclusive = 0, errors = 0;
  void add(Verdict v) {
    ++total;
    switch (v) {
      case Verdict::Satisfied:
        ++satisfied;
        break;
      case Verdict::PresumablySatisfied:
        ++presumably_satisfied;
        break;
      case Verdict::PresumablyViolated:
        ++presumably_violated;
        break;
      case Verdict::Violated:
        ++violated;
        break;
      case Verdict::Inconclusive:
        ++inconclusive;
        break;
      case Verdict::Error:
        ++errors;
        break;
    }
  }
};

std::string valuation_text(const Witness& w) {
  std::string out;
  for (const auto& [name, value] : w.valuation) {
    out += (out.empty() ? "" : " ") + name + "=" + (value ? "1" : "0");
  }
  return out;
}

const char* verdict_color(Verdict v) {
  switch (v) {
    case Verdict::Satisfied:
      return "\033[1;32m";
    case Verdict::PresumablySatisfied:
      return "\033[32m";
    case Verdict::PresumablyViolated:
      return "\033[33m";
    case Verdict::Violated:
      return "\033[1;31m";
    case Verdict::Inconclusive:
      return "\033[1;33m";
    case Verdict::Error:
      return "\033[1;35m";
  }
  return "";
}

}  // namespace

std::string witness_text(const PropertyResult& r) {
  std::string out;
  if (r.witness) {
    const Witness& w = *r.witness;
    if (r.verdict == Verdict::Violated && r.decided_at) {
      out += "step: " + std::to_string(w.step) + "\n";
      out += "time: " + fmt(w.time) + "\n";
      if (w.line) out += "line: " + std::to_string(w.line) + "\n";
    }
    if (!w.states.empty()) {
      std::string s;
      for (const std::string& x : w.states) s += (s.empty() ? "" : ", ") + x;
      out += "state before: " + s + "\n";
    }
    if (!w.valuation.empty()) out += "read: " + valuation_text(w) + "\n";
    for (const std::string& a : w.allowed) out += "allowed: " + a + "\n";
    if (!w.nearest.empty()) out += "nearest allowed guard: " + w.nearest + "\n";
    if (w.blame == "controllers")
      out += "broken by: the controllers (the observations as read allow an edge)\n";
    else if (w.blame == "global")
      out += "broken by: the global predicate (it must always hold)\n";
    else if (w.blame == "observations")
      out += "broken by: the observations (no controller vector allows an edge under them)\n";
    for (const Difference& d : w.differences) {
      out += "expected " + d.predicate + "=" + (d.expected ? "1" : "0") + ", got " + d.predicate +
             "=" + (d.got ? "1" : "0") + (d.role.empty() ? "" : " (" + d.role + ")") + "\n";
    }
    for (const std::string& d : w.details) out += d + "\n";
  }
  for (const std::string& p : r.pending) out += "pending: " + p + "\n";
  if (r.margin) out += "margin: " + fmt(*r.margin) + " (" + r.margin_meaning + ")\n";
  return out;
}

std::string text_report(const std::vector<TraceResult>& results, const ReportOptions& opt) {
  std::string out;
  Counts c;
  const char* reset = opt.color ? "\033[0m" : "";
  for (const TraceResult& t : results) {
    out += t.trace + " (" + t.format + ", " + std::to_string(t.steps) + " steps, " + t.semantics +
           (t.complete                   ? ""
            : t.diagnostics.has_errors() ? ", incomplete"
                                         : ", stopped early: all verdicts final") +
           ")\n";
    if (!t.diagnostics.empty()) {
      std::string d = render_text(t.diagnostics, opt.color);
      std::size_t start = 0;
      while (start < d.size()) {
        std::size_t nl = d.find('\n', start);
        if (nl == std::string::npos) nl = d.size();
        out += "  " + d.substr(start, nl - start) + "\n";
        start = nl + 1;
      }
    }
    std::size_t width = 0;
    for (const PropertyResult& p : t.properties) width = std::max(width, p.property.size());
    for (const PropertyResult& p : t.properties) {
      c.add(p.verdict);
      std::string v = to_string(p.verdict);
      out += "  " + p.property + std::string(width - p.property.size() + 2, ' ') +
             (opt.color ? verdict_color(p.verdict) : "") + v + reset +
             std::string(v.size() < 14 ? 14 - v.size() : 2, ' ') + p.summary + "\n";
      std::string w = witness_text(p);
      std::size_t start = 0;
      while (start < w.size()) {
        std::size_t nl = w.find('\n', start);
        out += "      " + w.substr(start, nl - start) + "\n";
        start = nl + 1;
      }
    }
  }
  out += std::to_string(results.size()) + (results.size() == 1 ? " trace, " : " traces, ") +
         std::to_string(c.total) + " properties: " + std::to_string(c.satisfied) + " satisfied, " +
         std::to_string(c.presumably_satisfied) + " presumably satisfied, " +
         std::to_string(c.presumably_violated) + " presumably violated, " +
         std::to_string(c.violated) + " violated, " + std::to_string(c.inconclusive) +
         " inconclusive, " + std::to_string(c.errors) + " errors\n";
  return out;
}

std::string json_report(const std::vector<TraceResult>& results, const ReportOptions& opt) {
  using Json = nlohmann::ordered_json;
  Json root;
  root["ltlc_version"] = opt.ltlc_version;
  root["strict"] = opt.strict;
  Json traces = Json::array();
  Counts c;
  for (const TraceResult& t : results) {
    Json jt;
    jt["trace"] = t.trace;
    jt["format"] = t.format;
    jt["semantics"] = t.semantics;
    jt["steps"] = t.steps;
    jt["complete"] = t.complete;
    jt["diagnostics"] = Json::parse(render_json(t.diagnostics));
    Json props = Json::array();
    for (const PropertyResult& p : t.properties) {
      c.add(p.verdict);
      Json jp;
      jp["property"] = p.property;
      jp["verdict"] = to_string(p.verdict);
      jp["summary"] = p.summary;
      jp["decided_at"] = p.decided_at ? Json(*p.decided_at) : Json(nullptr);
      if (p.margin) {
        jp["margin"] = *p.margin;
        jp["margin_meaning"] = p.margin_meaning;
      }
      if (p.witness) {
        const Witness& w = *p.witness;
        Json jw;
        jw["step"] = w.step;
        jw["time"] = w.time;
        jw["line"] = w.line;
        jw["states"] = w.states;
        Json val = Json::object();
        for (const auto& [name, value] : w.valuation) val[name] = value ? 1 : 0;
        jw["valuation"] = val;
        jw["allowed"] = w.allowed;
        jw["nearest"] = w.nearest;
        Json diffs = Json::array();
        for (const Difference& d : w.differences) {
          Json jd = {
              {"predicate", d.predicate}, {"expected", d.expected ? 1 : 0}, {"got", d.got ? 1 : 0}};
          if (!d.role.empty()) jd["role"] = d.role;
          diffs.push_back(jd);
        }
        jw["differences"] = diffs;
        if (!w.blame.empty()) jw["blame"] = w.blame;
        jw["details"] = w.details;
        jp["witness"] = jw;
      }
      jp["pending"] = p.pending;
      props.push_back(jp);
    }
    jt["properties"] = props;
    traces.push_back(jt);
  }
  root["traces"] = traces;
  root["summary"] = {{"traces", results.size()},
                     {"properties", c.total},
                     {"satisfied", c.satisfied},
                     {"presumably_satisfied", c.presumably_satisfied},
                     {"presumably_violated", c.presumably_violated},
                     {"violated", c.violated},
                     {"inconclusive", c.inconclusive},
                     {"errors", c.errors}};
  return root.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace) + "\n";
}

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (unsigned char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 allows only tab, newline and carriage return below 0x20.
        if (ch < 0x20 && ch != '\t' && ch != '\n' && ch != '\r')
          out += '?';
        else
          out += static_cast<char>(ch);
    }
  }
  return out;
}

std::string junit_report(const std::vector<TraceResult>& results, const ReportOptions& opt) {
  struct Suite {
    std::string body;
    std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  };
  std::vector<Suite> suites;
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  for (const TraceResult& t : results) {
    Suite s;
    std::string cls = xml_escape(t.trace);
    s.body += "    <properties>\n";
    s.body +=
        "      <property name=\"ltlc.version\" value=\"" + xml_escape(opt.ltlc_version) + "\"/>\n";
    s.body += "      <property name=\"semantics\" value=\"" + xml_escape(t.semantics) + "\"/>\n";
    s.body += "      <property name=\"format\" value=\"" + xml_escape(t.format) + "\"/>\n";
    s.body += "      <property name=\"steps\" value=\"" + std::to_string(t.steps) + "\"/>\n";
    s.body += "      <property name=\"strict\" value=\"" +
              std::string(opt.strict ? "true" : "false") + "\"/>\n";
    s.body += "    </properties>\n";
    std::string diag_text =
        t.diagnostics.empty() ? std::string() : render_text(t.diagnostics, false);
    for (const PropertyResult& p : t.properties) {
      ++s.tests;
      s.body += "    <testcase classname=\"" + cls + "\" name=\"" + xml_escape(p.property) +
                "\" time=\"0\">\n";
      std::string w = witness_text(p);
      switch (p.verdict) {
        case Verdict::Satisfied:
          break;
        case Verdict::PresumablySatisfied:
          s.body += "      <system-out>" + xml_escape(p.summary + "\n" + w) + "</system-out>\n";
          break;
        case Verdict::Violated:
          ++s.failures;
          s.body += "      <failure message=\"" + xml_escape(p.summary) +
                    "\" type=\"ltlc.violation\">" + xml_escape(w) + "</failure>\n";
          s.body += "      <system-out>" + xml_escape(p.summary + "\n" + w) + "</system-out>\n";
          break;
        case Verdict::Inconclusive:
        case Verdict::PresumablyViolated: {
          const std::string kind = to_string(p.verdict);
          if (opt.strict) {
            ++s.failures;
            s.body += "      <failure message=\"" + kind + ": " + xml_escape(p.summary) +
                      "\" type=\"ltlc." + kind + "\">" + xml_escape(w) + "</failure>\n";
          } else {
            ++s.skipped;
            std::string msg = kind + ": " + p.summary;
            if (!p.pending.empty()) msg += "; pending: " + p.pending.front();
            s.body += "      <skipped message=\"" + xml_escape(msg) + "\"/>\n";
          }
          s.body += "      <system-out>" + xml_escape(p.summary + "\n" + w) + "</system-out>\n";
          break;
        }
        case Verdict::Error:
          ++s.errors;
          s.body += "      <error message=\"" + xml_escape(p.summary) + "\" type=\"ltlc.error\">" +
                    xml_escape(diag_text) + "</error>\n";
          break;
      }
      s.body += "    </testcase>\n";
    }
    tests += s.tests;
    failures += s.failures;
    errors += s.errors;
    skipped += s.skipped;
    suites.push_back(std::move(s));
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites name=\"ltlc check\" tests=\"" + std::to_string(tests) + "\" failures=\"" +
         std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\" skipped=\"" +
         std::to_string(skipped) + "\" time=\"0\">\n";
  for (std::size_t i = 0; i < suites.size(); ++i) {
    const Suite& s = suites[i];
    out += "  <testsuite name=\"" + xml_escape(results[i].trace) + "\" tests=\"" +
           std::to_string(s.tests) + "\" failures=\"" + std::to_string(s.failures) +
           "\" errors=\"" + std::to_string(s.errors) + "\" skipped=\"" + std::to_string(s.skipped) +
           "\" time=\"0\">\n";
    out += s.body;
    out += "  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

}  // namespace ltlc::verify
