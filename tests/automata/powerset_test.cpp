// powerset() (automata/determinize.h) against the subset construction letter by letter:
// on random automata over two propositions, every subset state's successor on each of
// the four letters must be the set of the successors of its states on that letter, and
// the states must be exactly the reachable non-empty subsets (one letter partition serves
// all subsets, and a class's destinations are read off its cofactor's chain of nodes).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "automata/automaton.h"
#include "automata/determinize.h"

namespace ltlc::automata {
namespace {

TEST(Powerset, SuccessorsAreTheSubsetsLetterByLetter) {
  auto d = std::make_shared<PropDict>();
  const bdd a = d->literal(d->intern("a")), b = d->literal(d->intern("b"));
  const bdd guards[] = {bddtrue, a, !a, b, !b, a & b, a & !b, (!a) | b, bddfalse};
  const bdd letters[] = {a & b, a & !b, (!a) & b, (!a) & !b};
  std::mt19937 rng(4096);
  for (int round = 0; round < 500; ++round) {
    Automaton aut(d);
    aut.add_ap("a");
    aut.add_ap("b");
    const std::size_t n = 1 + rng() % 7;
    aut.new_states(n);
    aut.set_initial(0);
    if (rng() % 3 == 0) aut.add_initial(static_cast<StateId>(rng() % n));
    const std::size_t m = rng() % (3 * n + 2);
    for (std::size_t i = 0; i < m; ++i)
      aut.new_edge(static_cast<StateId>(rng() % n), static_cast<StateId>(rng() % n),
                   guards[rng() % 9]);
    std::vector<std::vector<StateId>> subsets;
    auto p = powerset(aut, 1000, &subsets);
    ASSERT_TRUE(p.has_value());
    ASSERT_EQ(subsets.size(), p->num_states());
    std::set<std::vector<StateId>> distinct(subsets.begin(), subsets.end());
    EXPECT_EQ(distinct.size(), subsets.size()) << "round " << round;
    std::set<std::vector<StateId>> reached{subsets[p->initial()]};
    for (StateId s = 0; s < p->num_states(); ++s) {
      for (const bdd& letter : letters) {
        std::vector<StateId> expected;
        for (StateId q : subsets[s])
          for (EdgeId e : aut.out(q))
            if ((aut.edge(e).cond & letter) != bddfalse) expected.push_back(aut.edge(e).dst);
        std::sort(expected.begin(), expected.end());
        expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
        std::vector<StateId> got;
        for (EdgeId e : p->out(s))
          if ((p->edge(e).cond & letter) != bddfalse) {
            EXPECT_TRUE(got.empty()) << "round " << round << ": not deterministic";
            got = subsets[p->edge(e).dst];
          }
        EXPECT_EQ(got, expected) << "round " << round << ", state " << s;
        if (!expected.empty()) reached.insert(expected);
      }
    }
    EXPECT_EQ(reached, distinct) << "round " << round;
  }
}

}  // namespace
}  // namespace ltlc::automata
