#pragma once
/// \file
/// The strongly connected components of an automaton together with the
/// acceptance marks of their internal edges: the one SCC analysis behind
/// pruning and acceptance-set reduction (simplify.h), degeneralization,
/// determinization (weak-automaton colouring, complementation), emptiness
/// and the non-blocking pruning of synthesis.

#include <cstddef>
#include <functional>
#include <vector>

#include "automata/automaton.h"

namespace ltlc::automata {

class SccInfo {
 public:
  /// The components of the graph of `aut` restricted to the edges whose
  /// guard is not `false`.
  explicit SccInfo(const Automaton& aut);
  /// ... restricted further to the edges for which `keep(edge id)` holds.
  SccInfo(const Automaton& aut, const std::function<bool(EdgeId)>& keep);

  /// Number of components.  Ids follow Tarjan's order, which is reverse
  /// topological: an edge leads to a component with a smaller or equal id.
  std::size_t count() const { return count_; }
  /// The component of state `s`.
  std::size_t of(StateId s) const { return comp_[s]; }
  /// The component of every state (indexed by StateId).
  const std::vector<std::size_t>& components() const { return comp_; }
  /// True if both ends of `e` are in one component.
  bool inner(const Edge& e) const { return comp_[e.src] == comp_[e.dst]; }

  /// The component has an internal edge (a cycle).
  bool has_cycle(std::size_t c) const { return has_cycle_[c]; }
  /// Union of the marks of its internal edges.
  AccMarks marks(std::size_t c) const { return marks_[c]; }
  /// Intersection of the marks of its internal edges (all sets when none).
  AccMarks common_marks(std::size_t c) const { return common_[c]; }
  /// A cycle whose edges carry every acceptance set exists inside it.
  bool accepting(std::size_t c) const { return has_cycle_[c] && (marks_[c] & all_) == all_; }
  /// The components reached by edges leaving `c` (sorted, without `c`).
  const std::vector<std::size_t>& successors(std::size_t c) const { return succ_[c]; }
  /// The states of component `c`, in increasing order.
  const std::vector<StateId>& states(std::size_t c) const { return members_[c]; }

 private:
  void compute(const Automaton& aut, const std::function<bool(EdgeId)>* keep);

  std::size_t count_ = 0;
  AccMarks all_ = 0;
  std::vector<std::size_t> comp_;
  std::vector<bool> has_cycle_;
  std::vector<AccMarks> marks_, common_;
  std::vector<std::vector<std::size_t>> succ_;
  std::vector<std::vector<StateId>> members_;
};

}  // namespace ltlc::automata
