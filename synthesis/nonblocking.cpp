#include "synthesis/nonblocking.h"

#include <algorithm>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <deque>
#include <limits>
#include <map>
#include <utility>

#include "automata/scc.h"
#include "frontend/cancel.h"
#include "frontend/diagnostic.h"
#include "synthesis/gr1.h"
#include "synthesis/guard_walk.h"

namespace ltlc::synthesis {

using automata::AccMarks;
using automata::Automaton;
using automata::Edge;

const char* to_string(Mode m) { return m == Mode::Game ? "game" : "paper"; }

const char* to_string(RemovalReason r) {
  switch (r) {
    case RemovalReason::CannotReachAcceptance:
      return "cannot-reach-acceptance";
    case RemovalReason::Blocked:
      return "blocked";
    case RemovalReason::Losing:
      return "losing";
  }
  return "blocked";
}

namespace {

constexpr std::uint32_t kUnranked = std::numeric_limits<std::uint32_t>::max();

// The automaton seen as a game arena: guards with G := 1, the edges that can
// still be enabled, their predecessors, and (game mode) which edges accept.
struct Arena {
  const Automaton* aut = nullptr;
  std::vector<bdd> guard;
  std::vector<bool> live;
  std::vector<bool> acc;
  std::vector<std::vector<EdgeId>> in;

  Arena(const Automaton& a, const Signature& sig) : aut(&a) {
    guard.reserve(a.num_edges());
    live.assign(a.num_edges(), false);
    in.resize(a.num_states());
    for (EdgeId e = 0; e < a.num_edges(); ++e) {
      const Edge& ed = a.edge(e);
      guard.push_back(sig.globals.empty() ? ed.cond : bdd_restrict(ed.cond, sig.global_cube));
      live[e] = guard.back() != bddfalse;
      if (live[e]) in[ed.dst].push_back(e);
    }
  }
  std::size_t num_states() const { return aut->num_states(); }
};

// ∀O ∃C ∨ guards of the edges of `s` selected by `good`: true, or the first
// valuation of the observations that blocks.
template <typename Good>
std::optional<ObservationBits> blocking_valuation(const Arena& ar, const Signature& sig,
                                                  const detail::VarMap& vm, StateId s, Good good) {
  bdd f = bddfalse;
  for (EdgeId e : ar.aut->out(s))
    if (ar.live[e] && good(e)) f |= ar.guard[e];
  bdd ex = bdd_exist(f, sig.controller_vars);
  if (bdd_forall(ex, sig.observation_vars) == bddtrue) return std::nullopt;
  return detail::first_observation(!ex, vm);
}

// Note [acceptance reachability]: a state can reach acceptance when it
// reaches a strongly connected component whose internal edges carry every
// acceptance set (for 0 sets: any component with an internal edge, i.e. a
// cycle).  The components are automata::SccInfo's over the live subgraph;
// Boost.Graph computes the reverse reachability on a CSR copy; no BGL type
// leaves this file.
using CsrGraph = boost::compressed_sparse_row_graph<boost::directedS>;

std::vector<bool> reaches_acceptance(const Arena& ar, const std::vector<bool>& alive,
                                     AccMarks all_acc, const std::vector<bool>* edge_ok = nullptr) {
  const Automaton& aut = *ar.aut;
  std::size_t n = aut.num_states();
  auto kept = [&](EdgeId e) {
    const Edge& ed = aut.edge(e);
    return ar.live[e] && alive[ed.src] && alive[ed.dst] && (!edge_ok || (*edge_ok)[e]);
  };
  std::vector<std::pair<std::size_t, std::size_t>> bwd;
  for (EdgeId e = 0; e < aut.num_edges(); ++e)
    if (kept(e)) bwd.emplace_back(aut.edge(e).dst, aut.edge(e).src);
  const automata::SccInfo scc(aut, kept);
  CsrGraph rg(boost::edges_are_unsorted_multi_pass, bwd.begin(), bwd.end(), n);
  std::vector<boost::default_color_type> color(n, boost::white_color);
  auto cmap = boost::make_iterator_property_map(color.begin(), get(boost::vertex_index, rg));
  boost::queue<std::size_t> buffer;
  for (std::size_t s = 0; s < n; ++s) {
    if (!alive[s] || !scc.has_cycle(scc.of(s)) || (scc.marks(scc.of(s)) & all_acc) != all_acc)
      continue;
    if (color[s] != boost::white_color) continue;
    boost::breadth_first_visit(rg, s, buffer, boost::default_bfs_visitor(), cmap);
  }
  std::vector<bool> reach(n, false);
  for (std::size_t s = 0; s < n; ++s) reach[s] = alive[s] && color[s] != boost::white_color;
  return reach;
}

std::string state_label(const Automaton& aut, StateId s) {
  if (s < aut.state_names.size() && !aut.state_names[s].empty()) return aut.state_names[s];
  return std::to_string(s);
}

// Paper-mode progress: Σ_i distance (in edges) to the next edge of set i.
std::vector<std::uint32_t> distance_progress(const Arena& ar, const Automaton& aut) {
  std::vector<std::uint32_t> prog(aut.num_edges(), 0);
  unsigned n = aut.num_acc_sets();
  constexpr std::uint32_t kFar = 1u << 20;
  for (unsigned i = 0; i < n; ++i) {
    std::vector<std::uint32_t> d(aut.num_states(), kFar);
    std::deque<StateId> q;
    for (StateId s = 0; s < aut.num_states(); ++s)
      for (EdgeId e : aut.out(s))
        if (ar.live[e] && (aut.edge(e).acc >> i & 1u) && d[s] != 0) {
          d[s] = 0;
          q.push_back(s);
        }
    while (!q.empty()) {
      StateId s = q.front();
      q.pop_front();
      for (EdgeId e : ar.in[s]) {
        StateId p = aut.edge(e).src;
        if (d[p] == kFar) {
          d[p] = d[s] + 1;
          q.push_back(p);
        }
      }
    }
    for (EdgeId e = 0; e < aut.num_edges(); ++e) {
      const Edge& ed = aut.edge(e);
      std::uint32_t de = (ed.acc >> i & 1u) ? 0 : std::min(kFar, d[ed.dst] + 1);
      prog[e] =
          std::min<std::uint32_t>(prog[e] + de, std::numeric_limits<std::uint32_t>::max() / 2);
    }
  }
  return prog;
}

void fill_names(Automaton& kept, const Automaton& src, const std::vector<StateId>& old_of_new) {
  kept.state_names.clear();
  for (StateId o : old_of_new) kept.state_names.push_back(state_label(src, o));
}

// ---------------------------------------------------------------------------
// Paper mode.

void explain_paper(const Arena& ar, const Signature& sig, const detail::VarMap& vm,
                   const std::vector<bool>& alive, const std::vector<Removal>& removed, StateId s0,
                   Explanation& ex) {
  const Automaton& aut = *ar.aut;
  std::size_t n = aut.num_states();
  // Note [forcing depth]: rank 0 = removed because no accepting cycle is
  // reachable; rank j+1 = some valuation makes every enabled edge lead to
  // rank ≤ j (an environment attractor inside the removed set).  Every
  // removed state gets a rank: by induction on the removal order, a state
  // blocked in some round had a valuation whose enabled edges all led to
  // states removed before it.
  std::vector<std::uint32_t> rank(n, kUnranked);
  std::vector<ObservationBits> witness(n, 0);
  for (const Removal& r : removed)
    if (r.reason == RemovalReason::CannotReachAcceptance) rank[r.state] = 0;
  for (std::uint32_t layer = 1;; ++layer) {
    std::vector<std::pair<StateId, ObservationBits>> joined;
    for (StateId s = 0; s < n; ++s) {
      if (alive[s] || rank[s] != kUnranked) continue;
      auto o = blocking_valuation(ar, sig, vm, s, [&](EdgeId e) {
        StateId d = aut.edge(e).dst;
        return alive[d] || rank[d] == kUnranked;
      });
      if (o) joined.emplace_back(s, *o);
    }
    if (joined.empty()) break;
    for (auto [s, o] : joined) {
      rank[s] = layer;
      witness[s] = o;
    }
  }
  ex.forcing_depth = rank[s0] == kUnranked ? 0 : rank[s0];
  std::vector<bool> all(aut.num_edges(), true);
  std::vector<detail::Candidate> cands;
  StateId s = s0;
  while (rank[s] != kUnranked && rank[s] > 0) {
    ForcingStep st;
    st.state = s;
    st.observation = witness[s];
    detail::enabled_candidates(aut, ar.guard, ar.live, {}, s, witness[s], vm, cands);
    if (cands.empty()) {
      ex.prefix.push_back(st);
      ex.ends_in = RemovalReason::Blocked;
      ex.end_state = s;
      return;
    }
    // ltlc's most resistant answer: the successor of highest rank.
    const detail::Candidate* best = &cands.front();
    for (const detail::Candidate& c : cands)
      if (rank[c.successor] != kUnranked &&
          (rank[best->successor] == kUnranked || rank[c.successor] > rank[best->successor]))
        best = &c;
    st.edge = best->edge;
    st.controllers = best->controllers;
    ex.prefix.push_back(st);
    s = best->successor;
  }
  ex.ends_in = RemovalReason::CannotReachAcceptance;
  ex.end_state = s;
}

NonBlocking prune_paper(const Automaton& aut, Signature sig) {
  NonBlocking nb(Automaton(aut.dict()));
  nb.mode = Mode::Paper;
  nb.signature = std::move(sig);
  const Signature& sg = nb.signature;
  Arena ar(aut, sg);
  detail::VarMap vm(sg, aut.props());
  std::size_t n = aut.num_states();
  std::vector<bool> alive(n, true);
  unsigned round = 0;

  auto acceptance_round = [&](std::vector<StateId>& fell) {
    std::vector<bool> reach = reaches_acceptance(ar, alive, aut.all_acc());
    for (StateId s = 0; s < n; ++s)
      if (alive[s] && !reach[s]) {
        alive[s] = false;
        fell.push_back(s);
        nb.removed.push_back({s, round, RemovalReason::CannotReachAcceptance, std::nullopt});
      }
  };

  std::vector<StateId> fell;
  acceptance_round(fell);
  std::deque<StateId> work;
  std::vector<bool> queued(n, false);
  auto push = [&](StateId s) {
    if (alive[s] && !queued[s]) {
      queued[s] = true;
      work.push_back(s);
    }
  };
  auto push_preds = [&](StateId s) {
    for (EdgeId e : ar.in[s]) push(aut.edge(e).src);
  };
  for (StateId s = 0; s < n; ++s) push(s);
  for (;;) {
    check_cancel();
    ++round;  // a blocking round, to its fixpoint
    bool any = false;
    while (!work.empty()) {
      StateId s = work.front();
      work.pop_front();
      queued[s] = false;
      if (!alive[s]) continue;
      auto o = blocking_valuation(ar, sg, vm, s, [&](EdgeId e) { return alive[aut.edge(e).dst]; });
      if (!o) continue;
      alive[s] = false;
      any = true;
      nb.removed.push_back({s, round, RemovalReason::Blocked, o});
      push_preds(s);
    }
    if (!any) break;
    ++round;  // an acceptance round inside what is left
    fell.clear();
    acceptance_round(fell);
    if (fell.empty()) break;
    for (StateId s : fell) push_preds(s);
  }
  nb.rounds = round + 1;

  std::vector<StateId> old_of_new;
  nb.automaton = automata::restrict_states(aut, alive, &old_of_new);
  fill_names(nb.automaton, aut, old_of_new);
  nb.original_state = old_of_new;
  nb.level.assign(old_of_new.size(), 0);
  nb.kept = alive;
  // restrict_states keeps the edges between kept states in source order.
  for (StateId o : old_of_new)
    for (EdgeId e : aut.out(o))
      if (alive[aut.edge(e).dst]) nb.original_edge.push_back(e);
  nb.strategy_edge.assign(nb.automaton.num_edges(), true);
  Arena kept_arena(nb.automaton, sg);
  nb.progress = distance_progress(kept_arena, nb.automaton);
  nb.status =
      nb.automaton.initial_states().empty() ? Realizability::MustRefine : Realizability::Realizable;
  if (nb.status == Realizability::MustRefine && !aut.initial_states().empty()) {
    Explanation ex;
    explain_paper(ar, sg, vm, alive, nb.removed, aut.initial_states().front(), ex);
    nb.explanation = std::move(ex);
  }
  return nb;
}

}  // namespace

NonBlocking prune(const Automaton& aut, const PruneOptions& options) {
  if (options.mode == Mode::Game) {
    // Note [explicit safety game]: without acceptance sets and assumptions the game is a
    // safety game, whose winning region is the greatest set with ∀O ∃C an edge into it:
    // the paper's pruning, computed state by state on the explicit automaton.  The
    // symbolic arena places the state bits below the propositions, so its transition
    // relation can be exponential where the explicit automaton is small (a phase chain
    // of n phases: each state reads its own c_i and o_i; docs/synthesis.md, "Chosen-edge
    // synthesis").  When nothing is removed the two results are the same (every edge a
    // strategy edge of progress 0, memory 0, rank 0; tested: Gr1.ExplicitSafetyGameEqualsSymbolic);
    // otherwise the symbolic game runs for its counter-strategy and its removal reasons.
    if (aut.num_acc_sets() == 0 && options.assumptions.empty() && !aut.initial_states().empty()) {
      NonBlocking nb = prune_paper(aut, signature_of(aut, options.unspecified_as));
      // The symbolic game also drops the edges that the global predicate disables.
      bool live_edges = true;
      for (const automata::Edge& e : nb.automaton.edges())
        live_edges =
            live_edges && (nb.signature.globals.empty()
                               ? e.cond != bddfalse
                               : bdd_restrict(e.cond, nb.signature.global_cube) != bddfalse);
      if (nb.status == Realizability::Realizable && nb.removed.empty() && live_edges) {
        // What solve_gr1 records for a safety game: one trivial justice (every edge), so
        // every winning state is in the first layer (rank 1) and every edge is progress.
        nb.mode = Mode::Game;
        nb.monitor_state.assign(nb.automaton.num_states(), {});
        nb.state_rank.assign(nb.automaton.num_states(), 1);
        nb.progress.assign(nb.automaton.num_edges(), 0);
        nb.rounds = 1;
        return nb;
      }
    }
    Gr1Options g;
    g.unspecified_as = options.unspecified_as;
    return solve_gr1(aut, options.assumptions, g);
  }
  return prune_paper(aut, signature_of(aut, options.unspecified_as));
}

std::string explain(const Automaton& aut, const NonBlocking& nb) {
  if (nb.status == Realizability::Realizable) return {};
  const Signature& sig = nb.signature;
  std::string out = "the specification must be refined: ";
  out += nb.mode == Mode::Paper ? "the largest non-blocking sub-automaton has no initial state\n"
                                : "the environment wins the game from the initial state\n";
  for (const Removal& r : nb.removed) {
    out += "  state " + state_label(aut, r.state) + ": ";
    switch (r.reason) {
      case RemovalReason::CannotReachAcceptance:
        out += "cannot reach an accepting cycle";
        break;
      case RemovalReason::Blocked:
        out += "blocked under " + observation_to_string(sig, *r.blocking_observation) +
               " (no controller vector enables an edge into the kept states)";
        break;
      case RemovalReason::Losing:
        out += "losing (the environment can prevent acceptance)";
        break;
    }
    if (nb.mode == Mode::Paper) out += " [round " + std::to_string(r.round) + "]";
    out += "\n";
  }
  if (!nb.explanation) return out;
  const Explanation& ex = *nb.explanation;
  auto where = [&](StateId s, const std::vector<StateId>& monitors) {
    std::string t = state_label(aut, s);
    if (!monitors.empty()) {
      t += " (assumption monitors in";
      for (StateId m : monitors) t += " " + std::to_string(m);
      t += ")";
    }
    return t;
  };
  auto step_text = [&](const ForcingStep& st) {
    std::string t = "    at " + where(st.state, st.monitors);
    t += " the environment plays " + observation_to_string(sig, st.observation);
    if (st.edge) {
      const Edge& ed = aut.edge(*st.edge);
      t += "; ltlc answers " + controllers_to_string(sig, st.controllers) + " to " +
           state_label(aut, ed.dst);
    } else {
      t += "; no controller vector enables any edge";
    }
    return t + "\n";
  };
  if (nb.mode == Mode::Paper) {
    out += "  the environment forces this in " + std::to_string(ex.forcing_depth) +
           " observation(s), e.g.:\n";
    for (const ForcingStep& st : ex.prefix) out += step_text(st);
    if (ex.ends_in == RemovalReason::CannotReachAcceptance)
      out += "    from " + state_label(aut, ex.end_state) + " no accepting cycle is reachable\n";
  } else {
    out += "  the environment's counter-strategy, played against ltlc's default answers:\n";
    for (const ForcingStep& st : ex.prefix) out += step_text(st);
    if (!ex.cycle.empty()) {
      out += "  then forever (no edge of acceptance set " +
             std::to_string(ex.avoided_set.value_or(0)) +
             (nb.monitor_names.empty() ? "" : ", while every assumption holds") + "):\n";
      for (const ForcingStep& st : ex.cycle) out += step_text(st);
    }
  }
  return out;
}

}  // namespace ltlc::synthesis
