#include "cli/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "synthesis/signature.h"

namespace ltlc::cli {

namespace {

control::NavKind nav_kind(spec::NavigationKind k) {
  switch (k) {
    case spec::NavigationKind::Printed: return control::NavKind::Printed;
    case spec::NavigationKind::Pairwise: return control::NavKind::Pairwise;
    case spec::NavigationKind::Normalized: break;
  }
  return control::NavKind::Normalised;
}

std::optional<std::size_t> index_in(const std::vector<spec::ControllerLaw>& laws,
                                    const std::string& name) {
  for (std::size_t i = 0; i < laws.size(); ++i)
    if (laws[i].predicate == name) return i;
  return std::nullopt;
}

std::string fmt(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

ControlModel build_control_model(const spec::Spec& spec, const synthesis::Signature& sig) {
  const std::size_t m = spec.robots.size();
  control::Team team;
  for (const spec::Robot& r : spec.robots) {
    team.radii.push_back(r.radius);
    team.goals.emplace_back(r.goal.x, r.goal.y);
  }
  control::Workspace ws;
  ws.centre = Eigen::Vector2d(spec.workspace.center.x, spec.workspace.center.y);
  ws.radius = spec.workspace.radius;
  control::NavParams nav;
  nav.kind = nav_kind(spec.global.kind);
  nav.k = spec.global.k;
  nav.lambda = spec.global.lambda;
  nav.h = spec.global.h;
  nav.d_s = spec.global.saturation_distance;
  // mrnf.md §5: γ_ref = γ_d(x_0), so that γ̂(x_0) = 1.
  std::vector<double> start = spec.start_state();
  Eigen::VectorXd x_robots = Eigen::Map<const Eigen::VectorXd>(start.data(),
                                                               static_cast<Eigen::Index>(start.size()));
  double gamma0 = control::goal_distance_squared(team, x_robots);
  nav.gamma_ref = gamma0 > 0 ? gamma0 : 1.0;

  control::BlendParams blend;
  blend.k1 = spec.global.gain;
  blend.eps1 = spec.global.eps1;
  blend.eps2 = spec.global.eps2;
  blend.eps3 = spec.global.eps3;

  control::SecondaryBank bank(m);
  ControlModel model{control::NavigationFunction(team, ws, nav), blend, bank, {}, {}, {}, {}};
  // Timers first (state entries 2m, 2m+1, ...), one per controller a timer(c) reads.
  std::vector<std::optional<std::uint32_t>> timer_of(spec.controllers.size());
  for (const std::string& name : spec::timed_controllers(spec)) {
    auto ci = index_in(spec.controllers, name);
    if (!ci) continue;
    timer_of[*ci] = model.bank.add_timer();
    model.timer_controller.push_back(*ci);
  }
  // Controllers in the signature's bit order.
  const std::size_t dim = spec.dimension();
  for (const std::string& name : sig.controller_names) {
    spec::LinearLaw law = spec::controller_matrix(spec, name);
    Eigen::MatrixXd A(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(dim));
    Eigen::VectorXd B(static_cast<Eigen::Index>(dim));
    for (std::size_t r = 0; r < dim; ++r) {
      B[static_cast<Eigen::Index>(r)] = law.b[r];
      for (std::size_t c = 0; c < dim; ++c)
        A(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = law.a[r * dim + c];
    }
    control::SecondaryController sc;
    sc.name = name;
    sc.kind = control::SecondaryController::Kind::Linear;
    sc.linear = control::make_linear_controller(name, A, B, law.gain, 1.0);
    if (auto ci = index_in(spec.controllers, name)) sc.timer = timer_of[*ci];
    model.bank.add(std::move(sc));
  }
  // Observers in the signature's bit order.
  for (const std::string& name : sig.observation_names) {
    const spec::Observer* obs = spec.find_observer(name);
    if (obs == nullptr) {
      throw InvalidArgument("observation '" + name + "' has no observer in the spec");
    }
    spec::ObserverExpr expr = obs->expr;
    const spec::Spec* sp = &spec;
    std::vector<std::size_t> timer_controller = model.timer_controller;
    model.observers.push_back(
        {name, [expr, sp, timer_controller](const Eigen::VectorXd& state) {
           const std::size_t n = sp->dimension();
           std::vector<double> timers(sp->controllers.size(), 0.0);
           for (std::size_t t = 0; t < timer_controller.size(); ++t)
             timers[timer_controller[t]] = state[static_cast<Eigen::Index>(n + t)];
           return spec::evaluate(expr, std::span<const double>(state.data(), n), timers);
         }});
  }
  model.x0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dim + model.bank.timers()));
  model.x0.head(static_cast<Eigen::Index>(dim)) = x_robots;
  model.sim.sample_period = spec.sim.sampling_period;
  model.sim.horizon = spec.sim.horizon;
  model.sim.abs_tol = spec.sim.atol;
  model.sim.rel_tol = spec.sim.rtol;
  model.sim.goal_tolerance = spec.sim.goal_tolerance;
  return model;
}

ClosedLoopRun run_closed_loop(const spec::Spec& spec, const synthesis::CompiledTask& task,
                              const ClosedLoopOptions& options) {
  const synthesis::DeltaTable& table = task.table;
  const synthesis::Signature& sig = task.nb.signature;
  ControlModel model = build_control_model(spec, sig);
  if (options.horizon >= 0) model.sim.horizon = options.horizon;

  ClosedLoopRun run;
  run.state_names = table.state_names;
  run.controller_names = sig.controller_names;
  run.observation_names = sig.observation_names;

  // The supervisor: Δ stepped at every sample (paper Sec. III, Prop. 1).
  // The trace records s_k, the state in which the letter P_k is read.
  std::optional<synthesis::StateId> current;
  synthesis::ControllerBits vector = 0;
  bool failed = false;
  // Δ with the lookahead and the spec's minimum dwell (docs/synthesis.md).
  synthesis::DeltaStepper stepper(
      table, options.lookahead,
      synthesis::dwell_samples_for(spec.sim.min_dwell, model.sim.sample_period));
  auto supervisor = [&](std::uint32_t sample, const Eigen::VectorXd&,
                        control::ObservationBits obs64) -> control::SupervisorOutput {
    auto obs = static_cast<synthesis::ObservationBits>(obs64);
    if (options.progress) options.progress(sample * model.sim.sample_period, model.sim.horizon);
    if (sample == 0) {
      current = synthesis::choose_initial(task.nb, table, obs);
      run.initial = current;
      if (!current) {
        failed = true;
        run.supervisor_error = "no initial state can be activated under the initial observations "
                               "(paper S_{0,f} is empty)";
      }
    }
    if (failed || !current) return {vector, -1};
    synthesis::StateId s = *current;
    synthesis::StepResult r = stepper.step(s, obs, vector);
    if (r.status != synthesis::StepStatus::Ok) {
      failed = true;
      run.supervisor_error = "at sample " + std::to_string(sample) + ", state " +
                             table.state_names[s] + ": " + synthesis::to_string(r.status) +
                             " under " + synthesis::observation_to_string(sig, obs);
      return {vector, static_cast<std::int32_t>(s)};
    }
    vector = r.controllers;
    if (r.next != s) {
      run.transitions.push_back({sample, sample * model.sim.sample_period, table.state_names[s],
                                 table.state_names[r.next]});
    }
    current = r.next;
    return {vector, static_cast<std::int32_t>(s)};
  };
  run.trace = control::simulate(model.nf, model.blend, model.bank, model.observers, supervisor,
                                model.x0, model.sim);
  return run;
}

std::string trace_to_csv(const spec::Spec& spec, const ClosedLoopRun& run) {
  std::string out = "t";
  for (const spec::Robot& r : spec.robots) out += ",x_" + r.name + ",y_" + r.name;
  std::vector<std::string> timed = spec::timed_controllers(spec);
  for (const std::string& c : timed) out += ",timer_" + c;
  out += ",state";
  for (const spec::Predicate& p : spec.predicates) out += "," + p.name;
  out += ",phi,beta,u_norm\n";
  const std::size_t dim = spec.dimension();
  for (const control::TraceSample& s : run.trace.samples) {
    out += fmt(s.t);
    for (std::size_t i = 0; i < dim; ++i) out += "," + fmt(s.x[static_cast<Eigen::Index>(i)]);
    for (std::size_t t = 0; t < timed.size(); ++t) {
      std::size_t k = dim + t;
      out += "," + fmt(k < static_cast<std::size_t>(s.x.size()) ? s.x[static_cast<Eigen::Index>(k)] : 0.0);
    }
    out += ",";
    if (s.state >= 0 && static_cast<std::size_t>(s.state) < run.state_names.size())
      out += run.state_names[static_cast<std::size_t>(s.state)];
    for (const spec::Predicate& p : spec.predicates) {
      bool v = false;
      if (p.role == spec::Role::Global) {
        v = true;
      } else if (p.role == spec::Role::Controller) {
        auto it = std::find(run.controller_names.begin(), run.controller_names.end(), p.name);
        if (it != run.controller_names.end())
          v = (s.controllers >> (it - run.controller_names.begin())) & 1u;
      } else {
        auto it = std::find(run.observation_names.begin(), run.observation_names.end(), p.name);
        if (it != run.observation_names.end()) {
          v = (s.observations >> (it - run.observation_names.begin())) & 1u;
        } else if (const spec::Observer* o = spec.find_observer(p.name)) {
          // Not read by Δ, but part of the trace: evaluate it directly.
          std::vector<double> timers(spec.controllers.size(), 0.0);
          v = spec::evaluate(o->expr, std::span<const double>(s.x.data(), dim), timers);
        }
      }
      out += v ? ",1" : ",0";
    }
    out += "," + fmt(s.phi) + "," + fmt(s.beta) + "," + fmt(s.u_norm) + "\n";
  }
  return out;
}

std::string summary_to_json(const spec::Spec& spec, const ClosedLoopRun& run) {
  const control::Trace& tr = run.trace;
  nlohmann::ordered_json j;
  j["schema"] = "ltlc-summary/1";
  j["task"] = spec.name;
  j["stop_reason"] = control::to_string(tr.reason);
  j["converged"] = tr.reason == control::StopReason::Converged || tr.converged_at >= 0;
  j["time_to_converge"] = tr.converged_at >= 0 ? nlohmann::ordered_json(tr.converged_at)
                                               : nlohmann::ordered_json(nullptr);
  if (!tr.message.empty()) j["message"] = tr.message;
  if (!run.supervisor_error.empty()) j["supervisor_error"] = run.supervisor_error;
  j["samples"] = tr.samples.size();
  j["final_time"] = tr.samples.empty() ? 0.0 : tr.samples.back().t;
  nlohmann::ordered_json errors = nlohmann::ordered_json::object();
  if (!tr.samples.empty()) {
    const Eigen::VectorXd& x = tr.samples.back().x;
    for (std::size_t i = 0; i < spec.robots.size(); ++i) {
      double dx = x[static_cast<Eigen::Index>(2 * i)] - spec.robots[i].goal.x;
      double dy = x[static_cast<Eigen::Index>(2 * i + 1)] - spec.robots[i].goal.y;
      errors[spec.robots[i].name] = std::hypot(dx, dy);
    }
  }
  j["final_errors"] = errors;
  j["min_clearance"] = tr.min_pair_clearance;
  j["min_wall_clearance"] = tr.min_wall_clearance;
  double max_increase = 0;
  for (std::size_t k = 1; k < tr.samples.size(); ++k)
    max_increase = std::max(max_increase, tr.samples[k].phi - tr.samples[k - 1].phi);
  j["phi_max_increase"] = max_increase;
  j["phi_monotone"] = max_increase <= 1e-9;
  j["phi_initial"] = tr.samples.empty() ? 1.0 : tr.samples.front().phi;
  j["phi_final"] = tr.samples.empty() ? 1.0 : tr.samples.back().phi;
  j["initial_state"] = run.initial ? nlohmann::ordered_json(run.state_names[*run.initial])
                                   : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json transitions = nlohmann::ordered_json::array();
  for (const auto& t : run.transitions)
    transitions.push_back({{"t", t.t}, {"sample", t.sample}, {"from", t.from}, {"to", t.to}});
  j["transitions"] = transitions;
  nlohmann::ordered_json switches = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < tr.samples.size(); ++k) {
    if (k > 0 && tr.samples[k].controllers == tr.samples[k - 1].controllers) continue;
    nlohmann::ordered_json active = nlohmann::ordered_json::array();
    for (std::size_t c = 0; c < run.controller_names.size(); ++c)
      if ((tr.samples[k].controllers >> c) & 1u) active.push_back(run.controller_names[c]);
    switches.push_back({{"t", tr.samples[k].t}, {"active", active}});
  }
  j["controller_switches"] = switches;
  // Changes of the applied vector (the first one is not a change) per
  // second of simulated time.
  const double duration = tr.samples.empty() ? 0.0 : tr.samples.back().t;
  const std::size_t changes = switches.empty() ? 0 : switches.size() - 1;
  j["switches_per_second"] = duration > 0 ? static_cast<double>(changes) / duration : 0.0;
  j["rhs_evaluations"] = tr.rhs_evaluations;
  j["rejected_steps"] = tr.rejected_steps;
  j["forced_steps"] = tr.forced_steps;
  return j.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace) + "\n";
}

}  // namespace ltlc::cli
