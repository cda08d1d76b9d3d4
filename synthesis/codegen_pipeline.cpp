#include "synthesis/codegen_pipeline.h"

#include "automata/translate.h"

namespace ltlc::synthesis {

namespace {

automata::ApRole ap_role(spec::Role r) {
  switch (r) {
    case spec::Role::Observation: return automata::ApRole::Observation;
    case spec::Role::Controller: return automata::ApRole::Controller;
    case spec::Role::Global: return automata::ApRole::Global;
  }
  return automata::ApRole::Unspecified;
}

}  // namespace

PipelineResult compile_task(const spec::Spec& spec, const PipelineOptions& options,
                            Diagnostics& diags) {
  PipelineResult out;
  auto dict = std::make_shared<automata::PropDict>();
  for (const spec::Predicate& p : spec.predicates) dict->intern(p.name, ap_role(p.role));
  automata::TranslateResult tr = automata::translate(spec.task, dict);
  for (const Diagnostic& d : tr.diagnostics.items()) diags.add(d);
  if (!tr.ok() || !tr.automaton) {
    if (!diags.has_errors())
      diags.error("translation-failed", spec.formula_range,
                  std::string("the task formula could not be translated: ") +
                      automata::to_string(tr.status));
    return out;
  }
  NonBlocking nb = prune(*tr.automaton, {.mode = options.mode});
  if (nb.status != Realizability::Realizable) {
    out.status = PipelineStatus::Unrealizable;
    out.explanation = explain(*tr.automaton, nb);
    out.task.emplace(CompiledTask{std::move(*tr.automaton), std::move(nb), {}});
    return out;
  }
  DeltaTable table = build_delta(nb, {.policy = options.policy});
  out.status = PipelineStatus::Ok;
  out.task.emplace(CompiledTask{std::move(*tr.automaton), std::move(nb), std::move(table)});
  return out;
}

}  // namespace ltlc::synthesis
