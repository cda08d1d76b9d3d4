#include "synthesis/delta_table.h"

#include <algorithm>
#include <bit>
#include <deque>

#include "synthesis/guard_walk.h"

namespace ltlc::synthesis {

const char* to_string(Policy p) { return p == Policy::Sticky ? "sticky" : "fewest-first"; }

const char* to_string(StepStatus s) {
  switch (s) {
    case StepStatus::Ok: return "ok";
    case StepStatus::NoActivatableLabel: return "no-activatable-label";
    case StepStatus::InvalidState: return "invalid-state";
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
  std::vector<bool> allowed(aut.num_edges(), false);
  guards.reserve(aut.num_edges());
  for (EdgeId e = 0; e < aut.num_edges(); ++e) {
    const automata::Edge& ed = aut.edge(e);
    guards.push_back(sig.globals.empty() ? ed.cond : bdd_restrict(ed.cond, sig.global_cube));
    allowed[e] = guards.back() != bddfalse && (e >= nb.strategy_edge.size() || nb.strategy_edge[e]);
  }
  const ControllerBits all = sig.all_controllers();
  std::vector<detail::Candidate> cands;
  t.rows.resize(aut.num_states());
  for (StateId s = 0; s < aut.num_states(); ++s) {
    ObservationBits reads = 0;
    for (EdgeId e : aut.out(s))
      if (allowed[e]) reads |= detail::support_observations(guards[e], vm);
    if (static_cast<unsigned>(std::popcount(reads)) > options.max_read_observations)
      throw InvalidArgument("build_delta: state " + t.state_names[s] + " reads " +
                            std::to_string(std::popcount(reads)) +
                            " observations; the explicit table allows " +
                            std::to_string(options.max_read_observations));
    t.rows[s] = {reads, static_cast<std::uint32_t>(t.cells.size())};
    std::uint32_t ncells = std::uint32_t{1} << std::popcount(reads);
    for (std::uint32_t idx = 0; idx < ncells; ++idx) {
      ObservationBits o = unpack_bits(idx, reads);
      detail::enabled_candidates(aut, guards, allowed, t.edge_progress, s, o, vm, cands);
      DeltaTable::Cell c;
      c.first_cube = static_cast<std::uint32_t>(t.cubes.size());
      for (const detail::Candidate& k : cands) t.cubes.push_back({k.mask, k.value, k.successor, k.edge});
      c.num_cubes = static_cast<std::uint32_t>(cands.size());
      detail::best_choices(cands);
      c.first_choice = static_cast<std::uint32_t>(t.choices.size());
      for (const detail::Candidate& k : cands)
        t.choices.push_back({k.controllers, all & ~k.mask, k.successor, k.edge});
      c.num_choices = static_cast<std::uint32_t>(cands.size());
      t.cells.push_back(c);
    }
  }
  return t;
}

namespace {

// Δ's tables as the runtime sees them (runtime/ltlc_runtime.h): the stepping
// code is the one the generated controllers embed.
runtime::DeltaTables<DeltaTable::Row, DeltaTable::Cell, Choice, EnabledCube, StateId> view(
    const DeltaTable& t, std::span<const StateId> initial = {}) {
  return {t.rows.data(),    t.rows.size(),  t.cells.data(),
          t.choices.data(), t.cubes.data(), initial.data(),
          initial.size(),   t.signature.all_controllers(),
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

ControllerBits apply_lookahead(const DeltaTable& table, const StepResult& r, ObservationBits obs) {
  const runtime::StepResult raw{r.next, r.controllers, r.free, r.edge,
                                static_cast<runtime::StepStatus>(r.status)};
  return runtime::apply_lookahead(view(table), raw, obs);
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
      out.warning("state-unreachable", {},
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
      std::uint32_t n = std::uint32_t{1} << std::popcount(r.reads);
      for (std::uint32_t i = 0; i < n; ++i) {
        const DeltaTable::Cell& c = table.cells[r.first_cell + i];
        for (std::uint32_t k = 0; k < c.num_choices; ++k)
          visit(table.choices[c.first_choice + k].successor);
        if (table.policy == Policy::Sticky)
          for (std::uint32_t k = 0; k < c.num_cubes; ++k) visit(table.cubes[c.first_cube + k].successor);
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
  (void)nb;
  return out;
}

}  // namespace ltlc::synthesis
