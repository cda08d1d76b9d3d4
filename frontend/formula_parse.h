#pragma once
/// \file
/// Parser for LTL formulas in Spot's syntax plus the paper's Unicode operators
/// (docs/automata.md, "Formula syntax", lists every spelling).
///
/// Precedence, from loosest to tightest, as in Spot: `->` `<->` (right
/// associative), `|`, `xor`, `&`, `*` (a conjunction), `U W R M` (right
/// associative), then the prefix operators `! X F G X[n] F[n..m] G[n..m]`,
/// then the postfix `=0` / `=1` of an atomic proposition.  Lexical rules
/// (Note [lexical rules] in formula_parse.cpp): `true`/`false` in any case,
/// `1`, `0`; atomic propositions are words of `[A-Za-z0-9_.]` not starting
/// with a digit, or double-quoted strings; a word that starts with F, G or X
/// (not followed by a digit) starts with that prefix operator (`GFp0` is
/// `G F p0`, `Ftrue` is `F true`).  The bounded operators are expanded while
/// parsing (`X[3]a` is `X X X a`).  SERE/PSL operators are rejected.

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

/// Where a subformula was written: every operand of a binary operator and the
/// whole formula, innermost first.  Formulas are hash-consed, so a later
/// stage (a conjunct an assumption is split into, say) finds its text by
/// equality; a formula the parser rewrote while building (flattening,
/// constant folding) may have no entry.
struct FormulaSpan {
  Formula formula;
  SourceRange range;
};

struct ParsedFormula {
  Formula formula;  ///< `false` when there are errors
  std::vector<ApOccurrence> aps;
  std::vector<FormulaSpan> spans;
  /// The first-written occurrence of `f`, or `fallback`.
  SourceRange range_of(const Formula& f, const SourceRange& fallback) const;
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
