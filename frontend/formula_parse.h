#pragma once
/// \file
/// Parser for LTL formulas in Spot's syntax plus the paper's Unicode operators.
///
/// Precedence, from loosest to tightest: `->` `<->` (right associative), `|`,
/// `xor`, `&`, `U W R M` (right associative), then the prefix operators
/// `! X F G`.  Synonyms: `~` `!` `¬`; `&&` `/\` `∧`; `||` `\/` `∨`;
/// `=>` `-->` `→` `⇒`; `<=>` `<-->` `↔` `⇔`; `^` `⊕` for xor; `[]` `□` for
/// G; `<>` `◇` `◊` for F; `()` `○` for X; `𝒰` (the paper's "unless") for W;
/// `1` `⊤` for true and `0` `⊥` for false.  An identifier that starts with
/// capital F, G or X letters followed by a lowercase letter or `_` is split,
/// as Spot does: `GFp0` is `G F p0`.  Atomic propositions are identifiers
/// `[A-Za-z_][A-Za-z0-9_]*` or double-quoted strings (`\"` and `\\` escapes).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/formula.h"

namespace ltlc::ltl {

struct ParseOptions {
  /// Deeper nesting is reported as `nesting-too-deep` instead of recursing.
  std::uint32_t max_depth = 1000;
};

/// Where each atomic proposition occurs in the source (first occurrence first).
struct ApOccurrence {
  std::string name;
  SourceRange range;
};

struct ParsedFormula {
  Formula formula;  ///< `false` when there are errors
  std::vector<ApOccurrence> aps;
  bool ok() const { return ok_; }
  bool ok_ = false;
};

/// Parses the bytes [begin, end) of `file` (the whole file by default) as one
/// formula; problems are appended to `diags` with their source ranges.
ParsedFormula parse_formula(const std::shared_ptr<const SourceFile>& file, std::size_t begin,
                            std::size_t end, Diagnostics& diags, const ParseOptions& opt = {});
ParsedFormula parse_formula(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
                            const ParseOptions& opt = {});

/// Convenience for tests and trusted input: parses `text` and throws
/// InvalidArgument with the rendered diagnostics on error.
Formula parse_formula_or_throw(std::string_view text);

}  // namespace ltlc::ltl
