#include "automata/emptiness.h"

#include <algorithm>
#include <deque>
#include <map>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "automata/paths.h"
#include "automata/scc.h"
#include "frontend/diagnostic.h"

namespace ltlc::automata {

// ---------------------------------------------------------------------------
// SCCs (automata/scc.h)

std::size_t strongly_connected_components(const Automaton& aut, std::vector<std::size_t>& comp) {
  SccInfo info(aut);
  comp = info.components();
  return info.count();
}

// ---------------------------------------------------------------------------
// Product

Automaton product(const Automaton& a, const Automaton& b) {
  if (a.dict() != b.dict()) throw InvalidArgument("product: automata use different PropDicts");
  if (a.num_acc_sets() + b.num_acc_sets() > kMaxAccSets)
    throw InvalidArgument("product: more than " + std::to_string(kMaxAccSets) + " acceptance sets");
  Automaton res(a.dict());
  for (std::size_t ap : a.aps()) res.add_ap(ap);
  for (std::size_t ap : b.aps()) res.add_ap(ap);
  const unsigned shift = a.num_acc_sets();
  res.set_num_acc_sets(a.num_acc_sets() + b.num_acc_sets());
  std::map<std::pair<StateId, StateId>, StateId> index;
  std::deque<std::pair<StateId, StateId>> queue;
  // A pair stands for the conjunction of its states, when both are named.
  const bool named = !a.state_names.empty() && !b.state_names.empty();
  auto paren = [](const std::string& n) {
    return n.find(' ') != std::string::npos ? "(" + n + ")" : n;
  };
  auto get = [&](StateId x, StateId y) {
    auto [it, fresh] = index.emplace(std::make_pair(x, y), 0);
    if (fresh) {
      it->second = res.new_state();
      if (named) {
        const std::string &nx = a.state_names[x], &ny = b.state_names[y];
        res.state_names.push_back(nx == "true"   ? ny
                                  : ny == "true" ? nx
                                                 : paren(nx) + " & " + paren(ny));
      }
      queue.emplace_back(x, y);
    }
    return it->second;
  };
  for (StateId x : a.initial_states())
    for (StateId y : b.initial_states()) res.add_initial(get(x, y));
  while (!queue.empty()) {
    auto [x, y] = queue.front();
    queue.pop_front();
    StateId src = index.at({x, y});
    for (EdgeId ea : a.out(x)) {
      const Edge& e1 = a.edge(ea);
      if (e1.cond == bddfalse) continue;
      for (EdgeId eb : b.out(y)) {
        const Edge& e2 = b.edge(eb);
        bdd c = e1.cond & e2.cond;
        if (c == bddfalse) continue;
        StateId dst = get(e1.dst, e2.dst);
        res.new_edge(src, dst, c, e1.acc | (shift >= kMaxAccSets ? 0 : (e2.acc << shift)));
      }
    }
  }
  return res;
}

// ---------------------------------------------------------------------------
// Emptiness

std::optional<AcceptingRun> find_accepting_run(const Automaton& aut) {
  std::vector<StateId> order = reachable_states(aut);
  if (order.empty()) return std::nullopt;
  const SccInfo scc(aut);
  const std::vector<std::size_t>& comp = scc.components();
  const AccMarks all = aut.all_acc();
  // The first reachable state (BFS order) whose SCC is accepting.
  std::optional<StateId> entry;
  for (StateId s : order) {
    if (scc.accepting(scc.of(s))) {
      entry = s;
      break;
    }
  }
  if (!entry) return std::nullopt;
  const std::size_t c = comp[*entry];
  AcceptingRun run;
  // Prefix: shortest path from an initial state to the entry.
  bool found_prefix = false;
  for (StateId i : aut.initial_states()) {
    if (i == *entry) {
      found_prefix = true;
      break;
    }
    auto p = bfs_path(
        aut, i, [](const Edge&) { return true; }, [&](const Edge& e) { return e.dst == *entry; });
    if (p) {
      run.prefix = std::move(*p);
      found_prefix = true;
      break;
    }
  }
  if (!found_prefix) throw InvalidArgument("find_accepting_run: internal error (no prefix)");
  // Cycle: greedily visit an edge of each missing set, then come back.
  auto inside = [&](const Edge& e) { return comp[e.src] == c && comp[e.dst] == c; };
  StateId cur = *entry;
  AccMarks missing = all;
  while (missing) {
    auto p = bfs_path(aut, cur, inside, [&](const Edge& e) { return (e.acc & missing) != 0; });
    if (!p) throw InvalidArgument("find_accepting_run: internal error (mark)");
    for (EdgeId e : *p) missing &= ~aut.edge(e).acc;
    cur = aut.edge(p->back()).dst;
    run.cycle.insert(run.cycle.end(), p->begin(), p->end());
  }
  if (run.cycle.empty() || cur != *entry) {
    StateId target = *entry;
    auto p = bfs_path(aut, cur, inside, [&](const Edge& e) { return e.dst == target; });
    if (!p) throw InvalidArgument("find_accepting_run: internal error (return)");
    run.cycle.insert(run.cycle.end(), p->begin(), p->end());
  }
  return run;
}

bool is_empty(const Automaton& aut) { return !find_accepting_run(aut).has_value(); }

// Note [product emptiness]: the containment oracle of the rewriting and the WDBA
// equivalence check only ask whether a product is empty (2 034 products for the first
// 100 formulas of bench/formulas/random.ltl, 8 % of their batch), and most of the
// oracle's products are not (a containment rarely holds).  So the pairs are explored
// depth first as they are reached, without building the product, by Couvreur's
// check (FM'99): a stack of the roots of the SCCs still open, each with the marks of
// the edges inside it and of the edge into it; an edge back to an open state merges the roots above it, and
// the search stops as soon as a merged root has every set (for 0 sets: any cycle).
// The answer is the language's emptiness, so it is the one is_empty(product(a, b))
// gives (Emptiness.ProductOnTheFlyAgreesWithTheBuiltProduct).
bool is_empty_product(const Automaton& a, const Automaton& b) {
  if (a.dict() != b.dict()) throw InvalidArgument("product: automata use different PropDicts");
  if (a.num_acc_sets() + b.num_acc_sets() > kMaxAccSets)
    throw InvalidArgument("product: more than " + std::to_string(kMaxAccSets) + " acceptance sets");
  const unsigned shift = a.num_acc_sets();
  const unsigned total = a.num_acc_sets() + b.num_acc_sets();
  const AccMarks all = total >= kMaxAccSets ? ~AccMarks{0} : ((AccMarks{1} << total) - 1);
  const std::size_t nb = b.num_states();
  // Pair (x, y) -> its DFS number + 1 (0: not seen), or kDead once its SCC is closed.
  constexpr std::uint32_t kDead = ~std::uint32_t{0};
  const std::size_t pairs = a.num_states() * nb;
  const bool flat = pairs <= (std::size_t{1} << 22);
  std::vector<std::uint32_t> flat_number(flat ? pairs : 0, 0);
  std::unordered_map<std::uint64_t, std::uint32_t> hashed_number;
  auto number = [&](StateId x, StateId y) -> std::uint32_t& {
    const std::uint64_t key = static_cast<std::uint64_t>(x) * nb + y;
    return flat ? flat_number[key] : hashed_number[key];
  };
  struct Frame {
    StateId x, y;
    std::uint32_t ia, ib;  // next pair of edges: a.out(x)[ia], b.out(y)[ib]
  };
  struct Root {
    std::uint32_t dfs;  // DFS number of the root
    AccMarks marks;     // of the edges inside its SCC
    AccMarks in;        // of the edge into the root (inside the SCC once it is merged)
  };
  std::vector<Frame> frames;
  std::vector<Root> roots;
  std::vector<std::pair<StateId, StateId>> live;  // the open states, in DFS order
  std::uint32_t counter = 0;
  // Enters (x, y), reached by an edge with `marks` (none for an initial pair).
  auto enter = [&](StateId x, StateId y, AccMarks marks) {
    number(x, y) = ++counter;
    frames.push_back({x, y, 0, 0});
    roots.push_back({counter, 0, marks});
    live.emplace_back(x, y);
  };
  for (StateId ix : a.initial_states())
    for (StateId iy : b.initial_states()) {
      if (number(ix, iy) != 0) continue;
      enter(ix, iy, 0);
      while (!frames.empty()) {
        Frame& f = frames.back();
        const auto out_a = a.out(f.x);
        const auto out_b = b.out(f.y);
        bool moved = false;
        while (f.ia < out_a.size()) {
          const Edge& e1 = a.edge(out_a[f.ia]);
          if (e1.cond == bddfalse || f.ib >= out_b.size()) {
            ++f.ia;
            f.ib = 0;
            continue;
          }
          const Edge& e2 = b.edge(out_b[f.ib++]);
          if ((e1.cond & e2.cond) == bddfalse) continue;
          const AccMarks m = e1.acc | (shift >= kMaxAccSets ? 0 : (e2.acc << shift));
          const std::uint32_t n = number(e1.dst, e2.dst);
          if (n == 0) {
            enter(e1.dst, e2.dst, m);  // (invalidates f)
            moved = true;
            break;
          }
          if (n == kDead) continue;
          // An edge back into an open SCC: everything from its root on is one SCC.
          AccMarks merged = m;
          while (roots.back().dfs > n) {
            merged |= roots.back().marks | roots.back().in;
            roots.pop_back();
          }
          roots.back().marks |= merged;
          if ((roots.back().marks & all) == all) return false;
        }
        if (moved) continue;
        // (x, y) is done; if it is the root of its SCC, the SCC closes (not accepting).
        const Frame done = frames.back();
        frames.pop_back();
        if (roots.back().dfs == number(done.x, done.y)) {
          roots.pop_back();
          while (true) {
            const auto [lx, ly] = live.back();
            live.pop_back();
            std::uint32_t& ln = number(lx, ly);
            const bool last = lx == done.x && ly == done.y;
            ln = kDead;
            if (last) break;
          }
        }
      }
    }
  return true;
}

bool included_given_complement(const Automaton& a, const Automaton& not_b) {
  return is_empty_product(a, not_b);
}

// ---------------------------------------------------------------------------
// Lasso words

Automaton lasso_automaton(const ltl::Lasso& word, const std::shared_ptr<PropDict>& dict,
                          const std::vector<std::size_t>& also) {
  if (word.cycle.empty()) throw InvalidArgument("lasso_automaton: empty cycle");
  Automaton res(dict);
  std::vector<std::size_t> idx;
  for (const std::string& n : word.aps) idx.push_back(dict->intern(n));
  for (std::size_t i : idx) res.add_ap(i);
  std::vector<std::size_t> extra;
  for (std::size_t i : also)
    if (std::find(idx.begin(), idx.end(), i) == idx.end()) {
      extra.push_back(i);
      res.add_ap(i);
    }
  const std::size_t n = word.size();
  res.new_states(n);
  res.set_initial(0);
  for (std::size_t k = 0; k < n; ++k) {
    const ltl::Valuation& v = word.at(k);
    if (v.size() != idx.size()) throw InvalidArgument("lasso_automaton: bad valuation size");
    bdd letter = bddtrue;
    for (std::size_t j = 0; j < idx.size(); ++j) {
      bdd lit = dict->literal(idx[j]);
      letter &= v[j] ? lit : !lit;
    }
    for (std::size_t j : extra) letter &= !dict->literal(j);
    res.new_edge(static_cast<StateId>(k), static_cast<StateId>(word.next(k)), letter);
  }
  return res;
}

bool accepts_lasso(const Automaton& aut, const ltl::Lasso& word) {
  // Propositions unknown to the automaton's dictionary cannot occur in its
  // guards: leave them out rather than registering them in the dictionary.
  ltl::Lasso known;
  std::vector<std::size_t> cols;
  for (std::size_t j = 0; j < word.aps.size(); ++j)
    if (aut.props().find(word.aps[j])) {
      known.aps.push_back(word.aps[j]);
      cols.push_back(j);
    }
  auto project = [&](const std::vector<ltl::Valuation>& part) {
    std::vector<ltl::Valuation> res;
    for (const ltl::Valuation& v : part) {
      if (v.size() != word.aps.size()) throw InvalidArgument("accepts_lasso: bad valuation size");
      ltl::Valuation p;
      for (std::size_t j : cols) p.push_back(v[j]);
      res.push_back(std::move(p));
    }
    return res;
  };
  known.prefix = project(word.prefix);
  known.cycle = project(word.cycle);
  Automaton w = lasso_automaton(known, aut.dict(), aut.aps());
  return !is_empty(product(w, aut));
}

}  // namespace ltlc::automata
