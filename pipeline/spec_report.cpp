#include "pipeline/spec_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "frontend/formula_print.h"

namespace ltlc::pipeline {

namespace {

std::string point(spec::Point p) {
  return "(" + spec::format_number(p.x) + ", " + spec::format_number(p.y) + ")";
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

// A resolved row of a law as the equation of its zero set, with s_B applied.
std::string row_equation(const spec::Spec& s, const spec::ControllerLaw& c, std::size_t r) {
  spec::Equation e;
  const std::size_t n = s.dimension();
  // The driven coordinate first, then the others in stacked order.
  std::vector<std::size_t> cols{c.row_coordinates[r]};
  for (std::size_t col = 0; col < n; ++col) {
    if (col != c.row_coordinates[r]) cols.push_back(col);
  }
  for (std::size_t col : cols) {
    double a = c.rows_a[r * n + col];
    if (a == 0) continue;
    spec::Equation::Term t;
    t.coefficient = a;
    t.coordinate.robot = {s.robots[col / 2].name, col / 2, {}};
    t.coordinate.axis = col % 2 ? spec::Axis::Y : spec::Axis::X;
    e.terms.push_back(t);
  }
  e.constant = c.offset_scale * c.rows_b[r];
  return spec::to_string(e);
}

}  // namespace

std::string spec_summary(const spec::Spec& s) {
  using spec::format_number;
  std::ostringstream out;
  out << "task " << s.name << "\n";
  if (s.workspace.shape == spec::WorkspaceShape::Rectangle) {
    out << "  workspace   rectangle " << point(s.workspace.lower) << " " << point(s.workspace.upper)
        << "\n";
  } else {
    out << "  workspace   disk, centre " << point(s.workspace.center) << ", radius "
        << format_number(s.workspace.radius) << "\n";
  }
  if (!s.obstacles.empty()) {
    out << "  obstacles   " << s.obstacles.size() << "\n";
    std::size_t ow = 0;
    for (const spec::Obstacle& o : s.obstacles) ow = std::max(ow, o.name.size());
    for (const spec::Obstacle& o : s.obstacles) {
      out << "    " << pad(o.name, ow + 1) << "disk, centre " << point(o.center) << ", radius "
          << format_number(o.radius) << "\n";
    }
  }
  if (!s.regions.empty()) {
    out << "  regions     " << s.regions.size() << "\n";
    std::size_t gw = 0;
    for (const spec::Region& g : s.regions) gw = std::max(gw, g.name.size());
    for (const spec::Region& g : s.regions) {
      out << "    " << pad(g.name, gw + 1);
      if (g.shape == spec::RegionShape::Disk) {
        out << "disk, centre " << point(g.center) << ", radius " << format_number(g.radius);
      } else {
        out << "polygon, " << g.vertices.size() << " vertices, area "
            << format_number(std::fabs(g.area())) << ", centroid " << point(g.centre());
      }
      out << "\n";
    }
  }
  out << "  robots      " << s.robots.size() << " (stacked state dimension " << s.dimension()
      << ")\n";
  std::size_t w = 0;
  for (const spec::Robot& r : s.robots) w = std::max(w, r.name.size());
  for (const spec::Robot& r : s.robots) {
    out << "    " << pad(r.name, w + 1) << "radius " << format_number(r.radius) << "  start "
        << point(r.start) << "  goal " << point(r.goal);
    if (r.is_unicycle()) {
      // docs/control.md, "Unicycle robots": what the navigation function sees.
      const spec::UnicycleParams& u = r.unicycle;
      out << "  unicycle heading " << format_number(u.heading) << " rad, offset "
          << format_number(u.offset) << " (navigation radius " << format_number(r.control_radius())
          << ")";
      if (u.max_speed) out << ", max speed " << format_number(*u.max_speed);
      if (u.max_turn_rate) out << ", max turn rate " << format_number(*u.max_turn_rate);
    }
    out << "\n";
  }
  std::size_t nobs = s.observation_predicates().size(), nctl = s.controller_predicates().size();
  out << "  predicates  " << s.predicates.size() << ": 1 global, " << nctl << " controller, "
      << nobs << " observation\n";
  std::size_t pw = 0;
  for (const spec::Predicate& p : s.predicates) pw = std::max(pw, p.name.size());
  for (const spec::Predicate& p : s.predicates) {
    out << "    " << pad(p.name, pw + 1) << pad(spec::to_string(p.role), 12);
    if (p.role == spec::Role::Global) {
      const spec::GlobalController& g = s.global;
      out << "navigation " << spec::to_string(g.kind);
      if (!g.kind_given) {
        // docs/navigation.md, "The default form by team size".
        out << " (default for " << s.robots.size() << (s.robots.size() == 1 ? " robot" : " robots")
            << ": normalized up to " << spec::kExactNavigationMaxRobots << ", pairwise beyond)";
      }
      out << ", k " << format_number(g.k) << ", lambda " << format_number(g.lambda) << ", h "
          << format_number(g.h) << ", saturation distance " << format_number(g.saturation_distance)
          << ", gain k1 " << format_number(g.gain) << ", eps1 " << format_number(g.eps1)
          << ", eps2 " << format_number(g.eps2) << ", eps3 " << format_number(g.eps3) << "\n";
    } else if (p.role == spec::Role::Controller) {
      const spec::ControllerLaw* c = s.find_controller(p.name);
      if (!c) {
        out << "\n";
        continue;
      }
      out << "moves";
      for (const spec::RobotRef& r : c->moves) out << " " << r.name;
      out << ", gain " << format_number(c->gain) << ", offset scale "
          << format_number(c->offset_scale) << ", " << c->row_coordinates.size()
          << (c->row_coordinates.size() == 1 ? " row (" : " rows (")
          << (c->form == spec::LawForm::Matrix ? "matrix" : "equations") << ")\n";
      for (std::size_t r = 0; r < c->row_coordinates.size(); ++r) {
        std::size_t coord = c->row_coordinates[r];
        out << "    " << std::string(pw + 13, ' ') << (coord % 2 ? "y(" : "x(")
            << s.robots[coord / 2].name << "): " << row_equation(s, *c, r) << "\n";
      }
    } else {
      const spec::Observer* o = s.find_observer(p.name);
      out << (o ? spec::to_string(o->expr) : "") << "\n";
    }
  }
  out << "  simulation  sampling period " << format_number(s.sim.sampling_period) << ", horizon "
      << format_number(s.sim.horizon) << ", rtol " << format_number(s.sim.rtol) << ", atol "
      << format_number(s.sim.atol) << ", goal tolerance " << format_number(s.sim.goal_tolerance);
  if (s.sim.min_dwell > 0) out << ", min dwell " << format_number(s.sim.min_dwell);
  out << "\n";
  for (const spec::AssumptionDecl& a : s.assumptions)
    out << "  assume      " << ltl::to_string(a.formula) << "\n";
  out << "  formula     " << ltl::to_string(s.formula) << "\n";
  out << "  task        " << ltl::to_string(s.task) << "  ["
      << ltl::to_string(s.task.syntactic_class()) << "]\n";
  return out.str();
}

}  // namespace ltlc::pipeline
