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

/// Reads `path` ('-' for stdin): the JSON form if the name ends in `.json`
/// or the text starts with '{', else the spec language. Diagnostics go to
/// `diags`; nullopt on error.
std::optional<spec::Spec> load_spec(const std::string& path, Diagnostics& diags);

/// Applies `key=value` overrides (docs/cli.md, "Parameter overrides"):
/// global-controller parameters (`k`, `lambda`, `h`, `ds`, `k1`, `eps1`,
/// `eps2`, `eps3`, `navigation`), simulation settings (`T_s`, `horizon`,
/// `rtol`, `atol`, `goal_tolerance`) and per-controller `gain.<c>` and
/// `offset_scale.<c>`. Unknown keys and bad values are `bad-override` errors.
bool apply_overrides(spec::Spec& spec, const std::vector<std::string>& sets, Diagnostics& diags);

/// The overrides as one canonical string ("k1=3,eps1=0.02"), for provenance.
std::string overrides_string(const std::vector<std::string>& sets);

}  // namespace ltlc::cli
