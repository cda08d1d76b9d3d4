#include "synthesis/delta_io.h"

#include <bit>
#include <nlohmann/json.hpp>

namespace ltlc::synthesis {

namespace {

using Json = nlohmann::ordered_json;

Json vector_json(const Signature& sig, ControllerBits v) {
  Json a = Json::array();
  for (std::size_t i = 0; i < sig.controllers.size(); ++i) a.push_back((v >> i & 1u) ? 1 : 0);
  return a;
}

Json names_json(const std::vector<std::string>& names, const runtime::Bits& bits) {
  Json a = Json::array();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (bits >> i & 1u) a.push_back(names[i]);
  return a;
}

Json choice_json(const Signature& sig, const Choice& c) {
  Json j;
  j["controllers"] = vector_json(sig, c.controllers);
  j["free"] = names_json(sig.controller_names, c.free);
  j["successor"] = c.successor;
  j["edge"] = c.edge;
  return j;
}

std::string role_name(const Signature& sig, std::size_t ap) {
  auto has = [ap](const std::vector<std::size_t>& v) {
    return std::find(v.begin(), v.end(), ap) != v.end();
  };
  if (has(sig.controllers)) return "controller";
  if (has(sig.globals)) return "global";
  return "observation";
}

}  // namespace

namespace {

std::string input_name(const automata::Automaton* input, StateId s) {
  if (input && s < input->state_names.size() && !input->state_names[s].empty())
    return input->state_names[s];
  return std::to_string(s);
}

Json observations_json(const Signature& sig, ObservationBits o) {
  Json obs = Json::object();
  for (std::size_t b = 0; b < sig.observations.size(); ++b)
    obs[sig.observation_names[b]] = static_cast<bool>(o >> b & 1u);
  return obs;
}

Json steps_json(const NonBlocking& nb, const std::vector<ForcingStep>& steps,
                const automata::Automaton* input) {
  Json a = Json::array();
  for (const ForcingStep& st : steps) {
    Json x;
    x["state"] = st.state;
    x["name"] = input_name(input, st.state);
    if (nb.mode == Mode::Game) x["level"] = st.level;
    if (!st.monitors.empty()) x["monitors"] = st.monitors;
    x["observations"] = observations_json(nb.signature, st.observation);
    if (st.edge) {
      x["edge"] = *st.edge;
      x["controllers"] = vector_json(nb.signature, st.controllers);
    } else {
      x["edge"] = nullptr;
      x["controllers"] = nullptr;
    }
    a.push_back(x);
  }
  return a;
}

}  // namespace

std::string delta_to_json(const NonBlocking& nb, const DeltaTable& t, const Diagnostics& warnings,
                          const automata::Automaton* input,
                          const std::vector<std::pair<std::string, std::string>>& meanings) {
  const Signature& sig = t.signature;
  const automata::Automaton& aut = nb.automaton;
  Json j;
  j["schema"] = kDeltaSchema;
  j["mode"] = to_string(nb.mode);
  j["policy"] = to_string(t.policy);
  // Schema 2: on a nondeterministic kept automaton the successor is Δ's choice, not a
  // function of the letter (docs/synthesis.md, "Chosen-edge synthesis").
  j["edge_choice"] = nb.automaton.is_deterministic() ? "deterministic" : "chosen";
  j["status"] = nb.status == Realizability::Realizable ? "realizable" : "must-refine";
  Json props = Json::array();
  for (std::size_t ap : aut.aps()) {
    Json p;
    p["name"] = aut.props().name(ap);
    p["role"] = role_name(sig, ap);
    p["declared"] = automata::to_string(aut.props().role(ap));
    props.push_back(p);
  }
  j["propositions"] = props;
  j["observations"] = sig.observation_names;
  j["controllers"] = sig.controller_names;
  j["acceptance_sets"] = aut.num_acc_sets();
  if (!nb.monitor_names.empty()) j["assumptions"] = nb.monitor_names;
  j["initial_states"] = aut.initial_states();
  if (t.initial)
    j["initial"] = *t.initial;
  else
    j["initial"] = nullptr;
  Json states = Json::array();
  for (StateId s = 0; s < t.num_states(); ++s) {
    Json st;
    st["id"] = s;
    st["name"] = t.state_names[s];
    for (const auto& [name, formula] : meanings)
      if (name == t.state_names[s]) st["formula"] = formula;
    if (s < nb.original_state.size()) st["original"] = nb.original_state[s];
    if (s < nb.level.size()) st["level"] = nb.level[s];
    if (s < nb.monitor_state.size() && !nb.monitor_state[s].empty())
      st["monitors"] = nb.monitor_state[s];
    if (s < nb.state_rank.size() && aut.num_acc_sets() > 0) st["rank"] = nb.state_rank[s];
    const DeltaTable::Row& r = t.rows[s];
    st["reads"] = names_json(sig.observation_names, r.reads);
    Json entries = Json::array();
    std::uint32_t n = std::uint32_t{1} << runtime::popcount(r.reads);
    for (std::uint32_t i = 0; i < n; ++i) {
      ObservationBits o = unpack_bits(i, r.reads);
      const DeltaTable::Cell& c = t.cells[r.first_cell + i];
      Json e;
      Json obs = Json::object();
      for (std::size_t b = 0; b < sig.observations.size(); ++b)
        if (r.reads >> b & 1u) obs[sig.observation_names[b]] = static_cast<bool>(o >> b & 1u);
      e["observations"] = obs;
      if (c.num_choices == 0) {
        e["choice"] = nullptr;
      } else {
        e["choice"] = choice_json(sig, t.choices[c.first_choice]);
      }
      Json alts = Json::array();
      for (std::uint32_t k = 1; k < c.num_choices; ++k)
        alts.push_back(choice_json(sig, t.choices[c.first_choice + k]));
      e["tied"] = alts;
      Json en = Json::array();
      for (std::uint32_t k = 0; k < c.num_cubes; ++k) {
        const EnabledCube& cb = t.cubes[c.first_cube + k];
        Json x;
        x["edge"] = cb.edge;
        x["successor"] = cb.successor;
        x["progress"] = cb.edge < t.edge_progress.size() ? t.edge_progress[cb.edge] : 0;
        Json req = Json::object();
        for (std::size_t b = 0; b < sig.controllers.size(); ++b)
          if (cb.mask >> b & 1u) req[sig.controller_names[b]] = (cb.value >> b & 1u) ? 1 : 0;
        x["requires"] = req;
        en.push_back(x);
      }
      e["enabled"] = en;
      entries.push_back(e);
    }
    st["entries"] = entries;
    states.push_back(st);
  }
  j["states"] = states;
  Json edges = Json::array();
  for (EdgeId e = 0; e < aut.num_edges(); ++e) {
    const automata::Edge& ed = aut.edge(e);
    Json x;
    x["id"] = e;
    x["src"] = ed.src;
    x["dst"] = ed.dst;
    x["guard"] = automata::guard_to_string(aut, ed.cond);
    Json acc = Json::array();
    for (unsigned i = 0; i < aut.num_acc_sets(); ++i)
      if (ed.acc >> i & 1u) acc.push_back(i);
    x["acc"] = acc;
    x["strategy"] = e < nb.strategy_edge.size() ? static_cast<bool>(nb.strategy_edge[e]) : true;
    x["progress"] = e < t.edge_progress.size() ? t.edge_progress[e] : 0;
    edges.push_back(x);
  }
  j["edges"] = edges;
  Json removed = Json::array();
  for (const Removal& r : nb.removed) {
    Json x;
    x["state"] = r.state;
    x["name"] = input_name(input, r.state);
    x["round"] = r.round;
    x["reason"] = to_string(r.reason);
    if (r.blocking_observation)
      x["blocking_observations"] = observations_json(sig, *r.blocking_observation);
    removed.push_back(x);
  }
  j["removed"] = removed;
  if (nb.explanation) {
    const Explanation& ex = *nb.explanation;
    Json x;
    x["forcing_depth"] = ex.forcing_depth;
    x["ends_in"] = to_string(ex.ends_in);
    x["end_state"] = ex.end_state;
    x["end_name"] = input_name(input, ex.end_state);
    if (!ex.end_monitors.empty()) x["end_monitors"] = ex.end_monitors;
    if (ex.avoided_set) x["avoided_set"] = *ex.avoided_set;
    x["prefix"] = steps_json(nb, ex.prefix, input);
    x["cycle"] = steps_json(nb, ex.cycle, input);
    j["explanation"] = x;
  } else {
    j["explanation"] = nullptr;
  }
  Json ws = Json::array();
  for (const Diagnostic& d : warnings) {
    Json w;
    w["code"] = d.code;
    w["message"] = d.message;
    ws.push_back(w);
  }
  j["warnings"] = ws;
  return j.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace) + "\n";
}

namespace {

std::string cell_text(const NonBlocking& nb, const DeltaTable& t, StateId s, ObservationBits o) {
  auto best = t.best(s, o);
  // In the game with assumptions an empty cell is an observation the
  // assumptions rule out (no allowed letter), not a block of ltlc's.
  if (best.empty()) return nb.monitor_names.empty() ? "blocked" : "—";
  const Choice& c = best.front();
  const Signature& sig = t.signature;
  std::string v = c.controllers == 0 ? "∅" : controllers_to_string(sig, c.controllers);
  return v + " → " + t.state_names[c.successor];
}

std::string valuation_header(const Signature& sig, ObservationBits o) {
  if (sig.observations.empty()) return "(any)";
  std::string h;
  for (std::size_t i = 0; i < sig.observations.size(); ++i) {
    if (i) h += " ";
    h += (o >> i & 1u) ? "" : "¬";
    h += sig.observation_names[i];
  }
  return h;
}

std::string md_escape(const std::string& s) {
  std::string r;
  for (char ch : s) {
    if (ch == '|')
      r += "\\|";
    else
      r += ch;
  }
  return r;
}

}  // namespace

std::string delta_to_markdown(const NonBlocking& nb, const DeltaTable& t,
                              const std::vector<std::pair<std::string, std::string>>& meanings) {
  const Signature& sig = t.signature;
  std::string out = "# Δ(s, O)\n\n";
  out += "Mode `" + std::string(to_string(nb.mode)) + "`, policy `" + to_string(t.policy) + "`. ";
  out += "Controller vectors are ordered (";
  for (std::size_t i = 0; i < sig.controller_names.size(); ++i) {
    if (i) out += ", ";
    out += sig.controller_names[i];
  }
  out +=
      "); `∅` means no controller is required (the set of active controllers is empty); "
      "`→ X` is the successor state.";
  if (t.initial) out += " Initial state: " + md_escape(t.state_names[*t.initial]) + ".";
  out += "\n\n";
  if (sig.observations.size() <= 6) {
    std::uint32_t n = std::uint32_t{1} << sig.observations.size();
    out += "| Δ |";
    for (std::uint32_t o = 0; o < n; ++o) out += " " + md_escape(valuation_header(sig, o)) + " |";
    out += "\n|---|";
    for (std::uint32_t o = 0; o < n; ++o) out += "---|";
    out += "\n";
    for (StateId s = 0; s < t.num_states(); ++s) {
      out += "| " + md_escape(t.state_names[s]) + " |";
      for (std::uint32_t o = 0; o < n; ++o) out += " " + md_escape(cell_text(nb, t, s, o)) + " |";
      out += "\n";
    }
  } else {
    out += "| state | observations read | Δ |\n|---|---|---|\n";
    for (StateId s = 0; s < t.num_states(); ++s) {
      const DeltaTable::Row& r = t.rows[s];
      std::uint32_t n = std::uint32_t{1} << runtime::popcount(r.reads);
      for (std::uint32_t i = 0; i < n; ++i) {
        ObservationBits o = unpack_bits(i, r.reads);
        out += "| " + md_escape(t.state_names[s]) + " | " +
               md_escape(observation_to_string(sig, o, r.reads)) + " | " +
               md_escape(cell_text(nb, t, s, o)) + " |\n";
      }
    }
  }
  if (!nb.monitor_names.empty()) {
    out +=
        "\n`—`: an observation the assumptions rule out (the environment broke one). A state "
        "name is the task automaton's state, then the state of each assumption monitor with "
        "more than one state, then `#j`, the acceptance set pursued next (with two or more). "
        "Assumptions, in order:\n\n";
    for (std::size_t k = 0; k < nb.monitor_names.size(); ++k)
      out += std::to_string(k + 1) + ". `" + md_escape(nb.monitor_names[k]) + "`\n";
  }
  if (!meanings.empty()) {
    out += "\nStates (each stands for the LTL formula that must still hold from it):\n\n";
    for (const auto& [name, formula] : meanings)
      out += "* " + md_escape(name) + ": `" + formula + "`\n";
  }
  return out;
}

}  // namespace ltlc::synthesis
