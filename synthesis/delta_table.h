#pragma once
/// \file
/// The driving function Δ(s, O) of paper Sec. III as an explicit table, the
/// choice policy of docs/synthesis.md ("Δ(s, O) and the choice policy"), and
/// the allocation-free stepping function shared by the simulator, the
/// generated code and the checker.
///
/// Δ is a function of (state, observations, current controller vector): the
/// paper's l_active rule keeps the vector now applied when it is one of the
/// best choices.  The table therefore stores, for every state and every
/// valuation of the observations that state reads, the ordered list of best
/// choices (the first is Δ's answer when the current vector is not among
/// them) plus every enabled (edge, controller cube) for the sticky policy and
/// for reports.  `step` replays the rule; see docs/synthesis.md.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "frontend/diagnostic.h"
#include "runtime/ltlc_runtime.h"
#include "synthesis/nonblocking.h"
#include "synthesis/signature.h"

namespace ltlc::synthesis {

enum class Policy : std::uint8_t {
  /// Fewest active controllers; among those the current vector; then
  /// progress towards acceptance; then the vector in lexicographic order
  /// (controller 0 first, off before on); then the edge id.  The default.
  FewestFirst,
  /// Keep the current vector whenever it still enables an allowed edge;
  /// otherwise as FewestFirst.  Never leaves a state whose self-loop accepts
  /// the current vector, e.g. the language-exact automaton of the paper's
  /// formula stays in the W-loop under p_d14 (docs/synthesis.md).
  Sticky,
};
const char* to_string(Policy p);

/// One candidate answer: apply `controllers` (free ones off), take `edge`.
struct Choice {
  ControllerBits controllers = 0;
  ControllerBits free = 0;  ///< controllers the edge's label leaves free ("don't care")
  StateId successor = 0;
  EdgeId edge = 0;
};

/// An enabled edge under one observation valuation: any controller vector V
/// with (V & mask) == value enables it (a path of the guard's BDD).
struct EnabledCube {
  ControllerBits mask = 0;
  ControllerBits value = 0;
  StateId successor = 0;
  EdgeId edge = 0;
};

/// Δ as a table over the states of NonBlocking::automaton.
struct DeltaTable {
  Policy policy = Policy::FewestFirst;
  Signature signature;
  std::vector<std::string> state_names;  ///< one per state
  std::vector<std::uint32_t> edge_progress;

  struct Row {
    /// Observations this state's allowed guards read; the other
    /// observations do not change Δ(s, ·).
    ObservationBits reads = 0;
    std::uint32_t first_cell = 0;  ///< cells [first_cell, first_cell + 2^popcount(reads))
  };
  /// Cell index = the read observations of O packed in increasing bit order.
  struct Cell {
    std::uint32_t first_choice = 0;
    std::uint32_t num_choices = 0;  ///< the best choices (all with the fewest controllers), ordered
    std::uint32_t first_cube = 0;
    std::uint32_t num_cubes = 0;  ///< every enabled allowed edge, ordered by (progress, edge, cube)
    /// Game mode: the enabled edges that are not strategy edges but lead to
    /// a kept state of no worse rank (step_dwelling), same order.
    std::uint32_t first_dwell = 0;
    std::uint32_t num_dwell = 0;
  };
  std::vector<Row> rows;
  std::vector<Cell> cells;
  std::vector<Choice> choices;
  std::vector<EnabledCube> cubes;
  std::vector<EnabledCube> dwell_cubes;
  std::optional<StateId> initial;  ///< set by choose_initial

  std::size_t num_states() const { return rows.size(); }
  const Cell& cell(StateId s, ObservationBits o) const;
  std::span<const Choice> best(StateId s, ObservationBits o) const;
  std::span<const EnabledCube> enabled(StateId s, ObservationBits o) const;
};

/// Packs the bits of `o` selected by `mask` into the low bits (pext), and the
/// inverse (pdep): the runtime's, shared with the generated code.
using runtime::pack_bits;
using runtime::unpack_bits;

/// The policy compile uses unless told otherwise: in game mode, on a task
/// with acceptance sets, Sticky — a vector once applied is kept while it
/// still enables a strategy edge, i.e. while it makes progress (same rank or
/// better in the attractor), which stops the switching at every sample a
/// rank-based strategy would do; otherwise FewestFirst (on safety tasks
/// every edge is progress, and the paper's table is fewest-first).
Policy default_policy(const NonBlocking& nb);

struct DeltaOptions {
  Policy policy = Policy::FewestFirst;
  /// A state may read at most this many observations (2^n cells).
  unsigned max_read_observations = 16;
};

/// Builds Δ for every state of `nb.automaton` and every valuation of the
/// observations it reads, using only `nb.strategy_edge` edges.  Throws
/// InvalidArgument if a state reads more than `max_read_observations`.
DeltaTable build_delta(const NonBlocking& nb, const DeltaOptions& options = {});

enum class StepStatus : std::uint8_t {
  Ok,
  NoActivatableLabel,  ///< no allowed edge can be enabled under these observations
  InvalidState,        ///< `current` is not a state of the table
};
const char* to_string(StepStatus s);

struct StepResult {
  StateId next = 0;
  ControllerBits controllers = 0;  ///< the vector to apply (free controllers off)
  ControllerBits free = 0;         ///< controllers the taken label leaves free
  EdgeId edge = 0;
  StepStatus status = StepStatus::Ok;
};

/// One sampling instant: in state `current`, with observations `obs` and the
/// controller vector `current_vector` now applied, Δ's answer under the
/// table's policy.  Allocation-free and O(cell size).  On failure `next` is
/// `current` and `controllers` is `current_vector`.
StepResult step(const DeltaTable& table, StateId current, ObservationBits obs,
                ControllerBits current_vector);

/// Δ while the vector now applied has been applied for less than the
/// minimum dwell time (docs/synthesis.md, "Minimum dwell"): the vector is
/// kept if it enables a strategy edge, or an edge into a kept state of no
/// worse rank (the switch can wait); otherwise step()'s answer (it cannot).
/// The run never leaves the kept states and its rank never grows during a
/// dwell.
StepResult step_dwelling(const DeltaTable& table, StateId current, ObservationBits obs,
                         ControllerBits current_vector);

/// docs/errata.md E6 "lookahead": the controllers a step leaves free take the
/// values Δ(next, obs) gives them (with `r.controllers` as the current vector),
/// so a don't-care step (the paper's ∅) already applies the next state's
/// vector.  Returns r.controllers unchanged when nothing is free.
ControllerBits apply_lookahead(const DeltaTable& table, const StepResult& r, ObservationBits obs);

/// Δ as the closed loop applies it, sample by sample: step() (or, within
/// the minimum dwell after a switch, step_dwelling()), then the docs/errata.md E6
/// lookahead on the controllers the label leaves free (not while a dwell
/// keeps the vector).  The simulator and the checker's Δ replay share it,
/// so they agree on every sample.  Allocation-free.
class DeltaStepper {
 public:
  /// `dwell_samples`: how many samples a new vector is kept at least (0 or
  /// 1: no minimum dwell); dwell_samples_for() computes it from seconds.
  DeltaStepper(const DeltaTable& table, bool lookahead, std::uint64_t dwell_samples);
  /// One sample; `r.controllers` is the vector to apply.
  StepResult step(StateId current, ObservationBits obs, ControllerBits current_vector);

 private:
  const DeltaTable* table_;
  bool lookahead_;
  std::uint64_t dwell_;
  std::uint64_t since_switch_ = 0;
  bool started_ = false;
};

/// Samples in a minimum dwell of `seconds` at sampling period `period`
/// (0 for no dwell).
std::uint64_t dwell_samples_for(double seconds, double period);

/// Paper S_{0,f}: the first initial state of nb.automaton for which some
/// label can be activated under the initial observations `o0`; nullopt if none.
std::optional<StateId> choose_initial(const NonBlocking& nb, const DeltaTable& table,
                                      ObservationBits o0);

/// Compile-time warnings (severity Warning, no source range), in a fixed order:
/// `controller-never-activated`, `observation-never-read`,
/// `state-unreachable` (not reachable in the input automaton from its initial
/// states) and `state-unreachable-under-delta` (a kept state Δ never enters
/// from `initial`, over all observations and current vectors).
Diagnostics delta_warnings(const automata::Automaton& input, const NonBlocking& nb,
                           const DeltaTable& table, std::optional<StateId> initial);

}  // namespace ltlc::synthesis
