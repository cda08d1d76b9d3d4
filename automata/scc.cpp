// SCCs with acceptance marks (automata/scc.h), through Boost.Graph.
#include "automata/scc.h"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

namespace ltlc::automata {

SccInfo::SccInfo(const Automaton& aut) { compute(aut, nullptr); }

SccInfo::SccInfo(const Automaton& aut, const std::function<bool(EdgeId)>& keep) {
  compute(aut, &keep);
}

void SccInfo::compute(const Automaton& aut, const std::function<bool(EdgeId)>* keep) {
  const std::size_t n = aut.num_states();
  all_ = aut.all_acc();
  auto live = [&](EdgeId e) {
    return aut.edge(e).cond != bddfalse && (keep == nullptr || (*keep)(e));
  };
  // The adaptor: a BGL adjacency list mirroring the live edges in the
  // automaton's edge order, so Tarjan's traversal is deterministic.
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph g(n);
  for (EdgeId e = 0; e < aut.num_edges(); ++e)
    if (live(e)) boost::add_edge(aut.edge(e).src, aut.edge(e).dst, g);
  comp_.assign(n, 0);
  count_ = n == 0 ? 0
                  : static_cast<std::size_t>(boost::strong_components(
                        g, boost::make_iterator_property_map(comp_.begin(),
                                                             boost::get(boost::vertex_index, g))));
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
