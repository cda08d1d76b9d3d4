#include "automata/simplify.h"

#include <algorithm>
#include <deque>
#include <map>
#include <tuple>

#include "automata/emptiness.h"
#include "automata/scc.h"

namespace ltlc::automata {

namespace {

Automaton empty_like(const Automaton& aut) {
  Automaton res(aut.dict());
  for (std::size_t ap : aut.aps()) res.add_ap(ap);
  res.name = aut.name;
  res.prefer_state_acc = aut.prefer_state_acc;
  res.new_state();
  res.set_initial(0);
  if (!aut.state_names.empty() && !aut.initial_states().empty())
    res.state_names.push_back(aut.state_names[aut.initial()]);
  return res;
}

// The out-edges of `s` with destinations replaced by their classes and
// parallel edges (same class, same marks) merged, in first-occurrence order.
using ClassEdges = std::vector<std::tuple<StateId, AccMarks, bdd>>;
ClassEdges class_edges(const Automaton& aut, StateId s, const std::vector<std::size_t>& cls) {
  ClassEdges merged;
  for (EdgeId e : aut.out(s)) {
    const Edge& ed = aut.edge(e);
    if (ed.cond == bddfalse) continue;
    StateId d = static_cast<StateId>(cls[ed.dst]);
    auto it = std::find_if(merged.begin(), merged.end(), [&](const auto& t) {
      return std::get<0>(t) == d && std::get<1>(t) == ed.acc;
    });
    if (it == merged.end())
      merged.emplace_back(d, ed.acc, ed.cond);
    else
      std::get<2>(*it) |= ed.cond;
  }
  return merged;
}

// A quotient of `aut` without edges or initial states: one state per class,
// named after its representative rep[c].
Automaton quotient_frame(const Automaton& aut, const std::vector<StateId>& rep) {
  Automaton res(aut.dict());
  for (std::size_t ap : aut.aps()) res.add_ap(ap);
  res.set_num_acc_sets(aut.num_acc_sets());
  res.prefer_state_acc = aut.prefer_state_acc;
  res.name = aut.name;
  res.new_states(rep.size());
  if (!aut.state_names.empty())
    for (StateId r : rep) res.state_names.push_back(aut.state_names[r]);
  return res;
}

}  // namespace

// Note [acceptance-set reduction]:
// After pruning, every remaining SCC with a cycle is either accepting (its
// internal edges cover all sets) or rejecting.  Marks only matter on
// internal edges of accepting SCCs: clearing them elsewhere cannot create an
// accepting cycle (a rejecting SCC stays missing every set) nor destroy one.
// A set i present on every internal edge of every accepting SCC is satisfied
// by every cycle there, so it can be dropped, unless it is the last set and
// a rejecting SCC with a cycle exists (with 0 sets every cycle accepts).  A
// set equal to an earlier kept one on all those edges is redundant.
Automaton prune(const Automaton& aut, bool reduce_marks) {
  if (aut.initial_states().empty()) return aut;
  const SccInfo info(aut);
  std::vector<StateId> reach = reachable_states(aut);
  std::vector<bool> reachable(aut.num_states(), false);
  for (StateId s : reach) reachable[s] = true;
  // Backward reachability from accepting SCCs.
  std::vector<std::vector<StateId>> preds(aut.num_states());
  for (const Edge& e : aut.edges())
    if (e.cond != bddfalse) preds[e.dst].push_back(e.src);
  std::vector<bool> useful(aut.num_states(), false);
  std::deque<StateId> queue;
  for (StateId s : reach)
    if (info.accepting(info.of(s))) {
      useful[s] = true;
      queue.push_back(s);
    }
  while (!queue.empty()) {
    StateId s = queue.front();
    queue.pop_front();
    for (StateId p : preds[s])
      if (!useful[p] && reachable[p]) {
        useful[p] = true;
        queue.push_back(p);
      }
  }
  bool any = false;
  for (StateId i : aut.initial_states()) any = any || useful[i];
  if (!any) return empty_like(aut);

  std::vector<StateId> old_of_new;
  Automaton res = restrict_states(aut, useful, &old_of_new);
  if (!reduce_marks) return res;
  // SCCs are unchanged by the restriction (an SCC is useful as a whole).
  auto comp_of = [&](StateId s) { return info.of(old_of_new[s]); };
  bool rejecting_cycle = false;
  std::vector<bool> seen_comp(info.count(), false);
  for (StateId s = 0; s < res.num_states(); ++s) {
    std::size_t c = comp_of(s);
    if (!seen_comp[c]) {
      seen_comp[c] = true;
      if (info.has_cycle(c) && !info.accepting(c)) rejecting_cycle = true;
    }
  }
  auto internal_accepting = [&](const Edge& e) {
    return comp_of(e.src) == comp_of(e.dst) && info.accepting(comp_of(e.src));
  };
  for (EdgeId id = 0; id < res.num_edges(); ++id) {
    Edge& e = res.edge(id);
    if (!internal_accepting(e)) e.acc = 0;
  }
  const unsigned n = aut.num_acc_sets();
  std::vector<unsigned> kept;
  for (unsigned i = 0; i < n; ++i) {
    bool everywhere = true;
    for (const Edge& e : res.edges())
      if (internal_accepting(e) && !(e.acc >> i & 1u)) everywhere = false;
    if (everywhere) continue;
    bool duplicate = false;
    for (unsigned j : kept) {
      bool same = true;
      for (const Edge& e : res.edges())
        if (internal_accepting(e) && ((e.acc >> i & 1u) != (e.acc >> j & 1u))) same = false;
      if (same) duplicate = true;
    }
    if (!duplicate) kept.push_back(i);
  }
  if (kept.empty() && rejecting_cycle) {
    // One set, on every internal edge of the accepting SCCs.
    for (EdgeId id = 0; id < res.num_edges(); ++id) {
      Edge& e = res.edge(id);
      e.acc = internal_accepting(e) ? 1u : 0u;
    }
    res.set_num_acc_sets(1);
    return res;
  }
  for (EdgeId id = 0; id < res.num_edges(); ++id) {
    Edge& e = res.edge(id);
    AccMarks m = 0;
    for (unsigned k = 0; k < kept.size(); ++k)
      if (e.acc >> kept[k] & 1u) m |= AccMarks{1} << k;
    e.acc = m;
  }
  res.set_num_acc_sets(static_cast<unsigned>(kept.size()));
  return res;
}

Automaton merge_parallel_edges(const Automaton& aut) {
  Automaton res(aut.dict());
  for (std::size_t ap : aut.aps()) res.add_ap(ap);
  res.set_num_acc_sets(aut.num_acc_sets());
  res.prefer_state_acc = aut.prefer_state_acc;
  res.name = aut.name;
  res.state_names = aut.state_names;
  res.new_states(aut.num_states());
  for (StateId s : aut.initial_states()) res.add_initial(s);
  for (StateId s = 0; s < aut.num_states(); ++s) {
    std::vector<std::tuple<StateId, AccMarks, bdd>> merged;
    for (EdgeId e : aut.out(s)) {
      const Edge& ed = aut.edge(e);
      if (ed.cond == bddfalse) continue;
      auto it = std::find_if(merged.begin(), merged.end(), [&](const auto& t) {
        return std::get<0>(t) == ed.dst && std::get<1>(t) == ed.acc;
      });
      if (it == merged.end())
        merged.emplace_back(ed.dst, ed.acc, ed.cond);
      else
        std::get<2>(*it) |= ed.cond;
    }
    for (auto& [d, m, g] : merged) res.new_edge(s, d, g, m);
  }
  return res;
}

// Note [bisimulation]:
// Signature-based partition refinement (as in Spot's "simulation" module,
// restricted to bisimulation): the signature of s is its current class and,
// for each (class of destination, marks), the OR of the guards of its edges
// with that destination class and marks.  States with equal signatures stay
// together; iterate until the number of classes is stable.  Guards are
// compared by BDD identity (canonical), and classes are numbered by first
// occurrence in state order, so the result is deterministic.
Automaton merge_bisimilar(const Automaton& aut) {
  const std::size_t n = aut.num_states();
  if (n == 0) return aut;
  std::vector<std::size_t> cls(n, 0);
  std::size_t num_classes = 1;
  using Sig = std::vector<std::tuple<std::size_t, AccMarks, int>>;
  std::vector<std::vector<std::tuple<std::size_t, AccMarks, bdd>>> edges_of(n);
  for (;;) {
    std::map<std::pair<std::size_t, Sig>, std::size_t> index;
    std::vector<std::size_t> next(n);
    for (StateId s = 0; s < n; ++s) {
      auto& m = edges_of[s];
      m.clear();
      for (EdgeId e : aut.out(s)) {
        const Edge& ed = aut.edge(e);
        if (ed.cond == bddfalse) continue;
        std::size_t c = cls[ed.dst];
        auto it = std::find_if(m.begin(), m.end(), [&](const auto& t) {
          return std::get<0>(t) == c && std::get<1>(t) == ed.acc;
        });
        if (it == m.end())
          m.emplace_back(c, ed.acc, ed.cond);
        else
          std::get<2>(*it) |= ed.cond;
      }
      std::sort(m.begin(), m.end(), [](const auto& a, const auto& b) {
        return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
      });
      Sig sig;
      for (auto& [c, acc, g] : m) sig.emplace_back(c, acc, g.id());
      auto [it, fresh] = index.emplace(std::make_pair(cls[s], std::move(sig)), index.size());
      next[s] = it->second;
    }
    std::size_t count = index.size();
    // Renumber by first occurrence for determinism.
    std::vector<std::size_t> renum(count, ~std::size_t{0});
    std::size_t k = 0;
    for (StateId s = 0; s < n; ++s) {
      if (renum[next[s]] == ~std::size_t{0}) renum[next[s]] = k++;
      next[s] = renum[next[s]];
    }
    cls = std::move(next);
    if (count == num_classes) break;
    num_classes = count;
  }
  if (num_classes == n) return aut;
  std::vector<StateId> rep(num_classes, ~StateId{0});
  for (StateId s = 0; s < n; ++s)
    if (rep[cls[s]] == ~StateId{0}) rep[cls[s]] = s;
  Automaton res = quotient_frame(aut, rep);
  for (StateId s : aut.initial_states()) res.add_initial(static_cast<StateId>(cls[s]));
  // Edges of each class from its representative, in its out() order.
  for (std::size_t c = 0; c < num_classes; ++c)
    for (auto& [d, m, g] : class_edges(aut, rep[c], cls))
      res.new_edge(static_cast<StateId>(c), d, g, m);
  return res;
}

namespace {
// Budget of reduce_direct_simulation, in guard operations (about 1-2 s).
constexpr double kSimulationWork = 2e8;
}  // namespace

// Note [direct simulation]:
// The greatest direct simulation is computed as a greatest fixpoint on
// pairs of states, starting from the pairs (s, t) where t enables every
// letter s does, and removing (s, t) while some edge s -(g, m)-> s' has a
// letter that no edge t -(g', m')-> t' with m' ⊇ m and (s', t') still in the
// relation covers: the check is g => OR of those g', one BDD implication on
// small guards.  Passes repeat until nothing is removed (the relation only
// shrinks, so this terminates after at most n² removals).  Mutually
// simulating states form the classes of the quotient.
Automaton reduce_direct_simulation(const Automaton& aut, std::size_t max_states) {
  const std::size_t n = aut.num_states();
  if (n <= 1 || n > max_states) return aut;
  // One pass over all pairs costs about (number of edges)² guard operations.
  const double edges = static_cast<double>(aut.num_edges());
  if (edges * edges > kSimulationWork) return aut;
  std::vector<bdd> enabled(n, bddfalse);
  for (const Edge& e : aut.edges()) enabled[e.src] |= e.cond;
  std::vector<std::vector<char>> sim(n, std::vector<char>(n, 0));  // sim[s][t]: t simulates s
  for (StateId s = 0; s < n; ++s)
    for (StateId t = 0; t < n; ++t)
      sim[s][t] = enabled[s] == enabled[t] || bdd_imp(enabled[s], enabled[t]) == bddtrue;
  auto covered = [&](StateId s, StateId t) {
    for (EdgeId e : aut.out(s)) {
      const Edge& es = aut.edge(e);
      if (es.cond == bddfalse) continue;
      bdd cover = bddfalse;
      for (EdgeId f : aut.out(t)) {
        const Edge& et = aut.edge(f);
        if ((es.acc & ~et.acc) == 0 && sim[es.dst][et.dst]) {
          cover |= et.cond;
          if (cover == bddtrue) break;
        }
      }
      if (bdd_imp(es.cond, cover) != bddtrue) return false;
    }
    return true;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (StateId s = 0; s < n; ++s)
      for (StateId t = 0; t < n; ++t)
        if (s != t && sim[s][t] && !covered(s, t)) {
          sim[s][t] = 0;
          changed = true;
        }
  }
  // Classes: mutually simulating states, numbered by first state.
  std::vector<std::size_t> cls(n, ~std::size_t{0});
  std::size_t k = 0;
  for (StateId s = 0; s < n; ++s) {
    if (cls[s] != ~std::size_t{0}) continue;
    cls[s] = k;
    for (StateId t = s + 1; t < n; ++t)
      if (cls[t] == ~std::size_t{0} && sim[s][t] && sim[t][s]) cls[t] = k;
    ++k;
  }
  std::vector<StateId> rep(k, ~StateId{0});
  for (StateId s = 0; s < n; ++s)
    if (rep[cls[s]] == ~StateId{0}) rep[cls[s]] = s;
  std::vector<std::vector<char>> above(k, std::vector<char>(k, 0));  // j simulates i
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) above[i][j] = sim[rep[i]][rep[j]];
  bool pruned_any = false;
  std::vector<ClassEdges> out(k);
  for (std::size_t c = 0; c < k; ++c) {
    ClassEdges& m = out[c];
    m = class_edges(aut, rep[c], cls);
    // Little brothers: (d1, m1) is dominated by (d2, m2) when d2 simulates
    // d1 and m2 ⊇ m1 (a strict partial order on distinct pairs, since the
    // class order is antisymmetric), so every letter keeps its maximal edges.
    std::vector<bdd> keep(m.size());
    for (std::size_t a = 0; a < m.size(); ++a) {
      auto& [d1, m1, g1] = m[a];
      bdd dominated = bddfalse;
      for (std::size_t b = 0; b < m.size(); ++b) {
        if (a == b) continue;
        auto& [d2, m2, g2] = m[b];
        if (above[d1][d2] && (m1 & ~m2) == 0) dominated |= g2;
      }
      keep[a] = g1 & !dominated;
      if (keep[a] != g1) pruned_any = true;
    }
    for (std::size_t a = 0; a < m.size(); ++a) std::get<2>(m[a]) = keep[a];
  }
  if (k == n && !pruned_any) return aut;
  Automaton res = quotient_frame(aut, rep);
  // Initial classes, without those simulated by another initial class.
  std::vector<StateId> init;
  for (StateId s : aut.initial_states()) {
    StateId c = static_cast<StateId>(cls[s]);
    if (std::find(init.begin(), init.end(), c) == init.end()) init.push_back(c);
  }
  for (StateId c : init) {
    bool dominated =
        std::any_of(init.begin(), init.end(), [&](StateId o) { return o != c && above[c][o]; });
    if (!dominated) res.add_initial(c);
  }
  for (std::size_t c = 0; c < k; ++c)
    for (auto& [d, m, g] : out[c])
      if (g != bddfalse) res.new_edge(static_cast<StateId>(c), d, g, m);
  return res;
}

Automaton canonical(const Automaton& aut) {
  Automaton sorted(aut.dict());
  for (std::size_t ap : aut.aps()) sorted.add_ap(ap);
  sorted.set_num_acc_sets(aut.num_acc_sets());
  sorted.prefer_state_acc = aut.prefer_state_acc;
  sorted.name = aut.name;
  sorted.state_names = aut.state_names;
  sorted.new_states(aut.num_states());
  for (StateId s : aut.initial_states()) sorted.add_initial(s);
  for (StateId s = 0; s < aut.num_states(); ++s) {
    struct Key {
      std::string guard;
      AccMarks acc;
      std::string dst_name;
      EdgeId id;
    };
    std::vector<Key> keys;
    for (EdgeId e : aut.out(s)) {
      const Edge& ed = aut.edge(e);
      if (ed.cond == bddfalse) continue;
      keys.push_back({guard_to_string(aut, ed.cond), ed.acc,
                      aut.state_names.empty() ? std::string() : aut.state_names[ed.dst], e});
    }
    std::stable_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
      return std::tie(a.guard, a.acc, a.dst_name) < std::tie(b.guard, b.acc, b.dst_name);
    });
    for (const Key& k : keys) {
      const Edge& ed = aut.edge(k.id);
      sorted.new_edge(s, ed.dst, ed.cond, ed.acc);
    }
  }
  return canonicalize(sorted);
}

// Automata above this size only get the bisimulation quotient.
constexpr std::size_t kSimulationLimit = 4096;

Automaton simplify(const Automaton& aut) {
  Automaton cur = aut;
  for (int round = 0; round < 16; ++round) {
    std::size_t ns = cur.num_states(), ne = cur.num_edges();
    unsigned na = cur.num_acc_sets();
    // Bisimulation first: linear per round, and it shrinks what the
    // quadratic simulation has to compare (which skips automata over its
    // size and work limits).
    cur = merge_parallel_edges(
        reduce_direct_simulation(merge_bisimilar(prune(cur)), kSimulationLimit));
    if (cur.num_states() == ns && cur.num_edges() == ne && cur.num_acc_sets() == na) break;
  }
  return canonical(cur);
}

bool is_weak(const Automaton& aut) {
  const SccInfo info(aut);
  const AccMarks all = aut.all_acc();
  for (std::size_t c = 0; c < info.count(); ++c)
    if (info.accepting(c) && (info.common_marks(c) & all) != all) return false;
  return true;
}

}  // namespace ltlc::automata
