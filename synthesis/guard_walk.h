#pragma once
/// \file
/// Internal to ltlc::synthesis: explicit walks over guard BDDs once the
/// observations are fixed (no BDD nodes are created), shared by pruning,
/// explanations and Δ construction.

#include <bdd.h>

#include <cstdint>
#include <vector>

#include "automata/automaton.h"
#include "synthesis/signature.h"

namespace ltlc::synthesis::detail {

/// Role and bit of each BDD variable number.
class VarMap {
 public:
  enum Kind : std::uint8_t { Other, Obs, Ctrl };
  VarMap(const Signature& sig, const automata::PropDict& dict);
  Kind kind(int var) const { return var < static_cast<int>(kind_.size()) ? kind_[var] : Other; }
  unsigned bit(int var) const { return bit_[var]; }

 private:
  std::vector<Kind> kind_;
  std::vector<std::uint8_t> bit_;
};

/// Calls `f(mask, value)` for each path to true of `g` with the observations
/// fixed to `o` (variables of other roles are taken as both values, as when
/// quantified existentially; pass guards with the globals restricted).
/// Paths are visited low branch first, so the order is canonical.
template <typename F>
void for_each_cube(int root, const VarMap& vm, ObservationBits o, ControllerBits mask,
                   ControllerBits value, F&& f) {
  if (root == 0) return;  // bddfalse
  if (root == 1) {
    f(mask, value);
    return;
  }
  int v = bdd_var(root);
  switch (vm.kind(v)) {
    case VarMap::Obs:
      for_each_cube((o >> vm.bit(v) & 1u) ? bdd_high(root) : bdd_low(root), vm, o, mask, value, f);
      return;
    case VarMap::Ctrl: {
      ControllerBits b = ControllerBits{1} << vm.bit(v);
      for_each_cube(bdd_low(root), vm, o, mask | b, value, f);
      for_each_cube(bdd_high(root), vm, o, mask | b, value | b, f);
      return;
    }
    case VarMap::Other:
      for_each_cube(bdd_low(root), vm, o, mask, value, f);
      for_each_cube(bdd_high(root), vm, o, mask, value, f);
      return;
  }
}

/// Is `g` true under observations o and controllers c (other variables: true
/// if either value makes it true)?
bool evaluate(int root, const VarMap& vm, ObservationBits o, ControllerBits c);

/// The observations in the support of `g`.
ObservationBits support_observations(const bdd& g, const VarMap& vm);

/// A valuation satisfying `f` (a function of the observations only), false
/// before true in BDD variable order, unmentioned observations false.
/// Requires f != bddfalse.
ObservationBits first_observation(const bdd& f, const VarMap& vm);

/// Lexicographic order on controller vectors: controller 0 compared first,
/// off before on.
inline bool lex_less(ControllerBits a, ControllerBits b) {
  ControllerBits d = a ^ b;
  if (d == 0) return false;
  ControllerBits low = d & (~d + 1);
  return (a & low) == 0;
}

/// A candidate answer at (s, O): the cheapest vectors of one guard path.
struct Candidate {
  ControllerBits controllers;  ///< free controllers off
  ControllerBits mask;         ///< the path's tested controllers (complement = free)
  ControllerBits value;
  StateId successor;
  EdgeId edge;
  std::uint32_t progress;
};

/// All enabled (edge, path) pairs of state `s` under `o`, over the edges
/// with allowed[e] (and guard `guards[e]`, globals restricted), in
/// (progress, edge, path) order.
void enabled_candidates(const automata::Automaton& aut, const std::vector<bdd>& guards,
                        const std::vector<bool>& allowed, const std::vector<std::uint32_t>& progress,
                        StateId s, ObservationBits o, const VarMap& vm, std::vector<Candidate>& out);

/// From `cands` (as returned above), the best choices under FewestFirst
/// without a current vector: fewest controllers, then progress, then
/// lexicographic vector, then edge id.  Keeps only the minimum popcount.
void best_choices(std::vector<Candidate>& cands);

}  // namespace ltlc::synthesis::detail
