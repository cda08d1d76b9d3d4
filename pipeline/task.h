#pragma once
/// \file
/// A compiled task as plain data: Δ's tables, the team, the laws and the observers,
/// without BDDs or formulas.  A Task is what simulation, the trace writers, the checker's
/// Δ oracle and the generated code's tests need; it is a value (copy it and change the
/// copy for a variant: another start, other gains) and, being free of BuDDy's and the
/// formula library's process-wide state, it may be shared read-only by any number of
/// threads that simulate it (pipeline/closed_loop.h).

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/params.h"
#include "control/simulate.h"
#include "frontend/spec.h"
#include "runtime/ltlc_runtime.h"
#include "synthesis/codegen_pipeline.h"
#include "synthesis/law_data.h"

namespace ltlc::pipeline {

/// Δ as the runtime's tables (runtime/ltlc_runtime.h, section 2).
struct DeltaData {
  using Row = runtime::DeltaRow<std::uint32_t, runtime::Bits>;
  using Cell = runtime::DeltaCell<std::uint32_t, std::uint32_t>;
  using Choice = runtime::DeltaChoice<std::uint32_t, std::uint32_t, runtime::Bits>;
  using Cube = runtime::DeltaCube<std::uint32_t, std::uint32_t, runtime::Bits>;
  using Tables = runtime::DeltaTables<Row, Cell, Choice, Cube, std::uint32_t, runtime::Bits>;
  using DwellSpan = runtime::DwellSpan<std::uint32_t>;
  using Dwell = runtime::DwellTables<DwellSpan, Cube>;

  synthesis::Policy policy = synthesis::Policy::FewestFirst;
  std::vector<std::string> state_names;        ///< index = state id
  std::vector<std::string> observation_names;  ///< bit order
  std::vector<std::string> controller_names;   ///< bit order
  std::vector<Row> rows;
  std::vector<Cell> cells;
  std::vector<Choice> choices;
  std::vector<Cube> cubes;
  std::vector<std::uint32_t> initial_states;  ///< in order (S_{0,f})
  runtime::Bits all_controllers = 0;
  /// The minimum dwell (docs/synthesis.md, "Minimum dwell"): per cell, the edges that keep
  /// a young vector besides Δ's own, and the dwell in samples (0: none).
  std::vector<DwellSpan> dwell_cells;
  std::vector<Cube> dwell_cubes;
  std::uint32_t dwell_samples = 0;

  Tables tables() const;
  Dwell dwell() const;
  std::optional<std::uint32_t> state_id(std::string_view name) const;
};

/// Copies Δ out of a synthesised table.
DeltaData delta_data(const synthesis::NonBlocking& nb, const synthesis::DeltaTable& table);

struct TaskRobot {
  std::string name;
  double radius = 0;                ///< the body's
  double start_x = 0, start_y = 0;  ///< the centre's
  double goal_x = 0, goal_y = 0;    ///< a unicycle's off-axis point's
  /// A unicycle (docs/control.md, "Unicycle robots"): heading θ0 (radians), offset ℓ and
  /// limits (+∞: none).
  bool unicycle = false;
  double heading = 0, offset = 0;
  double max_speed = std::numeric_limits<double>::infinity();
  double max_turn_rate = std::numeric_limits<double>::infinity();
};

/// One column of trace.csv per spec predicate, in declaration order.
struct TraceColumn {
  std::string name;
  spec::Role role = spec::Role::Observation;
  std::int32_t bit = -1;       ///< controller or observation bit, −1 if Δ does not use it
  std::int32_t observer = -1;  ///< an observation Δ does not read: its spec observer
};

/// The continuous side and Δ of one task.  Robots, the disk workspace and the global
/// controller are the paper's world; the control model (pipeline/closed_loop.h) is built
/// from these fields, so new kinds of participants and workspace shapes are new fields
/// here and new terms there.
struct Task {
  std::string name;
  std::vector<TaskRobot> robots;  ///< stacked-state order
  control::Workspace workspace;
  std::vector<std::string> obstacle_names;  ///< one per workspace.obstacles entry
  control::NavParams navigation;            ///< gamma_ref is each run's, from its start
  control::BlendParams blend;
  control::SimulationParams simulation;
  synthesis::LawData law;  ///< secondary laws (controller bits), timers, observers
  std::string global_predicate;
  std::vector<TraceColumn> columns;
  DeltaData delta;

  std::size_t dimension() const { return 2 * robots.size(); }
  /// Stacked x_0 and g.
  std::vector<double> start_state() const;
  std::vector<double> goal_state() const;
};

/// The task of a checked spec and its synthesised Δ (status Ok of compile_task).
Task make_task(const spec::Spec& spec, const synthesis::CompiledTask& compiled);

/// The task of `variant`, a spec that differs from the one `base` was compiled from only
/// in numbers (starts, parameters, noise; e.g. `--set` overrides): Δ is kept, the rest
/// is derived again, so the result equals make_task(variant, ...) without compiling.
/// Δ does not depend on those numbers.  Reads the spec: call it on the spec's thread.
Task retune_task(const Task& base, const spec::Spec& variant);

}  // namespace ltlc::pipeline
