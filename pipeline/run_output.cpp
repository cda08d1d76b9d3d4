#include "pipeline/run_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "pipeline/explain.h"

namespace ltlc::pipeline {

namespace {

std::string fmt(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

const std::string& state_name(const Task& task, std::int32_t s) {
  static const std::string none;
  if (s < 0 || static_cast<std::size_t>(s) >= task.delta.state_names.size()) return none;
  return task.delta.state_names[static_cast<std::size_t>(s)];
}

}  // namespace

std::vector<std::uint8_t> trace_predicates(const Task& task, const ClosedLoopRun& run) {
  const synthesis::LawData& law = task.law;
  const std::size_t dim = task.dimension();
  const runtime::ObserverProgram observers = law.spec_observer_program();
  std::vector<runtime::Truth> stack(observers.stack_size);
  std::vector<double> timers(law.timer_names.size());
  std::vector<std::uint8_t> out;
  out.reserve(run.trace.samples.size() * task.columns.size());
  for (const control::TraceSample& s : run.trace.samples) {
    for (std::size_t t = 0; t < timers.size(); ++t) {
      const std::size_t k = dim + t;
      timers[t] =
          k < static_cast<std::size_t>(s.x.size()) ? s.x[static_cast<Eigen::Index>(k)] : 0.0;
    }
    for (const TraceColumn& c : task.columns) {
      bool v = false;
      if (c.role == spec::Role::Global) {
        v = true;
      } else if (c.bit >= 0) {
        const auto bits = c.role == spec::Role::Controller ? s.controllers : s.observations;
        v = bits.test(static_cast<std::size_t>(c.bit));
      } else if (c.observer >= 0) {
        // Not read by Δ, but part of the trace: its observer at the recorded state.
        v = runtime::observer_holds(observers, static_cast<std::size_t>(c.observer), s.x.data(),
                                    timers.data(), stack.data());
      }
      out.push_back(v ? 1 : 0);
    }
  }
  return out;
}

std::string trace_csv(const Task& task, const ClosedLoopRun& run) {
  const synthesis::LawData& law = task.law;
  std::string out = "t";
  for (const TaskRobot& r : task.robots) out += ",x_" + r.name + ",y_" + r.name;
  // Headings of the unicycles only, so that holonomic traces keep their columns.
  for (const TaskRobot& r : task.robots)
    if (r.unicycle) out += ",theta_" + r.name;
  for (const std::string& c : law.timer_names) out += ",timer_" + c;
  out += ",state";
  for (const TraceColumn& c : task.columns) out += "," + c.name;
  out += ",phi,beta,u_norm\n";
  const std::size_t dim = task.dimension();
  const std::size_t timers = law.timer_names.size(), columns = task.columns.size();
  const std::vector<std::uint8_t> predicates = trace_predicates(task, run);
  std::size_t row = 0;
  for (const control::TraceSample& s : run.trace.samples) {
    out += fmt(s.t);
    for (std::size_t i = 0; i < dim; ++i) out += "," + fmt(s.x[static_cast<Eigen::Index>(i)]);
    // The headings follow the timers in the state (control/simulate.h).
    for (std::size_t h = dim + timers; h < static_cast<std::size_t>(s.x.size()); ++h)
      out += "," + fmt(s.x[static_cast<Eigen::Index>(h)]);
    for (std::size_t t = 0; t < timers; ++t) {
      const std::size_t k = dim + t;
      out += "," + fmt(k < static_cast<std::size_t>(s.x.size()) ? s.x[static_cast<Eigen::Index>(k)]
                                                                : 0.0);
    }
    out += "," + state_name(task, s.state);
    for (std::size_t c = 0; c < columns; ++c) out += predicates[row * columns + c] ? ",1" : ",0";
    out += "," + fmt(s.phi) + "," + fmt(s.beta) + "," + fmt(s.u_norm) + "\n";
    ++row;
  }
  return out;
}

std::string summary_json(const Task& task, const ClosedLoopRun& run) {
  const control::Trace& tr = run.trace;
  nlohmann::ordered_json j;
  j["schema"] = "ltlc-summary/1";
  j["task"] = task.name;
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
    // A unicycle's error is its off-axis point's, the point the goal is for.
    Eigen::Index heading = x.size();
    for (const TaskRobot& r : task.robots) heading -= r.unicycle ? 1 : 0;
    for (std::size_t i = 0; i < task.robots.size(); ++i) {
      double p[2] = {x[static_cast<Eigen::Index>(2 * i)], x[static_cast<Eigen::Index>(2 * i + 1)]};
      if (task.robots[i].unicycle)
        runtime::off_axis_point(p[0], p[1], x[heading++], task.robots[i].offset, p);
      const double dx = p[0] - task.robots[i].goal_x;
      const double dy = p[1] - task.robots[i].goal_y;
      errors[task.robots[i].name] = std::hypot(dx, dy);
    }
  }
  j["final_errors"] = errors;
  j["min_clearance"] = tr.min_pair_clearance;
  j["min_wall_clearance"] = tr.min_wall_clearance;
  // null without obstacles (docs/cli.md, summary.json).
  j["min_obstacle_clearance"] = std::isfinite(tr.min_obstacle_clearance)
                                    ? nlohmann::ordered_json(tr.min_obstacle_clearance)
                                    : nlohmann::ordered_json(nullptr);
  double max_increase = 0;
  for (std::size_t k = 1; k < tr.samples.size(); ++k)
    max_increase = std::max(max_increase, tr.samples[k].phi - tr.samples[k - 1].phi);
  j["phi_max_increase"] = max_increase;
  j["phi_monotone"] = max_increase <= 1e-9;
  j["phi_initial"] = tr.samples.empty() ? 1.0 : tr.samples.front().phi;
  j["phi_final"] = tr.samples.empty() ? 1.0 : tr.samples.back().phi;
  j["initial_state"] = run.initial ? nlohmann::ordered_json(task.delta.state_names[*run.initial])
                                   : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json transitions = nlohmann::ordered_json::array();
  for (const Transition& t : run.transitions)
    transitions.push_back({{"t", t.t},
                           {"sample", t.sample},
                           {"from", task.delta.state_names[t.from]},
                           {"to", task.delta.state_names[t.to]}});
  j["transitions"] = transitions;
  nlohmann::ordered_json switches = nlohmann::ordered_json::array();
  const std::vector<std::string>& ctl = task.delta.controller_names;
  for (std::size_t k = 0; k < tr.samples.size(); ++k) {
    if (k > 0 && tr.samples[k].controllers == tr.samples[k - 1].controllers) continue;
    nlohmann::ordered_json active = nlohmann::ordered_json::array();
    for (std::size_t c = 0; c < ctl.size(); ++c)
      if ((tr.samples[k].controllers >> c) & 1u) active.push_back(ctl[c]);
    switches.push_back({{"t", tr.samples[k].t}, {"active", active}});
  }
  j["controller_switches"] = switches;
  // Changes of the applied vector (the first entry is not a change) per second of
  // simulated time.
  const double duration = tr.samples.empty() ? 0.0 : tr.samples.back().t;
  const std::size_t changes = switches.empty() ? 0 : switches.size() - 1;
  j["switches_per_second"] = duration > 0 ? static_cast<double>(changes) / duration : 0.0;
  // Only for a run that ended without convergence (docs/control.md, "Explanations").
  if (const std::vector<Explanation> why = explain_run(task, run); !why.empty()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const Explanation& e : why) {
      nlohmann::ordered_json x;
      x["kind"] = e.kind;
      x["message"] = e.message;
      x["since"] = e.since;
      if (!e.state.empty()) x["state"] = e.state;
      if (!e.observation.empty()) {
        x["observation"] = e.observation;
        if (std::isfinite(e.closest)) {
          x["closest"] = e.closest;
          x["closest_at"] = e.at;
        }
      }
      if (!e.robots.empty()) x["robots"] = e.robots;
      if (!e.controllers.empty()) x["controllers"] = e.controllers;
      if (!e.factor.empty()) x["factor"] = e.factor;
      if (e.kind != "waiting-for-observation" && e.kind != "stalled" && e.kind != "horizon") {
        x["phi"] = e.phi;
        x["k1_grad_norm"] = e.grad_norm;
        x["beta"] = e.beta;
      }
      list.push_back(std::move(x));
    }
    j["explanations"] = std::move(list);
  }
  j["rhs_evaluations"] = tr.rhs_evaluations;
  j["rejected_steps"] = tr.rejected_steps;
  j["forced_steps"] = tr.forced_steps;
  return j.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace) + "\n";
}

std::string summary_text(const Task& task, const ClosedLoopRun& run) {
  const control::Trace& tr = run.trace;
  std::string s = "task " + task.name + ": " + std::to_string(tr.samples.size()) +
                  " samples, stopped: " + control::to_string(tr.reason);
  if (!tr.samples.empty()) s += " at t = " + fixed(tr.samples.back().t, 2) + " s";
  s += "\n";
  if (tr.converged_at >= 0) s += "  converged at t = " + fixed(tr.converged_at, 2) + " s\n";
  s += "  min clearance " + fixed(tr.min_pair_clearance, 4) + ", min wall clearance " +
       fixed(tr.min_wall_clearance, 4) +
       (std::isfinite(tr.min_obstacle_clearance)
            ? ", min obstacle clearance " + fixed(tr.min_obstacle_clearance, 4)
            : std::string()) +
       ", controller switches " + std::to_string(tr.controller_switches) + "\n";
  s += "  automaton: start " +
       (run.initial ? task.delta.state_names[*run.initial] : std::string("-"));
  for (const Transition& t : run.transitions)
    s += ", " + task.delta.state_names[t.from] + "->" + task.delta.state_names[t.to] + " at " +
         fixed(t.t, 2) + " s";
  s += "\n";
  if (!tr.message.empty()) s += "  " + tr.message + "\n";
  if (!run.supervisor_error.empty()) s += "  supervisor: " + run.supervisor_error + "\n";
  for (const Explanation& e : explain_run(task, run)) {
    s += "  not converged: " + e.message + " [" + e.kind + "]\n";
  }
  return s;
}

Scene scene_of(const Task& task) {
  Scene scene;
  scene.title = task.name + " (ltlc simulate)";
  scene.workspace_x = task.workspace.centre.x();
  scene.workspace_y = task.workspace.centre.y();
  scene.workspace_radius = task.workspace.radius;
  scene.rectangle = task.workspace.rectangle;
  scene.x0 = task.workspace.lower.x();
  scene.y0 = task.workspace.lower.y();
  scene.x1 = task.workspace.upper.x();
  scene.y1 = task.workspace.upper.y();
  for (std::size_t o = 0; o < task.workspace.obstacles.size(); ++o) {
    const control::Obstacle& ob = task.workspace.obstacles[o];
    scene.obstacles.push_back({o < task.obstacle_names.size() ? task.obstacle_names[o] : "",
                               ob.centre.x(), ob.centre.y(), ob.radius});
  }
  // The regions as the observers read them (synthesis/law_data.h).
  const synthesis::LawData& law = task.law;
  for (std::size_t g = 0; g < law.observer_regions.size(); ++g) {
    const runtime::ObserverRegion& r = law.observer_regions[g];
    SceneRegion sr;
    sr.name = g < law.region_names.size() ? law.region_names[g] : "";
    sr.polygon = r.num_vertices != 0;
    sr.x = r.cx;
    sr.y = r.cy;
    sr.radius = r.radius;
    for (std::uint32_t k = 0; k < r.num_vertices; ++k) {
      sr.vertices.push_back(law.observer_vertices[r.first_vertex + k].x);
      sr.vertices.push_back(law.observer_vertices[r.first_vertex + k].y);
    }
    scene.regions.push_back(std::move(sr));
  }
  for (const TaskRobot& r : task.robots)
    scene.robots.push_back({r.name, r.radius, r.goal_x, r.goal_y, r.unicycle});
  return scene;
}

std::vector<Frame> frames_of(const Task& task, const ClosedLoopRun& run) {
  std::vector<Frame> frames;
  const std::size_t dim = task.dimension();
  const std::vector<std::string>& ctl = task.delta.controller_names;
  for (const control::TraceSample& s : run.trace.samples) {
    Frame f;
    f.t = s.t;
    f.xy.assign(s.x.data(), s.x.data() + dim);
    // The unicycles' headings are the last entries of the state (control/simulate.h).
    std::size_t h = static_cast<std::size_t>(s.x.size());
    for (const TaskRobot& r : task.robots) h -= r.unicycle ? 1 : 0;
    for (const TaskRobot& r : task.robots)
      f.heading.push_back(r.unicycle ? s.x[static_cast<Eigen::Index>(h++)] : 0.0);
    f.state = state_name(task, s.state);
    for (std::size_t c = 0; c < ctl.size(); ++c) {
      if ((s.controllers >> c) & 1u) f.active += (f.active.empty() ? "" : " ") + ctl[c];
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

std::string figure_svg(const Task& task, const ClosedLoopRun& run) {
  return render_figure_svg(scene_of(task), frames_of(task, run));
}

std::string animation_html(const Task& task, const ClosedLoopRun& run) {
  return render_animation_html(scene_of(task), frames_of(task, run));
}

}  // namespace ltlc::pipeline
