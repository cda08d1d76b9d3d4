#pragma once
/// \file
/// Concrete lasso words u·v^ω and a direct evaluator of LTL on them.
///
/// The evaluator is deliberately independent of the automata translation: it
/// follows the textbook semantics (docs/semantics.md) on the finite set of
/// positions 0 .. |u|+|v|-1 of the lasso, where the successor of the last
/// position is |u| (the start of the cycle).  Every subformula gets one truth
/// value per position; X is the successor, and U / R (and F, G, W, M) are
/// computed as least / greatest fixpoints of their one-step expansions
///   a U b = b | (a & X(a U b))   (least),   a R b = b & (a | X(a R b))  (greatest)
/// by iterating around the loop until stable, which is exact because the
/// suffixes of a lasso word at positions i and i+|v| (i ≥ |u|) are equal.
/// Used as the second opinion for the translation and by the trace checker.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/formula.h"

namespace ltlc::ltl {

/// One letter: the truth value of each proposition of Lasso::aps, by position.
using Valuation = std::vector<bool>;

/// An ultimately periodic word u·v^ω over concrete valuations.  Propositions
/// not listed in `aps` are false at every position.  `cycle` must be
/// non-empty and every valuation must have aps.size() entries (else the
/// evaluator throws InvalidArgument).
struct Lasso {
  std::vector<std::string> aps;
  std::vector<Valuation> prefix;
  std::vector<Valuation> cycle;

  std::size_t size() const { return prefix.size() + cycle.size(); }
  /// Letter at position i (0 <= i < size()).
  const Valuation& at(std::size_t i) const {
    return i < prefix.size() ? prefix[i] : cycle[i - prefix.size()];
  }
  /// Successor position in the lasso graph.
  std::size_t next(std::size_t i) const { return i + 1 < size() ? i + 1 : prefix.size(); }
  /// Position of `name` in aps, or aps.size() if absent.
  std::size_t index_of(std::string_view name) const;
};

/// Truth of `f` at each position 0 .. w.size()-1 of the lasso (position i
/// stands for the suffix starting at i; positions in the cycle stand for all
/// their repetitions).
std::vector<bool> evaluate_positions(const Formula& f, const Lasso& w);

/// True iff the word satisfies `f` (i.e. `f` holds at position 0).
bool holds(const Formula& f, const Lasso& w);

/// Spot-style word text: `a&!b;b;cycle{a;!a}` with each letter printed as the
/// conjunction of all literals of w.aps (`1` when there are none).
std::string to_string(const Lasso& w);

}  // namespace ltlc::ltl
