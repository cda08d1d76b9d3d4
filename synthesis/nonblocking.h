#pragma once
/// \file
/// The largest non-blocking sub-automaton (paper Sec. III; docs/synthesis.md, "Paper mode")
/// and, in game mode, the winning region of the Büchi game in which the
/// environment picks the observations and ltlc then picks the controllers.
///
/// Both modes work on guards with the global predicate set to true
/// (guard[G:=1]) and quantify ∀O ∃C with BDD operations.  See
/// docs/synthesis.md for the definitions and a worked example.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "automata/automaton.h"
#include "synthesis/signature.h"

namespace ltlc::synthesis {

enum class Mode : std::uint8_t {
  Paper,  ///< greatest ∀O∃C-closed set whose states can reach acceptance (the paper's A^NB)
  Game,   ///< winning region of the GR(1) game (synthesis/gr1.h): acceptance is guaranteed
};
const char* to_string(Mode m);

struct PruneOptions {
  Mode mode = Mode::Paper;
  /// Role given to propositions declared with ApRole::Unspecified.
  automata::ApRole unspecified_as = automata::ApRole::Observation;
  /// Game mode: the deterministic monitors of the environment's assumptions
  /// (not owned; same PropDict as the automaton).  Paper mode ignores them.
  std::vector<const automata::Automaton*> assumptions = {};
};

enum class RemovalReason : std::uint8_t {
  CannotReachAcceptance,  ///< no accepting cycle is reachable inside the kept set
  Blocked,                ///< some observation valuation enables no edge back into the kept set
  Losing,                 ///< game mode: the environment can prevent acceptance from here
};
const char* to_string(RemovalReason r);

/// One state that fell, in paper mode.  Rounds alternate: round 0, 2, 4, ...
/// remove states that cannot reach acceptance, rounds 1, 3, ... remove blocked
/// states (each such round runs to its own fixpoint).
struct Removal {
  StateId state = 0;  ///< state of the input automaton
  unsigned round = 0;
  RemovalReason reason = RemovalReason::Blocked;
  /// For Blocked: the first blocking valuation (false before true, in
  /// observation order), under which no controller vector enables an edge
  /// into the set that was still kept.
  std::optional<ObservationBits> blocking_observation;
};

/// One move of the environment in an explanation: in `state` (of the input
/// automaton; `level` is the degeneralization counter in game mode) it
/// plays `observation`; ltlc answers with `controllers` over `edge` (absent
/// when no edge is enabled: the run blocks).
struct ForcingStep {
  StateId state = 0;
  unsigned level = 0;
  /// Game mode with assumptions: the state of each assumption monitor.
  std::vector<StateId> monitors;
  ObservationBits observation = 0;
  std::optional<EdgeId> edge;  ///< edge of the input automaton
  ControllerBits controllers = 0;
};

/// Why the initial state is not kept.
struct Explanation {
  /// Paper mode: the environment forces, against ltlc's most resistant
  /// answers, a shortest path to a state that blocks (last step has no
  /// edge) or from which no accepting cycle is reachable (`ends_in` says
  /// which).  Game mode: a play of the environment's memoryless
  /// counter-strategy against ltlc's default answers, as a lasso
  /// `prefix · cycle^ω` whose cycle has no accepting edge (or ends in a block).
  std::vector<ForcingStep> prefix;
  std::vector<ForcingStep> cycle;
  RemovalReason ends_in = RemovalReason::Blocked;
  /// Where the explanation ends (input automaton state and level): the state
  /// that blocks, that cannot reach acceptance, or where the lasso's cycle starts.
  StateId end_state = 0;
  unsigned end_level = 0;
  /// Length of the environment's forcing strategy (paper mode: the number of
  /// observations that suffice against every answer of ltlc).
  unsigned forcing_depth = 0;
  /// Game mode, a lasso: the acceptance set of the task the cycle never
  /// visits (while the environment meets every assumption on it).
  std::optional<unsigned> avoided_set;
  /// Game mode, where it ends: the states of the assumption monitors.
  std::vector<StateId> end_monitors;
};

enum class Realizability : std::uint8_t {
  Realizable,  ///< some initial state is kept
  MustRefine,  ///< no initial state is kept: "the specification must be refined"
};

/// Result of `prune`.
struct NonBlocking {
  explicit NonBlocking(automata::Automaton a) : automaton(std::move(a)) {}
  Mode mode = Mode::Paper;
  Signature signature;
  Realizability status = Realizability::MustRefine;
  /// The kept sub-automaton, renumbered in increasing input id (game mode
  /// with ≥ 2 acceptance sets: the kept part of the degeneralized product,
  /// one acceptance set).  State names are the input's (with "#level" in a
  /// degeneralized product), or the input state number.
  automata::Automaton automaton;
  /// For each kept state: the input automaton's state and, in game mode,
  /// the strategy's memory (the index of the acceptance set pursued next).
  std::vector<StateId> original_state;
  std::vector<unsigned> level;
  /// Game mode, for each kept state: the state of each assumption monitor
  /// (empty without assumptions), and its rank in the strategy's attractor
  /// (lower is closer to the next acceptance; edges of progress 0 accept).
  std::vector<std::vector<StateId>> monitor_state;
  std::vector<std::uint32_t> state_rank;
  /// For each edge of `automaton`: the input automaton's edge behind it.
  std::vector<EdgeId> original_edge;
  /// Game mode: the assumption monitors (their `name` is the conjunct).
  std::vector<std::string> monitor_names;
  /// Over the input automaton's states: kept (in paper mode; in game mode,
  /// kept at level 0).
  std::vector<bool> kept;
  /// For each edge of `automaton`: may Δ use it?  Always true in paper mode;
  /// in game mode only the edges of the winning strategy: the next
  /// acceptance set, a smaller rank, or waiting at no worse rank while an
  /// assumption's justice does not hold (docs/synthesis.md).
  std::vector<bool> strategy_edge;
  /// For each edge of `automaton`: progress towards acceptance, lower is
  /// better (Δ's third key).  Paper mode: Σ over acceptance sets of the edge
  /// distance to the next edge of that set; game mode: 0 for edges of the
  /// acceptance set pursued, else the attractor rank of the target.
  std::vector<std::uint32_t> progress;
  /// Paper mode: the states that fell, in removal order.  Game mode: the
  /// losing states of the input automaton at level 0 (reason Losing).
  std::vector<Removal> removed;
  unsigned rounds = 0;
  /// Present when status is MustRefine and the automaton has an initial state.
  std::optional<Explanation> explanation;
};

/// Computes the largest non-blocking sub-automaton (paper mode) or the
/// winning region of the GR(1) game (game mode, solve_gr1 with
/// options.assumptions) of `aut`.  Never throws on user-level problems:
/// an empty result is an answer (status MustRefine, with explanation).
NonBlocking prune(const automata::Automaton& aut, const PruneOptions& options = {});

/// Multi-line human-readable account of a MustRefine result (the removed
/// states with their rounds and reasons, then the explanation); empty for
/// Realizable.  Deterministic.
std::string explain(const automata::Automaton& aut, const NonBlocking& nb);

}  // namespace ltlc::synthesis
