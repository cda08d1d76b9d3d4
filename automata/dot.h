#pragma once
/// \file
/// Graphviz DOT output of automata, for pictures (`ltlc translate --dot`).

#include <string>

#include "automata/automaton.h"

namespace ltlc::automata {

struct DotOptions {
  /// Print the state names (aut.state_names) under the state numbers.
  bool state_names = true;
};

/// A `digraph` with left-to-right layout: one invisible node and arrow per
/// initial state, states labelled by their number (and name), edges
/// labelled by readable guards (guard_to_string: `a & !b | c`).
/// Acceptance: with state-based acceptance (aut.prefer_state_acc and
/// aut.is_state_based()) a state whose edges are in every set is drawn with
/// a double circle, and partial marks are listed in the state label; with
/// transition-based acceptance the marks follow the guard (`a & !b {0,1}`).
/// The graph label gives the acceptance condition.  Output is deterministic
/// (states and edges in stored order).
std::string to_dot(const Automaton& aut, const DotOptions& opt = {});

}  // namespace ltlc::automata
