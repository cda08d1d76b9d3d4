#include "pipeline/explain.h"

#include <algorithm>
#include <cmath>

#include "control/blend.h"
#include "frontend/number_format.h"

namespace ltlc::pipeline {

namespace {

std::string num(double v) {
  // Three significant digits: the explanations are for reading, the trace has the rest.
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string seconds(double t) { return "t = " + format_number(std::round(t * 100) / 100) + " s"; }

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) s += k + 1 == names.size() ? " and " : ", ";
    s += names[k];
  }
  return s;
}

/// The observer's margin at x: > 0 where it holds with room, the constraint's signed
/// value for one constraint, min over conjunctions, max over disjunctions, negated under
/// "not".  Its sign agrees with the observer except on a constraint's boundary.
double observer_margin(const runtime::ObserverProgram& p, std::size_t i, const double* x,
                       const double* timers) {
  const runtime::ObserverRange& r = p.observers[i];
  if (r.num_nodes == 0) return -std::numeric_limits<double>::infinity();
  std::vector<double> stack;
  for (std::size_t k = 0; k < r.num_nodes; ++k) {
    const runtime::ObserverNode& nd = p.nodes[r.first_node + k];
    switch (nd.op) {
      case runtime::ObserverOp::Constraint: {
        const runtime::ObserverConstraint& c = p.constraints[nd.arg];
        const double v = runtime::constraint_value(c, p.terms, x, timers, p.regions, p.vertices);
        const bool upper =
            c.op == runtime::Comparison::Less || c.op == runtime::Comparison::LessEqual;
        stack.push_back(upper ? -v : v);
        break;
      }
      case runtime::ObserverOp::Not:
        if (!stack.empty()) stack.back() = -stack.back();
        break;
      case runtime::ObserverOp::And:
      case runtime::ObserverOp::Or: {
        const std::size_t count = std::min<std::size_t>(nd.arg, stack.size());
        double v = stack.back();
        for (std::size_t q = stack.size() - count; q < stack.size(); ++q) {
          v = nd.op == runtime::ObserverOp::And ? std::min(v, stack[q]) : std::max(v, stack[q]);
        }
        stack.resize(stack.size() - count);
        stack.push_back(v);
        break;
      }
    }
  }
  return stack.empty() ? -std::numeric_limits<double>::infinity() : stack.back();
}

std::vector<std::string> controller_list(const Task& task, control::ControllerBits bits) {
  std::vector<std::string> out;
  for (std::size_t c = 0; c < task.delta.controller_names.size(); ++c) {
    if ((bits >> c) & 1u) out.push_back(task.delta.controller_names[c]);
  }
  return out;
}

/// The global and secondary parts of u at the recorded samples [first, end), at most
/// about 400 of them evenly spaced, without the fading of eq. (6).
struct Parts {
  double phi = 0, grad = 0, beta = 0, c1 = 0, c2 = 0, c3 = 0, u2 = 0, ratio = 0, cosine = 0;
  std::size_t count = 0;
};

Parts parts(const Task& task, const ClosedLoopRun& run, const ControlModel& model,
            std::size_t first, std::size_t end) {
  Parts p;
  const auto& samples = run.trace.samples;
  const auto n = static_cast<Eigen::Index>(task.dimension());
  const std::size_t stride = std::max<std::size_t>(1, (end - first) / 400);
  control::SecondaryBank bank = model.bank;
  control::ControllerBits active = 0;
  for (std::size_t k = first; k < end; k += stride) {
    const control::TraceSample& s = samples[k];
    if (s.controllers != active) {
      bank.on_switch(active, s.controllers, s.x);
      active = s.controllers;
    }
    const control::NavEval nav = model.nf.evaluate(s.x.head(n));
    const Eigen::VectorXd u2 = bank.signal(s.x, s.controllers);
    control::BlendWeights w;
    const double d = (s.x.head(n) - model.nf.goal()).norm();
    const Eigen::VectorXd u = control::global_control(nav.phi, d, nav.grad, u2, model.blend, &w);
    const double g = model.blend.k1 * nav.grad.norm();
    const double b = w.beta * u2.norm();
    p.phi += nav.phi;
    p.grad += g;
    p.beta += w.beta;
    p.c1 += w.c1;
    p.c2 += w.c2_minus + w.c2_plus;
    p.c3 += w.c2_plus > 0 ? w.c2_plus_c3 / w.c2_plus : 1.0;
    p.u2 += u2.norm();
    p.ratio += g + b > 0 ? u.norm() / (g + b) : 1.0;
    p.cosine += g > 0 && u2.norm() > 0 ? -nav.grad.dot(u2) / (nav.grad.norm() * u2.norm()) : 0.0;
    ++p.count;
  }
  if (p.count > 0) {
    const double c = static_cast<double>(p.count);
    p.phi /= c;
    p.grad /= c;
    p.beta /= c;
    p.c1 /= c;
    p.c2 /= c;
    p.c3 /= c;
    p.u2 /= c;
    p.ratio /= c;
    p.cosine /= c;
  }
  return p;
}

}  // namespace

std::vector<Explanation> explain_run(const Task& task, const ClosedLoopRun& run,
                                     const ExplainOptions& options) {
  std::vector<Explanation> out;
  const control::Trace& tr = run.trace;
  if (tr.converged_at >= 0 || tr.reason != control::StopReason::Horizon || tr.samples.size() < 2) {
    return out;
  }
  const auto& samples = tr.samples;
  const std::size_t last = samples.size() - 1;
  const double t_end = samples[last].t;
  const double duration = t_end - samples.front().t;
  const double long_enough = std::max(options.stall_time, options.stall_fraction * duration);
  const std::size_t m = task.robots.size();
  const std::size_t dim = task.dimension();
  const double tolerance = task.simulation.goal_tolerance;

  // ---- the automaton: the final state and the observations that would move it on ----
  const std::int32_t final_state = samples[last].state;
  if (final_state >= 0 && !run.supervisor_error.empty()) return out;
  if (final_state >= 0) {
    std::size_t enter = last;
    while (enter > 0 && samples[enter - 1].state == final_state) --enter;
    const auto s = static_cast<std::uint32_t>(final_state);
    const DeltaData::Tables delta = task.delta.tables();
    const runtime::Bits reads = task.delta.rows[s].reads;
    const auto obs_last = static_cast<runtime::Bits>(samples[last].observations);
    const auto ctl_last = static_cast<runtime::Bits>(samples[last].controllers);
    const runtime::ObserverProgram program = task.law.observation_program();
    for (std::size_t o = 0; o < task.delta.observation_names.size(); ++o) {
      const runtime::Bits bit = runtime::Bits{1} << o;
      if ((reads & bit) == 0) continue;
      bool constant = true;
      for (std::size_t k = enter; k <= last && constant; ++k) {
        constant = ((samples[k].observations ^ samples[last].observations) & bit) == 0;
      }
      if (!constant) continue;
      const runtime::StepResult moved = runtime::step(delta, s, obs_last ^ bit, ctl_last);
      if (moved.status != runtime::StepStatus::Ok || moved.next == s) continue;
      const bool needed = (obs_last & bit) == 0;  // the value that would have moved it on
      Explanation e;
      e.kind = "waiting-for-observation";
      e.state = task.delta.state_names[s];
      e.observation = task.delta.observation_names[o];
      e.since = samples[enter].t;
      e.closest = -std::numeric_limits<double>::infinity();
      for (std::size_t k = enter; k <= last; ++k) {
        const double* x = samples[k].x.data();
        const double margin = observer_margin(program, o, x, x + dim);
        const double toward = needed ? margin : -margin;
        if (toward > e.closest) {
          e.closest = toward;
          e.at = samples[k].t;
        }
      }
      const std::int32_t obs_index =
          o < task.law.observation_observer.size() ? task.law.observation_observer[o] : -1;
      const std::string text =
          obs_index >= 0 ? task.law.observer_text[static_cast<std::size_t>(obs_index)] : "";
      e.message = "the automaton waited in state " + e.state + " from " + seconds(e.since) +
                  " for observation " + e.observation + (text.empty() ? "" : " (" + text + ")") +
                  " to become " + (needed ? "true" : "false") + ", which it never did";
      if (std::isfinite(e.closest)) {
        e.message += "; the closest it came was a margin of " + num(e.closest) + " at " +
                     seconds(e.at) + " (it " + (needed ? "holds" : "fails") + " at a margin > 0)";
      }
      out.push_back(std::move(e));
    }
  }

  // ---- the robots: stalled or still moving ----
  const double v_stall = options.stall_speed * task.workspace.radius;
  std::vector<std::string> stalled, moving;
  std::size_t stall_first = last;  // the latest start of a stall among the stalled robots
  double moving_speed = 0, moving_distance = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const auto a = static_cast<Eigen::Index>(2 * i);
    const Eigen::Vector2d goal(task.robots[i].goal_x, task.robots[i].goal_y);
    const double distance = (samples[last].x.segment<2>(a) - goal).norm();
    if (distance <= tolerance) continue;
    // Slower than the stall speed, or than the speed that would reach the goal within ten
    // times the run: creeping counts as stalled.
    const double v_robot = std::max(v_stall, distance / (10.0 * std::max(duration, 1e-9)));
    std::size_t k = last;
    while (k > 0) {
      const double dt = samples[k].t - samples[k - 1].t;
      const double v = (samples[k].x.segment<2>(a) - samples[k - 1].x.segment<2>(a)).norm() / dt;
      if (!(v < v_robot)) break;
      --k;
    }
    if (t_end - samples[k].t >= long_enough) {
      stalled.push_back(task.robots[i].name);
      stall_first = std::min(stall_first, k);
    } else {
      // Mean speed over the last second (or the run).
      std::size_t j = last;
      while (j > 0 && t_end - samples[j - 1].t <= 1.0) --j;
      const double v = j < last
                           ? (samples[last].x.segment<2>(a) - samples[j].x.segment<2>(a)).norm() /
                                 (t_end - samples[j].t)
                           : 0.0;
      moving.push_back(task.robots[i].name);
      moving_speed = std::max(moving_speed, v);
      moving_distance = std::max(moving_distance, distance);
    }
  }

  ControlModel model = [&] {
    RunOptions ro;
    ro.start = std::vector<double>(samples.front().x.data(), samples.front().x.data() + dim);
    return build_control_model(task, ro);
  }();

  // ---- the secondary controllers of the final interval: suppressed or fighting ----
  std::size_t held = last;
  while (held > 0 && samples[held - 1].controllers == samples[last].controllers) --held;
  bool secondary_cause = false;
  if (samples[last].controllers != 0 && t_end - samples[held].t >= long_enough) {
    // The second half of the interval: the law and the gradient after the transient.
    const Parts p = parts(task, run, model, held + (samples.size() - held) / 2, samples.size());
    Explanation e;
    e.since = samples[held].t;
    e.controllers = controller_list(task, samples[last].controllers);
    e.phi = p.phi;
    e.grad_norm = p.grad;
    e.beta = p.beta;
    if (p.beta < 0.1 && p.u2 > 0) {
      e.kind = "beta-suppressed";
      // The smallest factor of β = c1·(c2− + c2+·c3) is the one that held it down.
      e.factor = p.c2 <= std::min(p.c1, p.c3) ? "c2" : p.c1 <= p.c3 ? "c1" : "c3";
      const std::string why =
          e.factor == "c1" ? "k1‖∇φ‖² stayed below ε1 (mean k1‖∇φ‖ = " + num(p.grad) +
                                 "), so the blend lets only the navigation function act"
          : e.factor == "c2"
              ? "the law's signal is orthogonal to ∇φ (|u2·∇φ| within ε2), where the blend "
                "switches it off; give the law a component along −∇φ (e.g. a waypoint ahead)"
              : "the law would raise φ faster than −k1∇φ lowers it, so the blend scales it "
                "down to keep the robots apart";
      e.message = "β held " + join(e.controllers) + " near zero from " + seconds(e.since) +
                  " (mean β = " + num(p.beta) + ", c1 = " + num(p.c1) +
                  ", c2- + c2+ = " + num(p.c2) + ", c3 = " + num(p.c3) + "): " + why;
      out.push_back(std::move(e));
      secondary_cause = true;
    } else if (p.ratio < 0.1 && p.cosine < -0.5) {
      e.kind = "formation-conflict";
      e.message = "the law of " + join(e.controllers) + " and the global controller cancel from " +
                  seconds(e.since) + ": ‖u‖ is " + num(p.ratio) +
                  " of the sum of their sizes (k1‖∇φ‖ = " + num(p.grad) + ", β‖u2‖ ≈ " +
                  num(p.beta * p.u2) + ") and they point apart (cosine " + num(p.cosine) +
                  "); the law's zero set is not where the navigation function leads";
      out.push_back(std::move(e));
      secondary_cause = true;
    }
  }

  if (!stalled.empty()) {
    Explanation e;
    e.kind = "stalled";
    e.robots = stalled;
    e.since = samples[stall_first].t;
    e.message = (stalled.size() == 1 ? "robot " : "robots ") + join(stalled) + " crept from " +
                seconds(e.since) + " on, away from " +
                (stalled.size() == 1 ? "its goal" : "their goals") + ": slower than " +
                num(v_stall) + " per second, or too slowly to arrive within ten runs this long";
    out.push_back(e);
    if (!secondary_cause) {
      const Parts p = parts(task, run, model, stall_first, samples.size());
      Explanation c;
      c.since = e.since;
      c.robots = stalled;
      c.phi = p.phi;
      c.grad_norm = p.grad;
      c.beta = p.beta;
      // Where no pair is within d_s and no robot within d_s of the wall, every proximity
      // term is saturated and φ is a bowl without critical points besides the goal
      // (docs/navigation.md §5): creeping there is the flat far field, not a trap.
      double nearest = std::numeric_limits<double>::infinity();
      const Eigen::VectorXd& x = samples[last].x;
      for (std::size_t i = 0; i < m; ++i) {
        const auto a = static_cast<Eigen::Index>(2 * i);
        nearest = std::min(nearest, task.workspace.radius - task.robots[i].radius -
                                        (x.segment<2>(a) - task.workspace.centre).norm());
        for (std::size_t j = i + 1; j < m; ++j) {
          nearest = std::min(
              nearest, (x.segment<2>(a) - x.segment<2>(static_cast<Eigen::Index>(2 * j))).norm());
        }
      }
      if (1.0 - p.phi < 1e-2 || (nearest > task.navigation.d_s && p.phi > 0.5)) {
        c.kind = "flat-far-field";
        c.message =
            "the navigation function is flat where the robots are: 1 − φ = " + num(1.0 - p.phi) +
            ", k1‖∇φ‖ = " + num(p.grad) +
            ", no robot within d_s of another or of the wall "
            "(docs/navigation.md, \"The flat far field\")";
      } else if (nearest > task.navigation.d_s) {
        c.kind = "shallow-descent";
        c.message =
            "φ is nearly flat where the robots are although far below 1: φ = " + num(p.phi) +
            ", k1‖∇φ‖ = " + num(p.grad) +
            ", no robot within d_s of another or of the wall; k1 is small for the "
            "distance left, or the form is numerically flat (the printed form, "
            "docs/navigation.md §5.1)";
      } else {
        c.kind = "local-minimum";
        c.message =
            "the robots rest at a critical point of φ away from the goals: φ = " + num(p.phi) +
            ", k1‖∇φ‖ = " + num(p.grad) +
            " (a saddle or local minimum; a larger k or a start off the symmetry "
            "line avoids it)";
      }
      out.push_back(std::move(c));
    }
  }
  if (!moving.empty()) {
    Explanation e;
    e.kind = "horizon";
    e.robots = moving;
    e.since = t_end;
    e.message = (moving.size() == 1 ? "robot " : "robots ") + join(moving) +
                " still moved at the horizon (up to " + num(moving_speed) + " per second, up to " +
                num(moving_distance) + " from the goal): a longer horizon may converge";
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace ltlc::pipeline
