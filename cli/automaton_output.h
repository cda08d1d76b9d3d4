#pragma once
/// \file
/// The output options shared by `ltlc translate` and `ltlc automaton` (HOA, DOT,
/// stats, word acceptance; rendered by pipeline/formulas.h).

#include <optional>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "cli/common.h"
#include "frontend/word.h"
#include "pipeline/formulas.h"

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

using pipeline::AutomatonItem;

/// Parses --accept-word (diagnostics to `diags`); nullopt if absent or bad.
std::optional<ltl::Word> parse_accept_word(const AutomatonOutputOptions& o, Diagnostics& diags);

/// Renders the items in the chosen format (pipeline::render_automata) and writes them
/// (stdout or -o, atomically).  Returns kExitNegative if some item rejects the word,
/// kExitError (with a diagnostic) if the output file cannot be written.
int emit_automata(const AutomatonOutputOptions& o, const std::vector<AutomatonItem>& items,
                  const std::optional<ltl::Word>& word, Diagnostics& diags);

}  // namespace ltlc::cli
