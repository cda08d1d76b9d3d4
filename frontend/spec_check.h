#pragma once
/// \file
/// The semantic checks of a spec, shared by the text reader (parse_spec,
/// frontend/spec_parse.h) and the JSON reader (spec_from_json,
/// frontend/spec_json.h): a Spec that passes them is resolved and consistent.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/formula_parse.h"
#include "frontend/spec.h"

namespace ltlc::spec {

/// Limits that keep the readers and the checker linear and their recursion
/// bounded on hostile input.
struct SpecParseOptions {
  /// Deeper nesting of observer expressions is the error `nesting-too-deep`.
  std::uint32_t max_depth = 100;
  /// The same for the formula (ltl::ParseOptions::max_depth).
  std::uint32_t max_formula_depth = 1000;
  /// More robots than this is the error `too-many-robots` (the stacked
  /// matrices have (2m)² entries).
  std::size_t max_robots = 1000;
};

/// The semantic checks shared by the text and JSON readers: resolves robot
/// and controller references to indices, expands the control laws into
/// Spec::ControllerLaw::rows_*, builds Spec::task = G global & formula, and
/// reports every inconsistency (see docs/cli.md for the codes).  `aps` are
/// the formula's atomic-proposition occurrences (for locations); nullptr
/// means the formula could not be parsed, and the formula checks are
/// skipped.  Returns true if no error was added.
bool check_spec(Spec& spec, const std::vector<ltl::ApOccurrence>* aps, Diagnostics& diags,
                const SpecParseOptions& opt = {});

}  // namespace ltlc::spec
