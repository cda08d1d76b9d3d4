#include "automata/emptiness.h"

#include <algorithm>
#include <deque>
#include <map>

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
    throw InvalidArgument("product: more than 32 acceptance sets");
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
        res.new_edge(src, dst, c, e1.acc | (shift >= 32 ? 0 : (e2.acc << shift)));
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

bool included_given_complement(const Automaton& a, const Automaton& not_b) {
  return is_empty(product(a, not_b));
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
