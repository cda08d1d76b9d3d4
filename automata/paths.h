#pragma once
// Paths through an automaton's edge graph, shared by the emptiness check's
// accepting runs and the WDBA minimisation's lasso words.

#include <algorithm>
#include <deque>
#include <optional>
#include <vector>

#include "automata/automaton.h"

namespace ltlc::automata {

// Shortest path (BFS, edges in out() order) from `from` to a state satisfying
// `target_edge(e)` on its last edge, restricted to edges with allowed(e).
// Returns the edges of the path (the last edge satisfies target_edge), or
// nullopt.
template <typename Allowed, typename Target>
std::optional<std::vector<EdgeId>> bfs_path(const Automaton& aut, StateId from, Allowed allowed,
                                            Target target_edge) {
  constexpr EdgeId kNone = ~EdgeId{0};
  std::vector<EdgeId> via(aut.num_states(), kNone);
  std::vector<bool> seen(aut.num_states(), false);
  std::deque<StateId> queue{from};
  seen[from] = true;
  while (!queue.empty()) {
    StateId s = queue.front();
    queue.pop_front();
    for (EdgeId e : aut.out(s)) {
      const Edge& ed = aut.edge(e);
      if (ed.cond == bddfalse || !allowed(ed)) continue;
      if (target_edge(ed)) {
        std::vector<EdgeId> path{e};
        for (StateId t = s; t != from;) {
          path.push_back(via[t]);
          t = aut.edge(via[t]).src;
        }
        std::reverse(path.begin(), path.end());
        return path;
      }
      if (!seen[ed.dst]) {
        seen[ed.dst] = true;
        via[ed.dst] = e;
        queue.push_back(ed.dst);
      }
    }
  }
  return std::nullopt;
}

}  // namespace ltlc::automata
