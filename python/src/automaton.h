#pragma once
/// \file
/// The formula and automaton wrappers, shared by the spec and task bindings.

#include <memory>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "frontend/formula.h"
#include "python/src/common.h"

namespace ltlc::python {

/// Destroyed under the symbolic lock (make_symbolic).
struct PyFormula {
  ltl::Formula formula;
};

struct PyEdge {
  std::uint32_t src = 0, dst = 0;
  std::string guard, label;
  std::vector<unsigned> acc;
};

/// Destroyed under the symbolic lock (make_symbolic): its guards are BDDs.
struct PyAutomaton {
  PyAutomaton(automata::Automaton a, std::string in, std::string m)
      : aut(std::move(a)), input(std::move(in)), method(std::move(m)) {}
  automata::Automaton aut;
  std::string input, method;
  std::vector<std::string> warnings;
};

/// Call with the lock held.
PyEdge edge_of(const automata::Automaton& aut, const automata::Edge& e);
/// Call with the lock held.
std::shared_ptr<PyAutomaton> wrap_automaton(automata::Automaton aut, std::string input,
                                            std::string method);

/// ltlc.parse: raises FormulaError.
std::shared_ptr<PyFormula> parse_formula_text(const std::string& text, const std::string& name);
/// The text of an ltlc.Formula (Spot syntax) or of a str.
std::string formula_text(const py::handle& f);

}  // namespace ltlc::python
