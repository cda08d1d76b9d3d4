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

/// Quotient by direct simulation equivalence, then removal of edges to
/// "little brothers" (Somenzi & Bloem, CAV 2000; Etessami & Holzmann,
/// CONCUR 2000; Spot applies the same reduction, Babiak et al., TACAS 2012).  State t directly
/// simulates s when every edge s -(a, m)-> s' is matched, letter by letter, by an edge t -(a, m')->
/// t' with m' ⊇ m and t' simulating s'.  Mutually simulating states are merged; an edge s -(g1,
/// m1)-> d1 loses the letters of any edge s -(g2, m2)-> d2 with d2 simulating d1, m2 ⊇ m1 and (d1,
/// m1) ≠ (d2, m2).  Both preserve the language; the result is never larger than merge_bisimilar's.
/// Automata with more than `max_states` states are returned unchanged (the fixpoint is O(n²) pairs
/// per pass).
Automaton reduce_direct_simulation(const Automaton& aut, std::size_t max_states = 2048);

/// Quotient by backward direct simulation equivalence (Note [backward
/// simulation]): states whose incoming edges match each other, letter by
/// letter with at least the same marks, from backward-similar sources, are
/// merged with all their outgoing edges.  With `prune_edges`, an edge
/// x1 -(a, m1)-> d also loses the letters of an edge x2 -(a, m2)-> d with
/// x1 <= x2 and m2 ⊇ m1 (backward little brothers).  Same language;
/// automata with more than `max_states` states are returned unchanged.  With
/// `prune_edges`, `*pruned` (if given) is set to true when the little brothers removed
/// letters: otherwise the result is the one without `prune_edges`.
Automaton reduce_backward_simulation(const Automaton& aut, std::size_t max_states = 2048,
                                     bool prune_edges = true, bool* pruned = nullptr);

/// Merges the two targets of a state's two edges with equal label and marks
/// when no other edge enters them (Note [delayed branching]).  Same language.
Automaton delay_branching(const Automaton& aut);

/// Canonical form: the out-edges of each state are sorted by (guard text,
/// marks, destination name) and states renumbered in BFS order from the
/// initial state(s), so equal automata print identically in every process.
Automaton canonical(const Automaton& aut);

/// prune, delay_branching, merge_bisimilar, reduce_direct_simulation and
/// reduce_backward_simulation (within their limits, each followed by a merge of
/// transient states: Notes [transient states by simulation] and [transient states by
/// backward simulation] in simplify.cpp) and merge_parallel_edges iterated until the number
/// of states and edges no longer changes, then canonical.  `backward_pruning`
/// is reduce_backward_simulation's `prune_edges`: it removes edges, which
/// usually lets later rounds merge more, but not always (translate() tries
/// both on small formulas).  `*backward_pruned` (if given) is set to true as soon as
/// a backward simulation with `backward_pruning` removes letters; while it is not,
/// every step has computed what it computes without `backward_pruning`, so a call
/// that leaves it false returned (or threw) exactly what simplify(aut, false) does.
/// With `backward_first`, each round runs the backward simulation before the direct one
/// (Note [simulation order] in simplify.cpp): both orders reach an automaton that neither
/// simulation reduces further, but not always the same one.
Automaton simplify(const Automaton& aut, bool backward_pruning = true,
                   bool* backward_pruned = nullptr, bool backward_first = false);

/// While an object of this class lives, the greatest simulations behind
/// reduce_direct_simulation and reduce_backward_simulation are kept and reused for
/// automata equal to one already reduced (states, initial states, edges and marks;
/// names aside): the results are the same, computed once (Note [simulation memo] in
/// simplify.cpp).  Scopes nest (the outermost one's memo serves); single-threaded, like
/// BuDDy.
struct SimulationMemo;
class SimulationMemoScope {
 public:
  SimulationMemoScope();
  ~SimulationMemoScope();
  SimulationMemoScope(const SimulationMemoScope&) = delete;
  SimulationMemoScope& operator=(const SimulationMemoScope&) = delete;
  /// Relations reused so far by the memo that serves (for tests).
  std::size_t hits() const;

 private:
  SimulationMemo* memo_ = nullptr;
};

/// Whether `a` and `b` are the same automaton: the same dictionary, propositions, name,
/// state names and initial states, and the same edges in the same order (what every
/// simplification computes its result from, so equal inputs give equal outputs).
bool same_automaton(const Automaton& a, const Automaton& b);
/// The same but for the state names (the simplifications never read them: Note
/// [simulation memo] in simplify.cpp).
bool same_automaton_but_names(const Automaton& a, const Automaton& b);

/// True if every SCC is homogeneous (a "weak" automaton, Dax et al. 2007):
/// either every internal edge carries all acceptance sets (every cycle
/// accepts), or the internal edges together miss some set (no cycle accepts).
bool is_weak(const Automaton& aut);

}  // namespace ltlc::automata
