#include "pipeline/closed_loop.h"

#include <algorithm>

#include "frontend/diagnostic.h"
#include "frontend/number_format.h"

namespace ltlc::pipeline {

namespace {

control::LinearController linear_controller(const Task& task, std::size_t c) {
  const synthesis::LawData& law = task.law;
  const auto n = static_cast<Eigen::Index>(task.dimension());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd B = Eigen::VectorXd::Zero(n);
  const runtime::LinearRange& r = law.linear_ranges[c];
  for (std::uint32_t k = 0; k < r.num_terms; ++k) {
    const runtime::LinearTerm& t = law.linear_terms[r.first_term + k];
    A(t.row, t.col) = t.value;
  }
  for (std::uint32_t k = 0; k < r.num_offsets; ++k) {
    const runtime::LinearOffset& o = law.linear_offsets[r.first_offset + k];
    B(o.row) = o.value;
  }
  return control::make_linear_controller(law.controller_names[c], A, B, law.linear_gains[c], 1.0);
}

}  // namespace

ControlModel build_control_model(const Task& task, const RunOptions& options) {
  const std::size_t dim = task.dimension();
  std::vector<double> start = options.start ? *options.start : task.start_state();
  if (start.size() != dim) {
    throw InvalidArgument("the start has " + std::to_string(start.size()) +
                          " coordinates; the task has " + std::to_string(dim));
  }
  control::Team team;
  std::vector<control::UnicycleRobot> unicycles;
  for (std::size_t i = 0; i < task.robots.size(); ++i) {
    const TaskRobot& r = task.robots[i];
    // A unicycle's off-axis point carries a disk of radius r + ℓ (docs/control.md,
    // "Unicycle robots").
    team.radii.push_back(r.unicycle ? r.radius + r.offset : r.radius);
    team.goals.emplace_back(r.goal_x, r.goal_y);
    if (r.unicycle) unicycles.push_back({i, r.offset, r.radius, r.max_speed, r.max_turn_rate});
  }
  std::vector<double> headings;
  for (const control::UnicycleRobot& u : unicycles)
    headings.push_back(task.robots[u.robot].heading);
  if (options.headings) {
    if (options.headings->size() != unicycles.size()) {
      throw InvalidArgument("the run has " + std::to_string(options.headings->size()) +
                            " start headings; the task has " + std::to_string(unicycles.size()) +
                            " unicycles");
    }
    headings = *options.headings;
  }
  const Eigen::VectorXd x_robots =
      Eigen::Map<const Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(dim));
  Eigen::VectorXd x_law = x_robots;  // the off-axis points at the start
  for (std::size_t j = 0; j < unicycles.size(); ++j) {
    const control::UnicycleRobot& u = unicycles[j];
    const auto a = static_cast<Eigen::Index>(2 * u.robot);
    runtime::off_axis_point(x_robots(a), x_robots(a + 1), headings[j], u.offset, x_law.data() + a);
  }
  control::NavParams nav = task.navigation;
  // γ_ref = γ_d(x_0) of this run, so that γ̂(x_0) = 1 (docs/navigation.md).
  nav.gamma_ref = runtime::reference_gamma(static_cast<runtime::NavKind>(nav.kind),
                                           control::goal_distance_squared(team, x_law));
  const synthesis::LawData& law = task.law;
  ControlModel model{control::NavigationFunction(team, task.workspace, nav),
                     task.blend,
                     control::SecondaryBank(task.robots.size()),
                     {},
                     {},
                     task.simulation};
  for (std::size_t k = 0; k < law.timer_names.size(); ++k) model.bank.add_timer();
  for (std::size_t c = 0; c < law.controller_names.size(); ++c) {
    control::SecondaryController sc;
    sc.name = law.controller_names[c];
    sc.kind = control::SecondaryController::Kind::Linear;
    sc.linear = linear_controller(task, c);
    for (std::size_t k = 0; k < law.timer_controller_bits.size(); ++k) {
      if (law.timer_controller_bits[k] == (runtime::Bits{1} << c))
        sc.timer = static_cast<std::uint32_t>(k);
    }
    model.bank.add(std::move(sc));
  }
  // Observers in Δ's bit order over the full state (robots, then the timers).
  const runtime::ObserverProgram program = law.observation_program();
  for (std::size_t o = 0; o < law.observation_names.size(); ++o) {
    model.observers.push_back(
        {law.observation_names[o], [program, o, dim](const Eigen::VectorXd& state) {
           std::vector<runtime::Truth> stack(program.stack_size);
           return runtime::observer_holds(program, o, state.data(), state.data() + dim,
                                          stack.data());
         }});
  }
  model.x0 = Eigen::VectorXd::Zero(
      static_cast<Eigen::Index>(dim + model.bank.timers() + unicycles.size()));
  model.x0.head(static_cast<Eigen::Index>(dim)) = x_robots;
  for (std::size_t j = 0; j < unicycles.size(); ++j) {
    model.x0(model.x0.size() - static_cast<Eigen::Index>(unicycles.size() - j)) = headings[j];
  }
  model.sim.unicycles = std::move(unicycles);
  if (options.horizon) model.sim.horizon = *options.horizon;
  return model;
}

ClosedLoopRun simulate(const Task& task, const RunOptions& options) {
  ControlModel model = build_control_model(task, options);
  const DeltaData::Tables delta = task.delta.tables();
  const DeltaData::Dwell dwell = task.delta.dwell();
  ClosedLoopRun run;
  // The supervisor: Δ stepped at every sample (paper Sec. III, Prop. 1).  The trace
  // records s_k, the state in which the letter P_k is read.
  runtime::SupervisorState state;
  runtime::DwellState held;
  bool failed = false;
  auto supervisor = [&](std::uint32_t sample, const Eigen::VectorXd&,
                        control::ObservationBits obs64) -> control::SupervisorOutput {
    const auto obs = static_cast<runtime::Bits>(obs64);
    const double t = decimal_multiple(sample, model.sim.sample_period);
    if (options.progress) options.progress(t, model.sim.horizon);
    if (sample == 0) {
      const runtime::InitialChoice init = runtime::choose_initial(delta, obs);
      if (init.found) {
        run.initial = init.state;
        state.state = init.state;
        state.started = true;
      } else {
        failed = true;
        run.supervisor_error =
            "no initial state can be activated under the initial observations "
            "(paper S_{0,f} is empty)";
      }
    }
    if (failed) return {state.controllers, -1};
    const std::uint32_t s = state.state;
    const runtime::StepResult r =
        runtime::supervise(delta, dwell, state, held, obs, options.lookahead);
    if (r.status != runtime::StepStatus::Ok) {
      failed = true;
      run.supervisor_error =
          "at sample " + std::to_string(sample) + ", state " + task.delta.state_names[s] + ": " +
          synthesis::to_string(static_cast<synthesis::StepStatus>(r.status)) + " under " +
          synthesis::observation_to_string(task.delta.observation_names, obs);
      return {state.controllers, static_cast<std::int32_t>(s)};
    }
    if (r.next != s) run.transitions.push_back({sample, t, s, r.next});
    return {state.controllers, static_cast<std::int32_t>(s)};
  };
  run.trace = control::simulate(model.nf, model.blend, model.bank, model.observers, supervisor,
                                model.x0, model.sim);
  // With sampling jitter the instants are not k·T_s: take them from the trace.
  for (Transition& tr : run.transitions) {
    if (tr.sample < run.trace.samples.size()) tr.t = run.trace.samples[tr.sample].t;
  }
  return run;
}

}  // namespace ltlc::pipeline
