#pragma once
/// \file
/// The chain spec → automaton → non-blocking sub-automaton → Δ that
/// `ltlc codegen` (and its tests) run before emitting code: paper Sec. III
/// end to end.  The spec's predicates are interned with their declared roles
/// (Sec. II: P = O ⊎ C ⊎ {G}); the task formula G g ∧ φ is translated to its
/// minimal deterministic automaton, pruned and tabulated (docs/synthesis.md).

#include <memory>
#include <optional>
#include <string>

#include "automata/automaton.h"
#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "synthesis/assumptions.h"
#include "synthesis/delta_table.h"
#include "synthesis/nonblocking.h"

namespace ltlc::synthesis {

struct PipelineOptions {
  /// The game (the default) guarantees the task under the assumptions;
  /// Mode::Paper is the paper's pruning (docs/synthesis.md, "Modes").
  Mode mode = Mode::Game;
  /// Δ's choice policy; unset: default_policy(nb).
  std::optional<Policy> policy;
  /// Environment assumptions (game mode).
  std::vector<Assumption> assumptions = {};
  /// Chosen-edge synthesis (docs/synthesis.md, "Chosen-edge synthesis"): when the
  /// minimal deterministic automaton would have more than twice the states of the
  /// nondeterministic one (plus 2), Δ chooses the edges of the nondeterministic
  /// automaton instead.  Off: always the deterministic automaton (as far as one exists),
  /// for comparisons.
  bool chosen_edge = true;
  /// States the deterministic automaton may have when the chosen-edge game is lost and
  /// realizability must be decided on it; beyond: error `deterministic-budget-exceeded`.
  std::size_t max_deterministic_states = 4096;
};

/// Everything later stages need: the input automaton, its pruned
/// sub-automaton and Δ (with `table.initial` unset: the initial state
/// depends on the first observations, paper S_{0,f}).
struct CompiledTask {
  /// The task's automaton, its states named A, B, C, ... in canonical order
  /// (as the paper's Fig. 3); `state_formulas` pairs each name with the
  /// formula the state stands for (the translation's state names).
  automata::Automaton input;
  NonBlocking nb;
  DeltaTable table;
  std::vector<std::pair<std::string, std::string>> state_formulas;
  /// The deterministic monitors of the assumptions (game mode; `nb` points
  /// into none of them after prune, they are kept for reports).
  std::vector<automata::Automaton> monitors = {};
  /// How `input` was obtained (automata::TranslateResult::method, plus the fallback).
  std::string method = {};
  /// `input` is nondeterministic and Δ chooses its edges (then `table`'s successors are
  /// choices, not functions of the letter).
  bool chosen_edge = false;
};

enum class PipelineStatus : std::uint8_t {
  Ok,
  Unrealizable,  ///< no initial state survives pruning: "the specification must be refined"
  Error,         ///< translation failed (diagnostics say why)
};

struct PipelineResult {
  PipelineStatus status = PipelineStatus::Error;
  std::optional<CompiledTask> task;  ///< set for Ok and Unrealizable (then `table` is empty)
  std::string explanation;           ///< Unrealizable: synthesis::explain()
};

/// Runs the chain.  Translation problems are appended to `diags` (error
/// severity); an unrealizable task is a result, not a diagnostic.
PipelineResult compile_task(const spec::Spec& spec, const PipelineOptions& options,
                            Diagnostics& diags);

}  // namespace ltlc::synthesis
