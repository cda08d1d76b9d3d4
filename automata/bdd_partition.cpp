#include "automata/bdd_partition.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "automata/automaton.h"

namespace ltlc::automata::detail {

namespace {

// Note [scratch variables]:
// The symbolic expansion needs BDD variables for "next" obligations and
// "promises", the simulation one per acceptance set and class, and the subset
// construction one per destination state.  They come from one process-wide
// pool of variables that no automaton uses, reused by every call: the library
// is single-threaded and no BDD mentioning them outlives the call (edge guards
// only keep proposition literals).  Reusing the pool keeps the number of
// BuDDy variables bounded however many formulas are translated.  The pool's
// variables come from their own region of the order, below every proposition
// (scratch_var_base()), so that each BDD over letters and scratch
// variables has the same shape whether the scratch variables or the
// propositions were created first.  When a proposition block is placed after
// the pool's variables (Note [proposition block] in automaton.cpp), the pool
// is renewed from the region below that block on entry to the next outermost
// ScratchScope: the computations that take scratch variables (the tableau,
// the simulation, the subset construction) each run inside one.
struct Pool {
  std::vector<int> vars;
  std::vector<char> is_scratch;  // by variable number, every pool variable ever taken
  bool retired = false;          // vars to be renewed (retire_scratch_pool)
  int depth = 0;                 // ScratchScope nesting
};

Pool& pool() {
  static Pool p;
  return p;
}

thread_local std::size_t current_edge_budget = static_cast<std::size_t>(-1);

}  // namespace

std::size_t edge_budget() { return current_edge_budget; }

EdgeBudgetScope::EdgeBudgetScope(std::size_t max_edges) : previous_(current_edge_budget) {
  current_edge_budget = max_edges;
}

EdgeBudgetScope::~EdgeBudgetScope() { current_edge_budget = previous_; }

void retire_scratch_pool() { pool().retired = true; }

ScratchScope::ScratchScope() {
  Pool& p = pool();
  if (p.depth++ == 0 && p.retired) {
    p.vars.clear();
    p.retired = false;
  }
}

ScratchScope::~ScratchScope() { --pool().depth; }

int scratch_var(std::size_t k) {
  Pool& p = pool();
  while (p.vars.size() <= k) {
    const int v = allocate_low_var();
    if (p.is_scratch.size() <= static_cast<std::size_t>(v)) p.is_scratch.resize(v + 1, 0);
    p.is_scratch[v] = 1;
    p.vars.push_back(v);
  }
  return p.vars[k];
}

bool is_scratch_var(int v) {
  const Pool& p = pool();
  return v >= 0 && static_cast<std::size_t>(v) < p.is_scratch.size() && p.is_scratch[v] != 0;
}

std::vector<int> support_vars(const bdd& f) {
  // On BuDDy's node numbers, without bdd handles: f keeps every node below it alive, and
  // nothing here creates nodes.  (With a hash set and a handle per node this was 2 % of a
  // batch of random formulas, most of it for the subset construction's small cofactors.)
  // (Seen nodes in a vector while there are few, as for those cofactors.)
  std::vector<int> vars;
  std::vector<BDD> seen;
  std::unordered_set<BDD> seen_many;
  std::vector<BDD> stack{f.id()};
  while (!stack.empty()) {
    const BDD n = stack.back();
    stack.pop_back();
    if (n == bddtrue.id() || n == bddfalse.id()) continue;
    if (seen.size() < 64) {
      if (std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
      seen.push_back(n);
      if (seen.size() == 64) seen_many.insert(seen.begin(), seen.end());
    } else if (!seen_many.insert(n).second) {
      continue;
    }
    vars.push_back(bdd_var(n));
    stack.push_back(bdd_low(n));
    stack.push_back(bdd_high(n));
  }
  std::sort(vars.begin(), vars.end());
  vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
  return vars;
}

// Note [letter classes]:
// Computed bottom-up on the BDD, memoised per node, independently of the
// variable order: at a letter-variable node the classes of both children are
// taken with the literal added; at a scratch node x the classes of the two
// children are intersected pairwise, with cofactor ite(x, c1, c0).  Classes
// with the same cofactor are merged, so the work is bounded by the number of
// distinct cofactors rather than by the number of letters.
const LetterPartition::Classes& LetterPartition::classes(const bdd& e) {
  auto it = memo_.find(e.id());
  if (it != memo_.end()) return it->second.second;
  Classes res(&arena_);
  auto add = [&res](const bdd& g, const bdd& c) {
    if (g == bddfalse) return;
    auto same = std::find_if(res.begin(), res.end(), [&](const auto& p) { return p.second == c; });
    if (same == res.end()) {
      res.emplace_back(g, c);
      // One class is one edge of the state (Note [edge budget] in translate.cpp):
      // 200 eventualities give 2^200 classes.
      check_edge_budget(res.size());
    } else {
      same->first |= g;
    }
  };
  if (e == bddtrue || e == bddfalse) {
    res.emplace_back(bddtrue, e);
  } else if (const int top = bdd_var(e); top >= proposition_var_end() && is_scratch_var(top)) {
    // Below the propositions, every variable is a scratch variable (Note [proposition
    // block] in automaton.cpp): one class, the node itself, which the recursion below
    // would rebuild node by node (a bdd_ite and a memo entry per node of the
    // cofactor).
    res.emplace_back(bddtrue, e);
  } else {
    int v = bdd_var(e);
    // References into memo_ (node-based: its elements never move).
    const Classes& hi = classes(bdd_high(e));
    const Classes& lo = classes(bdd_low(e));
    if (!is_scratch_var(v)) {
      bdd pos = bdd_ithvar(v), neg = bdd_nithvar(v);
      // The classes of each child have pairwise different cofactors, so a class of `lo`
      // can only join one of `hi`: those are looked up by cofactor (the linear search of
      // `add` made a node with k classes on each side cost k² comparisons).
      // (A hash index only for many classes: most nodes have a few.)
      res.reserve(hi.size() + lo.size());
      std::unordered_map<int, std::size_t> of_cofactor;
      const bool indexed = hi.size() > 8;
      for (auto& [g, c] : hi) {
        if (indexed) of_cofactor.emplace(c.id(), res.size());
        res.emplace_back(pos & g, c);
        check_edge_budget(res.size());  // (as in `add`)
      }
      const std::size_t from_hi = res.size();
      for (auto& [g, c] : lo) {
        std::size_t same = from_hi;
        if (indexed) {
          if (auto hit = of_cofactor.find(c.id()); hit != of_cofactor.end()) same = hit->second;
        } else {
          for (std::size_t i = 0; i < from_hi; ++i)
            if (res[i].second == c) {
              same = i;
              break;
            }
        }
        if (same == from_hi) {
          res.emplace_back(neg & g, c);
          check_edge_budget(res.size());
        } else {
          res[same].first |= neg & g;
        }
      }
    } else {
      bdd x = bdd_ithvar(v);
      for (auto& [g1, c1] : hi)
        for (auto& [g0, c0] : lo) {
          bdd g = g1 & g0;
          if (g != bddfalse) add(g, bdd_ite(x, c1, c0));
        }
    }
  }
  auto [pos, fresh] = memo_.emplace(e.id(), std::make_pair(e, std::move(res)));
  (void)fresh;
  return pos->second.second;
}

}  // namespace ltlc::automata::detail
