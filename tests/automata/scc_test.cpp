// Tests of automata/scc.h.  Second opinion: Boost.Graph's strong_components,
// which SccInfo used before its own Tarjan (Note [Tarjan's order] in
// automata/scc.cpp): the component ids must be the same, not only the partition,
// since pruning, colouring and the emptiness check follow them.
#include "automata/scc.h"

#include <gtest/gtest.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <random>

namespace ltlc::automata {
namespace {

// Boost's numbering of the components of the live edges (guard not false, keep(e)).
std::vector<std::size_t> boost_components(const Automaton& aut, const std::vector<bool>& keep,
                                          std::size_t* count) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph g(aut.num_states());
  for (EdgeId e = 0; e < aut.num_edges(); ++e)
    if (aut.edge(e).cond != bddfalse && keep[e])
      boost::add_edge(aut.edge(e).src, aut.edge(e).dst, g);
  std::vector<std::size_t> comp(aut.num_states(), 0);
  *count = aut.num_states() == 0
               ? 0
               : static_cast<std::size_t>(boost::strong_components(
                     g, boost::make_iterator_property_map(comp.begin(),
                                                          boost::get(boost::vertex_index, g))));
  return comp;
}

TEST(SccInfo, SameComponentsAsBoostGraph) {
  auto d = std::make_shared<PropDict>();
  const bdd a = d->literal(d->intern("a"));
  std::mt19937 rng(20261218);
  for (int round = 0; round < 3000; ++round) {
    Automaton aut(d);
    aut.add_ap("a");
    const std::size_t n = 1 + rng() % 14;
    aut.new_states(n);
    aut.set_initial(0);
    aut.set_num_acc_sets(2);
    // Sparse to dense graphs, with self-loops, parallel edges and false guards.
    const std::size_t m = rng() % (3 * n + 1);
    for (std::size_t i = 0; i < m; ++i) {
      const bdd guards[] = {bddtrue, a, !a, bddfalse};
      aut.new_edge(static_cast<StateId>(rng() % n), static_cast<StateId>(rng() % n),
                   guards[rng() % 4], rng() % 4);
    }
    std::vector<bool> keep(aut.num_edges());
    for (EdgeId e = 0; e < aut.num_edges(); ++e) keep[e] = rng() % 5 != 0;
    const bool filtered = round % 2 == 1;
    if (!filtered) keep.assign(aut.num_edges(), true);
    std::size_t expected_count = 0;
    const std::vector<std::size_t> expected = boost_components(aut, keep, &expected_count);
    const SccInfo scc = filtered ? SccInfo(aut, [&](EdgeId e) { return keep[e]; }) : SccInfo(aut);
    ASSERT_EQ(scc.count(), expected_count) << "round " << round;
    ASSERT_EQ(scc.components(), expected) << "round " << round;
    // The per-component data follow the ids.
    for (std::size_t c = 0; c < scc.count(); ++c) {
      bool cycle = false;
      AccMarks marks = 0;
      for (EdgeId e = 0; e < aut.num_edges(); ++e) {
        const Edge& ed = aut.edge(e);
        if (ed.cond == bddfalse || !keep[e] || expected[ed.src] != c || expected[ed.dst] != c)
          continue;
        cycle = true;
        marks |= ed.acc;
      }
      EXPECT_EQ(scc.has_cycle(c), cycle);
      EXPECT_EQ(scc.marks(c), marks);
      for (std::size_t succ : scc.successors(c)) EXPECT_LT(succ, c);  // reverse topological
    }
  }
}

}  // namespace
}  // namespace ltlc::automata
