// HOA acceptance → generalized Büchi (automata/hoa_acceptance.h).
#include "automata/hoa_acceptance.h"

#include <algorithm>

namespace ltlc::automata::hoa_detail {

namespace {

Cnf cnf_or(const Cnf& a, const Cnf& b) {
  Cnf out;
  for (const Clause& ca : a) {
    for (const Clause& cb : b) {
      Clause c = ca;
      for (const AccLit& l : cb)
        if (std::find(c.begin(), c.end(), l) == c.end()) c.push_back(l);
      out.push_back(std::move(c));
    }
  }
  return out;
}

// Disjunctions multiply clauses: a bound keeps hostile inputs cheap.
constexpr std::size_t kMaxClauses = 4096;

Cnf to_cnf(const std::vector<AccNode>& nodes, int i, AccMarks used, AccMarks all_edges_in,
           std::string_view text) {
  const AccNode& n = nodes[static_cast<std::size_t>(i)];
  switch (n.kind) {
    case AccNode::True:
      return {};
    case AccNode::False:
      return {Clause{}};
    case AccNode::Inf:
      return {Clause{{n.set, n.complemented}}};
    case AccNode::Fin: {
      AccMarks bit = AccMarks{1} << n.set;
      bool trivially_true = n.complemented ? (all_edges_in & bit) != 0 : (used & bit) == 0;
      if (trivially_true) return {};
      throw AccConversionError{
          "unsupported-acceptance", n.begin, n.end,
          "acceptance condition is not generalized Büchi: " +
              std::string(text.substr(n.begin, n.end - n.begin)) +
              " constrains a set that the automaton uses (only Inf conditions, t and f are "
              "supported; convert with e.g. `autfilt --gba`)"};
    }
    case AccNode::And: {
      Cnf a = to_cnf(nodes, n.lhs, used, all_edges_in, text);
      Cnf b = to_cnf(nodes, n.rhs, used, all_edges_in, text);
      a.insert(a.end(), b.begin(), b.end());
      return a;
    }
    case AccNode::Or: {
      Cnf out = cnf_or(to_cnf(nodes, n.lhs, used, all_edges_in, text),
                       to_cnf(nodes, n.rhs, used, all_edges_in, text));
      if (out.size() > kMaxClauses)
        throw AccConversionError{"unsupported-acceptance", n.begin, n.end,
                                 "acceptance condition is too large to convert to generalized "
                                 "Büchi"};
      return out;
    }
  }
  return {};
}

}  // namespace

// Note [generalized Büchi acceptance]: an acceptance condition is a
// positive Boolean formula over Inf(x), Inf(!x), Fin(x), Fin(!x).  We
// accept every condition that is equivalent, on the given automaton, to
// a conjunction of Inf atoms:
//  * Fin(x) is `t` when no edge is in x, Fin(!x) is `t` when every edge
//    is in x; any other Fin makes the condition unsupported;
//  * the rest is put in conjunctive normal form; a clause
//    Inf(a) | Inf(!b) | ... holds iff the run visits infinitely often an
//    edge of the union "a ∪ complement(b) ∪ ...", so each clause becomes
//    one acceptance set of the result, and `f` (an empty clause) becomes
//    a set that no edge belongs to.
// So `Inf(0)&Inf(1)`, `Inf(0)|Inf(1)`, `Inf(!0)` and Spot's
// `(Inf(0)|Inf(1)) & Inf(2)` are all read exactly.
Cnf to_generalized_buchi(const std::vector<AccNode>& nodes, int root, AccMarks used,
                         AccMarks all_edges_in, std::string_view text) {
  Cnf cnf = to_cnf(nodes, root, used, all_edges_in, text);
  // Sorted literals; duplicate clauses dropped (keeping the first).
  for (Clause& c : cnf) std::sort(c.begin(), c.end());
  Cnf unique;
  for (Clause& c : cnf)
    if (std::find(unique.begin(), unique.end(), c) == unique.end()) unique.push_back(c);
  return unique;
}

AccMarks clause_marks(const Cnf& cnf, AccMarks original) {
  AccMarks m = 0;
  for (std::size_t k = 0; k < cnf.size(); ++k) {
    for (const AccLit& l : cnf[k]) {
      bool in = (original >> l.set) & 1;
      if (in != l.complemented) {
        m |= AccMarks{1} << k;
        break;
      }
    }
  }
  return m;
}

bool is_plain_inf_conjunction(const Cnf& cnf, std::size_t k) {
  if (cnf.size() != k) return false;
  for (std::size_t i = 0; i < k; ++i)
    if (cnf[i].size() != 1 || cnf[i][0].set != i || cnf[i][0].complemented) return false;
  return true;
}

}  // namespace ltlc::automata::hoa_detail
