#pragma once
/// \file
/// Parser and semantic checker of the ltlc spec language (docs/spec-language.md).
///
/// The language is line-oriented: a declaration starts in column 1; lines
/// that start with white space continue the declaration above (its block of
/// properties, or the rows of a matrix); `#` starts a comment.  Every problem
/// is an ltlc::Diagnostic with a source range; the parser recovers at the
/// next line or declaration, so one run reports every independent error.
/// It never recurses deeper than SpecParseOptions::max_depth and its run time
/// is linear in the input (plus the size of the matrices it builds).

#include <memory>
#include <optional>

#include "frontend/diagnostic.h"
#include "frontend/formula_parse.h"
#include "frontend/spec.h"

namespace ltlc::spec {

struct SpecParseOptions {
  /// Deeper nesting of observer expressions is the error `nesting-too-deep`.
  std::uint32_t max_depth = 100;
  /// The same for the formula (ltl::ParseOptions::max_depth).
  std::uint32_t max_formula_depth = 1000;
  /// More robots than this is the error `too-many-robots` (the stacked
  /// matrices have (2m)² entries).
  std::size_t max_robots = 1000;
};

/// Parses and checks the spec in `file`.  Returns the Spec if there are no
/// errors (warnings may have been added), std::nullopt otherwise.
std::optional<Spec> parse_spec(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
                               const SpecParseOptions& opt = {});

/// The semantic checks shared by the text and JSON readers: resolves robot
/// and controller references to indices, expands the control laws into
/// Spec::ControllerLaw::rows_*, builds Spec::task = G global & formula, and
/// reports every inconsistency (see docs/cli.md for the codes).  `aps` are
/// the formula's atomic-proposition occurrences (for locations); nullptr
/// means the formula could not be parsed, and the formula checks are
/// skipped.  Returns true if no error was added.
bool check_spec(Spec& spec, const std::vector<ltl::ApOccurrence>* aps, Diagnostics& diags,
                const SpecParseOptions& opt = {});

/// Edit distance (Levenshtein with adjacent transpositions), for "did you mean" notes.
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The candidate closest to `word` if it is close enough to be a likely typo.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

}  // namespace ltlc::spec
