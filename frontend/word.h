#pragma once
/// \file
/// Ultimately periodic words in Spot's syntax: `a&!b;b;cycle{a;!a}`.
///
/// A word is an optional prefix of letters separated by `;`, then
/// `cycle{...}` with at least one letter.  Each letter is a Boolean formula
/// over atomic propositions (parsed with ltl::parse_formula, so every
/// operator synonym works) and stands for the set of valuations that satisfy
/// it: `a` leaves every other proposition free.  This is the word syntax of
/// Spot's `autfilt --accept-word` and `ltl2tgba`'s word output; acceptance
/// by an automaton is automata::accepts_word (automata/word.h).

#include <memory>
#include <string>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/formula.h"

namespace ltlc::ltl {

/// prefix · cycle^ω, letters being Boolean formulas.
struct Word {
  std::vector<Formula> prefix;
  std::vector<Formula>
      cycle;  ///< non-empty in a well-formed word (empty: a finite word, WordSyntax)
};

struct ParsedWord {
  Word word;
  /// Source range of each letter (prefix letters first, then cycle letters).
  std::vector<SourceRange> letter_ranges;
  bool ok = false;
};

/// What a word may look like.
struct WordSyntax {
  /// Also accept a word without `cycle{...}` (a finite sequence of letters,
  /// `cycle` then empty; a trailing `;` is allowed), as trace files do.
  bool allow_finite = false;
};

/// Parses the bytes [begin, end) of `file`.  Diagnostic codes:
/// `word-syntax` (misplaced `;`, `{`, `}` or text after the cycle, an empty
/// finite word), `word-missing-cycle`, `word-empty-cycle`, `word-empty-letter`,
/// `word-temporal-letter` (a letter with X, F, G, U, ...), and the formula
/// parser's own codes for a malformed letter, each with the letter's
/// file:line:column.
ParsedWord parse_word(const std::shared_ptr<const SourceFile>& file, std::size_t begin,
                      std::size_t end, Diagnostics& diags, WordSyntax syntax = {});
ParsedWord parse_word(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
                      WordSyntax syntax = {});

/// Convenience for tests and trusted input; throws InvalidArgument with the
/// rendered diagnostics on error.
Word parse_word_or_throw(const std::string& text);

/// Spot syntax, re-parsable: letters joined by `;`, e.g. `a & !b;b;cycle{a;!a}`.
std::string to_string(const Word& w);

}  // namespace ltlc::ltl
