#include "synthesis/assumptions.h"

#include "automata/translate.h"
#include "frontend/diagnostic_codes.h"
#include "frontend/formula_print.h"

namespace ltlc::synthesis {

std::vector<ltl::Formula> conjuncts(const ltl::Formula& f) {
  if (f.is(ltl::Op::And)) return f.children();
  return {f};
}

std::vector<automata::Automaton> assumption_monitors(
    const std::vector<Assumption>& assumptions, const std::shared_ptr<automata::PropDict>& dict,
    Diagnostics& diags) {
  std::vector<automata::Automaton> out;
  const std::size_t errors = diags.error_count();
  for (const Assumption& a : assumptions) {
    bool ok = true;
    for (const std::string& p : a.formula.atomic_propositions()) {
      auto i = dict->find(p);
      if (!i || dict->role(*i) == automata::ApRole::Unspecified) {
        diags.error(diag::assume_unknown_predicate, a.range,
                    "the assumption talks about '" + p +
                        "', which is neither an observation nor a controller of the task");
        ok = false;
      } else if (dict->role(*i) == automata::ApRole::Global) {
        diags.error(diag::assume_global, a.range,
                    "the assumption talks about the global predicate '" + p +
                        "', which always holds: there is nothing to assume about it");
        ok = false;
      }
    }
    if (!ok) continue;
    for (const ltl::Formula& c : conjuncts(a.formula)) {
      const std::string text = ltl::to_string(c);
      // The conjunct's own text where the parser recorded it.
      const ltl::FormulaSpan* span = nullptr;
      for (const ltl::FormulaSpan& s : a.spans) {
        if (s.formula == c && (!span || s.range.begin < span->range.begin)) span = &s;
      }
      const SourceRange at = span ? span->range : a.range;
      automata::TranslateResult tr = automata::translate(c, dict);
      if (tr.ok() && tr.automaton && !tr.automaton->is_deterministic()) {
        // The WDBA construction covers obligations the default misses.
        automata::TranslateOptions det;
        det.determinism = automata::Determinism::Deterministic;
        automata::TranslateResult d = automata::translate(c, dict, det);
        if (d.ok() && d.automaton && d.automaton->is_deterministic()) tr = std::move(d);
      }
      if (!tr.ok() && tr.status == automata::TranslateStatus::TooManyStates) {
        diags.error(diag::assume_too_large, at,
                    "the assumption '" + text + "' needs more automaton states than allowed");
        continue;
      }
      if (!tr.ok() || !tr.automaton || !tr.automaton->is_deterministic() ||
          tr.automaton->initial_states().size() != 1) {
        Diagnostic& d = diags.error(diag::assume_no_deterministic_automaton, at,
                                    "the assumption '" + text +
                                        "' has no deterministic automaton ltlc can monitor (" +
                                        ltl::to_string(c.syntactic_class()) + " formula)");
        d.notes.push_back(
            {{},
             "assumptions are monitored deterministically in the game: safety (G ...), "
             "obligations and recurrence (G F p, G(a -> F b)) can; persistence "
             "(F G p) cannot"});
        continue;
      }
      automata::Automaton m = std::move(*tr.automaton);
      m.name = text;
      out.push_back(std::move(m));
    }
  }
  if (diags.error_count() > errors) out.clear();
  return out;
}

}  // namespace ltlc::synthesis
