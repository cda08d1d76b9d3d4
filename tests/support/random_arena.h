// Random task automata ("arenas") for the synthesis tests and benchmarks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "automata/automaton.h"

namespace ltlc::test {

struct ArenaShape {
  std::uint32_t seed = 1;
  /// The guards come from a pool of random cubes (as translations share guards): the
  /// global predicate, one controller, and a second negated controller on half of them.
  unsigned guard_pool = 256;
  /// One state in `blocking_one_in` loses its observation-free edge (it then blocks under
  /// one observation value), so pruning has work to do; 0: none block.
  unsigned blocking_one_in = 50;
  /// With acceptance, one acceptance set on a quarter of the edges.
  bool acceptance = true;
  /// Prefix of the proposition names, so that several arenas can share one process's
  /// BuDDy variables without sharing propositions.
  std::string tag;
};

/// A random automaton with `n` states, 8 observations, 8 controllers and the global
/// predicate, and three edges per state: two split on one observation, a third one free
/// of observations (unless the state blocks) to the next state in a ring, so every state
/// is reachable. The propositions are interned in a fresh PropDict, so they are created
/// (in BuDDy) when this is called.
inline automata::Automaton random_arena(std::size_t n, const ArenaShape& shape = {}) {
  auto d = std::make_shared<automata::PropDict>();
  automata::Automaton a(d);
  const std::string& tag = shape.tag;
  a.add_ap(d->intern(tag + "g", automata::ApRole::Global));
  std::vector<bdd> obs, ctl;
  for (int i = 0; i < 8; ++i) {
    a.add_ap(d->intern(tag + "o" + std::to_string(i), automata::ApRole::Observation));
    a.add_ap(d->intern(tag + "c" + std::to_string(i), automata::ApRole::Controller));
    obs.push_back(d->literal(tag + "o" + std::to_string(i)));
    ctl.push_back(d->literal(tag + "c" + std::to_string(i)));
  }
  std::mt19937 rng(shape.seed);
  auto r = [&](unsigned m) { return static_cast<unsigned>(rng() % m); };
  std::vector<bdd> pool;
  for (unsigned k = 0; k < shape.guard_pool; ++k) {
    bdd c = d->literal(tag + "g") & ctl[r(8)];
    if (r(2)) c &= !ctl[r(8)];
    pool.push_back(c);
  }
  a.new_states(n);
  a.set_initial(0);
  if (shape.acceptance) a.set_num_acc_sets(1);
  const auto un = static_cast<unsigned>(n);
  auto mark = [&] { return shape.acceptance && r(4) == 0 ? 1u : 0u; };
  for (unsigned s = 0; s < un; ++s) {
    bdd o = obs[r(8)];
    const bool blocking = shape.blocking_one_in != 0 && r(shape.blocking_one_in) == 0;
    // The draws per edge come in the order mark, guard, successor: the order in which
    // GCC evaluated the arguments of the one-line calls these arenas were first made
    // with, so the benchmarks' arenas stay the ones their recorded figures were measured on.
    unsigned m = mark();
    bdd guard = o & pool[r(shape.guard_pool)];
    a.new_edge(s, r(un), guard, m);
    m = mark();
    guard = (!o) & pool[r(shape.guard_pool)];
    a.new_edge(s, r(un), guard, m);
    m = mark();
    guard = blocking ? (o & pool[r(shape.guard_pool)]) : pool[r(shape.guard_pool)];
    a.new_edge(s, (s + 1) % un, guard, m);
  }
  return a;
}

}  // namespace ltlc::test
