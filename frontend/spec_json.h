#pragma once
/// \file
/// The JSON form of a spec, for machines (`ltlc spec --json`,
/// `ltlc spec --from-json`).  The schema is documented in
/// docs/spec-language.md ("JSON form"); it is versioned by the top-level
/// fields `"format": "ltlc-spec"` and `"version": 1`.
///
/// Writing is deterministic (fixed key order, shortest round-trip numbers),
/// and spec_to_json(spec_from_json(spec_to_json(s))) == spec_to_json(s).

#include <memory>
#include <optional>
#include <string>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "frontend/spec_check.h"

namespace ltlc::spec {

inline constexpr int kSpecJsonVersion = 1;

/// The JSON text of `spec` (indented by 2, ending without a newline).
/// Control laws are written in the form they were given (matrix or
/// equations); the resolved rows and the task formula are included for
/// readers but ignored when reading back.
std::string spec_to_json(const Spec& spec);

/// Reads the JSON form from `file` and runs the same checks as parse_spec()
/// (check_spec).  JSON syntax errors are `json-syntax`, wrong or missing
/// fields `json-schema` (the message names the JSON pointer); every
/// diagnostic points at the offending JSON value.
std::optional<Spec> spec_from_json(const std::shared_ptr<const SourceFile>& file,
                                   Diagnostics& diags, const SpecParseOptions& opt = {});

/// Reads a spec in either form: the JSON form if the file's name ends in
/// `.json` or its text starts with '{', the spec language (parse_spec)
/// otherwise.
std::optional<Spec> read_spec(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
                              const SpecParseOptions& opt = {});

}  // namespace ltlc::spec
