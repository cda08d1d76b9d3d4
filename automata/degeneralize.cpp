#include "automata/degeneralize.h"

#include <deque>
#include <map>

#include "automata/scc.h"
#include "automata/simplify.h"
#include "frontend/cancel.h"

namespace ltlc::automata {

Automaton degeneralize(const Automaton& aut) {
  const unsigned n = aut.num_acc_sets();
  Automaton res(aut.dict());
  for (std::size_t ap : aut.aps()) res.add_ap(ap);
  res.name = aut.name;
  res.set_num_acc_sets(1);
  res.prefer_state_acc = true;
  if (n == 1 && aut.is_state_based()) {
    // Already a state-based Büchi automaton (e.g. a WDBA): only pruned.
    Automaton r = prune(aut, false);
    r.prefer_state_acc = true;
    return r;
  }
  if (n == 0) {
    res.new_states(aut.num_states());
    res.state_names = aut.state_names;
    for (StateId s : aut.initial_states()) res.add_initial(s);
    for (const Edge& e : aut.edges())
      if (e.cond != bddfalse) res.new_edge(e.src, e.dst, e.cond, 1);
    Automaton r = prune(res, false);
    r.set_num_acc_sets(1);
    r.prefer_state_acc = true;
    return r;
  }
  // Note [degeneralization levels]: an accepting run eventually stays in one
  // SCC, so the level with which an SCC is entered does not matter for the
  // language; the marks of edges between SCCs are don't-cares.  Reading them
  // as "all sets" enters every SCC in the accepting copy, which saves the
  // copies the plain construction makes of states entered at level 0 whose
  // loops carry every set (F p: 2 states instead of 3; F G p1 | ... | F G pn:
  // n + 1 instead of 2n + 1).
  // Entering a non-accepting SCC, no set is read (level 0: no accepting copy
  // of a state that no accepting run stays in).
  const SccInfo scc(aut);
  const AccMarks all = aut.all_acc();
  std::map<std::pair<StateId, unsigned>, StateId> index;
  std::deque<std::pair<StateId, unsigned>> queue;
  auto get = [&](StateId q, unsigned level) {
    auto [it, fresh] = index.emplace(std::make_pair(q, level), 0);
    if (fresh) {
      it->second = res.new_state();
      if (!aut.state_names.empty())
        res.state_names.push_back(aut.state_names[q] + " [" + std::to_string(level) + "]");
      queue.emplace_back(q, level);
    }
    return it->second;
  };
  for (StateId s : aut.initial_states()) res.add_initial(get(s, 0));
  while (!queue.empty()) {
    check_cancel();
    auto [q, level] = queue.front();
    queue.pop_front();
    StateId src = index.at({q, level});
    const bool accepting = level == n;
    const unsigned start = accepting ? 0 : level;
    for (EdgeId e : aut.out(q)) {
      const Edge& ed = aut.edge(e);
      if (ed.cond == bddfalse) continue;
      const AccMarks marks = scc.inner(ed)                              ? ed.acc
                             : (scc.marks(scc.of(ed.dst)) & all) == all ? all
                                                                        : AccMarks{0};
      unsigned j = start;
      while (j < n && (marks >> j & 1u)) ++j;
      res.new_edge(src, get(ed.dst, j), ed.cond, accepting ? 1u : 0u);
    }
  }
  // Copies of one state at different levels are often simulation-equivalent;
  // the reduction only merges states and deletes edges, so the result stays
  // state-based.
  Automaton r = merge_parallel_edges(reduce_direct_simulation(prune(res, false)));
  r.set_num_acc_sets(1);
  r.prefer_state_acc = true;
  return r;
}

}  // namespace ltlc::automata
