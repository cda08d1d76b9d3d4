#pragma once
/// \file
/// Deterministic text forms of Δ: `delta.json` (schema "ltlc-delta/2",
/// documented in docs/synthesis.md) and `delta.md` (a table like the paper's).

#include <string>

#include "frontend/diagnostic.h"
#include "synthesis/delta_table.h"
#include "synthesis/nonblocking.h"

namespace ltlc::synthesis {

inline constexpr const char* kDeltaSchema = "ltlc-delta/2";

/// The delta.json document (2-space indented, trailing newline).  With
/// `input` (the automaton given to prune), the removed states and the
/// explanation of a MustRefine result are included with their names.
/// `meanings` (name, formula) adds a "formula" to each state of that name.
std::string delta_to_json(const NonBlocking& nb, const DeltaTable& table,
                          const Diagnostics& warnings = {},
                          const automata::Automaton* input = nullptr,
                          const std::vector<std::pair<std::string, std::string>>& meanings = {});
/// The delta.md document: one row per state, one column per observation
/// valuation (up to 6 observations; beyond, one line per state and read valuation).
/// `meanings` (optional, indexed like nb.automaton's input states by name) lists
/// what each state stands for, printed as a legend under the table.
std::string delta_to_markdown(const NonBlocking& nb, const DeltaTable& table,
                              const std::vector<std::pair<std::string, std::string>>& meanings = {});

}  // namespace ltlc::synthesis
