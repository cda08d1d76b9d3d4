#pragma once
/// \file
/// Parser of the ltlc spec language (docs/spec-language.md).
///
/// The language is line-oriented: a declaration starts in column 1; lines
/// that start with white space continue the declaration above (its block of
/// properties, or the rows of a matrix); `#` starts a comment.  Every problem
/// is an ltlc::Diagnostic with a source range; the parser recovers at the
/// next line or declaration, so one run reports every independent error.
/// It never recurses deeper than SpecParseOptions::max_depth and its run time
/// is linear in the input (plus the size of the matrices it builds).
///
/// The parts: tokens (frontend/spec_lexer.h), this parser, the semantic
/// checker it shares with the JSON reader (frontend/spec_check.h) and "did
/// you mean" suggestions (frontend/spec_suggest.h).

#include <memory>
#include <optional>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "frontend/spec_check.h"

namespace ltlc::spec {

/// Parses and checks the spec in `file`.  Returns the Spec if there are no
/// errors (warnings may have been added), std::nullopt otherwise.
std::optional<Spec> parse_spec(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
                               const SpecParseOptions& opt = {});

}  // namespace ltlc::spec
