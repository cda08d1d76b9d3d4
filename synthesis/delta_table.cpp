#include "synthesis/delta_table.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <tuple>

#include "frontend/diagnostic_codes.h"
#include "synthesis/guard_walk.h"

namespace ltlc::synthesis {

const char* to_string(Policy p) { return p == Policy::Sticky ? "sticky" : "fewest-first"; }

Policy default_policy(const NonBlocking& nb) {
  return nb.mode == Mode::Game && nb.automaton.num_acc_sets() > 0 ? Policy::Sticky
                                                                  : Policy::FewestFirst;
}

const char* to_string(StepStatus s) {
  switch (s) {
    case StepStatus::Ok:
      return "ok";
    case StepStatus::NoActivatableLabel:
      return "no-activatable-label";
    case StepStatus::InvalidState:
      return "invalid-state";
  }
  return "ok";
}

const DeltaTable::Cell& DeltaTable::cell(StateId s, ObservationBits o) const {
  const Row& r = rows.at(s);
  return cells[r.first_cell + pack_bits(o, r.reads)];
}

std::span<const Choice> DeltaTable::best(StateId s, ObservationBits o) const {
  const Cell& c = cell(s, o);
  return {choices.data() + c.first_choice, c.num_choices};
}

std::span<const EnabledCube> DeltaTable::enabled(StateId s, ObservationBits o) const {
  const Cell& c = cell(s, o);
  return {cubes.data() + c.first_cube, c.num_cubes};
}

DeltaTable build_delta(const NonBlocking& nb, const DeltaOptions& options) {
  const automata::Automaton& aut = nb.automaton;
  DeltaTable t;
  t.policy = options.policy;
  t.signature = nb.signature;
  t.edge_progress = nb.progress;
  t.edge_progress.resize(aut.num_edges(), 0);
  for (StateId s = 0; s < aut.num_states(); ++s)
    t.state_names.push_back(s < aut.state_names.size() ? aut.state_names[s] : std::to_string(s));
  const Signature& sig = t.signature;
  detail::VarMap vm(sig, aut.props());
  std::vector<bdd> guards;
  std::vector<bool> allowed(aut.num_edges(), false), dwell(aut.num_edges(), false);
  guards.reserve(aut.num_edges());
  for (EdgeId e = 0; e < aut.num_edges(); ++e) {
    const automata::Edge& ed = aut.edge(e);
    guards.push_back(sig.globals.empty() ? ed.cond : bdd_restrict(ed.cond, sig.global_cube));
    allowed[e] = guards.back() != bddfalse && (e >= nb.strategy_edge.size() || nb.strategy_edge[e]);
    // Note [dwell edges]: the other edges into kept states whose target is
    // no worse in the strategy's rank (progress holds the target's rank).
    dwell[e] = guards.back() != bddfalse && !allowed[e] && ed.src < nb.state_rank.size() &&
               e < nb.progress.size() && nb.progress[e] <= nb.state_rank[ed.src];
  }
  const ControllerBits all = sig.all_controllers();
  std::vector<detail::Candidate> cands;
  t.rows.resize(aut.num_states());
  for (StateId s = 0; s < aut.num_states(); ++s) {
    ObservationBits reads = 0;
    for (EdgeId e : aut.out(s))
      if (allowed[e] || dwell[e]) reads |= detail::support_observations(guards[e], vm);
    if (static_cast<unsigned>(runtime::popcount(reads)) > options.max_read_observations)
      throw InvalidArgument("build_delta: state " + t.state_names[s] + " reads " +
                            std::to_string(runtime::popcount(reads)) +
                            " observations; the explicit table allows " +
                            std::to_string(options.max_read_observations));
    t.rows[s] = {reads, static_cast<std::uint32_t>(t.cells.size())};
    std::uint32_t ncells = std::uint32_t{1} << runtime::popcount(reads);
    for (std::uint32_t idx = 0; idx < ncells; ++idx) {
      ObservationBits o = unpack_bits(idx, reads);
      detail::enabled_candidates(aut, guards, allowed, t.edge_progress, s, o, vm, cands);
      DeltaTable::Cell c;
      c.first_cube = static_cast<std::uint32_t>(t.cubes.size());
      for (const detail::Candidate& k : cands)
        t.cubes.push_back({k.mask, k.value, k.successor, k.edge});
      c.num_cubes = static_cast<std::uint32_t>(cands.size());
      detail::best_choices(cands);
      c.first_choice = static_cast<std::uint32_t>(t.choices.size());
      for (const detail::Candidate& k : cands)
        t.choices.push_back({k.controllers, all & ~k.mask, k.successor, k.edge});
      c.num_choices = static_cast<std::uint32_t>(cands.size());
      detail::enabled_candidates(aut, guards, dwell, t.edge_progress, s, o, vm, cands);
      c.first_dwell = static_cast<std::uint32_t>(t.dwell_cubes.size());
      for (const detail::Candidate& k : cands)
        t.dwell_cubes.push_back({k.mask, k.value, k.successor, k.edge});
      c.num_dwell = static_cast<std::uint32_t>(cands.size());
      t.cells.push_back(c);
    }
  }
  return t;
}

namespace {

// Δ's tables as the runtime sees them (runtime/ltlc_runtime.h): the stepping
// code is the one the generated controllers embed.
runtime::DeltaTables<DeltaTable::Row, DeltaTable::Cell, Choice, EnabledCube, StateId, runtime::Bits>
view(const DeltaTable& t, std::span<const StateId> initial = {}) {
  return {t.rows.data(),
          t.rows.size(),
          t.cells.data(),
          t.choices.data(),
          t.cubes.data(),
          initial.data(),
          initial.size(),
          t.signature.all_controllers(),
          t.policy == Policy::Sticky};
}

StepResult from_runtime(const runtime::StepResult& r) {
  return {r.next, r.controllers, r.free, r.edge, static_cast<StepStatus>(r.status)};
}

}  // namespace

StepResult step(const DeltaTable& table, StateId current, ObservationBits obs,
                ControllerBits current_vector) {
  return from_runtime(runtime::step(view(table), current, obs, current_vector));
}

StepResult step_dwelling(const DeltaTable& table, StateId current, ObservationBits obs,
                         ControllerBits current_vector) {
  if (current >= table.rows.size())
    return {current, current_vector, 0, 0, StepStatus::InvalidState};
  const DeltaTable::Row& row = table.rows[current];
  const DeltaTable::Cell& c = table.cells[row.first_cell + pack_bits(obs, row.reads)];
  if (c.num_choices == 0) return {current, current_vector, 0, 0, StepStatus::NoActivatableLabel};
  const ControllerBits all = table.signature.all_controllers();
  for (const auto& [list, first, n] : {std::tuple{&table.cubes, c.first_cube, c.num_cubes},
                                       std::tuple{&table.dwell_cubes, c.first_dwell, c.num_dwell}})
    for (std::uint32_t i = 0; i < n; ++i) {
      const EnabledCube& k = (*list)[first + i];
      if ((current_vector & k.mask) == k.value)
        return {k.successor, current_vector & all, all & ~k.mask, k.edge, StepStatus::Ok};
    }
  return step(table, current, obs, current_vector);
}

ControllerBits apply_lookahead(const DeltaTable& table, const StepResult& r, ObservationBits obs) {
  const runtime::StepResult raw{r.next, r.controllers, r.free, r.edge,
                                static_cast<runtime::StepStatus>(r.status)};
  return runtime::apply_lookahead(view(table), raw, obs);
}

DeltaStepper::DeltaStepper(const DeltaTable& table, bool lookahead, std::uint64_t dwell_samples)
    : table_(&table), lookahead_(lookahead), dwell_(dwell_samples) {}

StepResult DeltaStepper::step(StateId current, ObservationBits obs, ControllerBits current_vector) {
  const bool dwelling = started_ && since_switch_ < dwell_;
  StepResult r = dwelling ? step_dwelling(*table_, current, obs, current_vector)
                          : synthesis::step(*table_, current, obs, current_vector);
  if (r.status != StepStatus::Ok) return r;
  const bool kept =
      dwelling && r.controllers == (current_vector & table_->signature.all_controllers());
  if (lookahead_ && !kept) r.controllers = apply_lookahead(*table_, r, obs);
  since_switch_ = started_ && r.controllers == current_vector ? since_switch_ + 1 : 1;
  started_ = true;
  return r;
}

std::uint64_t dwell_samples_for(double seconds, double period) {
  if (!(seconds > 0) || !(period > 0)) return 0;
  return static_cast<std::uint64_t>(std::ceil(seconds / period - 1e-9));
}

std::optional<StateId> choose_initial(const NonBlocking& nb, const DeltaTable& table,
                                      ObservationBits o0) {
  const runtime::InitialChoice c =
      runtime::choose_initial(view(table, nb.automaton.initial_states()), o0);
  if (!c.found) return std::nullopt;
  return c.state;
}

namespace {

std::string name_list(const std::vector<std::string>& names) {
  std::string out;
  std::size_t shown = std::min<std::size_t>(names.size(), 10);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i) out += ", ";
    out += names[i];
  }
  if (names.size() > shown) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return out;
}

// The closed loop of Δ from `initial` over (state, current vector), every
// observation valuation, with the docs/errata.md E6 lookahead as the simulator applies it;
// a reachable cycle whose edges all miss some acceptance set i, rendered as
// "A -(o)-> B -(!o)-> A".  Tarjan on the graph without the edges of set i.
std::optional<std::pair<unsigned, std::string>> non_accepting_cycle(const NonBlocking& nb,
                                                                    const DeltaTable& table,
                                                                    StateId initial) {
  const Signature& sig = table.signature;
  struct Arc {
    std::size_t to;
    automata::AccMarks acc;
    ObservationBits obs;
  };
  std::map<std::pair<StateId, ControllerBits>, std::size_t> id;
  std::vector<std::pair<StateId, ControllerBits>> nodes;
  std::vector<std::vector<Arc>> arcs;
  std::vector<std::size_t> work;
  auto get = [&](StateId s, ControllerBits v) {
    auto [it, fresh] = id.emplace(std::make_pair(s, v), nodes.size());
    if (fresh) {
      nodes.emplace_back(s, v);
      arcs.emplace_back();
      work.push_back(it->second);
    }
    return it->second;
  };
  constexpr std::size_t kLimit = 100000;
  get(initial, 0);
  while (!work.empty() && nodes.size() < kLimit) {
    std::size_t u = work.back();
    work.pop_back();
    auto [s, v] = nodes[u];
    const DeltaTable::Row& r = table.rows[s];
    std::uint32_t n = std::uint32_t{1} << runtime::popcount(r.reads);
    for (std::uint32_t k = 0; k < n; ++k) {
      ObservationBits o = unpack_bits(k, r.reads);
      StepResult res = step(table, s, o, v);
      if (res.status != StepStatus::Ok) continue;
      std::size_t to = get(res.next, apply_lookahead(table, res, o));
      arcs[u].push_back({to, nb.automaton.edge(res.edge).acc, o});
    }
  }
  const std::size_t n = nodes.size();
  for (unsigned set = 0; set < nb.automaton.num_acc_sets(); ++set) {
    std::vector<int> idx(n, -1), low(n, 0), comp(n, -1);
    std::vector<bool> on(n, false);
    std::vector<std::size_t> st;
    int counter = 0, ncomp = 0;
    // Iterative Tarjan (the graph can be deep).
    for (std::size_t root = 0; root < n; ++root) {
      if (idx[root] >= 0) continue;
      std::vector<std::pair<std::size_t, std::size_t>> call{{root, 0}};
      idx[root] = low[root] = counter++;
      st.push_back(root);
      on[root] = true;
      while (!call.empty()) {
        auto& [u, k] = call.back();
        if (k < arcs[u].size()) {
          const Arc& a = arcs[u][k++];
          if ((a.acc >> set) & 1u) continue;
          if (idx[a.to] < 0) {
            idx[a.to] = low[a.to] = counter++;
            st.push_back(a.to);
            on[a.to] = true;
            call.push_back({a.to, 0});
          } else if (on[a.to]) {
            low[u] = std::min(low[u], idx[a.to]);
          }
          continue;
        }
        if (low[u] == idx[u]) {
          for (;;) {
            std::size_t w = st.back();
            st.pop_back();
            on[w] = false;
            comp[w] = ncomp;
            if (w == u) break;
          }
          ++ncomp;
        }
        std::size_t done = u;
        call.pop_back();
        if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
      }
    }
    for (std::size_t u = 0; u < n; ++u)
      for (const Arc& a : arcs[u]) {
        if (((a.acc >> set) & 1u) || comp[a.to] != comp[u]) continue;
        // A cycle through this arc: BFS inside the component from its
        // target back to u.
        std::vector<std::size_t> prev(n, n);
        std::vector<ObservationBits> via(n, 0);
        std::vector<bool> seen(n, false);
        std::deque<std::size_t> q{a.to};
        seen[a.to] = true;
        bool found = a.to == u;
        while (!q.empty() && !found) {
          std::size_t x = q.front();
          q.pop_front();
          for (const Arc& b : arcs[x]) {
            if (((b.acc >> set) & 1u) || comp[b.to] != comp[u] || seen[b.to]) continue;
            seen[b.to] = true;
            prev[b.to] = x;
            via[b.to] = b.obs;
            if (b.to == u) {
              found = true;
              break;
            }
            q.push_back(b.to);
          }
        }
        auto hop = [&](std::size_t from, ObservationBits o, std::size_t to) {
          const ObservationBits reads = table.rows[nodes[from].first].reads;
          return " -(" + (reads ? observation_to_string(sig, o, reads) : std::string("any")) +
                 ")-> " + table.state_names[nodes[to].first];
        };
        std::vector<std::size_t> back;  // the targets from a.to (excluded) to u
        for (std::size_t x = u; x != a.to; x = prev[x]) back.push_back(x);
        std::reverse(back.begin(), back.end());
        std::string text = table.state_names[nodes[u].first] + hop(u, a.obs, a.to);
        for (std::size_t x : back) text += hop(prev[x], via[x], x);
        return std::make_pair(set, text);
      }
  }
  return std::nullopt;
}

}  // namespace

Diagnostics delta_warnings(const automata::Automaton& input, const NonBlocking& nb,
                           const DeltaTable& table, std::optional<StateId> initial) {
  Diagnostics out;
  const Signature& sig = table.signature;
  ControllerBits activated = 0;
  for (const Choice& c : table.choices) activated |= c.controllers;
  for (std::size_t i = 0; i < sig.controllers.size(); ++i)
    if (!(activated >> i & 1u))
      out.warning("controller-never-activated", {},
                  "controller '" + sig.controller_names[i] + "' is never activated by Δ");
  ObservationBits read = 0;
  for (const DeltaTable::Row& r : table.rows) read |= r.reads;
  for (std::size_t i = 0; i < sig.observations.size(); ++i)
    if (!(read >> i & 1u))
      out.warning("observation-never-read", {},
                  "observation '" + sig.observation_names[i] + "' is never read by Δ");
  {
    std::vector<bool> reach(input.num_states(), false);
    for (StateId s : automata::reachable_states(input)) reach[s] = true;
    std::vector<std::string> names;
    for (StateId s = 0; s < input.num_states(); ++s)
      if (!reach[s])
        names.push_back(s < input.state_names.size() && !input.state_names[s].empty()
                            ? input.state_names[s]
                            : std::to_string(s));
    if (!names.empty())
      out.warning(
          "state-unreachable", {},
          std::to_string(names.size()) +
              " automaton state(s) unreachable from the initial state: " + name_list(names));
  }
  if (initial && *initial < table.num_states()) {
    std::vector<bool> seen(table.num_states(), false);
    std::deque<StateId> q{*initial};
    seen[*initial] = true;
    auto visit = [&](StateId d) {
      if (!seen[d]) {
        seen[d] = true;
        q.push_back(d);
      }
    };
    while (!q.empty()) {
      StateId s = q.front();
      q.pop_front();
      const DeltaTable::Row& r = table.rows[s];
      std::uint32_t n = std::uint32_t{1} << runtime::popcount(r.reads);
      for (std::uint32_t i = 0; i < n; ++i) {
        const DeltaTable::Cell& c = table.cells[r.first_cell + i];
        for (std::uint32_t k = 0; k < c.num_choices; ++k)
          visit(table.choices[c.first_choice + k].successor);
        if (table.policy == Policy::Sticky)
          for (std::uint32_t k = 0; k < c.num_cubes; ++k)
            visit(table.cubes[c.first_cube + k].successor);
      }
    }
    std::vector<std::string> names;
    for (StateId s = 0; s < table.num_states(); ++s)
      if (!seen[s]) names.push_back(table.state_names[s]);
    if (!names.empty())
      out.warning("state-unreachable-under-delta", {},
                  std::to_string(names.size()) + " kept state(s) never entered under Δ from " +
                      table.state_names[*initial] + ": " + name_list(names));
  }
  if (nb.mode == Mode::Paper && nb.automaton.num_acc_sets() > 0 && initial &&
      *initial < table.num_states())
    if (auto cycle = non_accepting_cycle(nb, table, *initial))
      out.warning(diag::delta_non_accepting_cycle, {},
                  "paper mode ignores acceptance, and Δ can run forever without acceptance set " +
                      std::to_string(cycle->first) + ": " + cycle->second +
                      " (the game mode, the default, guarantees acceptance)");
  return out;
}

}  // namespace ltlc::synthesis
