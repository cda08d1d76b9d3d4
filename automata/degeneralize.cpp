#include "automata/degeneralize.h"

#include <deque>
#include <map>

#include "automata/simplify.h"

namespace ltlc::automata {

Automaton degeneralize(const Automaton& aut) {
  const unsigned n = aut.num_acc_sets();
  Automaton res(aut.dict());
  for (std::size_t ap : aut.aps()) res.add_ap(ap);
  res.name = aut.name;
  res.set_num_acc_sets(1);
  res.prefer_state_acc = true;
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
    auto [q, level] = queue.front();
    queue.pop_front();
    StateId src = index.at({q, level});
    const bool accepting = level == n;
    const unsigned start = accepting ? 0 : level;
    for (EdgeId e : aut.out(q)) {
      const Edge& ed = aut.edge(e);
      if (ed.cond == bddfalse) continue;
      unsigned j = start;
      while (j < n && (ed.acc >> j & 1u)) ++j;
      res.new_edge(src, get(ed.dst, j), ed.cond, accepting ? 1u : 0u);
    }
  }
  Automaton r = prune(res, false);
  r.set_num_acc_sets(1);
  r.prefer_state_acc = true;
  return r;
}

}  // namespace ltlc::automata
