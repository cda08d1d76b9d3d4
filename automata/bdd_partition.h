#pragma once
/// \file
/// Internal BDD helpers shared by the translation and the subset
/// construction (not part of the pipeline's public API).

#include <bdd.h>

#include <cstddef>
#include <exception>
#include <memory_resource>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

#include "automata/automaton.h"

namespace ltlc::automata::detail {

/// Note [edge budget] (translate.cpp): the most edges any automaton built by the
/// translation in progress may have, and the most letter classes of one state.  Set by
/// translate() for its duration (EdgeBudgetScope); unlimited outside it.
std::size_t edge_budget();
/// Thrown when a construction would exceed edge_budget().
class TooManyEdges : public std::exception {
 public:
  const char* what() const noexcept override { return "too many edges"; }
};
/// Throws TooManyEdges if `edges` exceeds the budget.
inline void check_edge_budget(std::size_t edges) {
  if (edges > edge_budget()) throw TooManyEdges();
}
/// Sets edge_budget() for its lifetime (and restores the previous one).
class EdgeBudgetScope {
 public:
  explicit EdgeBudgetScope(std::size_t max_edges);
  ~EdgeBudgetScope();
  EdgeBudgetScope(const EdgeBudgetScope&) = delete;
  EdgeBudgetScope& operator=(const EdgeBudgetScope&) = delete;

 private:
  std::size_t previous_;
};

/// Propositions take the BuDDy variables of blocks after automata::kStateVarBlock, in
/// the order they are created; the scratch variables (the pool below) the variables of
/// a region after the current block, below every proposition, whichever was created
/// first (Note [proposition block] in automaton.cpp, Note [scratch variables] in
/// bdd_partition.cpp).  The first block holds kInitialPropositionBlock variables.
inline constexpr int kInitialPropositionBlock = 64;
/// The first variable of the current scratch region.
int scratch_var_base();
/// One more than the highest variable any proposition has had: the variables from it on
/// are scratch variables (or not yet created).
int proposition_var_end();
/// The next variable of the current scratch region (the pool's only source; defined in
/// automaton.cpp with the propositions' counter).
int allocate_low_var();
/// Makes the pool take fresh variables (from the current scratch region) from the next
/// outermost ScratchScope on: a new proposition block was placed after its variables.
void retire_scratch_pool();

/// Marks a computation that uses scratch variables (a translation, a simulation, a
/// subset construction).  The outermost one renews a retired pool on entry: none of
/// the pool's variables is in use then.
class ScratchScope {
 public:
  ScratchScope();
  ~ScratchScope();
  ScratchScope(const ScratchScope&) = delete;
  ScratchScope& operator=(const ScratchScope&) = delete;
};
/// Variables of the proposition block that dead dictionaries returned and no dictionary
/// holds now (for tests).
std::size_t free_proposition_vars();

/// BDD variable number k of a process-wide pool of auxiliary variables that
/// no automaton uses (see Note [scratch variables] in bdd_partition.cpp).
int scratch_var(std::size_t k);
/// True if `v` is one of the pool's variables.
bool is_scratch_var(int v);

/// Variables occurring in `f`, in increasing order (a traversal of the
/// nodes; unlike bdd_support it allocates nothing inside BuDDy).
std::vector<int> support_vars(const bdd& f);

/// Partition of the letters (valuations of the non-scratch variables) by the
/// cofactor that a BDD over letters and scratch variables takes on them.
class LetterPartition {
 public:
  /// Pairs (set of letters, cofactor over scratch variables): the sets are
  /// disjoint, cover all letters, and have pairwise different cofactors.
  using Classes = std::pmr::vector<std::pair<bdd, bdd>>;
  const Classes& classes(const bdd& e);

 private:
  // By node id; an unordered_map's elements do not move either (classes() returns
  // references into it while it inserts), and it was a sixth of classes() as a std::map.
  // Note [partition arena]: the memo has an entry and a vector per BDD node it meets
  // (fam_kr-n n = 8: 372 000 in the last conjunct's tableau), all freed together when the
  // partition goes, so they come from one monotonic arena (declared first, destroyed last):
  // an allocation is a pointer bump, and destroying the memo frees nothing one by one.
  std::pmr::monotonic_buffer_resource arena_;
  std::pmr::unordered_map<int, std::pair<bdd, Classes>> memo_{&arena_};
};

}  // namespace ltlc::automata::detail
