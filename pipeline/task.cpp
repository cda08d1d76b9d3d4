#include "pipeline/task.h"

#include <algorithm>

namespace ltlc::pipeline {

namespace {

std::int32_t position(const std::vector<std::string>& names, const std::string& n) {
  auto it = std::find(names.begin(), names.end(), n);
  return it == names.end() ? -1 : static_cast<std::int32_t>(it - names.begin());
}

control::NavKind nav_kind(spec::NavigationKind k) {
  switch (k) {
    case spec::NavigationKind::Printed:
      return control::NavKind::Printed;
    case spec::NavigationKind::Pairwise:
      return control::NavKind::Pairwise;
    case spec::NavigationKind::Normalized:
      break;
  }
  return control::NavKind::Normalised;
}

}  // namespace

DeltaData::Tables DeltaData::tables() const {
  return {rows.data(),           rows.size(),     cells.data(),
          choices.data(),        cubes.data(),    initial_states.data(),
          initial_states.size(), all_controllers, policy == synthesis::Policy::Sticky};
}

DeltaData::Dwell DeltaData::dwell() const {
  return {dwell_cells.data(), dwell_cubes.data(), dwell_samples};
}

std::optional<std::uint32_t> DeltaData::state_id(std::string_view name) const {
  for (std::size_t i = 0; i < state_names.size(); ++i) {
    if (state_names[i] == name) return static_cast<std::uint32_t>(i);
  }
  return std::nullopt;
}

DeltaData delta_data(const synthesis::NonBlocking& nb, const synthesis::DeltaTable& table) {
  DeltaData d;
  d.policy = table.policy;
  d.state_names = table.state_names;
  d.observation_names = table.signature.observation_names;
  d.controller_names = table.signature.controller_names;
  d.all_controllers = table.signature.all_controllers();
  for (const auto& r : table.rows) d.rows.push_back({r.reads, r.first_cell});
  for (const auto& c : table.cells)
    d.cells.push_back({c.first_choice, c.num_choices, c.first_cube, c.num_cubes});
  for (const auto& c : table.choices)
    d.choices.push_back({c.controllers, c.free, c.successor, c.edge});
  for (const auto& c : table.cubes) d.cubes.push_back({c.mask, c.value, c.successor, c.edge});
  for (const auto& c : table.cells) d.dwell_cells.push_back({c.first_dwell, c.num_dwell});
  for (const auto& c : table.dwell_cubes)
    d.dwell_cubes.push_back({c.mask, c.value, c.successor, c.edge});
  for (synthesis::StateId s : nb.automaton.initial_states()) d.initial_states.push_back(s);
  return d;
}

std::vector<double> Task::start_state() const {
  std::vector<double> x;
  for (const TaskRobot& r : robots) x.insert(x.end(), {r.start_x, r.start_y});
  return x;
}

std::vector<double> Task::goal_state() const {
  std::vector<double> x;
  for (const TaskRobot& r : robots) x.insert(x.end(), {r.goal_x, r.goal_y});
  return x;
}

namespace {

// The continuous side of a task: robots, workspace, parameters and laws.  Δ's bit order
// (t.delta) must be set.
void set_continuous(Task& t, const spec::Spec& spec) {
  t.name = spec.name;
  t.robots.clear();
  for (const spec::Robot& r : spec.robots) {
    TaskRobot tr{r.name, r.radius, r.start.x, r.start.y, r.goal.x, r.goal.y};
    if (r.is_unicycle()) {
      const spec::UnicycleParams& u = r.unicycle;
      tr.unicycle = true;
      tr.heading = u.heading;
      tr.offset = u.offset;
      if (u.max_speed) tr.max_speed = *u.max_speed;
      if (u.max_turn_rate) tr.max_turn_rate = *u.max_turn_rate;
    }
    t.robots.push_back(std::move(tr));
  }
  t.workspace.centre = Eigen::Vector2d(spec.workspace.center.x, spec.workspace.center.y);
  t.workspace.radius = spec.workspace.radius;
  t.workspace.rectangle = spec.workspace.shape == spec::WorkspaceShape::Rectangle;
  t.workspace.lower = Eigen::Vector2d(spec.workspace.lower.x, spec.workspace.lower.y);
  t.workspace.upper = Eigen::Vector2d(spec.workspace.upper.x, spec.workspace.upper.y);
  t.workspace.obstacles.clear();
  t.obstacle_names.clear();
  for (const spec::Obstacle& o : spec.obstacles) {
    t.obstacle_names.push_back(o.name);
    t.workspace.obstacles.push_back({Eigen::Vector2d(o.center.x, o.center.y), o.radius});
  }
  const spec::GlobalController& g = spec.global;
  t.navigation.kind = nav_kind(g.kind);
  t.navigation.k = g.k;
  t.navigation.lambda = g.lambda;
  t.navigation.h = g.h;
  t.navigation.d_s = g.saturation_distance;
  t.blend.k1 = g.gain;
  t.blend.eps1 = g.eps1;
  t.blend.eps2 = g.eps2;
  t.blend.eps3 = g.eps3;
  // Per robot in workspace radii per second -> the stacked vector's speed.
  t.blend.far_field_rate = g.far_field_rate;
  t.simulation.sample_period = spec.sim.sampling_period;
  t.simulation.horizon = spec.sim.horizon;
  t.simulation.abs_tol = spec.sim.atol;
  t.simulation.rel_tol = spec.sim.rtol;
  t.simulation.goal_tolerance = spec.sim.goal_tolerance;
  t.simulation.observation_noise = spec.sim.observation_noise;
  t.simulation.disturbance = spec.sim.disturbance;
  t.simulation.sampling_jitter = spec.sim.sampling_jitter;
  t.simulation.seed = static_cast<std::uint64_t>(spec.sim.seed);
  t.global_predicate = g.predicate;
  t.delta.dwell_samples = static_cast<std::uint32_t>(
      synthesis::dwell_samples_for(spec.sim.min_dwell, spec.sim.sampling_period));
  t.law = synthesis::law_data(spec, t.delta.observation_names, t.delta.controller_names);
}

}  // namespace

Task make_task(const spec::Spec& spec, const synthesis::CompiledTask& compiled) {
  Task t;
  t.delta = delta_data(compiled.nb, compiled.table);
  set_continuous(t, spec);
  for (const spec::Predicate& p : spec.predicates) {
    TraceColumn c{p.name, p.role, -1, -1};
    if (p.role == spec::Role::Controller) c.bit = position(t.delta.controller_names, p.name);
    if (p.role == spec::Role::Observation) {
      c.bit = position(t.delta.observation_names, p.name);
      if (c.bit < 0) c.observer = position(t.law.observer_names, p.name);
    }
    t.columns.push_back(c);
  }
  return t;
}

Task retune_task(const Task& base, const spec::Spec& variant) {
  if (variant.robots.size() != base.robots.size() ||
      variant.predicates.size() != base.columns.size()) {
    throw InvalidArgument("retune_task: the variant is not a variant of the task's spec");
  }
  Task t = base;
  set_continuous(t, variant);
  return t;
}

}  // namespace ltlc::pipeline
