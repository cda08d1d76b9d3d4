#pragma once
/// \file
/// HOA acceptance conditions and their conversion to generalized Büchi
/// (internal to the HOA reader; docs/automata.md, "HOA input and output").

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "automata/automaton.h"

namespace ltlc::automata::hoa_detail {

/// A node of a parsed `Acceptance:` condition; children are indices into
/// the node vector.  [begin, end) is its source range.
struct AccNode {
  enum Kind : std::uint8_t { True, False, Inf, Fin, And, Or } kind = True;
  std::uint64_t set = 0;
  bool complemented = false;  ///< Inf(!x), Fin(!x)
  int lhs = -1, rhs = -1;
  std::size_t begin = 0, end = 0;
};

/// `Inf(set)` or `Inf(!set)` inside a clause.
struct AccLit {
  std::uint64_t set;
  bool complemented;
  bool operator<(const AccLit& o) const {
    return set != o.set ? set < o.set : complemented < o.complemented;
  }
  bool operator==(const AccLit& o) const { return set == o.set && complemented == o.complemented; }
};
using Clause = std::vector<AccLit>;
/// Conjunctive normal form: empty = true; an empty clause = false.
using Cnf = std::vector<Clause>;

/// Why a condition is not generalized Büchi: a diagnostic code and message
/// for the source range [begin, end).
struct AccConversionError {
  const char* code;
  std::size_t begin, end;
  std::string message;
};

/// The condition rooted at `root` as a CNF over Inf literals, for an
/// automaton whose edges together use the sets `used` and all carry
/// `all_edges_in` (Note [generalized Büchi acceptance]).  `text` is the
/// source, for messages.  Clauses are sorted and duplicates removed.
/// Throws AccConversionError.
Cnf to_generalized_buchi(const std::vector<AccNode>& nodes, int root, AccMarks used,
                         AccMarks all_edges_in, std::string_view text);

/// The marks of an edge that carried `original` in the file: bit k is set
/// iff the edge satisfies clause k of `cnf`.
AccMarks clause_marks(const Cnf& cnf, AccMarks original);

/// True if `cnf` is exactly Inf(0) & ... & Inf(k-1).
bool is_plain_inf_conjunction(const Cnf& cnf, std::size_t k);

}  // namespace ltlc::automata::hoa_detail
