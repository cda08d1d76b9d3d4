#include "pipeline/compile.h"

#include <nlohmann/json.hpp>

#include "automata/dot.h"
#include "automata/hoa.h"
#include "pipeline/formation_checks.h"
#include "synthesis/delta_io.h"
#include "synthesis/delta_table.h"
#include "synthesis/law_data.h"

namespace ltlc::pipeline {

namespace {

// Paper Sec. III: the initial observation vector O_0 is the observers evaluated at the
// start configuration, all timers at 0.
runtime::Bits initial_observations(const spec::Spec& spec, const synthesis::Signature& sig) {
  const synthesis::LawData law =
      synthesis::law_data(spec, sig.observation_names, sig.controller_names);
  const std::vector<double> x = spec.start_state();
  const std::vector<double> timers(law.timer_names.size(), 0.0);
  std::vector<runtime::Truth> stack(law.observer_stack_size);
  return runtime::observe_bits(law.observation_program(), x.data(), timers.data(), stack.data());
}

void compile_checked(const spec::Spec& spec, const CompileOptions& options, Diagnostics& diags,
                     Compiled& out) {
  if (options.formation_checks) {
    check_formations(spec, diags);
    if (diags.has_errors()) return;
  }
  synthesis::PipelineResult pr =
      synthesis::compile_task(spec,
                              {.mode = options.mode,
                               .policy = options.policy,
                               .chosen_edge = options.chosen_edge,
                               .max_deterministic_states = options.max_deterministic_states},
                              diags);
  out.status = pr.status;
  out.explanation = std::move(pr.explanation);
  if (pr.status == synthesis::PipelineStatus::Error || !pr.task) {
    out.status = synthesis::PipelineStatus::Error;
    return;
  }
  synthesis::CompiledTask& t = *pr.task;
  out.initial_observations = initial_observations(spec, t.nb.signature);
  if (pr.status == synthesis::PipelineStatus::Ok) {
    t.table.initial = synthesis::choose_initial(t.nb, t.table, out.initial_observations);
    out.task = make_task(spec, t);
  }
  out.realizable = t.nb.status == synthesis::Realizability::Realizable && t.table.initial;
  // Δ's warnings only mean something for a table that will be used.
  if (out.realizable)
    out.warnings = synthesis::delta_warnings(t.input, t.nb, t.table, t.table.initial);
  out.synthesis = std::move(pr.task);
}

}  // namespace

Compiled compile(const spec::Spec& spec, const CompileOptions& options, Diagnostics& diags) {
  Compiled out;
  // Limits of the explicit Δ table (InvalidArgument) or of the BDD package (BddError)
  // are diagnostics, not crashes.
  try {
    compile_checked(spec, options, diags, out);
  } catch (const automata::BddError& e) {
    diags.error("bdd-error", {}, e.what());
    out = Compiled{};
  } catch (const InvalidArgument& e) {
    diags.error("synthesis-limit", {}, e.what());
    out = Compiled{};
  }
  return out;
}

CompileReport compile_report(const spec::Spec& spec, const Compiled& compiled) {
  CompileReport rep;
  if (!compiled.synthesis) return rep;
  const synthesis::CompiledTask& t = *compiled.synthesis;
  const automata::Automaton& aut = t.input;
  const synthesis::NonBlocking& nb = t.nb;
  const synthesis::DeltaTable& table = t.table;
  const synthesis::Signature& sig = nb.signature;
  const runtime::Bits o0 = compiled.initial_observations;
  rep.files = {
      {"automaton.hoa", automata::to_hoa(aut)},
      {"nonblocking.hoa", automata::to_hoa(nb.automaton)},
      {"automaton.dot", automata::to_dot(aut)},
      {"delta.json",
       synthesis::delta_to_json(nb, table, compiled.warnings, &aut, t.state_formulas)},
      {"delta.md", synthesis::delta_to_markdown(nb, table, t.state_formulas)},
  };
  nlohmann::ordered_json j;
  j["spec"] = spec.name;
  j["status"] = compiled.realizable ? "realizable" : "must-refine";
  j["mode"] = synthesis::to_string(nb.mode);
  j["policy"] = synthesis::to_string(table.policy);
  j["automaton"] = {{"states", aut.num_states()},
                    {"edges", aut.num_edges()},
                    {"acceptance_sets", aut.num_acc_sets()},
                    {"deterministic", aut.is_deterministic()},
                    {"edge_choice", t.chosen_edge ? "chosen" : "deterministic"}};
  j["kept_states"] = nb.automaton.num_states();
  j["initial_observations"] = synthesis::observation_to_string(sig, o0);
  if (table.initial)
    j["initial"] = table.state_names[*table.initial];
  else
    j["initial"] = nullptr;
  j["files"] = nlohmann::ordered_json::array();
  for (const auto& f : rep.files) j["files"].push_back(f.first);
  rep.json = j.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace) + "\n";

  std::string& s = rep.text;
  s = "spec " + spec.name + ": automaton " + std::to_string(aut.num_states()) + " states, " +
      std::to_string(aut.num_edges()) + " edges, " + std::to_string(aut.num_acc_sets()) +
      " acceptance sets" +
      (aut.is_deterministic() ? ", deterministic" : ", nondeterministic (Δ chooses the edges)") +
      "\n";
  s += std::string(synthesis::to_string(nb.mode)) +
       " mode: " + std::to_string(nb.automaton.num_states()) + " of " +
       std::to_string(aut.num_states()) + " states kept\n";
  if (compiled.realizable) {
    const synthesis::StepResult r = synthesis::step(table, *table.initial, o0, 0);
    std::string names;
    for (std::size_t i = 0; i < sig.controller_names.size(); ++i)
      names += (i ? ", " : "") + sig.controller_names[i];
    s += "initial state " + table.state_names[*table.initial] + " under " +
         synthesis::observation_to_string(sig, o0) +
         ": Δ = " + synthesis::controllers_to_string(sig, r.controllers) + " over (" + names +
         ")\n";
  } else if (nb.status == synthesis::Realizability::Realizable) {
    s += "the specification must be refined: no initial state can activate a label under the "
         "initial observations " +
         synthesis::observation_to_string(sig, o0) + "\n";
  } else {
    s += synthesis::explain(aut, nb);
  }
  return rep;
}

}  // namespace ltlc::pipeline
