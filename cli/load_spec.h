#pragma once
/// \file
/// Reading a spec (text or its JSON form) and `--set key=value` overrides,
/// shared by the subcommands that take a SPEC.

#include <optional>
#include <string>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"

namespace ltlc::cli {

/// Reads `path` ('-' for stdin) with spec::read_spec (frontend/spec_json.h):
/// the JSON form if the name ends in `.json` or the text starts with '{',
/// else the spec language. Diagnostics go to `diags`; nullopt on error.
std::optional<spec::Spec> load_spec(const std::string& path, Diagnostics& diags);

/// Applies `key=value` overrides (docs/cli.md, `ltlc simulate`) with
/// spec::apply_overrides (frontend/spec_params.h); bad keys and values are
/// `bad-override` errors.
bool apply_overrides(spec::Spec& spec, const std::vector<std::string>& sets, Diagnostics& diags);

/// The overrides as one canonical string ("k1=3,eps1=0.02"), for provenance.
std::string overrides_string(const std::vector<std::string>& sets);

}  // namespace ltlc::cli
