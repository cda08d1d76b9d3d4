#include "automata/simplify.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <tuple>
#include <unordered_map>

#include "automata/bdd_partition.h"
#include "automata/emptiness.h"
#include "automata/scc.h"
#include "frontend/cancel.h"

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
  // Note [implied sets in an SCC]: inside one accepting SCC, when every
  // internal edge carrying set j also carries set i (j ≠ i), a cycle there
  // that visits j visits i: set i can go on every internal edge of the SCC
  // without changing which of its cycles accept.  One set at a time, each
  // against the marks as they are then (two sets implying each other must
  // not both go).  The marks become more uniform, so the simulations and the
  // bisimulation compare fewer combinations, and a set present everywhere is
  // dropped below.  (A Dwyer et al. pattern with four sets, G(p0 -> ((p1 ->
  // (!p2 U (!p2 & p3 & X(!p2 U p4)))) U (p2 | G(p1 -> (p3 & X F p4))))).)
  {
    std::vector<std::vector<EdgeId>> inner(info.count());
    for (EdgeId id = 0; id < res.num_edges(); ++id)
      if (internal_accepting(res.edge(id))) inner[comp_of(res.edge(id).src)].push_back(id);
    for (const std::vector<EdgeId>& ids : inner) {
      if (ids.empty()) continue;
      for (unsigned i = 0; i < n; ++i) {
        const AccMarks bi = AccMarks{1} << i;
        bool everywhere = true;
        for (EdgeId id : ids) everywhere = everywhere && (res.edge(id).acc & bi);
        if (everywhere) continue;
        for (unsigned j = 0; j < n; ++j) {
          if (j == i) continue;
          const AccMarks bj = AccMarks{1} << j;
          bool implied = true;
          for (EdgeId id : ids)
            if ((res.edge(id).acc & bj) && !(res.edge(id).acc & bi)) implied = false;
          if (!implied) continue;
          for (EdgeId id : ids) res.edge(id).acc |= bi;
          break;
        }
      }
    }
    // Note [sets renamed per SCC]: a run that accepts stays in one SCC, and
    // inside an accepting SCC a set on every internal edge constrains none of
    // its cycles, nor does a second set on the same edges as a first.  So
    // each accepting SCC keeps only its other sets, renumbered 0, 1, ... in
    // their order, and gets every higher set on all its internal edges: its
    // accepting cycles stay the same (those that visit every set it keeps),
    // and the sets above the largest number of sets one SCC needs are then on
    // every internal edge of every accepting SCC, dropped below.  Spot's
    // acceptance simplification reduces sets in the same spirit; fewer sets
    // let the simulations merge more states (!((p2 U (X p2 -> G p3)) U
    // ((G F G p4 M (p0 M p4)) W G p0)): 4 sets and 31 states before, 2 sets
    // and 26 states after the simulations).
    const AccMarks all_sets = n >= 64 ? ~AccMarks{0} : (AccMarks{1} << n) - 1;
    for (const std::vector<EdgeId>& ids : inner) {
      if (ids.empty()) continue;
      std::vector<unsigned> needed;
      for (unsigned i = 0; i < n; ++i) {
        const AccMarks bi = AccMarks{1} << i;
        bool everywhere = true;
        for (EdgeId id : ids) everywhere = everywhere && (res.edge(id).acc & bi);
        if (everywhere) continue;
        bool duplicate = false;
        for (unsigned j : needed) {
          const AccMarks bj = AccMarks{1} << j;
          bool same = true;
          for (EdgeId id : ids)
            if (((res.edge(id).acc & bi) != 0) != ((res.edge(id).acc & bj) != 0)) same = false;
          if (same) duplicate = true;
        }
        if (!duplicate) needed.push_back(i);
      }
      for (EdgeId id : ids) {
        Edge& e = res.edge(id);
        const AccMarks low =
            needed.size() >= 64 ? ~AccMarks{0} : (AccMarks{1} << needed.size()) - 1;
        AccMarks m = all_sets & ~low;
        for (std::size_t k = 0; k < needed.size(); ++k)
          if (e.acc >> needed[k] & 1u) m |= AccMarks{1} << k;
        e.acc = m;
      }
    }
  }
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
      check_cancel();  // guards of many edges are or-ed here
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
// Note [marks of transient states]: a state on no cycle is visited at
// most once by any run, so the marks of its outgoing edges never decide
// acceptance.  When its edges equal those of a state on a cycle up to
// marks (same guards to the same states), it has that state's language,
// and every edge into it can be redirected there.  (Spot's simulation ends
// with the same merge of "trivial SCCs".)
Automaton merge_transient_states(const Automaton& aut) {
  const std::size_t n = aut.num_states();
  if (n <= 1) return aut;
  const SccInfo scc(aut);
  // Out-edges per destination with guards OR-ed, marks ignored.
  auto signature = [&](StateId s) {
    std::vector<std::pair<StateId, bdd>> sig;
    for (EdgeId e : aut.out(s)) {
      const Edge& ed = aut.edge(e);
      if (ed.cond == bddfalse) continue;
      auto it =
          std::find_if(sig.begin(), sig.end(), [&](const auto& p) { return p.first == ed.dst; });
      if (it == sig.end())
        sig.emplace_back(ed.dst, ed.cond);
      else
        it->second |= ed.cond;
    }
    std::sort(sig.begin(), sig.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::pair<StateId, int>> key;
    for (auto& [d, g] : sig) key.emplace_back(d, g.id());
    return std::make_pair(key, sig);  // sig keeps the guards' nodes alive
  };
  std::map<std::vector<std::pair<StateId, int>>, StateId> cyclic;
  std::vector<decltype(signature(0))> sigs;
  sigs.reserve(n);
  for (StateId s = 0; s < n; ++s) sigs.push_back(signature(s));
  for (StateId s = 0; s < n; ++s)
    if (scc.has_cycle(scc.of(s))) cyclic.emplace(sigs[s].first, s);
  std::vector<StateId> redirect(n);
  bool any = false;
  for (StateId s = 0; s < n; ++s) {
    redirect[s] = s;
    if (scc.has_cycle(scc.of(s))) continue;
    auto it = cyclic.find(sigs[s].first);
    if (it == cyclic.end()) continue;
    redirect[s] = it->second;
    any = true;
  }
  if (!any) return aut;
  Automaton res = aut;
  for (EdgeId e = 0; e < res.num_edges(); ++e) res.edge(e).dst = redirect[res.edge(e).dst];
  std::vector<StateId> init;
  for (StateId s : aut.initial_states()) init.push_back(redirect[s]);
  res.set_initial(init.front());
  for (StateId s : init) res.add_initial(s);
  return canonicalize(res);
}

// Budget of reduce_direct_simulation, in guard operations (about 1-2 s).
constexpr double kSimulationWork = 2e8;
// Live BDD nodes the signatures of one simulation may hold (Note [signature budget]).
constexpr int kSignatureNodes = 1 << 19;
// The same for the backward simulation, whose signatures carry the class of every
// predecessor: on fam_ccj-alpha n = 8 they grow close to 2^19 nodes and reduce nothing,
// taking most of the translation's time.
constexpr int kBackwardSignatureNodes = 1 << 17;
}  // namespace

// Note [simulation by signatures]: the greatest (forward or backward)
// direct simulation is computed on classes, as Spot's simulation does
// (after Etessami & Holzmann's algorithm): the signature of a state is the
// BDD  OR over its edges (to its successors, or from its predecessors when
// going backward) of  guard & missing(marks) & above(class of the other
// end),  where missing(m) is the conjunction of one variable per
// acceptance set *not* in m, and above(c) the conjunction of one variable
// per class that simulates c.  Both are monotone, so a term implies
// another exactly when its letters, marks and class are dominated; hence
// t simulates s for the current relation iff sig(s) => sig(t).  States are
// split by (class, signature), the relation between the new classes is
// recomputed by implication of signatures (within the previous relation),
// and the loop stops when neither changes: the relation only shrinks, so
// this is the greatest fixpoint.  Going backward, initial states add one
// more variable to their signature (an initial state is only simulated by
// initial states).  One round costs about (edges + related pairs of classes) BDD
// operations, instead of (edges)² per pair of states: a new class is only
// compared with the children of the classes its old class was related to, and
// rounds that split nothing only redo what changed (Note [incremental rounds]).
//
// Note [signature budget]: the signatures are BDDs over the letters, the
// acceptance variables and one variable per class, and with the letters
// above the class variables in the order a signature can need a node per
// (letter path, set of classes reached): on fam_gh-q n = 7 one operation on
// them reached the node table's cap of the translation (2^21 nodes) and
// failed the whole translation.  When the table would grow past
// kSignatureNodes nodes more than are live at the start, the computation is
// abandoned (nullopt) and the automaton is left as it is: a relation from an
// unfinished fixpoint could be larger than the greatest simulation, so
// nothing else would be sound.
namespace {
std::optional<std::vector<std::vector<char>>> greatest_simulation_within_cap(const Automaton& aut,
                                                                             bool backward);
std::optional<std::vector<std::vector<char>>> greatest_simulation_uncached(const Automaton& aut,
                                                                           bool backward);

// Note [simulation memo]: the greatest simulation is a function of the automaton's
// states, initial states, edges and marks (not of its names), so while a
// SimulationMemoScope lives the relations computed are kept, keyed by those (the guards
// by BDD id, the entry holding the guards so that the ids stay theirs), and an equal
// automaton gets the kept relation.  translate() holds one per translation: the
// rewriting variants without and with backward pruning start from the same tableau,
// and different variants' tableaux often simplify to the same automaton with other
// state names.  Only automata up to kMemoStates states are kept, up to kMemoBytes of
// relations (n² bytes each) and keys in all, and abandoned computations (Note [signature
// budget]) are not.
constexpr std::size_t kMemoStates = 512;
constexpr std::size_t kMemoBytes = std::size_t{1} << 26;
}  // namespace

struct SimulationMemo {
  struct Hash {
    std::size_t operator()(const std::vector<std::uint64_t>& k) const noexcept {
      std::uint64_t h = 0xcbf29ce484222325ULL;
      for (std::uint64_t x : k) h = (h ^ x) * 0x100000001b3ULL;
      return static_cast<std::size_t>(h);
    }
  };
  struct Entry {
    std::vector<bdd> guards;  // keep the ids of the key alive
    std::vector<std::vector<char>> sim;
  };
  std::unordered_map<std::vector<std::uint64_t>, Entry, Hash> entries;
  std::size_t hits = 0;
  std::size_t bytes = 0;  // of the relations and keys kept
  static SimulationMemo* current;
};
SimulationMemo* SimulationMemo::current = nullptr;

namespace {
std::vector<std::uint64_t> simulation_key(const Automaton& aut, bool backward) {
  std::vector<std::uint64_t> key;
  key.reserve(4 + aut.initial_states().size() + 4 * aut.num_edges());
  key.push_back(backward ? 1 : 0);
  key.push_back(aut.num_acc_sets());
  key.push_back(aut.num_states());
  key.push_back(aut.initial_states().size());
  for (StateId s : aut.initial_states()) key.push_back(s);
  for (const Edge& e : aut.edges()) {
    if (e.cond == bddfalse) continue;  // (greatest_simulation ignores them)
    key.push_back(e.src);
    key.push_back(e.dst);
    key.push_back(e.acc);
    key.push_back(static_cast<std::uint64_t>(static_cast<std::uint32_t>(e.cond.id())));
  }
  return key;
}
}  // namespace

SimulationMemoScope::SimulationMemoScope() {
  if (SimulationMemo::current != nullptr) return;  // an enclosing scope's memo serves
  memo_ = new SimulationMemo();
  SimulationMemo::current = memo_;
}

std::size_t SimulationMemoScope::hits() const {
  return SimulationMemo::current != nullptr ? SimulationMemo::current->hits : 0;
}

SimulationMemoScope::~SimulationMemoScope() {
  if (memo_ == nullptr) return;
  SimulationMemo::current = nullptr;
  delete memo_;
}

std::optional<std::vector<std::vector<char>>> greatest_simulation(const Automaton& aut,
                                                                  bool backward) {
  SimulationMemo* memo = SimulationMemo::current;
  std::vector<std::uint64_t> key;
  if (memo != nullptr && aut.num_states() <= kMemoStates) {
    key = simulation_key(aut, backward);
    auto it = memo->entries.find(key);
    if (it != memo->entries.end()) {
      ++memo->hits;
      return it->second.sim;
    }
  }
  auto sim = greatest_simulation_uncached(aut, backward);
  const std::size_t size =
      aut.num_states() * aut.num_states() + key.size() * sizeof(std::uint64_t);
  if (sim && !key.empty() && memo->bytes + size <= kMemoBytes) {
    memo->bytes += size;
    SimulationMemo::Entry e;
    for (const Edge& ed : aut.edges())
      if (ed.cond != bddfalse) e.guards.push_back(ed.cond);
    e.sim = *sim;
    memo->entries.emplace(std::move(key), std::move(e));
  }
  return sim;
}

namespace {
std::optional<std::vector<std::vector<char>>> greatest_simulation_uncached(const Automaton& aut,
                                                                           bool backward) {
  // One operation on two signatures can exceed any budget by itself, so the budget is a
  // cap on BuDDy's node table for the duration (bdd_setmaxnodenum: the table may not
  // grow beyond it; a tighter cap already set, e.g. translate()'s, stays), restored on
  // every exit; BuDDy's error at the cap is a BddError.
  try {
    // (At least the table's current size: a table grown past the budget by earlier
    // work, as in a long batch, must stay usable.)
    const detail::BddNodeCapScope cap(
        static_cast<std::size_t>(bdd_getnodenum()) +
            (backward ? kBackwardSignatureNodes : kSignatureNodes),
        /*keep_tighter=*/true);
    return greatest_simulation_within_cap(aut, backward);
  } catch (const BddError&) {
    return std::nullopt;
  }
}

// BuDDy's constant nodes.
constexpr int kFalseNode = 0;
constexpr int kTrueNode = 1;

std::optional<std::vector<std::vector<char>>> greatest_simulation_within_cap(const Automaton& aut,
                                                                             bool backward) {
  const detail::ScratchScope scratch_scope;
  const std::size_t n = aut.num_states();
  const unsigned nacc = aut.num_acc_sets();
  std::vector<bool> initial(n, false);
  for (StateId s : aut.initial_states()) initial[s] = true;
  auto acc_var = [](unsigned i) { return bdd_ithvar(detail::scratch_var(i)); };
  const bdd init_var = bdd_ithvar(detail::scratch_var(nacc));
  auto class_var = [&](std::size_t c) { return bdd_ithvar(detail::scratch_var(nacc + 1 + c)); };
  auto missing = [&](AccMarks m) {
    bdd r = bddtrue;
    for (unsigned i = 0; i < nacc; ++i)
      if (!(m >> i & 1u)) r &= acc_var(i);
    return r;
  };
  // Each move's guard and missing marks, the same in every round (in the order of the
  // edges; missing(m) once per set of marks).
  std::vector<std::vector<std::pair<bdd, StateId>>> guarded(n);
  {
    std::vector<std::size_t> count(n, 0);
    for (const Edge& e : aut.edges())
      if (e.cond != bddfalse) ++count[backward ? e.dst : e.src];
    for (StateId s = 0; s < n; ++s) guarded[s].reserve(count[s]);
    std::vector<std::pair<AccMarks, bdd>> missing_of;
    for (const Edge& e : aut.edges()) {
      if (e.cond == bddfalse) continue;
      auto it = std::find_if(missing_of.begin(), missing_of.end(),
                             [&](const auto& mb) { return mb.first == e.acc; });
      if (it == missing_of.end()) {
        missing_of.emplace_back(e.acc, missing(e.acc));
        it = missing_of.end() - 1;
      }
      if (backward)
        guarded[e.dst].emplace_back(e.cond & it->second, e.src);
      else
        guarded[e.src].emplace_back(e.cond & it->second, e.dst);
    }
  }
  // States whose signature reads the class of each state (its predecessors going
  // forward, its successors going backward), each once.
  std::vector<std::vector<StateId>> readers(n);
  for (StateId s = 0; s < n; ++s)
    for (const auto& [gm, o] : guarded[s]) readers[o].push_back(s);
  for (auto& r : readers) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  std::vector<std::size_t> cls(n, 0);
  std::size_t k = 1;
  // up[c]: the classes that simulate class c (c among them), increasing.  Kept as lists:
  // the relation is sparse once the classes are many (fam_kr-n n = 8: 3 078 classes,
  // 3 000 to 6 000 pairs), and a matrix made every round cost k² steps.
  std::vector<std::vector<std::size_t>> up{{0}};
  std::vector<bdd> sig(n);
  std::vector<bdd> rel;
  // Note [incremental rounds]: while the partition stays the same, a round only
  // removes pairs from the relation, and only the classes whose list `up` lost a pair
  // have a new above(c); only the states with a successor (backward: a predecessor) in
  // such a class have a new signature, and only the pairs (i, j) whose sig(i) changed
  // can change: signatures only grow as the relation shrinks (above(c) has fewer
  // conjuncts), so sig(i) => sig(j) with sig(i) unchanged still holds when sig(j) grew.
  // Every round computes the same classes and relation as recomputing everything would.
  bool renumbered = true;         // classes numbered anew: everything is recomputed
  std::vector<char> row_changed;  // (same partition) classes whose list lost pairs
  std::vector<char> sig_changed(n, 1);
  std::vector<char> stale(n, 0);
  std::vector<std::vector<StateId>> members;  // (same partition) states of each class
  auto build_rel = [&](std::size_t c) {
    // Highest class variable first: each conjunction then adds a node on top.
    bdd r = bddtrue;
    for (auto x = up[c].rbegin(); x != up[c].rend(); ++x) r = class_var(*x) & r;
    rel[c] = r;
  };
  for (std::size_t round = 0; round <= n + 1; ++round) {
    if (renumbered) {
      rel.assign(k, bddtrue);
      for (std::size_t c = 0; c < k; ++c) build_rel(c);
      std::fill(stale.begin(), stale.end(), 1);
    } else {
      std::fill(stale.begin(), stale.end(), 0);
      for (std::size_t c = 0; c < k; ++c) {
        if (!row_changed[c]) continue;
        build_rel(c);
        for (StateId m : members[c])
          for (StateId r : readers[m]) stale[r] = 1;
      }
    }
    for (StateId s = 0; s < n; ++s) {
      if (!stale[s]) {
        sig_changed[s] = 0;
        continue;
      }
      bdd sg = bddfalse;
      for (const auto& [gm, o] : guarded[s]) {
        check_cancel();  // signatures can be large BDDs (Note [simulation by signatures])
        sg |= gm & rel[cls[o]];
      }
      if (backward && initial[s]) sg |= init_var;
      sig_changed[s] = renumbered || sg != sig[s];
      sig[s] = sg;
    }
    // The new classes, numbered in the order of their first state: the (class,
    // signature, state) triples sorted, each state is numbered by its group's first.
    std::vector<std::size_t> ncls(n);
    std::vector<StateId> rep;
    {
      std::vector<std::tuple<std::size_t, int, StateId>> pairs(n);
      for (StateId s = 0; s < n; ++s) pairs[s] = {cls[s], sig[s].id(), s};
      std::sort(pairs.begin(), pairs.end());
      std::vector<StateId> first(n);
      for (std::size_t i = 0; i < n; ++i)
        first[std::get<2>(pairs[i])] =
            i > 0 && std::get<0>(pairs[i]) == std::get<0>(pairs[i - 1]) &&
                    std::get<1>(pairs[i]) == std::get<1>(pairs[i - 1])
                ? first[std::get<2>(pairs[i - 1])]
                : std::get<2>(pairs[i]);
      std::vector<std::size_t> number(n, n);
      for (StateId s = 0; s < n; ++s) {
        if (number[first[s]] == n) {
          number[first[s]] = rep.size();
          rep.push_back(s);
        }
        ncls[s] = number[first[s]];
      }
    }
    const std::size_t nk = rep.size();
    // Classes whose pairs are recomputed: all of them after a renumbering, otherwise
    // those whose signature changed (the same for all members of a class).
    const bool same_partition = nk == k && ncls == cls;
    std::vector<char> redo(nk, 1);
    if (same_partition && !renumbered)
      for (std::size_t i = 0; i < nk; ++i) redo[i] = sig_changed[rep[i]];
    // Note [implication prefilter]: sig(i) => sig(j) fails at once when sig(j) is false at
    // one satisfying assignment of sig(i) (its variables set true; the others false);
    // evaluating a BDD at a point is a walk down one path, where bdd_imp builds a BDD
    // (a false sig(i), with no such assignment, implies everything).
    // The answer is the same; fam_kr-n n = 8 (3 078 classes that no simulation merges)
    // spent most of its backward simulation on those implications.
    std::vector<std::vector<int>> point(nk);
    // (One path to `true`, read off the signature without building it as a cube; on
    // BuDDy's node indices, which the signatures keep alive, without the C++ handles'
    // reference counting.)
    for (std::size_t i = 0; i < nk; ++i) {
      if (!redo[i]) continue;
      for (int c = sig[rep[i]].id(); c != kTrueNode && c != kFalseNode;) {
        const bool positive = bdd_low(c) == kFalseNode;
        if (positive) point[i].push_back(bdd_var(c));
        c = positive ? bdd_high(c) : bdd_low(c);
      }
      std::sort(point[i].begin(), point[i].end());
    }
    auto true_at = [](int f, const std::vector<int>& trues) {
      while (f != kTrueNode && f != kFalseNode)
        f = std::binary_search(trues.begin(), trues.end(), bdd_var(f)) ? bdd_high(f) : bdd_low(f);
      return f == kTrueNode;
    };
    auto implies = [&](std::size_t i, std::size_t j) {
      return i == j || sig[rep[i]] == sig[rep[j]] ||
             ((sig[rep[i]] == bddfalse || true_at(sig[rep[j]].id(), point[i])) &&
              bdd_imp(sig[rep[i]], sig[rep[j]]) == bddtrue);
    };
    if (!same_partition) {
      // New classes i, j are compared when their old classes were related.
      std::vector<std::vector<std::size_t>> children(k);
      for (std::size_t i = 0; i < nk; ++i) children[cls[rep[i]]].push_back(i);
      std::vector<std::vector<std::size_t>> nup(nk);
      for (std::size_t i = 0; i < nk; ++i) {
        check_cancel();  // implications of signatures per class
        for (std::size_t cj : up[cls[rep[i]]])
          for (std::size_t j : children[cj])
            if (implies(i, j)) nup[i].push_back(j);
        std::sort(nup[i].begin(), nup[i].end());
      }
      cls = std::move(ncls);
      up = std::move(nup);
      k = nk;
      renumbered = true;
      continue;
    }
    // The same classes, numbered the same: the classes whose signature changed lose the
    // pairs that no longer hold.
    row_changed.assign(k, 0);
    bool relation_changed = false;
    for (std::size_t i = 0; i < k; ++i) {
      if (!redo[i]) continue;
      check_cancel();  // implications of signatures per changed class
      const std::size_t before = up[i].size();
      std::erase_if(up[i], [&](std::size_t j) { return !implies(i, j); });
      if (up[i].size() != before) row_changed[i] = relation_changed = true;
    }
    if (!relation_changed) break;
    if (renumbered) {
      members.assign(k, {});
      for (StateId s = 0; s < n; ++s) members[cls[s]].push_back(s);
    }
    renumbered = false;
  }
  std::vector<std::vector<StateId>> of_class(k);
  for (StateId s = 0; s < n; ++s) of_class[cls[s]].push_back(s);
  std::vector<std::vector<char>> sim(n, std::vector<char>(n, 0));
  for (StateId s = 0; s < n; ++s)
    for (std::size_t x : up[cls[s]])
      for (StateId t : of_class[x]) sim[s][t] = 1;
  return sim;
}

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
  // sim[s][t]: t simulates s (Note [simulation by signatures]).
  const auto sim_opt = greatest_simulation(aut, false);
  if (!sim_opt) return aut;  // Note [signature budget]
  const std::vector<std::vector<char>>& sim = *sim_opt;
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
    check_cancel();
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

// Note [backward simulation]:
// t backward-simulates s (s <= t) when s initial implies t initial and
// every edge s' -(a, m)-> s into s is matched, letter by letter, by an edge
// t' -(a, m')-> t into t with m' ⊇ m and s' <= t' (the reverse simulation
// of Somenzi & Bloem, CAV 2000, with transition marks; Spot's
// "cosimulation").  The greatest such relation is computed as the forward
// one, on incoming edges.  Mutually similar states are merged, keeping the
// edges of every member (their futures differ; their pasts agree).  The
// quotient has the same language: an accepting run of the quotient lifts,
// prefix by prefix, to runs of the original from an initial state with at
// least the same marks (backwards along the relation, which ends in an
// initial state by the first condition), and König's lemma gives one
// infinite run with all of those prefixes.
Automaton reduce_backward_simulation(const Automaton& aut, std::size_t max_states,
                                     bool prune_edges, bool* pruned) {
  const std::size_t n = aut.num_states();
  if (n <= 1 || n > max_states) return aut;
  const double edges = static_cast<double>(aut.num_edges());
  if (edges * edges > kSimulationWork) return aut;
  // sim[s][t]: s <= t (Note [simulation by signatures], backward).
  const auto sim_opt = greatest_simulation(aut, true);
  if (!sim_opt) return aut;  // Note [signature budget]
  const std::vector<std::vector<char>>& sim = *sim_opt;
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
  Automaton res = quotient_frame(aut, rep);
  // A merged state stands for the union of its members' futures.
  if (!aut.state_names.empty()) {
    std::vector<std::vector<StateId>> members(k);
    for (StateId s = 0; s < n; ++s) members[cls[s]].push_back(s);
    for (std::size_t c = 0; c < k; ++c) {
      if (members[c].size() < 2) continue;
      std::string name;
      for (StateId s : members[c]) {
        if (!name.empty()) name += " | ";
        const std::string& part = aut.state_names[s];
        name += part.find(' ') != std::string::npos ? "(" + part + ")" : part;
      }
      res.state_names[c] = name;
    }
  }
  for (StateId s : aut.initial_states()) res.add_initial(static_cast<StateId>(cls[s]));
  // Edges between classes, parallel ones merged, grouped by destination.
  std::map<std::tuple<StateId, StateId, AccMarks>, bdd> merged;
  for (StateId s = 0; s < n; ++s)
    for (EdgeId e : aut.out(s)) {
      const Edge& ed = aut.edge(e);
      if (ed.cond == bddfalse) continue;
      bdd& g = merged[{static_cast<StateId>(cls[ed.dst]), static_cast<StateId>(cls[s]), ed.acc}];
      g = g.id() == bddfalse.id() ? ed.cond : (g | ed.cond);
    }
  // Little brothers, backward: an edge x1 -(a, m1)-> d loses the letters
  // of any edge x2 -(a, m2)-> d with x1 <= x2 and m2 ⊇ m1: a run through
  // the first can take the second instead, after a prefix into x2 with at
  // least the marks of its prefix into x1 (only a finite prefix changes).
  // The order on (class, marks) is strict on distinct pairs, so every
  // letter keeps its maximal edges.
  bool pruned_any = false;
  std::vector<std::tuple<StateId, StateId, AccMarks, bdd>> kept;  // src, dst, marks, guard
  for (auto it = merged.begin(); it != merged.end();) {
    const StateId d = std::get<0>(it->first);
    auto end = it;
    while (end != merged.end() && std::get<0>(end->first) == d) ++end;
    for (auto a = it; a != end; ++a) {
      const auto& [d1, x1, m1] = a->first;
      bdd dominated = bddfalse;
      for (auto b = it; b != end; ++b) {
        if (a == b) continue;
        const auto& [d2, x2, m2] = b->first;
        if (prune_edges && sim[rep[x1]][rep[x2]] && (m1 & ~m2) == 0) dominated |= b->second;
      }
      bdd keep = a->second & !dominated;
      if (keep != a->second) pruned_any = true;
      if (keep != bddfalse) kept.emplace_back(x1, d1, m1, keep);
    }
    it = end;
  }
  // (Without pruning, `dominated` is false and every guard is kept as it is: the
  // result is the one without prune_edges exactly when nothing was pruned.)
  if (pruned_any && pruned != nullptr) *pruned = true;
  if (k == n && !pruned_any) return aut;
  for (auto& [x, d, m, g] : kept) res.new_edge(x, d, g, m);
  return merge_parallel_edges(res);
}

// Note [delayed branching]: when a state has two edges with the same label
// and marks to two states that no other edge enters, the choice between
// them can be made one step later: the two become one state with both
// sets of outgoing edges (its language is the union of theirs, which is
// all the source could reach through them).  Spot applies the same
// rewriting after its translation ("delay branching").
Automaton delay_branching(const Automaton& aut) {
  const std::size_t n = aut.num_states();
  std::vector<std::size_t> in_count(n, 0);
  for (const Edge& e : aut.edges())
    if (e.cond != bddfalse) ++in_count[e.dst];
  for (StateId s : aut.initial_states()) ++in_count[s];  // initial states are entered too
  std::vector<StateId> merged_into(n);
  for (StateId s = 0; s < n; ++s) merged_into[s] = s;
  std::vector<bool> target(n, false);  // receives another state's edges
  bool any = false;
  for (StateId x = 0; x < n; ++x) {
    auto out = aut.out(x);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Edge& a = aut.edge(out[i]);
      if (a.cond == bddfalse || in_count[a.dst] != 1 || a.dst == x || merged_into[a.dst] != a.dst)
        continue;
      for (std::size_t j = i + 1; j < out.size(); ++j) {
        const Edge& b = aut.edge(out[j]);
        if (b.cond != a.cond || b.acc != a.acc || b.dst == a.dst || b.dst == x ||
            in_count[b.dst] != 1 || merged_into[b.dst] != b.dst || target[b.dst])
          continue;
        merged_into[b.dst] = a.dst;  // b.dst's edges move to a.dst
        target[a.dst] = true;
        any = true;
        break;
      }
    }
  }
  if (!any) return aut;
  Automaton res(aut.dict());
  for (std::size_t ap : aut.aps()) res.add_ap(ap);
  res.set_num_acc_sets(aut.num_acc_sets());
  res.prefer_state_acc = aut.prefer_state_acc;
  res.name = aut.name;
  res.state_names = aut.state_names;
  res.new_states(n);
  for (StateId s : aut.initial_states()) res.add_initial(s);
  for (StateId s = 0; s < n; ++s) {
    if (merged_into[s] != s && !res.state_names.empty()) {
      StateId t = merged_into[s];
      auto paren = [](const std::string& p) {
        return p.find(' ') != std::string::npos ? "(" + p + ")" : p;
      };
      res.state_names[t] = paren(res.state_names[t]) + " | " + paren(aut.state_names[s]);
    }
  }
  for (StateId s = 0; s < n; ++s)
    for (EdgeId e : aut.out(s)) {
      const Edge& ed = aut.edge(e);
      if (ed.cond == bddfalse) continue;
      // The edge into a merged-away state disappears (its twin remains).
      if (merged_into[ed.dst] != ed.dst) continue;
      res.new_edge(merged_into[s], ed.dst, ed.cond, ed.acc);
    }
  return canonicalize(merge_parallel_edges(res));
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
    check_cancel();  // a state's edges are sorted by printed guard: can be long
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

bool same_automaton(const Automaton& a, const Automaton& b) {
  return a.state_names == b.state_names && same_automaton_but_names(a, b);
}

bool same_automaton_but_names(const Automaton& a, const Automaton& b) {
  if (a.dict() != b.dict() || a.num_states() != b.num_states() || a.num_edges() != b.num_edges() ||
      a.num_acc_sets() != b.num_acc_sets() || a.initial_states() != b.initial_states() ||
      a.prefer_state_acc != b.prefer_state_acc || a.aps() != b.aps() || a.name != b.name)
    return false;
  for (EdgeId e = 0; e < a.num_edges(); ++e) {
    const Edge& x = a.edge(e);
    const Edge& y = b.edge(e);
    if (x.src != y.src || x.dst != y.dst || x.acc != y.acc || x.cond != y.cond) return false;
  }
  return true;
}

namespace {
// Note [transient states by simulation]: a state s on no cycle has the language of a
// state t on a cycle when t simulates s (L(s) ⊆ L(t)) and every letter of every edge
// t -(a, m)-> d' is also on an edge s -(a)-> d with d simulating d' (L(t) ⊆ L(s): the
// marks of the first step do not decide acceptance).  Then t may be initial instead of
// s, and an edge x -> s may go to t when x is not reachable from t: such an edge is
// then taken at most once by any run, which continues from t in the automaton as it
// was (one transient state at a time, so that two redirections cannot close a cycle
// together).  Nothing in this needs s to be on no cycle: a state s on a cycle goes to an
// equivalent t of an SCC with a smaller id (so that no two states go to each other), and
// its edges from states not reachable from t (those of its own SCC among them, when t
// does not reach s) go to t.  The simulation misses such pairs when the edge from s
// towards t leaves s's SCC: its marks are cleared (Note [acceptance-set reduction]), so
// s does not simulate t: G !e & ((!c U G !e) W (!a & !e)), which goes to G !e when !a or
// e holds, has the language G !e, and ((c R F e) M (!e -> a)) <-> G(c xor G e) has
// 11 states instead of 15 (Spot's size).  This is Spot's merge of trivial SCCs at the
// end of its simulation (simulation.cc compares signatures without marks, and
// signatures are modulo the simulation relation), with the reachability condition added
// so that no new cycle appears; merge_transient_states is the special case of equal
// edges.
// X F(G a M b) & (!a R b): the initial state X F(b & G a) & (!a R b) lacks only the edge
// a & b -> G(a & b) of F(b & G a) & (!a R b), whose other edge under a & b goes to
// itself, which simulates G(a & b): 4 states instead of 5 (Spot's size).  Only automata
// of up to kTransientSimulationStates states, whose relation is cheap.
constexpr std::size_t kTransientSimulationStates = 128;

Automaton merge_transient_states_by_simulation(const Automaton& aut) {
  const std::size_t n = aut.num_states();
  if (n <= 1 || n > kTransientSimulationStates) return aut;
  const SccInfo scc(aut);
  std::vector<StateId> cyclic;
  for (StateId s = 0; s < n; ++s)
    if (scc.has_cycle(scc.of(s))) cyclic.push_back(s);
  if (cyclic.empty()) return aut;
  // Equivalent states enable the same letters: without such a pair, no relation is
  // computed.
  std::vector<bdd> letters(n, bddfalse);
  for (const Edge& e : aut.edges()) letters[e.src] |= e.cond;
  // A state on a cycle goes only to a state of an SCC with a smaller id (Tarjan's order
  // is reverse topological), so that no two states go to each other.
  auto may_go = [&](StateId s, StateId t) {
    return letters[s] == letters[t] &&
           (!scc.has_cycle(scc.of(s)) || scc.of(t) < scc.of(s));
  };
  bool candidate = false;
  for (StateId s = 0; s < n && !candidate; ++s)
    for (StateId t : cyclic) candidate = candidate || may_go(s, t);
  if (!candidate) return aut;
  // Language inclusions between states: the direct simulation of the automaton with the
  // marks shared by all outgoing edges of a state moved to its incoming edges, which has
  // the same state languages (every visit of a state after the first position enters it
  // by one edge and leaves it by another, so a run meets a set infinitely often on the
  // edges into a state iff on the edges out of it; Spot's direct simulation reads
  // state-based automata so).  An edge into an accepting sink then carries the sink's
  // marks and matches the sink's own loop.  (The union with the relation of the
  // automaton as it is merged no more on the seed sets of docs/automata.md, at twice
  // the cost.)
  std::optional<std::vector<std::vector<char>>> sim;
  {
    std::vector<AccMarks> out_marks(n, ~AccMarks{0});
    std::vector<char> leaves(n, 0);
    for (const Edge& e : aut.edges()) {
      out_marks[e.src] &= e.acc;
      leaves[e.src] = 1;
    }
    bool moved = false;
    Automaton pulled = aut;
    for (EdgeId i = 0; i < pulled.num_edges(); ++i) {
      Edge& e = pulled.edge(i);
      const AccMarks from = leaves[e.src] ? out_marks[e.src] : 0;
      const AccMarks to = leaves[e.dst] ? out_marks[e.dst] : 0;
      const AccMarks acc = (e.acc & ~from) | to;
      moved = moved || acc != e.acc;
      e.acc = acc;
    }
    sim = greatest_simulation(moved ? pulled : aut, false);
    if (!sim) return aut;
  }
  auto equivalent = [&](StateId s, StateId t) {
    if (!(*sim)[s][t]) return false;
    for (EdgeId et : aut.out(t)) {
      const Edge& e2 = aut.edge(et);
      if (e2.cond == bddfalse) continue;
      bdd covered = bddfalse;
      for (EdgeId es : aut.out(s)) {
        const Edge& e1 = aut.edge(es);
        if ((*sim)[e2.dst][e1.dst]) covered |= e1.cond;
      }
      if ((e2.cond & !covered) != bddfalse) return false;
    }
    return true;
  };
  std::vector<StateId> target(n);
  bool any = false;
  for (StateId s = 0; s < n; ++s) target[s] = s;
  for (StateId s = 0; s < n; ++s)
    for (StateId t : cyclic)
      if (may_go(s, t) && equivalent(s, t)) {
        target[s] = t;
        any = true;
        break;
      }
  if (!any) return aut;
  // One transient state at a time, with reachability in the automaton as redirected so
  // far: each step keeps every state's language (its redirected edges are taken at most
  // once by any run), so the inclusions above stay true, and no two redirected edges can
  // close a cycle together.
  Automaton res = aut;
  bool changed = false;
  std::vector<char> reached(n);
  for (StateId s = 0; s < n; ++s) {
    const StateId t = target[s];
    if (t == s) continue;
    std::fill(reached.begin(), reached.end(), 0);
    std::vector<StateId> stack{t};
    reached[t] = 1;
    while (!stack.empty()) {
      const StateId q = stack.back();
      stack.pop_back();
      for (EdgeId e : res.out(q)) {
        const StateId d = res.edge(e).dst;
        if (!reached[d]) {
          reached[d] = 1;
          stack.push_back(d);
        }
      }
    }
    for (EdgeId i = 0; i < res.num_edges(); ++i) {
      Edge& e = res.edge(i);
      if (e.dst == s && !reached[e.src]) {
        e.dst = t;
        changed = true;
      }
    }
  }
  std::vector<StateId> init;
  for (StateId s : aut.initial_states()) {
    init.push_back(target[s]);
    changed = changed || target[s] != s;
  }
  if (!changed) return aut;
  res.set_initial(init.front());
  for (StateId s : init) res.add_initial(s);
  return canonicalize(res);
}
}  // namespace

namespace {
// Note [transient states by backward simulation]: the dual of Note [transient states by
// simulation].  A state s on no cycle whose pasts are those of a state t on a cycle (the
// same finite words lead to both from an initial state) may give its outgoing edges to t
// and go, provided t is not reachable from s.  A run of the new automaton takes one of
// the moved edges at most once (they lead to states that cannot reach t), and its prefix
// into t leads to s as well in the old automaton, which continues by the same edge: the
// same word, and the same marks after that prefix.  A run of the old automaton visits s
// at most once, and its prefix into s leads to t (whose incoming paths never pass
// through s, which cannot reach t).  Only the finite prefixes matter, so the pasts are
// compared by the backward simulation of the automaton without its marks (after a cheap
// filter: the same letters into both, both initial or neither, and the same length of
// the shortest path from an initial state), where Spot's cosimulation (simulation.cc,
// its merge of trivial SCCs) compares signatures without marks after a simulation with
// them.  The pasts of the other states do not change (the moved edges only replace paths
// through s by paths through t on the same words), so one relation serves every merge,
// one transient state at a time with reachability in the automaton as merged so far; t
// is named after both.  Fa R (d U X X e): the state X e & F a, entered from
// the same states under the same letters as X e & (F a R (d U X X e)) but with other
// marks, which are only those of edges between SCCs, joins it (Spot's tableau has the
// same pair; its cosimulation merges it): 9 states instead of 14, Spot's size.
// Only automata of up to 32 states: the relation without marks is one more backward
// simulation per round (on bench/formulas/random.ltl, 1.3 % more instructions in all at
// this bound, 10 % with the bound of the forward merge, 128, for 4 more states off the
// 5 500 formulas of the seed sets of docs/automata.md).
constexpr std::size_t kBackwardTransientStates = 32;

Automaton merge_transient_states_by_backward_simulation(const Automaton& aut) {
  const std::size_t n = aut.num_states();
  if (n <= 1 || n > kBackwardTransientStates) return aut;
  const SccInfo scc(aut);
  std::vector<StateId> transient, cyclic;
  for (StateId s = 0; s < n; ++s) (scc.has_cycle(scc.of(s)) ? cyclic : transient).push_back(s);
  if (transient.empty() || cyclic.empty()) return aut;
  // Equal pasts need the same letters into both states: without such a pair, no relation
  // is computed.
  std::vector<bdd> letters(n, bddfalse);
  for (const Edge& e : aut.edges()) letters[e.dst] |= e.cond;
  std::vector<char> initial(n, 0);
  for (StateId s : aut.initial_states()) initial[s] = 1;
  // ... and the same length of their shortest pasts.
  std::vector<std::size_t> depth(n, n);
  {
    std::deque<StateId> queue;
    for (StateId s : aut.initial_states()) {
      depth[s] = 0;
      queue.push_back(s);
    }
    while (!queue.empty()) {
      const StateId q = queue.front();
      queue.pop_front();
      for (EdgeId e : aut.out(q)) {
        const StateId d = aut.edge(e).dst;
        if (depth[d] == n && aut.edge(e).cond != bddfalse) {
          depth[d] = depth[q] + 1;
          queue.push_back(d);
        }
      }
    }
  }
  auto may_share_past = [&](StateId s, StateId t) {
    return letters[s] == letters[t] && initial[s] == initial[t] && depth[s] == depth[t];
  };
  bool candidate = false;
  for (StateId s : transient)
    for (StateId t : cyclic) candidate = candidate || may_share_past(s, t);
  if (!candidate) return aut;
  std::optional<std::vector<std::vector<char>>> sim;
  {
    Automaton unmarked = aut;
    for (EdgeId i = 0; i < unmarked.num_edges(); ++i) unmarked.edge(i).acc = 0;
    unmarked.set_num_acc_sets(0);
    sim = greatest_simulation(unmarked, true);
    if (!sim) return aut;
  }
  // src[e]: the source of edge e as merged so far.
  std::vector<StateId> src(aut.num_edges());
  for (EdgeId i = 0; i < aut.num_edges(); ++i) src[i] = aut.edge(i).src;
  std::vector<std::vector<EdgeId>> out(n);
  for (EdgeId i = 0; i < aut.num_edges(); ++i) out[src[i]].push_back(i);
  std::vector<char> gone(n, 0);
  std::vector<std::vector<StateId>> joined(n);  // the states that gave t their edges
  std::vector<char> reached(n);
  bool any = false;
  for (StateId s : transient) {
    for (StateId t : cyclic) {
      if (!may_share_past(s, t) || !(*sim)[s][t] || !(*sim)[t][s]) continue;
      std::fill(reached.begin(), reached.end(), 0);
      std::vector<StateId> stack{s};
      reached[s] = 1;
      while (!stack.empty() && !reached[t]) {
        const StateId q = stack.back();
        stack.pop_back();
        for (EdgeId e : out[q]) {
          const StateId d = aut.edge(e).dst;
          if (!reached[d] && !gone[d]) {
            reached[d] = 1;
            stack.push_back(d);
          }
        }
      }
      if (reached[t]) continue;
      for (EdgeId e : out[s]) src[e] = t;
      out[t].insert(out[t].end(), out[s].begin(), out[s].end());
      out[s].clear();
      gone[s] = 1;
      joined[t].push_back(s);
      any = true;
      break;
    }
  }
  if (!any) return aut;
  std::vector<StateId> identity(n);
  for (StateId s = 0; s < n; ++s) identity[s] = s;
  Automaton res = quotient_frame(aut, identity);
  // t now stands for the union of its future and those of the states joined to it (as
  // the merged states of reduce_backward_simulation).
  if (!aut.state_names.empty())
    for (StateId t = 0; t < n; ++t) {
      if (joined[t].empty()) continue;
      auto part = [&](StateId q) {
        const std::string& x = aut.state_names[q];
        return x.find(' ') != std::string::npos ? "(" + x + ")" : x;
      };
      std::string name = part(t);
      for (StateId q : joined[t]) name += " | " + part(q);
      res.state_names[t] = name;
    }
  for (EdgeId i = 0; i < aut.num_edges(); ++i) {
    const Edge& e = aut.edge(i);
    if (!gone[e.dst]) res.new_edge(src[i], e.dst, e.cond, e.acc);
  }
  std::vector<StateId> init;
  for (StateId s : aut.initial_states())
    if (!gone[s]) init.push_back(s);
  res.set_initial(init.front());
  for (StateId s : init) res.add_initial(s);
  return canonicalize(merge_parallel_edges(res));
}
}  // namespace

// Note [simulation order]: the quotients and little brothers of one simulation change
// what the other can merge, so the fixpoint of the rounds depends on which runs first.
// Direct first is the default (Spot's order); backward first sometimes ends smaller:
// ((p4 R F(p1 | p3)) R Fp3) M (p0 R F(p0 | XF!Gp4)) has 19 states direct first and 17
// (Spot's size) backward first.  An automaton that both leave unchanged is a fixpoint of
// either order, so only the first rounds differ; translate() tries both orders on small
// formulas (Note [rewriting variants] in translate.cpp).
Automaton simplify(const Automaton& aut, bool backward_pruning, bool* backward_pruned,
                   bool backward_first) {
  Automaton cur = aut;
  // Note [unchanged simulations]: an automaton that both simulations returned as it was,
  // if any.  When the next round's bisimulation gives it back again, the simulations
  // would return it again (they are functions of the automaton), so they are not rerun:
  // the result is the same, and on fam_kr-n n = 8 (3 078 states, which neither reduces)
  // the second round of simulations took half of the translation.
  std::optional<Automaton> unchanged_by_simulations;
  for (int round = 0; round < 16; ++round) {
    check_cancel();
    std::size_t ns = cur.num_states(), ne = cur.num_edges();
    unsigned na = cur.num_acc_sets();
    // Bisimulation first: linear per round, and it shrinks what the
    // quadratic simulation has to compare (which skips automata over its
    // size and work limits).
    cur = merge_bisimilar(delay_branching(prune(cur)));
    if (!unchanged_by_simulations || !same_automaton(cur, *unchanged_by_simulations)) {
      Automaton before = cur;
      auto direct = [&] {
        cur = merge_transient_states(reduce_direct_simulation(cur, kSimulationLimit));
        cur = merge_transient_states_by_simulation(cur);
      };
      auto backward = [&] {
        cur = merge_parallel_edges(
            reduce_backward_simulation(cur, kSimulationLimit, backward_pruning, backward_pruned));
        cur = merge_transient_states_by_backward_simulation(cur);
      };
      if (backward_first) {
        backward();
        direct();
      } else {
        direct();
        backward();
      }
      if (same_automaton(cur, before))
        unchanged_by_simulations = std::move(before);
      else
        unchanged_by_simulations.reset();
    }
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
