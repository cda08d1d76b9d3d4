#include "synthesis/codegen_pipeline.h"

#include <set>

#include "automata/translate.h"
#include "frontend/diagnostic_codes.h"

namespace ltlc::synthesis {

namespace {

automata::ApRole ap_role(spec::Role r) {
  switch (r) {
    case spec::Role::Observation:
      return automata::ApRole::Observation;
    case spec::Role::Controller:
      return automata::ApRole::Controller;
    case spec::Role::Global:
      return automata::ApRole::Global;
  }
  return automata::ApRole::Unspecified;
}

// A, B, ..., Z, AA, AB, ... (spreadsheet columns).
std::string letter_name(std::size_t i) {
  std::string s;
  for (std::size_t n = i + 1; n > 0; n = (n - 1) / 26)
    s.insert(s.begin(), char('A' + (n - 1) % 26));
  return s;
}

// Short names for tables, traces and generated code; the formulas are kept.
std::vector<std::pair<std::string, std::string>> name_states(automata::Automaton& aut) {
  std::vector<std::pair<std::string, std::string>> meanings;
  std::vector<std::string> names;
  for (std::size_t s = 0; s < aut.num_states(); ++s) {
    names.push_back(letter_name(s));
    if (s < aut.state_names.size() && !aut.state_names[s].empty())
      meanings.emplace_back(names.back(), aut.state_names[s]);
  }
  aut.state_names = std::move(names);
  return meanings;
}

}  // namespace

namespace {

// Δ's vectors hold runtime::kMaxBits observations and as many controllers; the
// signature_of check would only say so after the translation, which for a task that large
// is the expensive part (seconds), so the count of the formula's propositions by role is
// checked first.  The task and the assumptions are what the signature is built from.
bool within_vector_width(const spec::Spec& spec, const PipelineOptions& options,
                         Diagnostics& diags) {
  std::set<std::string> names;
  for (const std::string& a : spec.task.atomic_propositions()) names.insert(a);
  for (const spec::AssumptionDecl& a : spec.assumptions)
    for (const std::string& n : a.formula.atomic_propositions()) names.insert(n);
  for (const Assumption& a : options.assumptions)
    for (const std::string& n : a.formula.atomic_propositions()) names.insert(n);
  std::size_t observations = 0, controllers = 0;
  for (const std::string& n : names) {
    const spec::Predicate* p = nullptr;
    for (const spec::Predicate& q : spec.predicates)
      if (q.name == n) p = &q;
    if (p && p->role == spec::Role::Controller)
      ++controllers;
    else if (!p || p->role == spec::Role::Observation)
      ++observations;
  }
  for (const auto& [count, what] :
       {std::pair{observations, "observation"}, std::pair{controllers, "controller"}}) {
    if (count > runtime::kMaxBits) {
      diags.error(diag::synthesis_limit, spec.formula_range,
                  "synthesis supports at most " + std::to_string(runtime::kMaxBits) + " " + what +
                      " propositions (the width of Δ's vectors), this task has " +
                      std::to_string(count));
      return false;
    }
  }
  return true;
}

}  // namespace

PipelineResult compile_task(const spec::Spec& spec, const PipelineOptions& options,
                            Diagnostics& diags) {
  PipelineResult out;
  if (!within_vector_width(spec, options, diags)) return out;
  auto dict = std::make_shared<automata::PropDict>();
  for (const spec::Predicate& p : spec.predicates) dict->intern(p.name, ap_role(p.role));
  automata::TranslateOptions topt;
  if (options.chosen_edge)
    topt.bound_determinization = automata::TranslateOptions::DeterminizationBound{};
  automata::TranslateResult tr = automata::translate(spec.task, dict, topt);
  for (const Diagnostic& d : tr.diagnostics.items()) diags.add(d);
  if (!tr.ok() || !tr.automaton) {
    if (!diags.has_errors())
      diags.error("translation-failed", spec.formula_range,
                  std::string("the task formula could not be translated: ") +
                      automata::to_string(tr.status));
    return out;
  }
  std::vector<std::pair<std::string, std::string>> meanings = name_states(*tr.automaton);
  std::vector<Assumption> assumptions;
  for (const spec::AssumptionDecl& a : spec.assumptions)
    assumptions.push_back({a.formula, a.range, a.spans});
  assumptions.insert(assumptions.end(), options.assumptions.begin(), options.assumptions.end());
  std::vector<automata::Automaton> monitors;
  if (!assumptions.empty()) {
    if (options.mode == Mode::Paper) {
      diags.warning(diag::assumptions_ignored, assumptions.front().range,
                    "paper mode prunes the task automaton alone: the assumptions are not used "
                    "(the game mode, the default, uses them)");
    } else {
      const std::size_t errors = diags.error_count();
      monitors = assumption_monitors(assumptions, dict, diags);
      if (diags.error_count() > errors) return out;
    }
  }
  PruneOptions prune_options{.mode = options.mode};
  for (const automata::Automaton& m : monitors) prune_options.assumptions.push_back(&m);
  automata::Automaton input = std::move(*tr.automaton);
  std::string method = tr.method;
  NonBlocking nb = prune(input, prune_options);
  const bool nondeterministic = !input.is_deterministic();
  // Note [chosen-edge fallback]: on a nondeterministic automaton the game lets Δ choose
  // the edge, which is sound (every play is an accepting run on the word produced) but
  // may lose where the task is realizable (docs/synthesis.md, "When choosing the edge is
  // complete").  So a lost chosen-edge game is decided again on the deterministic
  // automaton, within a budget.
  if (nondeterministic && nb.status != Realizability::Realizable) {
    automata::TranslateOptions dopt;
    dopt.determinism = automata::Determinism::Deterministic;
    dopt.max_states = options.max_deterministic_states;
    automata::TranslateResult dr = automata::translate(spec.task, dict, dopt);
    if (dr.ok() && dr.automaton) {
      method = dr.method + " (the chosen-edge game on the " + std::to_string(input.num_states()) +
               "-state nondeterministic automaton was lost)";
      meanings = name_states(*dr.automaton);
      input = std::move(*dr.automaton);
      nb = prune(input, prune_options);
    } else if (dr.status == automata::TranslateStatus::TooManyStates) {
      diags.error(diag::deterministic_budget_exceeded, spec.formula_range,
                  "the environment wins the game in which Δ chooses the edges of the "
                  "nondeterministic automaton (" +
                      std::to_string(input.num_states()) +
                      " states), and deciding realizability needs the deterministic "
                      "automaton, which has more than " +
                      std::to_string(options.max_deterministic_states) +
                      " states (raise --max-deterministic-states)");
      return out;
    } else {
      diags.warning(diag::chosen_edge_incomplete, spec.formula_range,
                    "the environment wins the game in which Δ chooses the edges of the "
                    "nondeterministic automaton (" +
                        std::to_string(input.num_states()) +
                        " states), and the task has no deterministic automaton ltlc can "
                        "build: the specification may still be realizable with another "
                        "resolution of the nondeterminism");
    }
  }
  const bool chosen = !input.is_deterministic();
  if (nb.status != Realizability::Realizable) {
    out.status = PipelineStatus::Unrealizable;
    out.explanation = explain(input, nb);
    out.task.emplace(CompiledTask{std::move(input),
                                  std::move(nb),
                                  {},
                                  std::move(meanings),
                                  std::move(monitors),
                                  std::move(method),
                                  chosen});
    return out;
  }
  DeltaTable table = build_delta(nb, {.policy = options.policy.value_or(default_policy(nb))});
  out.status = PipelineStatus::Ok;
  out.task.emplace(CompiledTask{std::move(input), std::move(nb), std::move(table),
                                std::move(meanings), std::move(monitors), std::move(method),
                                chosen});
  return out;
}

}  // namespace ltlc::synthesis
