// ltlc._check and ltlc.CheckResult (docs/python.md, "Checking"): pipeline::check over a
// trace file or a trace in memory (the package turns NumPy columns into one), with the
// spec's task formula, invariants, Δ and observer conformance.
#include "pipeline/check.h"
#include "python/src/interrupt.h"
#include "python/src/task.h"

namespace ltlc::python {

namespace {

struct PyVerdict {
  std::string property, verdict, summary, margin_meaning;
  std::vector<std::string> pending;
  std::optional<double> margin;
  std::optional<std::uint64_t> decided_at;
  py::object witness;
};

struct PyCheck {
  pipeline::CheckReport report;
};

py::object witness_of(const std::optional<verify::Witness>& w) {
  if (!w) return py::none();
  py::dict d;
  d["step"] = w->step;
  d["time"] = w->time;
  d["line"] = w->line;
  d["states"] = w->states;
  py::dict valuation;
  for (const auto& [name, value] : w->valuation) valuation[py::str(name)] = value;
  d["valuation"] = valuation;
  d["allowed"] = w->allowed;
  d["nearest"] = w->nearest;
  py::list diffs;
  for (const verify::Difference& x : w->differences) {
    py::dict dd;
    dd["predicate"] = x.predicate;
    dd["expected"] = x.expected;
    dd["got"] = x.got;
    diffs.append(dd);
  }
  d["differences"] = diffs;
  d["details"] = w->details;
  return d;
}

std::vector<PyVerdict> verdicts_of(const PyCheck& c) {
  std::vector<PyVerdict> out;
  if (c.report.results.empty()) return out;
  for (const verify::PropertyResult& p : c.report.results.front().properties) {
    out.push_back({p.property, verify::to_string(p.verdict), p.summary, p.margin_meaning, p.pending,
                   p.margin, p.decided_at, witness_of(p.witness)});
  }
  return out;
}

}  // namespace

void bind_check(py::module_& m) {
  py::class_<PyVerdict>(m, "Verdict",
                        "The verdict of one property on a trace (docs/check.md): property, "
                        "verdict ('satisfied', 'violated', 'inconclusive', 'error'), summary, "
                        "witness (a dict: step, time, line, states, valuation, allowed, "
                        "nearest, differences, details; None unless violated), pending, "
                        "margin, decided_at.")
      .def_readonly("property", &PyVerdict::property)
      .def_readonly("verdict", &PyVerdict::verdict)
      .def_readonly("summary", &PyVerdict::summary)
      .def_readonly("witness", &PyVerdict::witness)
      .def_readonly("pending", &PyVerdict::pending)
      .def_readonly("margin", &PyVerdict::margin)
      .def_readonly("margin_meaning", &PyVerdict::margin_meaning)
      .def_readonly("decided_at", &PyVerdict::decided_at)
      .def("__repr__", [](const PyVerdict& v) {
        return "<ltlc.Verdict " + v.property + ": " + v.verdict + ">";
      });

  py::class_<PyCheck, std::shared_ptr<PyCheck>>(
      m, "CheckResult",
      "What `ltlc check` reports for one trace: the verdicts, the reports as text, JSON "
      "and JUnit, and the exit status (0 pass, 1 violated, 2 error, 3 inconclusive under "
      "strict).")
      .def_property_readonly("verdicts", &verdicts_of)
      .def(
          "__getitem__",
          [](const PyCheck& c, const std::string& property) {
            for (PyVerdict& v : verdicts_of(c))
              if (v.property == property) return v;
            throw py::key_error(property);
          },
          py::arg("property"))
      .def_property_readonly("exit_status", [](const PyCheck& c) { return c.report.exit_status; })
      .def_property_readonly("ok", [](const PyCheck& c) { return c.report.exit_status == 0; })
      .def_property_readonly("text", [](const PyCheck& c) { return c.report.text; })
      .def_property_readonly(
          "json", [](const PyCheck& c) { return json_loads(c.report.json); },
          "The JSON report (`ltlc check --json`) as Python data.")
      .def_property_readonly("junit", [](const PyCheck& c) { return c.report.junit; })
      .def_property_readonly("steps",
                             [](const PyCheck& c) -> std::uint64_t {
                               return c.report.results.empty() ? 0 : c.report.results.front().steps;
                             })
      .def_property_readonly("semantics",
                             [](const PyCheck& c) -> std::string {
                               return c.report.results.empty() ? ""
                                                               : c.report.results.front().semantics;
                             })
      .def_property_readonly("diagnostics",
                             [](const PyCheck& c) {
                               Diagnostics all = c.report.diagnostics;
                               for (const verify::TraceResult& r : c.report.results)
                                 all.append(r.diagnostics);
                               return diagnostic_list(all);
                             })
      .def("__repr__", [](const PyCheck& c) {
        std::string s = "<ltlc.CheckResult exit " + std::to_string(c.report.exit_status);
        for (const PyVerdict& v : verdicts_of(c)) s += ", " + v.property + ": " + v.verdict;
        return s + ">";
      });

  m.def(
      "_check",
      [](const std::string& name, const std::optional<std::string>& text,
         const std::shared_ptr<PySpec>& spec, const std::shared_ptr<PyTask>& task,
         const std::vector<std::string>& formulas, const std::vector<std::string>& automata,
         const std::string& format, const std::string& semantics, bool strict, bool lookahead,
         bool physical, bool delta, bool observers, const std::string& mode,
         const std::string& policy, bool stop_on_violation) {
        pipeline::CheckOptions c;
        c.traces.push_back({name, text});
        c.formulas = formulas;
        c.automata = automata;
        if (format != "auto" && format != "csv" && format != "jsonl" && format != "word")
          throw py::value_error("format must be 'auto', 'csv', 'jsonl' or 'word', not '" + format +
                                "'");
        c.format = format;
        if (semantics == "rv")
          c.semantics = verify::Semantics::Rv;
        else if (semantics == "ltl3")
          c.semantics = verify::Semantics::Ltl3;
        else if (semantics == "ltlf")
          c.semantics = verify::Semantics::Ltlf;
        else
          throw py::value_error("semantics must be 'rv', 'ltl3' or 'ltlf', not '" + semantics +
                                "'");
        c.stop_on_violation = stop_on_violation;
        c.physical = physical;
        c.compile = compile_options(mode, policy, false);
        c.lookahead = lookahead;
        c.delta = delta;
        c.observers = observers;
        c.report.ltlc_version = LTLC_VERSION_STRING;
        c.report.strict = strict;
        c.report.color = false;
        auto out = std::make_shared<PyCheck>();
        const spec::Spec* sp = spec ? &spec->spec : nullptr;
        const pipeline::Task* tk = task && task->task ? task->task.get() : nullptr;
        interruptible(
            [&] { locked_without_gil([&] { out->report = pipeline::check(c, sp, tk); }); });
        if (out->report.diagnostics.has_errors()) {
          bool located = false;
          for (const Diagnostic& d : out->report.diagnostics) located |= d.range.valid();
          raise_diagnostics(located ? exceptions().formula_error : exceptions().error,
                            out->report.diagnostics);
        }
        return out;
      },
      py::arg("name"), py::arg("text"), py::arg("spec"), py::arg("task"), py::arg("formulas"),
      py::arg("automata"), py::arg("format"), py::arg("semantics"), py::arg("strict"),
      py::arg("lookahead"), py::arg("physical"), py::arg("delta"), py::arg("observers"),
      py::arg("mode"), py::arg("policy"), py::arg("stop_on_violation"),
      "The check stage on one trace (a file, or `text` shown as `name`); use ltlc.check.");
}

}  // namespace ltlc::python
