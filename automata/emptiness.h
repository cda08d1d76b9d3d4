#pragma once
/// \file
/// Products, emptiness checks and word acceptance for TGBAs.
///
/// The emptiness check is SCC-based (Couvreur 1999; Tarjan SCCs,
/// automata/scc.h): the language of a TGBA with acceptance Inf(0)&...&Inf(n-1)
/// is non-empty iff some strongly connected component reachable from an
/// initial state contains, among its internal edges, at least one edge of
/// every acceptance set (for n = 0: at least one internal edge, i.e. a cycle).
/// Edges whose guard is `false` are treated as absent.

#include <optional>
#include <vector>

#include "automata/automaton.h"
#include "frontend/lasso.h"

namespace ltlc::automata {

/// Synchronous product: states are the reachable pairs (BFS from the pairs of
/// initial states), an edge exists for each pair of edges whose guards
/// intersect, labelled with the conjunction.  Acceptance sets: a's sets, then
/// b's shifted by a.num_acc_sets().  Both automata must share the same
/// PropDict (throws InvalidArgument otherwise, or if the product would need
/// more than 32 acceptance sets).  The propositions are a's then b's.  When
/// both automata name their states, a pair is named "x & y".
Automaton product(const Automaton& a, const Automaton& b);

/// An accepting lasso run: `prefix` edges from an initial state, then `cycle`
/// edges that return to the first state of the cycle; the cycle is non-empty
/// and its edges cover every acceptance set.  EdgeIds refer to `aut`.
struct AcceptingRun {
  std::vector<EdgeId> prefix;
  std::vector<EdgeId> cycle;
};

/// An accepting run, or nullopt iff the language of `aut` is empty.  The run
/// is found deterministically (first accepting SCC in BFS order of its entry
/// state, shortest prefix, greedy shortest cycle through the missing sets).
std::optional<AcceptingRun> find_accepting_run(const Automaton& aut);

/// True iff no infinite word is accepted.
bool is_empty(const Automaton& aut);

/// is_empty(product(a, b)), decided on the fly (Couvreur's SCC-based check over the
/// reachable pairs, Note [product emptiness] in emptiness.cpp): the product is
/// neither stored nor named, and the search stops at the first accepting cycle.
/// Same preconditions and exceptions as product().
bool is_empty_product(const Automaton& a, const Automaton& b);

/// The lasso word as a deterministic automaton over `dict` (one state per
/// position, 0 acceptance sets, every run accepting).  Propositions of the
/// word are interned in `dict`; each letter is the full cube over the word's
/// propositions and the extra propositions `also` (false unless listed).
Automaton lasso_automaton(const ltl::Lasso& word, const std::shared_ptr<PropDict>& dict,
                          const std::vector<std::size_t>& also = {});

/// True iff `aut` accepts the lasso word u·v^ω.  Propositions of `aut` that
/// the word does not mention are false in every letter; propositions of the
/// word unknown to aut's dictionary are ignored (the dictionary is not
/// modified).
bool accepts_lasso(const Automaton& aut, const ltl::Lasso& word);

/// True iff L(a) ⊆ L(b) can be refuted by a witness in L(a) ∩ L(not_b);
/// i.e. returns true iff product(a, not_b) is empty, where `not_b` must
/// accept the complement of L(b) (e.g. the translation of the negated
/// formula).  Convenience for equivalence checks.
bool included_given_complement(const Automaton& a, const Automaton& not_b);

/// Strongly connected components of the graph of `aut` restricted to edges
/// with non-false guards: comp[s] for every state (component ids in Tarjan's
/// order, i.e. reverse topological: successors' components have smaller or
/// equal ids), returns the number of components.
std::size_t strongly_connected_components(const Automaton& aut, std::vector<std::size_t>& comp);

}  // namespace ltlc::automata
