#pragma once
/// \file
/// The environment's assumptions as deterministic monitors for the GR(1)
/// game (synthesis/gr1.h, docs/synthesis.md "Assumptions").
///
/// Each top-level conjunct of each assumption becomes one monitor: the
/// automaton of automata::translate (safety and obligation conjuncts get
/// their minimal deterministic automaton; G F p, G(a -> F b) and other
/// recurrence conjuncts the deterministic Büchi automaton of the
/// translation), which must be deterministic.  A monitor's acceptance sets
/// are the environment's justice conditions; a letter it has no edge for
/// violates the assumption.

#include <memory>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "frontend/diagnostic.h"
#include "frontend/formula.h"
#include "frontend/formula_parse.h"

namespace ltlc::synthesis {

/// One assumption (an `assume` declaration) and where it was written.
struct Assumption {
  ltl::Formula formula;
  SourceRange range;
  /// Where its subformulas were written, so that a problem with one
  /// conjunct points at that conjunct (empty: at `range`).
  std::vector<ltl::FormulaSpan> spans = {};
};

/// The monitors of all conjuncts, in order (each named after its conjunct,
/// its states after the formulas they stand for).  Propositions must be in
/// `dict` with the observation or controller role; problems are errors in
/// `diags` at the assumption's range, and the result is then empty:
/// `assume-unknown-predicate` (a proposition the task does not declare),
/// `assume-global` (the global predicate: always true, nothing to assume),
/// `assume-no-deterministic-automaton` (a conjunct such as F G p, a
/// persistence property, that no deterministic Büchi automaton recognises),
/// `assume-too-large` (the translation exceeded its state bound).
std::vector<automata::Automaton> assumption_monitors(
    const std::vector<Assumption>& assumptions, const std::shared_ptr<automata::PropDict>& dict,
    Diagnostics& diags);

/// The top-level conjuncts of f (f itself if it is not a conjunction).
std::vector<ltl::Formula> conjuncts(const ltl::Formula& f);

}  // namespace ltlc::synthesis
