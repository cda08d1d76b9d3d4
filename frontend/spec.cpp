#include "frontend/spec.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ltlc::spec {

void ParameterRanges::set(std::string_view name, SourceRange r) {
  for (auto& [n, range] : items) {
    if (n == name) {
      range = std::move(r);
      return;
    }
  }
  items.emplace_back(std::string(name), std::move(r));
}

SourceRange ParameterRanges::find(std::string_view name, const SourceRange& fallback) const {
  for (const auto& [n, range] : items) {
    if (n == name) return range;
  }
  return fallback;
}

const char* to_string(Role r) {
  switch (r) {
    case Role::Observation:
      return "observation";
    case Role::Controller:
      return "controller";
    case Role::Global:
      return "global";
  }
  return "observation";
}

const char* to_string(Dynamics d) { return d == Dynamics::Unicycle ? "unicycle" : "holonomic"; }

Point Robot::control_start() const {
  if (!is_unicycle()) return start;
  return {start.x + unicycle.offset * std::cos(unicycle.heading),
          start.y + unicycle.offset * std::sin(unicycle.heading)};
}

double Robot::control_radius() const { return is_unicycle() ? radius + unicycle.offset : radius; }

const char* to_string(NavigationKind k) {
  switch (k) {
    case NavigationKind::Normalized:
      return "normalized";
    case NavigationKind::Printed:
      return "printed";
    case NavigationKind::Pairwise:
      return "pairwise";
  }
  return "normalized";
}

NavigationKind default_navigation_kind(std::size_t robots) {
  return robots <= kExactNavigationMaxRobots ? NavigationKind::Normalized
                                             : NavigationKind::Pairwise;
}

std::optional<NavigationKind> navigation_kind_from_string(std::string_view s) {
  if (s == "normalized") return NavigationKind::Normalized;
  if (s == "printed") return NavigationKind::Printed;
  if (s == "pairwise") return NavigationKind::Pairwise;
  return std::nullopt;
}

const char* to_string(Comparison c) {
  switch (c) {
    case Comparison::Less:
      return "<";
    case Comparison::LessEqual:
      return "<=";
    case Comparison::Greater:
      return ">";
    case Comparison::GreaterEqual:
      return ">=";
  }
  return ">=";
}

double Workspace::clearance(Point p) const {
  if (shape == WorkspaceShape::Disk) return radius - std::hypot(p.x - center.x, p.y - center.y);
  return std::min(std::min(p.x - lower.x, upper.x - p.x), std::min(p.y - lower.y, upper.y - p.y));
}

Point Workspace::middle() const {
  if (shape == WorkspaceShape::Disk) return center;
  return {0.5 * (lower.x + upper.x), 0.5 * (lower.y + upper.y)};
}

const Region* Spec::find_region(std::string_view n) const {
  for (const Region& r : regions) {
    if (r.name == n) return &r;
  }
  return nullptr;
}

// The polygon's signed distance: the distance to the nearest edge, negated inside; inside
// by the even-odd rule with a horizontal ray (for a simple polygon the same as a non-zero
// winding number).  runtime/ltlc_runtime.h (region_signed_distance) computes the same for
// the generated code and the closed loop.
double Region::signed_distance(Point p) const {
  if (shape == RegionShape::Disk) return std::hypot(p.x - center.x, p.y - center.y) - radius;
  const std::size_t n = vertices.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point a = vertices[j], b = vertices[i];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double len2 = ex * ex + ey * ey;
    double t = len2 > 0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - (a.x + t * ex), p.y - (a.y + t * ey)));
    if ((a.y > p.y) != (b.y > p.y)) {
      const double cross = a.x + (p.y - a.y) * ex / ey;
      if (p.x < cross) inside = !inside;
    }
  }
  return inside ? -best : best;
}

double Region::area() const {
  if (shape == RegionShape::Disk) return std::numbers::pi * radius * radius;
  // The shoelace formula relative to the first vertex (fewer cancellations).
  double a = 0;
  if (vertices.empty()) return 0;
  const Point o = vertices[0];
  for (std::size_t i = 0, n = vertices.size(); i < n; ++i) {
    const Point p = vertices[i], q = vertices[(i + 1) % n];
    a += (p.x - o.x) * (q.y - o.y) - (q.x - o.x) * (p.y - o.y);
  }
  return a / 2;
}

Point Region::centre() const {
  if (shape == RegionShape::Disk || vertices.empty()) return center;
  // Centroid of the area, relative to the first vertex (fewer cancellations far from
  // the origin); a degenerate polygon (zero area) falls back to the vertex mean.
  const Point o = vertices[0];
  double a = 0, cx = 0, cy = 0;
  for (std::size_t i = 0, n = vertices.size(); i < n; ++i) {
    const double px = vertices[i].x - o.x, py = vertices[i].y - o.y;
    const double qx = vertices[(i + 1) % n].x - o.x, qy = vertices[(i + 1) % n].y - o.y;
    const double w = px * qy - qx * py;
    a += w;
    cx += (px + qx) * w;
    cy += (py + qy) * w;
  }
  if (a == 0) {
    double mx = 0, my = 0;
    for (const Point& v : vertices) mx += v.x, my += v.y;
    return {mx / static_cast<double>(vertices.size()), my / static_cast<double>(vertices.size())};
  }
  return {o.x + cx / (3 * a), o.y + cy / (3 * a)};
}

bool Spec::has_unicycles() const {
  return std::any_of(robots.begin(), robots.end(), [](const Robot& r) { return r.is_unicycle(); });
}

const Robot* Spec::find_robot(std::string_view n) const {
  for (const Robot& r : robots) {
    if (r.name == n) return &r;
  }
  return nullptr;
}

std::optional<std::size_t> Spec::robot_index(std::string_view n) const {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].name == n) return i;
  }
  return std::nullopt;
}

const Predicate* Spec::find_predicate(std::string_view n) const {
  for (const Predicate& p : predicates) {
    if (p.name == n) return &p;
  }
  return nullptr;
}

std::optional<Role> Spec::role_of(std::string_view n) const {
  const Predicate* p = find_predicate(n);
  if (!p) return std::nullopt;
  return p->role;
}

const ControllerLaw* Spec::find_controller(std::string_view n) const {
  for (const ControllerLaw& c : controllers) {
    if (c.predicate == n) return &c;
  }
  return nullptr;
}

const Observer* Spec::find_observer(std::string_view n) const {
  for (const Observer& o : observers) {
    if (o.predicate == n) return &o;
  }
  return nullptr;
}

std::vector<std::string> Spec::predicates_with_role(Role r) const {
  std::vector<std::string> out;
  for (const Predicate& p : predicates) {
    if (p.role == r) out.push_back(p.name);
  }
  return out;
}

std::vector<double> Spec::start_state() const {
  std::vector<double> x;
  x.reserve(dimension());
  for (const Robot& r : robots) {
    x.push_back(r.start.x);
    x.push_back(r.start.y);
  }
  return x;
}

std::vector<double> Spec::goal_state() const {
  std::vector<double> x;
  x.reserve(dimension());
  for (const Robot& r : robots) {
    x.push_back(r.goal.x);
    x.push_back(r.goal.y);
  }
  return x;
}

LinearLaw controller_matrix(const Spec& spec, std::string_view predicate) {
  const ControllerLaw* law = spec.find_controller(predicate);
  if (!law)
    throw InvalidArgument("controller_matrix: no controller '" + std::string(predicate) + "'");
  const std::size_t n = spec.dimension();
  LinearLaw out;
  out.dimension = n;
  out.a.assign(n * n, 0.0);
  out.b.assign(n, 0.0);
  out.gain = law->gain;
  if (law->rows_a.size() != law->row_coordinates.size() * n ||
      law->rows_b.size() != law->row_coordinates.size()) {
    throw InvalidArgument("controller_matrix: controller '" + law->predicate +
                          "' is not resolved (run check_spec first)");
  }
  for (std::size_t r = 0; r < law->row_coordinates.size(); ++r) {
    std::size_t row = law->row_coordinates[r];
    if (row >= n) throw InvalidArgument("controller_matrix: row coordinate out of range");
    for (std::size_t c = 0; c < n; ++c) out.a[row * n + c] += law->rows_a[r * n + c];
    out.b[row] += law->offset_scale * law->rows_b[r];
  }
  return out;
}

LinearLaw combined_law(const Spec& spec, const std::vector<std::string>& active) {
  const std::size_t n = spec.dimension();
  LinearLaw out;
  out.dimension = n;
  out.a.assign(n * n, 0.0);
  out.b.assign(n, 0.0);
  out.gain = 1;
  for (const std::string& name : active) {
    LinearLaw l = controller_matrix(spec, name);
    for (std::size_t i = 0; i < n * n; ++i) out.a[i] += l.gain * l.a[i];
    for (std::size_t i = 0; i < n; ++i) out.b[i] += l.gain * l.b[i];
  }
  return out;
}

std::vector<double> apply_law(const LinearLaw& law, std::span<const double> x) {
  if (x.size() != law.dimension) throw InvalidArgument("apply_law: state has the wrong dimension");
  std::vector<double> u(law.dimension, 0.0);
  for (std::size_t r = 0; r < law.dimension; ++r) {
    double s = law.b[r];
    for (std::size_t c = 0; c < law.dimension; ++c) s += law.a[r * law.dimension + c] * x[c];
    u[r] = -law.gain * s;
  }
  return u;
}

namespace {

void collect_timers(const ObserverExpr& e, std::vector<bool>& used) {
  if (e.kind == ObserverExpr::Kind::Constraint) {
    for (const Constraint::Term& t : e.constraint.terms) {
      if (t.variable.kind == Variable::Kind::Timer && t.variable.controller_index < used.size()) {
        used[t.variable.controller_index] = true;
      }
    }
    return;
  }
  for (const ObserverExpr& c : e.children) collect_timers(c, used);
}

double coord(std::span<const double> x, std::size_t i) {
  if (i >= x.size()) throw InvalidArgument("evaluate: state too short for the observer");
  return x[i];
}

}  // namespace

std::vector<std::string> timed_controllers(const Spec& spec) {
  std::vector<bool> used(spec.controllers.size(), false);
  for (const Observer& o : spec.observers) collect_timers(o.expr, used);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (used[i]) out.push_back(spec.controllers[i].predicate);
  }
  return out;
}

double evaluate(const Variable& v, std::span<const double> x, std::span<const double> timers) {
  switch (v.kind) {
    case Variable::Kind::Coordinate:
      return coord(x, v.coordinate.stacked_index());
    case Variable::Kind::RobotDistance: {
      std::size_t i = 2 * v.coordinate.robot.index, j = 2 * v.other.index;
      return std::hypot(coord(x, i) - coord(x, j), coord(x, i + 1) - coord(x, j + 1));
    }
    case Variable::Kind::PointDistance: {
      std::size_t i = 2 * v.coordinate.robot.index;
      return std::hypot(coord(x, i) - v.point.x, coord(x, i + 1) - v.point.y);
    }
    case Variable::Kind::RegionDistance: {
      if (!v.region)
        throw InvalidArgument("evaluate: dist to an unresolved region '" + v.other.name + "'");
      std::size_t i = 2 * v.coordinate.robot.index;
      return v.region->signed_distance({coord(x, i), coord(x, i + 1)});
    }
    case Variable::Kind::Timer:
      if (v.controller_index >= timers.size()) {
        throw InvalidArgument("evaluate: no timer value for controller '" + v.controller + "'");
      }
      return timers[v.controller_index];
  }
  return 0;
}

double constraint_value(const Constraint& c, std::span<const double> x,
                        std::span<const double> timers) {
  double s = c.constant;
  for (const Constraint::Term& t : c.terms) s += t.coefficient * evaluate(t.variable, x, timers);
  return s;
}

bool evaluate(const Constraint& c, std::span<const double> x, std::span<const double> timers) {
  double v = constraint_value(c, x, timers);
  switch (c.op) {
    case Comparison::Less:
      return v < 0;
    case Comparison::LessEqual:
      return v <= 0;
    case Comparison::Greater:
      return v > 0;
    case Comparison::GreaterEqual:
      return v >= 0;
  }
  return false;
}

bool evaluate(const ObserverExpr& e, std::span<const double> x, std::span<const double> timers) {
  switch (e.kind) {
    case ObserverExpr::Kind::Constraint:
      return evaluate(e.constraint, x, timers);
    case ObserverExpr::Kind::Not:
      return !evaluate(e.children.at(0), x, timers);
    case ObserverExpr::Kind::And:
      for (const ObserverExpr& c : e.children) {
        if (!evaluate(c, x, timers)) return false;
      }
      return true;
    case ObserverExpr::Kind::Or:
      for (const ObserverExpr& c : e.children) {
        if (evaluate(c, x, timers)) return true;
      }
      return false;
  }
  return false;
}

namespace {

std::string coordinate_string(const CoordinateRef& c) {
  return std::string(c.axis == Axis::X ? "x(" : "y(") + c.robot.name + ")";
}

// "a·v" terms joined with + and -, then the constant; `lead` is whether the
// first printed term needs no sign.
template <class Term, class Name>
std::string linear_string(const std::vector<Term>& terms, double constant, Name name) {
  std::string out;
  for (const Term& t : terms) {
    double c = t.coefficient;
    if (out.empty()) {
      if (c < 0) out += "-";
    } else {
      out += c < 0 ? " - " : " + ";
    }
    double mag = std::fabs(c);
    if (mag != 1) out += format_number(mag) + " ";
    out += name(t);
  }
  if (constant != 0 || out.empty()) {
    if (out.empty()) {
      out += format_number(constant);
    } else {
      out += constant < 0 ? " - " : " + ";
      out += format_number(std::fabs(constant));
    }
  }
  return out;
}

}  // namespace

std::string to_string(const Variable& v) {
  switch (v.kind) {
    case Variable::Kind::Coordinate:
      return coordinate_string(v.coordinate);
    case Variable::Kind::RobotDistance:
    case Variable::Kind::RegionDistance:
      return "dist(" + v.coordinate.robot.name + ", " + v.other.name + ")";
    case Variable::Kind::PointDistance:
      return "dist(" + v.coordinate.robot.name + ", (" + format_number(v.point.x) + ", " +
             format_number(v.point.y) + "))";
    case Variable::Kind::Timer:
      return "timer(" + v.controller + ")";
  }
  return "?";
}

std::string to_string(const Constraint& c) {
  if (c.membership && c.terms.size() == 1) {
    const Variable& v = c.terms[0].variable;
    return "in(" + v.coordinate.robot.name + ", " + v.other.name + ")";
  }
  // Print as "terms OP -constant" to read like the source (x(R1) - x(R4) >= 0.3).
  std::string lhs =
      linear_string(c.terms, 0.0, [](const Constraint::Term& t) { return to_string(t.variable); });
  return lhs + " " + to_string(c.op) + " " + format_number(c.constant == 0 ? 0.0 : -c.constant);
}

std::string to_string(const ObserverExpr& e) {
  switch (e.kind) {
    case ObserverExpr::Kind::Constraint:
      return to_string(e.constraint);
    case ObserverExpr::Kind::Not: {
      const ObserverExpr& c = e.children.at(0);
      std::string inner = to_string(c);
      const bool atom = c.kind == ObserverExpr::Kind::Not ||
                        (c.kind == ObserverExpr::Kind::Constraint && c.constraint.membership);
      return atom ? "!" + inner : "!(" + inner + ")";
    }
    case ObserverExpr::Kind::And:
    case ObserverExpr::Kind::Or: {
      std::string out;
      const char* sep = e.kind == ObserverExpr::Kind::And ? " & " : " | ";
      for (std::size_t i = 0; i < e.children.size(); ++i) {
        if (i) out += sep;
        const ObserverExpr& c = e.children[i];
        bool paren = c.kind == ObserverExpr::Kind::And || c.kind == ObserverExpr::Kind::Or;
        out += paren ? "(" + to_string(c) + ")" : to_string(c);
      }
      return out;
    }
  }
  return "?";
}

std::string to_string(const Equation& e) {
  std::string lhs = linear_string(
      e.terms, 0.0, [](const Equation::Term& t) { return coordinate_string(t.coordinate); });
  // The region centres go to the right-hand side, with the constant: x(R1) = centre_x(a).
  std::string rhs;
  for (const Equation::Centre& c : e.centres) {
    const double k = -c.coefficient;
    if (rhs.empty()) {
      if (k < 0) rhs += "-";
    } else {
      rhs += k < 0 ? " - " : " + ";
    }
    if (std::fabs(k) != 1) rhs += format_number(std::fabs(k)) + " ";
    rhs += std::string(c.axis == Axis::X ? "centre_x(" : "centre_y(") + c.region + ")";
  }
  if (rhs.empty()) return lhs + " = " + format_number(e.constant == 0 ? 0.0 : -e.constant);
  if (e.constant != 0)
    rhs += (e.constant > 0 ? " - " : " + ") + format_number(std::fabs(e.constant));
  return lhs + " = " + rhs;
}

}  // namespace ltlc::spec
