#include "frontend/spec_params.h"

#include <charconv>
#include <cmath>

#include "frontend/diagnostic_codes.h"

namespace ltlc::spec {

namespace {

using B = ParamBlock;
using D = ParamDomain;
using G = GlobalController;
using C = ControllerLaw;
using S = SimulationSettings;

ParamInfo global(std::string_view name, std::string_view set_name, D domain,
                 std::string_view meaning, std::string_view doc, double G::*member) {
  ParamInfo p{name, set_name, B::Global, domain, meaning, doc};
  p.global = member;
  return p;
}

ParamInfo controller(std::string_view name, D domain, std::string_view meaning,
                     std::string_view doc, double C::*member) {
  ParamInfo p{name, name, B::Controller, domain, meaning, doc};
  p.controller = member;
  return p;
}

ParamInfo simulation(std::string_view name, std::string_view set_name, D domain,
                     std::string_view meaning, std::string_view doc, double S::*member) {
  ParamInfo p{name, set_name, B::Simulation, domain, meaning, doc};
  p.simulation = member;
  return p;
}

ParamInfo navigation() {
  ParamInfo p{"navigation",
              "navigation",
              B::Global,
              D::Navigation,
              "navigation-function kind",
              "the navigation function the global controller descends (docs/navigation.md)"};
  p.kind = &G::kind;
  return p;
}

// The order of the rows is the order of the docs, of the JSON form and of
// the "expected ..." lists in messages.
const std::vector<ParamInfo>& table() {
  static const std::vector<ParamInfo> t = {
      navigation(),
      global("k", "k", D::AtLeastOne, "navigation-function exponent",
             "exponent k of the navigation function", &G::k),
      global("lambda", "lambda", D::Positive, "RVF lambda",
             "λ of the radial vector field used near collisions", &G::lambda),
      global("h", "h", D::Positive, "RVF h", "h of the radial vector field", &G::h),
      global("saturation_distance", "ds", D::Positive, "saturation distance",
             "d_s: the centre distance at which the normalised proximities saturate",
             &G::saturation_distance),
      global("gain", "k1", D::Positive, "global gain", "k1 of u = -k1 ∇φ + β u2*", &G::gain),
      global("eps1", "eps1", D::Positive, "eps1", "ε1 of the blending function c1", &G::eps1),
      global("eps2", "eps2", D::Positive, "eps2", "ε2 of the blending functions c2±", &G::eps2),
      global("eps3", "eps3", D::Positive, "fading time",
             "ε3: the fading time of a newly chosen controller (seconds)", &G::eps3),
      global("far_field_rate", "far_field_rate", D::NonNegative, "far-field rate",
             "the gradient term moves at least at this rate times ‖x − g‖ (1/s) where it acts "
             "alone or φ > 0.99 (docs/navigation.md, \"The flat far field\"); 0: off",
             &G::far_field_rate),
      controller("gain", D::Positive, "controller gain", "k of u = -k(A x + s_B B)", &C::gain),
      controller("offset_scale", D::Finite, "offset scale",
                 "s_B: the offset B is multiplied by it (docs/errata.md E14)", &C::offset_scale),
      simulation("sampling_period", "T_s", D::Positive, "sampling period",
                 "T_s: the automaton steps at t_k = k·T_s (seconds)", &S::sampling_period),
      simulation("horizon", "horizon", D::Positive, "horizon", "simulated time (seconds)",
                 &S::horizon),
      simulation("rtol", "rtol", D::Positive, "relative tolerance",
                 "relative tolerance of the adaptive integrator", &S::rtol),
      simulation("atol", "atol", D::Positive, "absolute tolerance",
                 "absolute tolerance of the adaptive integrator", &S::atol),
      simulation("goal_tolerance", "goal_tolerance", D::Positive, "goal tolerance",
                 "a robot is at its goal within this distance", &S::goal_tolerance),
      simulation("min_dwell", "min_dwell", D::PositiveOrOff, "minimum dwell time",
                 "a controller vector, once applied, stays at least this long while it still "
                 "makes progress (seconds, > 0 and at most the horizon; left out: none)",
                 &S::min_dwell),
      simulation("observation_noise", "observation_noise", D::NonNegative, "observation noise",
                 "σ of the Gaussian noise added to each robot coordinate the observers read "
                 "(docs/sweep.md)",
                 &S::observation_noise),
      simulation("disturbance", "disturbance", D::NonNegative, "actuator disturbance",
                 "σ of a Gaussian velocity disturbance per robot coordinate, held over each "
                 "sampling period",
                 &S::disturbance),
      simulation("sampling_jitter", "sampling_jitter", D::NonNegative, "sampling jitter",
                 "each sampling instant after the first is late by a uniform draw in [0, "
                 "sampling_jitter) seconds (below T_s)",
                 &S::sampling_jitter),
      simulation("seed", "seed", D::Integer, "noise seed",
                 "the seed of the noise draws, an integer in [0, 2^53]", &S::seed),
  };
  return t;
}

[[noreturn]] void wrong_block(const ParamInfo& p, const char* block) {
  throw InvalidArgument("parameter '" + std::string(p.name) + "' is not a number of the " + block +
                        " block");
}

std::string join_choices(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) out += i + 1 == words.size() ? " or " : ", ";
    out += words[i];
  }
  return out;
}

std::optional<double> parse_finite(std::string_view s) {
  double v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The names `--set` lists when it does not know a key: global and
// simulation parameters by their set_name, then the per-controller ones.
std::string known_override_names() {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  for (ParamBlock b : {B::Global, B::Simulation}) {
    for (const ParamInfo* p : parameters_of(b)) add(std::string(p->set_name));
  }
  for (const ParamInfo* p : parameters_of(B::Controller)) {
    add(std::string(p->set_name) + ".<controller>");
  }
  add("start.<robot>");
  add("heading.<robot>");
  return out;
}

const ParamInfo* find_override(ParamBlock b, std::string_view key) {
  for (const ParamInfo* p : parameters_of(b)) {
    if (p->set_name == key || p->name == key) return p;
  }
  return nullptr;
}

}  // namespace

const char* to_string(ParamBlock b) {
  switch (b) {
    case B::Global:
      return "global";
    case B::Controller:
      return "controller";
    case B::Simulation:
      return "simulation";
  }
  return "global";
}

std::span<const ParamInfo> spec_parameters() { return table(); }

std::vector<const ParamInfo*> parameters_of(ParamBlock b) {
  std::vector<const ParamInfo*> out;
  for (const ParamInfo& p : table()) {
    if (p.block == b) out.push_back(&p);
  }
  return out;
}

const ParamInfo* find_parameter(ParamBlock b, std::string_view name) {
  for (const ParamInfo& p : table()) {
    if (p.block == b && p.name == name) return &p;
  }
  return nullptr;
}

std::vector<std::string> parameter_choices(const ParamInfo& p) {
  if (p.domain != D::Navigation) return {};
  std::vector<std::string> out;
  for (NavigationKind k :
       {NavigationKind::Normalized, NavigationKind::Printed, NavigationKind::Pairwise}) {
    out.emplace_back(to_string(k));
  }
  return out;
}

double& number_of(const ParamInfo& p, GlobalController& g) {
  if (!p.global) wrong_block(p, "global");
  return g.*p.global;
}
double& number_of(const ParamInfo& p, ControllerLaw& c) {
  if (!p.controller) wrong_block(p, "controller");
  return c.*p.controller;
}
double& number_of(const ParamInfo& p, SimulationSettings& s) {
  if (!p.simulation) wrong_block(p, "simulation");
  return s.*p.simulation;
}
double number_of(const ParamInfo& p, const GlobalController& g) {
  if (!p.global) wrong_block(p, "global");
  return g.*p.global;
}
double number_of(const ParamInfo& p, const ControllerLaw& c) {
  if (!p.controller) wrong_block(p, "controller");
  return c.*p.controller;
}
double number_of(const ParamInfo& p, const SimulationSettings& s) {
  if (!p.simulation) wrong_block(p, "simulation");
  return s.*p.simulation;
}

double default_number(const ParamInfo& p) {
  switch (p.block) {
    case B::Global:
      return number_of(p, GlobalController{});
    case B::Controller:
      return number_of(p, ControllerLaw{});
    case B::Simulation:
      return number_of(p, SimulationSettings{});
  }
  return 0;
}

std::string default_text(const ParamInfo& p) {
  if (p.domain == D::Navigation) return to_string(GlobalController{}.*p.kind);
  return format_number(default_number(p));
}

DomainProblem domain_problem(const ParamInfo& p, double v) {
  if (p.domain == D::Navigation) return DomainProblem::None;
  if (!std::isfinite(v)) return DomainProblem::NotFinite;
  if (p.domain == D::Finite) return DomainProblem::None;
  if (p.domain == D::NonNegative || p.domain == D::Integer) {
    if (v < 0) return DomainProblem::Negative;
    if (p.domain == D::Integer && (v != std::floor(v) || v > 9007199254740992.0)) {
      return DomainProblem::NotInteger;
    }
    return DomainProblem::None;
  }
  if (!(v > 0)) return DomainProblem::NotPositive;
  if (p.domain == D::AtLeastOne && v < 1) return DomainProblem::BelowOne;
  return DomainProblem::None;
}

bool apply_override(Spec& spec, std::string_view item, Diagnostics& diags) {
  auto bad = [&](const std::string& msg) {
    diags.error(diag::bad_override, {}, msg);
    return false;
  };
  std::size_t eq = item.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    return bad("--set expects key=value, got '" + std::string(item) + "'");
  }
  const std::string key(item.substr(0, eq)), text(item.substr(eq + 1));
  // A robot's start: start.R1=x,y (docs/cli.md, `ltlc simulate`).
  if (key.rfind("start.", 0) == 0) {
    const std::string name = key.substr(6);
    Robot* robot = nullptr;
    for (Robot& r : spec.robots) {
      if (r.name == name) robot = &r;
    }
    if (!robot) return bad("no robot '" + name + "' in the spec (in '" + key + "')");
    const std::size_t comma = text.find(',');
    std::optional<double> x, y;
    if (comma != std::string::npos) {
      x = parse_finite(std::string_view(text).substr(0, comma));
      y = parse_finite(std::string_view(text).substr(comma + 1));
    }
    if (!x || !y) return bad("value of '" + key + "' is not a point x,y: '" + text + "'");
    robot->start = {*x, *y};
    return true;
  }
  // A unicycle's start heading: heading.R1=θ in radians (docs/cli.md, `ltlc simulate`),
  // the `heading` attribute of the spec, which accepts any finite angle.
  if (key.rfind("heading.", 0) == 0) {
    const std::string name = key.substr(8);
    Robot* robot = nullptr;
    for (Robot& r : spec.robots) {
      if (r.name == name) robot = &r;
    }
    if (!robot) return bad("no robot '" + name + "' in the spec (in '" + key + "')");
    if (!robot->is_unicycle()) {
      return bad("robot '" + name + "' has no heading: it is holonomic (only a robot with " +
                 "'dynamics unicycle' has one; in '" + key + "')");
    }
    double v = 0;
    const char* b = text.data();
    const char* e = text.data() + text.size();
    auto [end, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range && end == e) {
      return bad("value of '" + key + "' is out of range: '" + text +
                 "' is not a finite number of radians");
    }
    if (ec != std::errc() || end != e || text.empty()) {
      return bad("value of '" + key + "' is not a number (an angle in radians): '" + text + "'");
    }
    if (!std::isfinite(v)) {
      return bad("value of '" + key + "' is out of range: the heading must be a finite " +
                 "number of radians, got '" + text + "'");
    }
    robot->unicycle.heading = v;
    return true;
  }
  // Which parameter, and of which block (and controller).
  const ParamInfo* p = find_override(B::Global, key);
  if (!p) p = find_override(B::Simulation, key);
  ControllerLaw* law = nullptr;
  std::string controller_name;
  if (!p) {
    if (std::size_t dot = key.find('.'); dot != std::string::npos) {
      p = find_override(B::Controller, std::string_view(key).substr(0, dot));
      controller_name = key.substr(dot + 1);
    }
  }
  if (!p) return bad("unknown parameter '" + key + "' (known: " + known_override_names() + ")");
  if (p->domain == D::Navigation) {
    auto kind = navigation_kind_from_string(text);
    if (!kind) {
      return bad(std::string(p->set_name) + " must be " + join_choices(parameter_choices(*p)) +
                 ", got '" + text + "'");
    }
    spec.global.*p->kind = *kind;
    spec.global.kind_given = true;
    return true;
  }
  auto v = parse_finite(text);
  if (!v) return bad("value of '" + key + "' is not a finite number: '" + text + "'");
  switch (domain_problem(*p, *v)) {
    case DomainProblem::None:
    case DomainProblem::NotFinite:  // excluded by parse_finite
      break;
    case DomainProblem::NotPositive:
      if (p->domain == D::AtLeastOne) {
        return bad(std::string(p->set_name) + " must be at least 1, got " + text);
      }
      if (p->domain == D::PositiveOrOff) {
        return bad(std::string(p->set_name) + " must be positive, got " + text +
                   " (a spec without it has no " + std::string(p->meaning) + ")");
      }
      return bad(std::string(p->set_name) + " must be positive, got " + text);
    case DomainProblem::BelowOne:
      return bad(std::string(p->set_name) + " must be at least 1, got " + text);
    case DomainProblem::Negative:
      return bad(std::string(p->set_name) + " must not be negative, got " + text);
    case DomainProblem::NotInteger:
      return bad(std::string(p->set_name) + " must be an integer in [0, 2^53], got " + text);
  }
  switch (p->block) {
    case B::Global:
      number_of(*p, spec.global) = *v;
      break;
    case B::Simulation:
      number_of(*p, spec.sim) = *v;
      break;
    case B::Controller:
      for (ControllerLaw& c : spec.controllers) {
        if (c.predicate == controller_name) law = &c;
      }
      if (!law)
        return bad("no controller '" + controller_name + "' in the spec (in '" + key + "')");
      number_of(*p, *law) = *v;
      break;
  }
  return true;
}

std::vector<ParameterConflict> parameter_conflicts(const Spec& spec) {
  std::vector<ParameterConflict> out;
  const GlobalController& g = spec.global;
  if (g.kind != NavigationKind::Printed && std::isfinite(g.saturation_distance) &&
      g.saturation_distance > 0) {
    // β_s,ij = d_s² − (r_i + r_j)² must be positive (docs/navigation.md §5.2).
    bool found = false;
    for (std::size_t i = 0; i < spec.robots.size() && !found; ++i) {
      for (std::size_t j = i + 1; j < spec.robots.size() && !found; ++j) {
        // The navigation function sees a unicycle as its off-axis point with r + ℓ.
        const double rr = spec.robots[i].control_radius() + spec.robots[j].control_radius();
        if (std::isfinite(rr) && g.saturation_distance <= rr) {
          out.push_back({ParameterConflict::Kind::SaturationWithinContact, i, j, rr});
          found = true;
        }
      }
    }
  }
  const SimulationSettings& s = spec.sim;
  if (std::isfinite(s.horizon) && std::isfinite(s.sampling_period) && s.sampling_period > 0 &&
      s.horizon > 0 && s.horizon < s.sampling_period) {
    out.push_back({ParameterConflict::Kind::HorizonBelowSamplingPeriod});
  }
  // Sampling instants must stay in order: t_k + T_s + δ_{k+1} − δ_k > t_k needs δ < T_s.
  if (std::isfinite(s.sampling_jitter) && std::isfinite(s.sampling_period) &&
      s.sampling_period > 0 && s.sampling_jitter > 0 && s.sampling_jitter >= s.sampling_period) {
    out.push_back({ParameterConflict::Kind::JitterNotBelowSamplingPeriod});
  }
  return out;
}

bool apply_overrides(Spec& spec, std::span<const std::string> items, Diagnostics& diags) {
  bool ok = true;
  for (const std::string& item : items) ok = apply_override(spec, item, diags) && ok;
  if (!ok || items.empty()) return ok;
  // Starts moved by start.<robot> must stay free: inside the workspace, apart from the
  // other robots' starts (the checks of the spec checker, as `bad-override`).
  const Workspace& w = spec.workspace;
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    const Robot& r = spec.robots[i];
    if (w.shape == WorkspaceShape::Rectangle) {
      const double c = w.clearance(r.start);
      if (c < r.radius) {
        diags.error(diag::bad_override, {},
                    "with these overrides, robot '" + r.name +
                        "' starts outside the workspace: its disk is " +
                        format_compared(c, r.radius) + " from the nearest side, less than its " +
                        "radius " + format_number(r.radius));
        ok = false;
      }
    } else {
      const double d = std::hypot(r.start.x - w.center.x, r.start.y - w.center.y);
      if (d + r.radius > w.radius) {
        diags.error(diag::bad_override, {},
                    "with these overrides, robot '" + r.name + "' starts outside the workspace: " +
                        format_compared(d + r.radius, w.radius) + " > " + format_number(w.radius));
        ok = false;
      }
    }
    for (const Obstacle& o : spec.obstacles) {
      const double d = std::hypot(r.start.x - o.center.x, r.start.y - o.center.y);
      if (d <= r.radius + o.radius) {
        diags.error(diag::bad_override, {},
                    "with these overrides, robot '" + r.name + "' starts touching obstacle '" +
                        o.name + "': centre distance " + format_compared(d, r.radius + o.radius) +
                        " <= " + format_number(r.radius + o.radius));
        ok = false;
        break;
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const Robot& a = spec.robots[j];
      const double dd = std::hypot(r.start.x - a.start.x, r.start.y - a.start.y);
      if (dd < r.radius + a.radius) {
        diags.error(diag::bad_override, {},
                    "with these overrides, robots '" + a.name + "' and '" + r.name +
                        "' overlap at their starts: centre distance " +
                        format_compared(dd, r.radius + a.radius) + " < " +
                        format_number(r.radius + a.radius));
        ok = false;
        break;
      }
    }
    // A unicycle's off-axis point carries the disk of radius r + offset that the
    // navigation function keeps free (docs/control.md, "Unicycle robots"); a start or a
    // heading moves it, so it must be free at the start too.
    if (!r.is_unicycle() || !(r.unicycle.offset > 0)) continue;
    const Point p = r.control_start();
    const double rc = r.control_radius();
    const std::string point = "with these overrides, the off-axis point of robot '" + r.name +
                              "' (" + format_number(p.x) + ", " + format_number(p.y) +
                              ", disk radius " + format_number(rc) + ") ";
    const double wall = w.shape == WorkspaceShape::Rectangle
                            ? w.clearance(p)
                            : w.radius - std::hypot(p.x - w.center.x, p.y - w.center.y);
    if (!(wall > rc)) {
      diags.error(diag::bad_override, {},
                  point + "is " + format_compared(wall, rc) +
                      " from the workspace boundary at the start, not more than " +
                      format_number(rc));
      ok = false;
      continue;
    }
    for (const Obstacle& o : spec.obstacles) {
      const double d = std::hypot(p.x - o.center.x, p.y - o.center.y);
      if (!(d > rc + o.radius)) {
        diags.error(diag::bad_override, {},
                    point + "touches obstacle '" + o.name + "' at the start: centre distance " +
                        format_compared(d, rc + o.radius) + " <= " + format_number(rc + o.radius));
        ok = false;
        break;
      }
    }
    for (std::size_t j = 0; j < spec.robots.size(); ++j) {
      const Robot& a = spec.robots[j];
      if (j == i || (a.is_unicycle() && !(a.unicycle.offset > 0))) continue;
      const Point q = a.control_start();
      const double need = rc + a.control_radius();
      const double d = std::hypot(p.x - q.x, p.y - q.y);
      // Each pair once: a holonomic partner, or the later of two unicycles.
      if (a.is_unicycle() && j > i) continue;
      if (d < need) {
        diags.error(diag::bad_override, {},
                    point + "overlaps the disk of robot '" + a.name + "' at the start: distance " +
                        format_compared(d, need) + " < " + format_number(need));
        ok = false;
        break;
      }
    }
  }
  for (const ParameterConflict& c : parameter_conflicts(spec)) {
    switch (c.kind) {
      case ParameterConflict::Kind::SaturationWithinContact:
        diags.error(diag::bad_override, {},
                    "with these overrides, ds " + format_number(spec.global.saturation_distance) +
                        " must exceed the sum of the radii of robots '" +
                        spec.robots[c.robot_i].name + "' and '" + spec.robots[c.robot_j].name +
                        "' (" + format_compared(c.sum_of_radii, spec.global.saturation_distance) +
                        ")");
        break;
      case ParameterConflict::Kind::JitterNotBelowSamplingPeriod:
        diags.error(
            diag::bad_override, {},
            "with these overrides, sampling_jitter " + format_number(spec.sim.sampling_jitter) +
                " is not below the sampling period " + format_number(spec.sim.sampling_period));
        break;
      case ParameterConflict::Kind::HorizonBelowSamplingPeriod:
        diags.error(diag::bad_override, {},
                    "with these overrides, the horizon " + format_number(spec.sim.horizon) +
                        " is shorter than one sampling period (" +
                        format_number(spec.sim.sampling_period) + ")");
        break;
    }
    ok = false;
  }
  return ok;
}

}  // namespace ltlc::spec
