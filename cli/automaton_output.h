#pragma once
/// \file
/// Output shared by `ltlc translate` and `ltlc automaton`: HOA, DOT, stats
/// (text or JSON) and word acceptance for a list of automata.

#include <optional>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "cli/common.h"
#include "frontend/word.h"

namespace ltlc::cli {

/// The options both subcommands understand.
struct AutomatonOutputOptions {
  bool hoa = false;
  bool dot = false;
  bool stats = false;
  bool json = false;
  std::string accept_word;  ///< empty: no word test
  std::string output;       ///< empty: stdout
  bool word_given = false;
};

/// Adds --hoa --dot --stats --json --accept-word -o to `sub`.
void add_automaton_output_options(CLI::App* sub, AutomatonOutputOptions& o);

/// One automaton to print, with where it came from.
struct OutputItem {
  std::string input;  ///< the formula text, or "FILE:LINE" of the HOA automaton
  automata::Automaton automaton;
  std::optional<double> time_ms;  ///< translation time (stats only)
  std::string method;             ///< how it was obtained (stats only), may be empty
};

/// Parses --accept-word (diagnostics to `diags`); nullopt if absent or bad.
std::optional<ltl::Word> parse_accept_word(const AutomatonOutputOptions& o, Diagnostics& diags);

/// Renders the items in the chosen format and writes them (stdout or -o,
/// atomically).  With a word, prints one `accepted`/`rejected` line per item
/// (or JSON) and returns kExitNegative if some item rejects it.  Returns
/// kExitError (with a diagnostic) if the output file cannot be written.
int emit_automata(const AutomatonOutputOptions& o, const std::vector<OutputItem>& items,
                  const std::optional<ltl::Word>& word, Diagnostics& diags);

}  // namespace ltlc::cli
