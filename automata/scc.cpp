// SCCs with acceptance marks (automata/scc.h), by Tarjan's algorithm.
#include "automata/scc.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace ltlc::automata {

SccInfo::SccInfo(const Automaton& aut) { compute(aut, nullptr); }

SccInfo::SccInfo(const Automaton& aut, const std::function<bool(EdgeId)>& keep) {
  compute(aut, &keep);
}

void SccInfo::compute(const Automaton& aut, const std::function<bool(EdgeId)>* keep) {
  const std::size_t n = aut.num_states();
  all_ = aut.all_acc();
  std::vector<char> is_live(aut.num_edges());
  for (EdgeId e = 0; e < aut.num_edges(); ++e)
    is_live[e] = aut.edge(e).cond != bddfalse && (keep == nullptr || (*keep)(e));
  auto live = [&](EdgeId e) { return is_live[e] != 0; };
  // Note [Tarjan's order]: the components are numbered as Boost.Graph's
  // strong_components numbers them (which this replaces: building its adjacency list
  // was most of the cost, 6 % of a batch of random formulas): a depth-first search
  // from the states in increasing order, each state's live edges in edge-id order,
  // and a component numbered when its root finishes.  Any correct Tarjan with that
  // traversal finishes the roots in the same order, so every id is the same
  // (SccInfo.SameComponentsAsBoostGraph compares them on random graphs).
  // The live edges' targets by source, in edge-id order (a counting sort).
  std::vector<std::uint32_t> start(n + 1, 0);
  std::vector<StateId> target;
  {
    std::size_t live_count = 0;
    for (EdgeId e = 0; e < aut.num_edges(); ++e)
      if (live(e)) {
        ++start[aut.edge(e).src + 1];
        ++live_count;
      }
    for (std::size_t s = 0; s < n; ++s) start[s + 1] += start[s];
    target.resize(live_count);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (EdgeId e = 0; e < aut.num_edges(); ++e)
      if (live(e)) target[fill[aut.edge(e).src]++] = aut.edge(e).dst;
  }
  constexpr std::uint32_t kUnvisited = ~std::uint32_t{0};
  std::vector<std::uint32_t> index(n, kUnvisited), low(n, 0);
  std::vector<char> on_stack(n, 0);
  std::vector<StateId> stack;
  std::vector<std::pair<StateId, std::uint32_t>> frames;  // state, next edge position
  comp_.assign(n, 0);
  std::size_t count = 0;
  std::uint32_t time = 0;
  for (StateId root = 0; root < n; ++root) {
    if (index[root] != kUnvisited) continue;
    index[root] = low[root] = time++;
    stack.push_back(root);
    on_stack[root] = 1;
    frames.emplace_back(root, start[root]);
    while (!frames.empty()) {
      auto& [v, pos] = frames.back();
      if (pos < start[v + 1]) {
        const StateId w = target[pos++];
        if (index[w] == kUnvisited) {
          index[w] = low[w] = time++;
          stack.push_back(w);
          on_stack[w] = 1;
          frames.emplace_back(w, start[w]);  // (invalidates v and pos)
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      const StateId done = v;
      frames.pop_back();
      if (low[done] == index[done]) {
        StateId w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          comp_[w] = count;
        } while (w != done);
        ++count;
      }
      if (!frames.empty()) {
        const StateId parent = frames.back().first;
        low[parent] = std::min(low[parent], low[done]);
      }
    }
  }
  count_ = count;
  has_cycle_.assign(count_, false);
  marks_.assign(count_, 0);
  common_.assign(count_, ~AccMarks{0});
  succ_.assign(count_, {});
  members_.assign(count_, {});
  for (StateId s = 0; s < n; ++s) members_[comp_[s]].push_back(s);
  for (EdgeId e = 0; e < aut.num_edges(); ++e) {
    if (!live(e)) continue;
    const Edge& ed = aut.edge(e);
    const std::size_t c = comp_[ed.src];
    if (c == comp_[ed.dst]) {
      has_cycle_[c] = true;
      marks_[c] |= ed.acc;
      common_[c] &= ed.acc;
    } else {
      succ_[c].push_back(comp_[ed.dst]);
    }
  }
  for (auto& s : succ_) {
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
  }
}

}  // namespace ltlc::automata
