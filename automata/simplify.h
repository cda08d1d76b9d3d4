#pragma once
/// \file
/// Language-preserving simplifications of TGBAs (docs/automata.md,
/// "Simplifications").  Every function returns a new automaton with the same
/// language as its argument.

#include "automata/automaton.h"

namespace ltlc::automata {

/// SCC-based cleanup (as in Spot's scc_filter, Somenzi & Bloem 2000 and
/// Etessami & Holzmann 2000): removes unreachable states and states that
/// cannot reach an accepting SCC (an SCC whose internal edges cover all
/// acceptance sets); clears the marks of edges between SCCs and of edges in
/// non-accepting SCCs; drops acceptance sets that are present on every
/// internal edge of every accepting SCC, and sets that duplicate another set
/// (keeping at least one set if some cycle must be rejected).  An empty
/// language gives one initial state without edges.  With reduce_marks =
/// false, only the useless states are removed and marks are left untouched
/// (keeps a state-based automaton state-based).
Automaton prune(const Automaton& aut, bool reduce_marks = true);

/// Merges edges with the same source, destination and marks (OR of guards)
/// and drops edges with false guards.  Edge order: first occurrence.
Automaton merge_parallel_edges(const Automaton& aut);

/// Quotient by the coarsest forward bisimulation that respects marks: two
/// states are merged when, for every class C and marks m, the guards of
/// their edges into C with marks m are equal (signature-based partition
/// refinement).  Runs of the quotient lift to runs with the same marks, so
/// the language is unchanged.  State names of merged states are those of the
/// smallest old state.
Automaton merge_bisimilar(const Automaton& aut);

/// Canonical form: the out-edges of each state are sorted by (guard text,
/// marks, destination name) and states renumbered in BFS order from the
/// initial state(s), so equal automata print identically in every process.
Automaton canonical(const Automaton& aut);

/// prune, merge_bisimilar and merge_parallel_edges iterated until the number
/// of states and edges no longer changes, then canonical.
Automaton simplify(const Automaton& aut);

/// True if every SCC is homogeneous (a "weak" automaton, Dax et al. 2007):
/// either every internal edge carries all acceptance sets (every cycle
/// accepts), or the internal edges together miss some set (no cycle accepts).
bool is_weak(const Automaton& aut);

}  // namespace ltlc::automata
