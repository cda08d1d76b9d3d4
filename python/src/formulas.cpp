// ltlc.parse, ltlc.Formula, ltlc.translate and ltlc.Automaton (docs/python.md,
// "Formulas and automata"): the frontend's formulas and the automata library through
// pipeline/formulas.h, the calls of `ltlc parse` and `ltlc translate`.
#include <sstream>

#include "automata/dot.h"
#include "automata/hoa.h"
#include "automata/word.h"
#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "frontend/word.h"
#include "pipeline/formulas.h"
#include "python/src/automaton.h"
#include "python/src/common.h"
#include "python/src/interrupt.h"

namespace ltlc::python {

namespace {

ltl::Syntax syntax_of(const std::string& s) {
  if (s == "spot") return ltl::Syntax::Spot;
  if (s == "unicode") return ltl::Syntax::Unicode;
  if (s == "spin") return ltl::Syntax::Spin;
  if (s == "lbt") return ltl::Syntax::Lbt;
  throw py::value_error("syntax must be 'spot', 'unicode', 'spin' or 'lbt', not '" + s + "'");
}

automata::Determinism determinism_of(const std::string& s) {
  if (s == "small") return automata::Determinism::Small;
  if (s == "deterministic") return automata::Determinism::Deterministic;
  if (s == "prefer-deterministic") return automata::Determinism::Auto;
  if (s == "nondeterministic") return automata::Determinism::Nondeterministic;
  throw py::value_error(
      "determinism must be 'small', 'deterministic', 'prefer-deterministic' or "
      "'nondeterministic', not '" +
      s + "'");
}

/// The value of HOA header `key` ("Acceptance:") in `hoa`, without the key.
std::string hoa_header(const std::string& hoa, const std::string& key) {
  std::istringstream in(hoa);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) == 0) return line.substr(key.size() + 1);
    if (line == "--BODY--") break;
  }
  return {};
}

}  // namespace

std::shared_ptr<PyFormula> parse_formula_text(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const SourceFile>(name, text);
  Diagnostics diags;
  std::shared_ptr<PyFormula> out = locked([&]() -> std::shared_ptr<PyFormula> {
    ltl::ParsedFormula pf = ltl::parse_formula(file, diags);
    if (!pf.ok()) return nullptr;
    return make_symbolic<PyFormula>(PyFormula{pf.formula});
  });
  if (!out) raise_diagnostics(exceptions().formula_error, diags);
  return out;
}

std::string formula_text(const py::handle& f) {
  if (py::isinstance<PyFormula>(f)) {
    const auto& pf = f.cast<const PyFormula&>();
    return locked([&] { return ltl::to_string(pf.formula); });
  }
  if (py::isinstance<py::str>(f)) return f.cast<std::string>();
  throw py::type_error("expected an ltlc.Formula or a str, got " +
                       std::string(py::str(py::type::handle_of(f).attr("__name__"))));
}

std::shared_ptr<PyAutomaton> wrap_automaton(automata::Automaton aut, std::string input,
                                            std::string method) {
  // Called with the lock held.
  return make_symbolic<PyAutomaton>(std::move(aut), std::move(input), std::move(method));
}

void bind_automaton_class(py::module_& m) {
  py::class_<PyEdge>(m, "Edge",
                     "One edge of an automaton: src, dst (state numbers), guard (readable, "
                     "e.g. 'a & !b'), label (HOA form over AP numbers) and acc (the "
                     "acceptance sets it belongs to).")
      .def_readonly("src", &PyEdge::src)
      .def_readonly("dst", &PyEdge::dst)
      .def_readonly("guard", &PyEdge::guard)
      .def_readonly("label", &PyEdge::label)
      .def_readonly("acc", &PyEdge::acc)
      .def("__repr__", [](const PyEdge& e) {
        std::string acc;
        for (unsigned a : e.acc) acc += (acc.empty() ? " {" : ",") + std::to_string(a);
        if (!acc.empty()) acc += "}";
        return "<ltlc.Edge " + std::to_string(e.src) + " -> " + std::to_string(e.dst) + " [" +
               e.guard + "]" + acc + ">";
      });

  py::class_<PyAutomaton, std::shared_ptr<PyAutomaton>>(
      m, "Automaton",
      "A transition-based generalized Büchi automaton with BDD guards (docs/automata.md). "
      "In a notebook it is drawn with Graphviz when `dot` is installed, else shown as DOT "
      "text.")
      .def_property_readonly("num_states", [](const PyAutomaton& a) { return a.aut.num_states(); })
      .def_property_readonly("num_edges", [](const PyAutomaton& a) { return a.aut.num_edges(); })
      .def_property_readonly(
          "states",
          [](const PyAutomaton& a) {
            std::vector<std::uint32_t> s(a.aut.num_states());
            for (std::uint32_t i = 0; i < s.size(); ++i) s[i] = i;
            return s;
          },
          "The state numbers 0 .. num_states-1.")
      .def_property_readonly(
          "state_names",
          [](const PyAutomaton& a) {
            std::vector<std::string> n = a.aut.state_names;
            n.resize(a.aut.num_states());
            return n;
          },
          "One name per state (the formula it stands for, or the paper's letters for a "
          "compiled task); empty strings where none.")
      .def_property_readonly("initial_states",
                             [](const PyAutomaton& a) { return a.aut.initial_states(); })
      .def_property_readonly(
          "edges",
          [](const PyAutomaton& a) {
            return locked([&] {
              std::vector<PyEdge> out;
              for (const automata::Edge& e : a.aut.edges()) out.push_back(edge_of(a.aut, e));
              return out;
            });
          },
          "Every edge, in stored order.")
      .def(
          "out",
          [](const PyAutomaton& a, std::uint32_t s) {
            if (s >= a.aut.num_states()) throw py::index_error("no state " + std::to_string(s));
            return locked([&] {
              std::vector<PyEdge> out;
              for (automata::EdgeId e : a.aut.out(s)) out.push_back(edge_of(a.aut, a.aut.edge(e)));
              return out;
            });
          },
          py::arg("state"), "The edges leaving `state`.")
      .def_property_readonly(
          "aps",
          [](const PyAutomaton& a) {
            std::vector<std::string> n;
            for (std::size_t i : a.aut.aps()) n.push_back(a.aut.props().name(i));
            return n;
          },
          "The atomic propositions, in HOA `AP:` order.")
      .def_property_readonly(
          "ap_roles",
          [](const PyAutomaton& a) {
            py::dict d;
            for (std::size_t i : a.aut.aps())
              d[py::str(a.aut.props().name(i))] = automata::to_string(a.aut.props().role(i));
            return d;
          },
          "Each proposition's role: unspecified, observation, controller or global.")
      .def_property_readonly("num_acceptance_sets",
                             [](const PyAutomaton& a) { return a.aut.num_acc_sets(); })
      .def_property_readonly(
          "acceptance",
          [](const PyAutomaton& a) {
            return hoa_header(locked([&] { return automata::to_hoa(a.aut); }), "Acceptance:");
          },
          "The acceptance condition as in HOA, e.g. '2 Inf(0)&Inf(1)'.")
      .def_property_readonly(
          "acc_name",
          [](const PyAutomaton& a) {
            return hoa_header(locked([&] { return automata::to_hoa(a.aut); }), "acc-name:");
          },
          "'Buchi', 'generalized-Buchi n' or 'all'.")
      .def_property_readonly(
          "is_deterministic",
          [](const PyAutomaton& a) { return locked([&] { return a.aut.is_deterministic(); }); })
      .def_property_readonly(
          "is_complete",
          [](const PyAutomaton& a) { return locked([&] { return a.aut.is_complete(); }); })
      .def_property_readonly("name", [](const PyAutomaton& a) { return a.aut.name; })
      .def_property_readonly(
          "method", [](const PyAutomaton& a) { return a.method; },
          "How the translation obtained it (e.g. 'safety: minimal "
          "deterministic ...').")
      .def_property_readonly("warnings", [](const PyAutomaton& a) { return a.warnings; })
      .def(
          "to_hoa",
          [](const PyAutomaton& a) { return locked([&] { return automata::to_hoa(a.aut); }); },
          "The automaton in HOA v1 (the text `ltlc translate` prints).")
      .def(
          "to_dot",
          [](const PyAutomaton& a, bool state_names) {
            return locked([&] { return automata::to_dot(a.aut, {.state_names = state_names}); });
          },
          py::arg("state_names") = true, "The automaton as a Graphviz digraph.")
      .def(
          "accepts",
          [](const PyAutomaton& a, const std::string& word) {
            auto file = std::make_shared<const SourceFile>("<word>", word);
            Diagnostics diags;
            const int r = locked([&] {
              ltl::ParsedWord pw = ltl::parse_word(file, diags);
              if (!pw.ok) return -1;
              return automata::accepts_word(a.aut, pw.word) ? 1 : 0;
            });
            if (r < 0) raise_diagnostics(exceptions().formula_error, diags);
            return r == 1;
          },
          py::arg("word"),
          "Whether the automaton accepts the ultimately periodic word, in Spot's syntax: "
          "letters (Boolean formulas) separated by ';', then cycle{...}, e.g. "
          "'a & !b; cycle{b}'. A malformed word raises FormulaError.")
      .def("__repr__", [](const PyAutomaton& a) {
        return "<ltlc.Automaton " + a.aut.name + ": " + std::to_string(a.aut.num_states()) +
               " states, " + std::to_string(a.aut.num_edges()) + " edges, " +
               std::to_string(a.aut.num_acc_sets()) + " acceptance sets>";
      });
}

PyEdge edge_of(const automata::Automaton& aut, const automata::Edge& e) {
  PyEdge p;
  p.src = e.src;
  p.dst = e.dst;
  p.guard = automata::guard_to_string(aut, e.cond);
  p.label = automata::hoa_label(aut, e.cond);
  for (unsigned k = 0; k < 32; ++k)
    if ((e.acc >> k) & 1u) p.acc.push_back(k);
  return p;
}

void bind_formulas(py::module_& m) {
  py::class_<PyFormula, std::shared_ptr<PyFormula>>(
      m, "Formula",
      "An LTL formula (hash-consed: equal formulas are the same object in the formula "
      "table). str() is Spot's syntax, which parse() reads back.")
      .def("__str__",
           [](const PyFormula& f) { return locked([&] { return ltl::to_string(f.formula); }); })
      .def("__repr__",
           [](const PyFormula& f) {
             const std::string s = locked([&] { return ltl::to_string(f.formula); });
             return "ltlc.parse(" + std::string(py::repr(py::str(s))) + ")";
           })
      .def(
          "to_str",
          [](const PyFormula& f, const std::string& syntax) {
            const ltl::Syntax s = syntax_of(syntax);
            return locked([&] { return ltl::to_string(f.formula, s); });
          },
          py::arg("syntax") = "spot",
          "The formula in 'spot', 'unicode' (the paper's operators), 'spin' or 'lbt' syntax.")
      .def_property_readonly(
          "syntactic_class",
          [](const PyFormula& f) {
            return locked([&] { return std::string(ltl::to_string(f.formula.syntactic_class())); });
          },
          "The syntactic class in the Manna-Pnueli hierarchy: boolean, safety, guarantee, "
          "obligation, recurrence, persistence or reactivity.")
      .def_property_readonly(
          "aps",
          [](const PyFormula& f) {
            return locked([&] { return f.formula.atomic_propositions(); });
          },
          "The atomic propositions, in order of first occurrence.")
      .def_property_readonly(
          "is_boolean",
          [](const PyFormula& f) { return locked([&] { return f.formula.is_boolean(); }); })
      .def_property_readonly(
          "size", [](const PyFormula& f) { return locked([&] { return f.formula.tree_size(); }); },
          "Number of nodes of the formula's syntax tree.")
      .def(
          "nnf",
          [](const PyFormula& f) {
            return locked(
                [&] { return make_symbolic<PyFormula>(PyFormula{ltl::to_nnf(f.formula)}); });
          },
          "The negation normal form.")
      .def("__eq__",
           [](const PyFormula& a, const py::object& b) {
             return py::isinstance<PyFormula>(b) && a.formula == b.cast<const PyFormula&>().formula;
           })
      .def("__hash__", [](const PyFormula& f) { return f.formula.id(); });

  m.def("parse", &parse_formula_text, py::arg("formula"), py::arg("name") = "<formula>",
        "Parses an LTL formula (Spot's syntax or the paper's Unicode operators, "
        "docs/spec-language.md). Raises FormulaError with located diagnostics (name:line:column) "
        "if it does not parse.");

  bind_automaton_class(m);

  m.def(
      "translate",
      [](const py::object& formula, const std::string& determinism, bool buchi,
         std::size_t max_states, const std::vector<std::string>& ins,
         const std::vector<std::string>& outs) {
        const std::string text = formula_text(formula);
        pipeline::TranslateStageOptions opt;
        opt.translate.determinism = determinism_of(determinism);
        opt.translate.buchi = buchi;
        opt.translate.max_states = max_states;
        opt.ins = ins;
        opt.outs = outs;
        Diagnostics diags;
        auto file = std::make_shared<const SourceFile>("<formula>", text);
        std::shared_ptr<PyAutomaton> out = interruptible([&] {
          return locked_without_gil([&]() -> std::shared_ptr<PyAutomaton> {
            pipeline::TranslateStageResult r = pipeline::translate_formulas(
                {pipeline::FormulaSource{file, 0, text.size(), 0}}, opt, diags);
            if (diags.has_errors() || r.items.empty()) return nullptr;
            pipeline::AutomatonItem& item = r.items.front();
            auto a = wrap_automaton(std::move(item.automaton), item.input, item.method);
            for (const Diagnostic& d : diags) a->warnings.push_back(d.message);
            return a;
          });
        });
        if (!out) {
          bool parse_error = false;
          for (const Diagnostic& d : diags)
            parse_error |= d.severity == Severity::Error && d.range.valid();
          raise_diagnostics(parse_error ? exceptions().formula_error : exceptions().error, diags);
        }
        return out;
      },
      py::arg("formula"), py::kw_only(), py::arg("determinism") = "small", py::arg("buchi") = false,
      py::arg("max_states") = 100000, py::arg("ins") = std::vector<std::string>{},
      py::arg("outs") = std::vector<std::string>{},
      "Translates a formula (an ltlc.Formula or its text) into an automaton, as `ltlc "
      "translate`: determinism 'small' (the smaller of the minimal deterministic and the "
      "simplified automaton), 'deterministic', 'prefer-deterministic' (what compile uses) or "
      "'nondeterministic'; buchi=True degeneralizes to one acceptance set; ins/outs give "
      "observation/controller roles (HOA controllable-AP). Releases the GIL. Raises "
      "FormulaError for a formula that does not parse, and Error when the translation gives "
      "up (too-many-states) or, with determinism='deterministic', when the formula has no "
      "deterministic automaton (no-deterministic-automaton).");
}

}  // namespace ltlc::python
