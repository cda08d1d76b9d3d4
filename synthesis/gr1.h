#pragma once
/// \file
/// The GR(1) game of a task (Piterman, Pnueli & Sa'ar, "Synthesis of
/// Reactive(1) Designs", VMCAI 2006): the system (ltlc's controllers) must
/// meet the guarantee automaton's acceptance whenever the environment (the
/// observations, i.e. the physics) meets its assumptions.
///
/// The arena is the product of the guarantee automaton (the task formula's
/// automaton; the system picks its edge, so it may be nondeterministic) and
/// one deterministic monitor per assumption conjunct.  Each acceptance set
/// of the guarantee is a system justice condition (none: a safety game,
/// every edge counts); each acceptance set of a monitor is an environment
/// justice condition; a letter a monitor has no edge for violates that
/// assumption.  The environment picks the observations O, then the system
/// the controllers C and an edge; it may only pick letters every monitor
/// allows into states from which the assumptions can still hold, so it
/// never wins by breaking an assumption through its own moves.
///
/// The winning region is the triply nested fixpoint
///   Z = νZ. ∧_j μY. ∨_i νX. CPre((J^s_j ∧ Z') ∨ Y' ∨ (¬J^e_i ∧ X'))
/// computed symbolically with BuDDy (state bits of every component, current
/// and next, join the propositions' variables); J^s_j and J^e_i are edge
/// predicates (transition-based acceptance).  docs/synthesis.md, "The GR(1)
/// game", has the definitions, the strategy and a worked example.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "synthesis/nonblocking.h"

namespace ltlc::synthesis {

/// Figures of one solve, for reports and benchmarks.
struct Gr1Stats {
  unsigned state_bits = 0;             ///< BDD variables of one copy of the product state
  std::size_t transition_nodes = 0;    ///< BDD nodes of the product's transition relation
  std::size_t winning_nodes = 0;       ///< BDD nodes of the winning region Z
  std::size_t peak_live_nodes = 0;     ///< largest number of live BuDDy nodes seen during the solve
  unsigned outer_iterations = 0;       ///< of νZ
  unsigned cpre_calls = 0;             ///< controllable-predecessor computations
  std::size_t guarantee_justice = 0;   ///< J^s conditions (1 for a safety task)
  std::size_t assumption_justice = 0;  ///< J^e conditions (0 without liveness assumptions)
  std::size_t explicit_states = 0;     ///< states of the kept automaton built from the solution
};

struct Gr1Options {
  /// Build the kept automaton, the strategy and (when losing) the
  /// counter-strategy from the symbolic solution.  Off: only the winning
  /// region and the statistics (benchmarks).
  bool extract = true;
  /// Upper bound on the explicit states built for the kept automaton and
  /// the counter-strategy; beyond it the result says so (InvalidArgument).
  std::size_t max_explicit_states = 2'000'000;
  automata::ApRole unspecified_as = automata::ApRole::Observation;
};

/// Solves the game and returns the kept automaton as game mode does
/// (docs/synthesis.md): its states are the winning product states
/// (guarantee state, monitor states, memory j = the system justice being
/// pursued), `strategy_edge` marks the edges the strategy allows, `progress`
/// ranks them, and a losing task gets the environment's counter-strategy as
/// a lasso.  `assumptions` must be deterministic and share the guarantee's
/// PropDict (InvalidArgument otherwise).
NonBlocking solve_gr1(const automata::Automaton& guarantee,
                      std::span<const automata::Automaton* const> assumptions,
                      const Gr1Options& options = {}, Gr1Stats* stats = nullptr);

}  // namespace ltlc::synthesis
