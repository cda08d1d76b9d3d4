#pragma once
/// \file
/// The formula stages as values: parsing formulas for `ltlc parse`, translating them to
/// automata for `ltlc translate`, reading HOA automata for `ltlc automaton`, and the
/// output all three print (HOA, DOT, statistics, word acceptance).

#include <optional>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "automata/translate.h"
#include "frontend/diagnostic.h"
#include "frontend/formula_print.h"
#include "frontend/word.h"
#include "pipeline/source.h"

namespace ltlc::pipeline {

/// `ltlc parse`: each formula normalised with its syntactic class, one line each
/// (`<formula>\t<class>`, with `nnf` its negation normal form), or a JSON array.
/// Formulas with errors add diagnostics and are left out.
std::string parse_formulas(const std::vector<FormulaSource>& sources, ltl::Syntax syntax, bool nnf,
                           bool json, Diagnostics& diags);

/// One automaton to print, with where it came from.
struct AutomatonItem {
  std::string input;  ///< the formula text, or "FILE#k (name)" of a HOA automaton
  automata::Automaton automaton;
  std::optional<double> time_ms;  ///< translation time (statistics only)
  std::string method;             ///< how it was obtained (statistics only), may be empty
};

struct TranslateStageOptions {
  automata::TranslateOptions translate;
  std::vector<std::string> ins, outs;  ///< roles: observations / controllers (HOA controllable-AP)
};

struct TranslateStageResult {
  std::vector<AutomatonItem> items;
  /// Some formula has no deterministic automaton (with Determinism::Deterministic): an
  /// answer, reported as a warning.
  bool negative = false;
};

/// `ltlc translate`: every formula parsed first (a bad one anywhere means no automaton
/// at all), then translated.
TranslateStageResult translate_formulas(const std::vector<FormulaSource>& sources,
                                        const TranslateStageOptions& options, Diagnostics& diags);

/// `ltlc automaton`: the automata of HOA files ("-" for stdin), several per file allowed.
std::vector<AutomatonItem> read_automata(const std::vector<std::string>& files, Diagnostics& diags);

enum class AutomatonFormat : std::uint8_t { Hoa, Dot, Stats };

struct AutomataOutput {
  std::string text;
  bool all_accept = true;  ///< with a word: every automaton accepts it
};

/// The automata as HOA, DOT or statistics (text or JSON), or with `word` one
/// accepted/rejected line per automaton (or JSON).
AutomataOutput render_automata(const std::vector<AutomatonItem>& items, AutomatonFormat format,
                               bool json, const std::optional<ltl::Word>& word);

}  // namespace ltlc::pipeline
