#include "frontend/spec_check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "frontend/diagnostic_codes.h"
#include "frontend/formula_print.h"
#include "frontend/spec_params.h"
#include "frontend/spec_suggest.h"

namespace ltlc::spec {

namespace {

std::string num(double v) { return format_number(v); }
// Values the checker computes (sums, distances) carry rounding noise in their
// last bits; they are shown rounded, with the digits the comparison in the
// message needs (frontend/number_format.h).
std::string derived(double v, double against) { return format_compared(v, against); }

class Checker {
 public:
  // Note [checker indexes]: names are looked up through maps (first
  // declaration wins) so that the checks stay O(n log n) on inputs with
  // tens of thousands of declarations or references (fuzzers make those).
  Checker(Spec& spec, Diagnostics& diags, const SpecParseOptions& opt)
      : spec_(spec), diags_(diags), opt_(opt) {
    for (std::size_t i = 0; i < spec_.robots.size(); ++i) robots_.emplace(spec_.robots[i].name, i);
    for (std::size_t i = 0; i < spec_.regions.size(); ++i)
      regions_.emplace(spec_.regions[i].name, i);
    for (std::size_t i = 0; i < spec_.predicates.size(); ++i) {
      predicates_.emplace(spec_.predicates[i].name, i);
    }
    for (std::size_t i = 0; i < spec_.controllers.size(); ++i) {
      controllers_.emplace(spec_.controllers[i].predicate, i);
    }
  }

  void run(const std::vector<ltl::ApOccurrence>* aps) {
    check_numbers();
    check_workspace();
    check_robots();
    check_obstacles();
    check_regions();
    check_unicycles();
    check_predicates();
    check_global();
    check_controllers();
    check_observers();
    check_simulation();
    if (aps) check_formula(*aps);
    check_assumptions();
  }

 private:
  // Every diagnostic gets a location: an element built without a range (a
  // default, a field missing from JSON) is reported at the start of the file.
  SourceRange located(const SourceRange& r) const {
    if (r.valid()) return r;
    return SourceRange{first_file(), 0, 0};
  }

  Diagnostic& error(const DiagnosticCode& code, const SourceRange& r, std::string msg) {
    return diags_.error(code, located(r), std::move(msg));
  }
  Diagnostic& warning(const DiagnosticCode& code, const SourceRange& r, std::string msg) {
    return diags_.warning(code, located(r), std::move(msg));
  }

  void finite(double v, const SourceRange& r, const std::string& what) {
    if (!std::isfinite(v)) {
      error(diag::non_finite_number, r, what + " is " + num(v) + "; expected a finite number");
    }
  }

  // NaN/inf can come from JSON (e.g. 1e999); the text parser rejects them earlier.
  void check_numbers() {
    const Workspace& w = spec_.workspace;
    if (has_workspace() && w.shape == WorkspaceShape::Disk) {
      finite(w.center.x, w.value_ranges.find("center", w.range), "the workspace centre");
      finite(w.center.y, w.value_ranges.find("center", w.range), "the workspace centre");
      finite(w.radius, w.value_ranges.find("radius", w.range), "the workspace radius");
    }
    if (has_workspace() && w.shape == WorkspaceShape::Rectangle) {
      const SourceRange lo = w.value_ranges.find("lower", w.range);
      const SourceRange hi = w.value_ranges.find("upper", w.range);
      finite(w.lower.x, lo, "the lower-left corner of the workspace");
      finite(w.lower.y, lo, "the lower-left corner of the workspace");
      finite(w.upper.x, hi, "the upper-right corner of the workspace");
      finite(w.upper.y, hi, "the upper-right corner of the workspace");
    }
    for (const Obstacle& o : spec_.obstacles) {
      const SourceRange c = pick(o.center_range, o.range);
      finite(o.center.x, c, "the centre of obstacle '" + o.name + "'");
      finite(o.center.y, c, "the centre of obstacle '" + o.name + "'");
      finite(o.radius, pick(o.radius_range, o.range), "the radius of obstacle '" + o.name + "'");
    }
    for (const Region& g : spec_.regions) {
      if (g.shape == RegionShape::Disk) {
        const SourceRange c = pick(g.center_range, g.range);
        finite(g.center.x, c, "the centre of region '" + g.name + "'");
        finite(g.center.y, c, "the centre of region '" + g.name + "'");
        finite(g.radius, pick(g.radius_range, g.range), "the radius of region '" + g.name + "'");
      }
      for (std::size_t k = 0; k < g.vertices.size(); ++k) {
        const SourceRange at = k < g.vertex_ranges.size() ? g.vertex_ranges[k] : g.range;
        finite(g.vertices[k].x, at,
               "vertex " + std::to_string(k + 1) + " of region '" + g.name + "'");
        finite(g.vertices[k].y, at,
               "vertex " + std::to_string(k + 1) + " of region '" + g.name + "'");
      }
    }
    for (const Robot& r : spec_.robots) {
      finite(r.radius, pick(r.radius_range, r.range), "the radius of robot '" + r.name + "'");
      finite(r.start.x, pick(r.start_range, r.range), "the start of robot '" + r.name + "'");
      finite(r.start.y, pick(r.start_range, r.range), "the start of robot '" + r.name + "'");
      finite(r.goal.x, pick(r.goal_range, r.range), "the goal of robot '" + r.name + "'");
      finite(r.goal.y, pick(r.goal_range, r.range), "the goal of robot '" + r.name + "'");
    }
    for (const ControllerLaw& c : spec_.controllers) {
      for (double v : c.a)
        finite(v, pick(c.a_range, c.range), "an entry of A of '" + c.predicate + "'");
      for (double v : c.b)
        finite(v, pick(c.b_range, c.range), "an entry of B of '" + c.predicate + "'");
      for (const Equation& e : c.equations) {
        finite(e.constant, pick(e.range, c.range), "a constant of an equation");
        for (const Equation::Term& t : e.terms) {
          finite(t.coefficient, pick(e.range, c.range), "a coefficient of an equation");
        }
        for (const Equation::Centre& t : e.centres) {
          finite(t.coefficient, pick(t.range, c.range), "a coefficient of an equation");
        }
      }
    }
  }

  static SourceRange pick(const SourceRange& a, const SourceRange& b) { return a.valid() ? a : b; }

  // A workspace without a range was not declared (or its declaration had a
  // syntax error): the reader has reported that already.
  bool has_workspace() const { return spec_.workspace.range.valid(); }

  void check_workspace() {
    const Workspace& w = spec_.workspace;
    if (!has_workspace()) return;
    if (w.shape == WorkspaceShape::Rectangle) {
      const SourceRange hi = w.value_ranges.find("upper", w.range);
      const SourceRange lo = w.value_ranges.find("lower", w.range);
      for (int axis = 0; axis < 2; ++axis) {
        const double a = axis == 0 ? w.lower.x : w.lower.y;
        const double b = axis == 0 ? w.upper.x : w.upper.y;
        if (!std::isfinite(a) || !std::isfinite(b) || b > a) continue;
        const std::string c = axis == 0 ? "x" : "y";
        error(diag::invalid_workspace, hi,
              "the workspace rectangle is empty: " + c + "1 = " + num(b) + " <= " + c +
                  "0 = " + num(a) + "; expected the lower-left corner, then the upper-right one")
            .notes.push_back({lo, "the lower-left corner (x0, y0) is given here"});
      }
    } else if (std::isfinite(w.radius) && !(w.radius > 0)) {
      error(diag::invalid_radius, w.value_ranges.find("radius", w.range),
            "the workspace radius is " + num(w.radius) + "; expected a positive number");
    }
  }

  bool workspace_usable() const {
    const Workspace& w = spec_.workspace;
    if (!has_workspace()) return false;
    if (w.shape == WorkspaceShape::Rectangle) {
      return std::isfinite(w.lower.x) && std::isfinite(w.lower.y) && std::isfinite(w.upper.x) &&
             std::isfinite(w.upper.y) && w.upper.x > w.lower.x && w.upper.y > w.lower.y;
    }
    return std::isfinite(w.radius) && w.radius > 0 && std::isfinite(w.center.x) &&
           std::isfinite(w.center.y);
  }

  static bool usable(const Obstacle& o) {
    return std::isfinite(o.center.x) && std::isfinite(o.center.y) && std::isfinite(o.radius) &&
           o.radius > 0;
  }

  SourceRange workspace_size_range() const {
    const Workspace& w = spec_.workspace;
    if (w.shape == WorkspaceShape::Rectangle) return w.range;
    return w.value_ranges.find("radius", w.range);
  }

  // Obstacles are fixed participants of the navigation function (docs/navigation.md,
  // "Obstacles"): a sphere world needs them strictly inside the workspace and pairwise
  // disjoint; a gap narrower than a robot's diameter disconnects the free space (the
  // robots cannot pass, so a goal beyond it is unreachable) and is a warning.  A gap equal
  // to the diameter up to rounding (1 - 0.5 - 0.4 = 0.0999...) is not narrower.
  void check_obstacles() {
    std::map<std::string, std::size_t> names;
    const bool ws_ok = workspace_usable();
    double diameter = 0;
    for (const Robot& r : spec_.robots) {
      if (std::isfinite(r.radius) && r.radius > 0) diameter = std::max(diameter, 2 * r.radius);
    }
    for (std::size_t i = 0; i < spec_.obstacles.size(); ++i) {
      const Obstacle& o = spec_.obstacles[i];
      if (auto [it, fresh] = names.emplace(o.name, i); !fresh) {
        error(diag::duplicate_name, o.range, "obstacle '" + o.name + "' is declared twice")
            .notes.push_back({spec_.obstacles[it->second].range, "first declared here"});
      }
      if (std::isfinite(o.radius) && !(o.radius > 0)) {
        error(diag::invalid_radius, pick(o.radius_range, o.range),
              "obstacle '" + o.name + "' has radius " + num(o.radius) +
                  "; expected a positive number");
      }
      if (!usable(o) || !ws_ok) continue;
      const double gap = spec_.workspace.clearance(o.center) - o.radius;
      if (!(gap > 0)) {
        error(diag::obstacle_outside_workspace, pick(o.center_range, o.range),
              "obstacle '" + o.name + "' is not strictly inside the workspace: the distance " +
                  "from its centre to the boundary is " +
                  derived(spec_.workspace.clearance(o.center), o.radius) + ", not more than " +
                  "its radius " + num(o.radius))
            .notes.push_back({workspace_size_range(), "the workspace is declared here"});
      } else if (diameter > 0 && gap < diameter * (1 - 1e-9)) {
        warning(diag::narrow_passage, pick(o.center_range, o.range),
                "the gap between obstacle '" + o.name + "' and the workspace boundary is " +
                    derived(gap, diameter) + ", narrower than a robot (diameter " + num(diameter) +
                    "): no robot can pass there");
      }
      for (std::size_t j = 0; j < i; ++j) {
        const Obstacle& p = spec_.obstacles[j];
        if (!usable(p)) continue;
        const double d = std::hypot(o.center.x - p.center.x, o.center.y - p.center.y);
        const double g = d - o.radius - p.radius;
        if (!(g > 0)) {
          Diagnostic& e = error(
              diag::obstacles_overlap, pick(o.center_range, o.range),
              "obstacles '" + p.name + "' and '" + o.name + "' overlap: centre distance " +
                  derived(d, o.radius + p.radius) + " <= " + num(p.radius) + " + " + num(o.radius));
          e.notes.push_back({pick(p.center_range, p.range), "'" + p.name + "' is here"});
          e.notes.push_back({{},
                             "the navigation function needs disjoint obstacles: merge them "
                             "into one disk or move them apart"});
        } else if (diameter > 0 && g < diameter * (1 - 1e-9)) {
          warning(diag::narrow_passage, pick(o.center_range, o.range),
                  "the gap between obstacles '" + p.name + "' and '" + o.name + "' is " +
                      derived(g, diameter) + ", narrower than a robot (diameter " + num(diameter) +
                      "): no robot can pass between them")
              .notes.push_back({pick(p.center_range, p.range), "'" + p.name + "' is here"});
        }
      }
    }
    for (const Robot& r : spec_.robots) {
      if (!std::isfinite(r.radius) || !(r.radius > 0)) continue;
      in_obstacle(r, r.start, r.start_range, "starts");
      in_obstacle(r, r.goal, r.goal_range, "has its goal");
    }
  }

  // Reports the first obstacle the robot's disk at `p` overlaps or touches.
  void in_obstacle(const Robot& r, Point p, const SourceRange& at, const std::string& verb) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    for (const Obstacle& o : spec_.obstacles) {
      if (!usable(o)) continue;
      const double d = std::hypot(p.x - o.center.x, p.y - o.center.y);
      if (d <= r.radius + o.radius) {
        error(diag::robot_in_obstacle, pick(at, r.range),
              "robot '" + r.name + "' " + verb + " " + (d <= o.radius ? "inside" : "touching") +
                  " obstacle '" + o.name + "': centre distance " + derived(d, r.radius + o.radius) +
                  " <= " + num(r.radius) + " + " + num(o.radius))
            .notes.push_back({pick(o.center_range, o.range), "'" + o.name + "' is here"});
        return;
      }
    }
  }

  // ---- regions (docs/spec-language.md, "Regions") ----
  static bool finite_point(Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }

  SourceRange vertex_range(const Region& g, std::size_t k) const {
    return k < g.vertex_ranges.size() ? pick(g.vertex_ranges[k], g.range) : g.range;
  }

  // Orientation of (a, b, c): > 0 counter-clockwise, < 0 clockwise, 0 collinear.
  static double orient(Point a, Point b, Point c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  }
  // c on the segment [a, b], given that the three are collinear.
  static bool within(Point a, Point b, Point c) {
    return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
           c.y <= std::max(a.y, b.y);
  }
  // The closed segments [a, b] and [c, d] share a point.
  static bool segments_meet(Point a, Point b, Point c, Point d) {
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
                 o4 = orient(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
      return true;
    return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
           (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
  }

  // The first pair of edges (i, j), i < j, of a polygon that makes it non-simple: a
  // repeated vertex (a zero-length edge), adjacent edges folding back on each other, or
  // non-adjacent edges that meet.  Edges are swept in order of their left end so that
  // only pairs whose x extents overlap are compared; the sweep stops at the first hit.
  static std::optional<std::pair<std::size_t, std::size_t>> self_intersection(
      const std::vector<Point>& v) {
    const std::size_t n = v.size();
    auto a = [&](std::size_t e) { return v[e]; };
    auto b = [&](std::size_t e) { return v[(e + 1) % n]; };
    for (std::size_t e = 0; e < n; ++e) {
      if (a(e) == b(e)) return std::pair{e, (e + 1) % n};
      // Edge e ends where edge e+1 starts: they overlap beyond it iff collinear and the
      // second turns back (its far end lies on the first's side of the shared vertex).
      const std::size_t f = (e + 1) % n;
      const Point p = a(e), q = b(e), r = b(f);
      if (orient(p, q, r) == 0 && (p.x - q.x) * (r.x - q.x) + (p.y - q.y) * (r.y - q.y) > 0)
        return std::pair{std::min(e, f), std::max(e, f)};
    }
    std::vector<std::size_t> order(n);
    for (std::size_t e = 0; e < n; ++e) order[e] = e;
    auto lo = [&](std::size_t e) { return std::min(a(e).x, b(e).x); };
    auto hi = [&](std::size_t e) { return std::max(a(e).x, b(e).x); };
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return lo(x) < lo(y) || (lo(x) == lo(y) && x < y);
    });
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t e = order[i];
      for (std::size_t k = i + 1; k < n && lo(order[k]) <= hi(e); ++k) {
        const std::size_t f = order[k];
        const bool adjacent = (e + 1) % n == f || (f + 1) % n == e;
        if (adjacent) continue;  // share a vertex; folding back is handled above
        if (segments_meet(a(e), b(e), a(f), b(f))) return std::pair{std::min(e, f), std::max(e, f)};
      }
    }
    return std::nullopt;
  }

  void check_regions() {
    std::map<std::string, std::size_t> names;
    const bool ws_ok = workspace_usable();
    const Workspace& w = spec_.workspace;
    // Touching the boundary is allowed; rounding in the clearance is not a violation.
    const double size = w.shape == WorkspaceShape::Rectangle
                            ? std::max(w.upper.x - w.lower.x, w.upper.y - w.lower.y)
                            : w.radius;
    const double slack = 1e-9 * (std::isfinite(size) ? std::fabs(size) : 0.0);
    for (std::size_t i = 0; i < spec_.regions.size(); ++i) {
      const Region& g = spec_.regions[i];
      if (auto [it, fresh] = names.emplace(g.name, i); !fresh) {
        error(diag::duplicate_name, g.range, "region '" + g.name + "' is declared twice")
            .notes.push_back({spec_.regions[it->second].range, "first declared here"});
      } else if (auto r = robots_.find(g.name); r != robots_.end()) {
        error(diag::duplicate_name, g.range,
              "region '" + g.name + "' has the name of a robot: dist(R, " + g.name +
                  ") would be ambiguous")
            .notes.push_back({spec_.robots[r->second].range, "the robot is declared here"});
      }
      if (g.shape == RegionShape::Disk) {
        if (std::isfinite(g.radius) && !(g.radius > 0)) {
          error(diag::invalid_radius, pick(g.radius_range, g.range),
                "region '" + g.name + "' has radius " + num(g.radius) +
                    "; expected a positive number");
          continue;
        }
        if (!ws_ok || !finite_point(g.center) || !std::isfinite(g.radius)) continue;
        const double c = w.clearance(g.center);
        if (c - g.radius < -slack) {
          error(diag::region_outside_workspace, pick(g.center_range, g.range),
                "region '" + g.name + "' is not inside the workspace: the distance from its " +
                    "centre to the boundary is " + derived(c, g.radius) +
                    ", less than its radius " + num(g.radius))
              .notes.push_back({workspace_size_range(), "the workspace is declared here"});
        }
        continue;
      }
      const std::vector<Point>& v = g.vertices;
      if (v.size() < 3) {
        error(diag::region_too_few_vertices, pick(g.shape_range, g.range),
              "polygon region '" + g.name + "' has " + std::to_string(v.size()) +
                  (v.size() == 1 ? " vertex" : " vertices") + "; a polygon needs at least 3")
            .notes.push_back({{},
                              "write them in order around the polygon: region " + g.name +
                                  " polygon (0, 0) (1, 0) (0, 1)"});
        continue;
      }
      bool finite_vertices = true;
      for (const Point& p : v) finite_vertices = finite_vertices && finite_point(p);
      if (!finite_vertices) continue;
      // Zero area: every vertex on the line through v0 and the vertex farthest from it
      // (up to rounding).  A self-intersecting polygon can have zero signed area without
      // being flat (a symmetric bow tie); that is reported as not simple below.
      std::size_t far = 0;
      double ext = 0;
      for (std::size_t k = 0; k < v.size(); ++k) {
        const double dk = std::hypot(v[k].x - v[0].x, v[k].y - v[0].y);
        if (dk > ext) ext = dk, far = k;
      }
      double off = 0;
      for (const Point& p : v) off = std::max(off, std::fabs(orient(v[0], v[far], p)) / ext);
      if (!(ext > 0) || !(off > 1e-12 * ext)) {
        error(diag::region_zero_area, pick(g.shape_range, g.range),
              "polygon region '" + g.name + "' has zero area: its " + std::to_string(v.size()) +
                  " vertices are on one line");
        continue;
      }
      if (auto hit = self_intersection(v)) {
        const auto [e, f] = *hit;
        const std::size_t n = v.size();
        auto edge = [&](std::size_t k) {
          return "edge " + std::to_string(k + 1) + "-" + std::to_string((k + 1) % n + 1);
        };
        Diagnostic& d =
            (v[e] == v[(e + 1) % n])
                ? error(diag::region_self_intersecting, vertex_range(g, (e + 1) % n),
                        "polygon region '" + g.name + "' repeats a vertex: vertices " +
                            std::to_string(e + 1) + " and " + std::to_string((e + 1) % n + 1) +
                            " are both (" + num(v[e].x) + ", " + num(v[e].y) + ")")
                : error(diag::region_self_intersecting, vertex_range(g, e),
                        "polygon region '" + g.name + "' is not simple: its " + edge(e) +
                            " meets its " + edge(f) + " (vertices numbered in the order written)");
        if (!(v[e] == v[(e + 1) % n]))
          d.notes.push_back({vertex_range(g, f), "the other edge starts here"});
        d.notes.push_back(
            {{}, "a region polygon must be simple: its edges meet only at shared vertices"});
        continue;
      }
      if (!ws_ok) continue;
      // The workspace is convex (a disk or a rectangle): the polygon is inside iff its
      // vertices are.
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (w.clearance(v[k]) >= -slack) continue;
        error(diag::region_outside_workspace, vertex_range(g, k),
              "region '" + g.name + "' is not inside the workspace: vertex " +
                  std::to_string(k + 1) + " (" + num(v[k].x) + ", " + num(v[k].y) +
                  ") is outside it")
            .notes.push_back({workspace_size_range(), "the workspace is declared here"});
        break;
      }
    }
  }

  // A region named in an observer or an equation; nullptr (reported) if there is none.
  const Region* resolve_region(const std::string& name, const SourceRange& at,
                               const std::string& what) {
    if (auto it = regions_.find(name); it != regions_.end()) return &spec_.regions[it->second];
    Diagnostic& d = error(diag::unknown_region, at, what + ": no region '" + name + "'");
    std::vector<std::string> names;
    for (const auto& [n, i] : regions_) names.push_back(n);
    if (auto m = suggest(name, names)) {
      d.notes.push_back({spec_.regions[regions_.at(*m)].range, "did you mean '" + *m + "'?"});
    } else if (robots_.count(name)) {
      d.notes.push_back({spec_.robots[robots_.at(name)].range, "'" + name + "' is a robot"});
    } else if (names.empty()) {
      d.notes.push_back({{}, "declare it: region " + name + " disk center (0, 0) radius 0.3"});
    }
    return nullptr;
  }

  void region_variable(Variable& v, const Region& g) {
    v.kind = Variable::Kind::RegionDistance;
    v.other.index = static_cast<std::size_t>(&g - spec_.regions.data());
    v.region = std::make_shared<const Region>(g);
  }

  bool usable_number(double v) const { return std::isfinite(v); }

  void check_robots() {
    bool ws_ok = workspace_usable();
    for (std::size_t i = 0; i < spec_.robots.size(); ++i) {
      const Robot& r = spec_.robots[i];
      if (std::size_t j = robots_.at(r.name); j != i) {
        error(diag::duplicate_robot, r.range, "robot '" + r.name + "' is declared twice")
            .notes.push_back({spec_.robots[j].range, "first declared here"});
      }
      if (std::isfinite(r.radius) && !(r.radius > 0)) {
        error(
            diag::invalid_radius, pick(r.radius_range, r.range),
            "robot '" + r.name + "' has radius " + num(r.radius) + "; expected a positive number");
      }
      if (!ws_ok || !std::isfinite(r.radius) || !(r.radius > 0)) continue;
      inside(r, r.start, r.start_range, "starts");
      inside(r, r.goal, r.goal_range, "has its goal");
    }
    overlaps(true);
    overlaps(false);
  }

  void inside(const Robot& r, Point p, const SourceRange& at, const char* verb) {
    const Workspace& w = spec_.workspace;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    if (w.shape == WorkspaceShape::Rectangle) {
      const double c = w.clearance(p);
      if (c < r.radius) {
        error(diag::outside_workspace, pick(at, r.range),
              "robot '" + r.name + "' " + verb + " outside the workspace: its disk at (" +
                  num(p.x) + ", " + num(p.y) + ") is " + derived(c, r.radius) +
                  " from the nearest side, less than its radius " + num(r.radius))
            .notes.push_back({w.range, "the workspace rectangle is declared here"});
      }
      return;
    }
    double d = std::hypot(p.x - w.center.x, p.y - w.center.y);
    if (d + r.radius > w.radius) {
      error(diag::outside_workspace, pick(at, r.range),
            "robot '" + r.name + "' " + verb + " outside the workspace: |(" + num(p.x) + ", " +
                num(p.y) + ") - (" + num(w.center.x) + ", " + num(w.center.y) + ")| + " +
                num(r.radius) + " = " + derived(d + r.radius, w.radius) + " > " + num(w.radius))
          .notes.push_back({w.value_ranges.find("radius", w.range), "workspace radius given here"});
    }
  }

  // Each robot is reported with the first earlier robot it overlaps, so the
  // number of diagnostics is at most the number of robots.
  void overlaps(bool start) {
    const auto& rs = spec_.robots;
    for (std::size_t j = 1; j < rs.size(); ++j) {
      const Robot& b = rs[j];
      Point pb = start ? b.start : b.goal;
      if (!std::isfinite(b.radius) || b.radius <= 0) continue;
      for (std::size_t i = 0; i < j; ++i) {
        const Robot& a = rs[i];
        if (!std::isfinite(a.radius) || a.radius <= 0 || a.name == b.name) continue;
        Point pa = start ? a.start : a.goal;
        double d = std::hypot(pa.x - pb.x, pa.y - pb.y);
        if (std::isfinite(d) && d < a.radius + b.radius) {
          error(diag::robots_overlap, pick(start ? b.start_range : b.goal_range, b.range),
                "robots '" + a.name + "' and '" + b.name + "' overlap at their " +
                    (start ? "start" : "goal") + " positions: centre distance " +
                    derived(d, a.radius + b.radius) + " < " + num(a.radius) + " + " + num(b.radius))
              .notes.push_back(
                  {pick(start ? a.start_range : a.goal_range, a.range),
                   "'" + a.name + "' " + (start ? "starts" : "has its goal") + " here"});
          break;
        }
      }
    }
  }

  // A unicycle is driven through its off-axis point p = centre + ℓ(cos θ, sin θ), and the
  // navigation function keeps the disk of radius r + ℓ around p free (docs/control.md,
  // "Unicycle robots").  That disk must be free where the run starts (the point at the
  // start heading) and where it ends (the goal is the point's); the body checks above
  // passed, so a failure here is the offset's.
  void check_unicycles() {
    const bool ws_ok = workspace_usable();
    const auto& rs = spec_.robots;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const Robot& r = rs[i];
      if (!r.is_unicycle()) continue;
      const UnicycleParams& u = r.unicycle;
      const SourceRange at = pick(u.offset_range, pick(r.dynamics_range, r.range));
      finite(u.heading, pick(u.heading_range, r.range), "the heading of robot '" + r.name + "'");
      bool ok = std::isfinite(u.offset);
      if (ok && !(u.offset > 0)) {
        error(diag::invalid_offset, at,
              "robot '" + r.name + "' has offset " + num(u.offset) +
                  "; expected a positive distance (the off-axis point must be off the axle)")
            .notes.push_back(
                {{}, "the linearisation divides the turn rate by the offset (docs/control.md)"});
        ok = false;
      }
      auto limit = [&](const std::optional<double>& v, const SourceRange& vr, const char* what) {
        if (!v) return;
        if (!std::isfinite(*v)) {
          finite(*v, pick(vr, r.range), std::string(what) + " of robot '" + r.name + "'");
        } else if (!(*v > 0)) {
          error(diag::invalid_limit, pick(vr, r.range),
                std::string(what) + " of robot '" + r.name + "' is " + num(*v) +
                    "; expected a positive number (leave it out for no limit)");
        }
      };
      limit(u.max_speed, u.max_speed_range, "the speed limit 'max_speed'");
      limit(u.max_turn_rate, u.max_turn_rate_range, "the turn-rate limit 'max_turn_rate'");
      if (!ok || !ws_ok || !std::isfinite(r.radius) || !(r.radius > 0)) continue;
      const double rc = r.control_radius();
      const auto too_large = [&](const std::string& why) {
        error(diag::offset_too_large, at,
              "the offset " + num(u.offset) + " of robot '" + r.name + "' is too large: " + why)
            .notes.push_back(
                {{},
                 "the navigation function keeps a disk of radius r + offset = " + num(rc) +
                     " around the off-axis point free (docs/control.md, "
                     "\"Unicycle robots\"); reduce the offset"});
      };
      for (int end = 0; end < 2; ++end) {
        const Point p = end == 0 ? r.control_start() : r.goal;
        const char* where = end == 0 ? "at the start" : "at the goal";
        const double wall =
            spec_.workspace.shape == WorkspaceShape::Rectangle
                ? spec_.workspace.clearance(p)
                : spec_.workspace.radius -
                      std::hypot(p.x - spec_.workspace.center.x, p.y - spec_.workspace.center.y);
        if (std::isfinite(wall) && wall <= rc) {
          too_large(std::string(where) + " its off-axis point (" + num(p.x) + ", " + num(p.y) +
                    ") is " + derived(wall, rc) + " from the boundary, not more than " + num(rc));
          break;
        }
        bool hit = false;
        for (const Obstacle& o : spec_.obstacles) {
          if (!usable(o)) continue;
          const double d = std::hypot(p.x - o.center.x, p.y - o.center.y);
          if (d <= rc + o.radius) {
            too_large(std::string(where) + " its off-axis point is " + derived(d, rc + o.radius) +
                      " from the centre of obstacle '" + o.name + "', not more than " + num(rc) +
                      " + " + num(o.radius));
            hit = true;
            break;
          }
        }
        if (hit) break;
        for (std::size_t j = 0; j < rs.size() && !hit; ++j) {
          const Robot& a = rs[j];
          if (j == i || !std::isfinite(a.radius) || !(a.radius > 0)) continue;
          if (a.is_unicycle() && !(a.unicycle.offset > 0)) continue;
          const Point q = end == 0 ? a.control_start() : a.goal;
          const double d = std::hypot(p.x - q.x, p.y - q.y);
          const double need = rc + a.control_radius();
          if (std::isfinite(d) && d < need) {
            too_large(std::string(where) + " its off-axis point is " + derived(d, need) + " from " +
                      (a.is_unicycle() ? "the off-axis point of " : "") + "robot '" + a.name +
                      "', less than " + num(rc) + " + " + num(a.control_radius()));
            hit = true;
          }
        }
        if (hit) break;
      }
    }
  }

  void check_predicates() {
    std::vector<const Predicate*> globals;
    for (std::size_t i = 0; i < spec_.predicates.size(); ++i) {
      const Predicate& p = spec_.predicates[i];
      if (std::size_t j = predicates_.at(p.name); j != i) {
        error(diag::duplicate_predicate, p.range,
              "predicate '" + p.name + "' is declared twice (as " + to_string(p.role) +
                  ", first as " + to_string(spec_.predicates[j].role) + ")")
            .notes.push_back({spec_.predicates[j].range, "first declared here"});
        continue;
      }
      if (!ltl::is_plain_ap_name(p.name)) {
        Diagnostic& d = error(diag::bad_predicate_name, p.range,
                              "'" + p.name +
                                  "' cannot be used as a predicate name: in a formula "
                                  "it reads as an operator or constant");
        d.notes.push_back({{},
                           "LTL reserves true, false, xor, X F G U W R M V, and splits names "
                           "like 'Gp' into 'G p'; choose another name"});
      }
      if (p.role == Role::Global) globals.push_back(&p);
    }
    if (globals.empty()) {
      error(diag::missing_global, SourceRange{first_file(), 0, 0},
            "the spec declares no global predicate")
          .notes.push_back({{},
                            "add a global controller, e.g. 'global g' (paper Sec. II: every "
                            "task is □G ∧ φ)"});
    }
    for (std::size_t i = 1; i < globals.size(); ++i) {
      error(diag::multiple_globals, globals[i]->range,
            "a second global predicate '" + globals[i]->name + "'; exactly one is allowed")
          .notes.push_back({globals[0]->range,
                            "the global predicate '" + globals[0]->name + "' is declared here"});
    }
  }

  std::shared_ptr<const SourceFile> first_file() const {
    if (spec_.source) return spec_.source;
    if (spec_.name_range.valid()) return spec_.name_range.file;
    if (spec_.workspace.range.valid()) return spec_.workspace.range.file;
    if (spec_.formula_range.valid()) return spec_.formula_range.file;
    for (const Predicate& p : spec_.predicates) {
      if (p.range.valid()) return p.range.file;
    }
    for (const Robot& r : spec_.robots) {
      if (r.range.valid()) return r.range.file;
    }
    return nullptr;
  }

  // The domain of every numeric parameter of block `b` (frontend/spec_params.h),
  // located at the parameter's value or, if it was not written, at `fallback`.
  template <class Owner>
  void check_parameters(ParamBlock b, const Owner& o, const SourceRange& fallback,
                        const std::string& owner) {
    for (const ParamInfo* p : parameters_of(b)) {
      if (!p->is_number()) continue;
      const double v = number_of(*p, o);
      const SourceRange at = o.value_ranges.find(p->name, fallback);
      if (p->domain == ParamDomain::PositiveOrOff && v == 0 &&
          !o.value_ranges.find(p->name, SourceRange{}).valid()) {
        continue;  // left out: the feature is off
      }
      const std::string head = "'" + std::string(p->name) + "' of " + owner + " is " + num(v);
      switch (domain_problem(*p, v)) {
        case DomainProblem::None:
          break;
        case DomainProblem::NotFinite:
          error(diag::non_finite_number, at, head + "; expected a finite number");
          break;
        case DomainProblem::NotPositive:
          error(
              diag::invalid_parameter, at,
              head + "; expected a positive number" +
                  (p->domain == ParamDomain::PositiveOrOff
                       ? std::string(" (leave the line out for no ") + std::string(p->meaning) + ")"
                       : std::string()));
          break;
        case DomainProblem::BelowOne:
          error(diag::invalid_parameter, at,
                head + "; the " + std::string(p->meaning) + " must be at least 1");
          break;
        case DomainProblem::Negative:
          error(diag::invalid_parameter, at, head + "; expected a number >= 0 (0: none)");
          break;
        case DomainProblem::NotInteger:
          error(diag::invalid_parameter, at, head + "; expected an integer in [0, 2^53]");
          break;
      }
    }
  }

  void check_global() {
    GlobalController& g = spec_.global;
    if (g.predicate.empty()) return;  // missing-global reported
    if (!g.kind_given) g.kind = default_navigation_kind(spec_.robots.size());
    const auto& pr = g.value_ranges;
    check_parameters(ParamBlock::Global, g, g.range, "the global controller");
    for (const ParameterConflict& c : parameter_conflicts(spec_)) {
      if (c.kind != ParameterConflict::Kind::SaturationWithinContact) continue;
      const bool given = pr.find("saturation_distance", SourceRange{}).valid();
      error(diag::invalid_parameter, pr.find("saturation_distance", g.range),
            std::string(given ? "" : "the default ") + "'saturation_distance' " +
                num(g.saturation_distance) + " must exceed the sum of the radii of robots '" +
                spec_.robots[c.robot_i].name + "' and '" + spec_.robots[c.robot_j].name + "' (" +
                derived(c.sum_of_radii, g.saturation_distance) + ")")
          .notes.push_back({{},
                            std::string("the saturated proximity divides by d_s² - "
                                        "(r_i + r_j)² (docs/navigation.md §5.2)") +
                                (given ? ""
                                       : "; set 'saturation_distance' in the "
                                         "global block")});
    }
  }

  bool resolve_robot(RobotRef& r, const char* context) {
    if (auto it = robots_.find(r.name); it != robots_.end()) {
      r.index = it->second;
      return true;
    }
    Diagnostic& d =
        error(diag::undeclared_robot, r.range, "unknown robot '" + r.name + "' in " + context);
    std::vector<std::string> names;
    for (const auto& [name, i] : robots_) names.push_back(name);
    if (auto m = suggest(r.name, names)) {
      d.notes.push_back({spec_.robots[robots_.at(*m)].range, "did you mean '" + *m + "'?"});
    }
    return false;
  }

  void check_controllers() {
    const std::size_t n = spec_.dimension();
    // Every controller predicate has exactly one law entry.
    for (const Predicate& p : spec_.predicates) {
      if (p.role != Role::Controller) continue;
      if (!controllers_.count(p.name)) {
        error(diag::missing_law, p.range, "controller '" + p.name + "' has no control law");
      }
    }
    for (ControllerLaw& c : spec_.controllers) {
      const std::string ctx = "controller '" + c.predicate + "'";
      c.row_coordinates.clear();
      c.rows_a.clear();
      c.rows_b.clear();
      check_parameters(ParamBlock::Controller, c, c.range, ctx);
      bool moves_ok = !c.moves.empty();
      if (c.moves.empty()) {
        error(diag::missing_property, c.range, ctx + " does not say which robots it moves")
            .notes.push_back({{}, "add an indented line such as 'moves R1 R2'"});
      }
      std::vector<bool> moved(spec_.robots.size(), false);
      for (std::size_t i = 0; i < c.moves.size(); ++i) {
        RobotRef& r = c.moves[i];
        bool dup = false;
        for (std::size_t j = 0; j < i; ++j) {
          if (c.moves[j].name == r.name) dup = true;
        }
        if (dup) {
          error(diag::duplicate_robot, r.range,
                "robot '" + r.name + "' is listed twice in 'moves'");
          moves_ok = false;
          continue;
        }
        if (!resolve_robot(r, ("the 'moves' of " + ctx).c_str())) {
          moves_ok = false;
          continue;
        }
        moved[r.index] = true;
      }
      switch (c.form) {
        case LawForm::None:
          error(diag::missing_law, c.range, ctx + " has no control law")
              .notes.push_back({{},
                                "give 'A [...]' and 'B [...]' over the stacked state (x1 y1 "
                                "x2 y2 ...), or equations such as 'x(R1) - x(R2) = 0.1'"});
          break;
        case LawForm::Matrix:
          if (moves_ok) matrix_law(c, moved, n);
          break;
        case LawForm::Equations:
          equation_law(c, moved, n, moves_ok);
          break;
      }
    }
  }

  void matrix_law(ControllerLaw& c, const std::vector<bool>& moved, std::size_t n) {
    const std::string ctx = "controller '" + c.predicate + "'";
    const std::size_t restricted = 2 * c.moves.size();
    if (c.a.empty() && c.matrix_rows == 0) {
      error(diag::missing_law, c.range, ctx + " gives B but no matrix A");
      return;
    }
    if (c.b.empty()) {
      error(diag::missing_law, c.range, ctx + " gives A but no offset vector B")
          .notes.push_back({{}, "add 'B [...]' (use zeros for no offset)"});
      return;
    }
    bool ok = true;
    if (c.matrix_cols != n) {
      error(diag::matrix_size, pick(c.a_range, c.range),
            "A of " + ctx + " has " + std::to_string(c.matrix_cols) + " columns; expected " +
                std::to_string(n) + " (2 per robot: the stacked state x1 y1 ... of " +
                std::to_string(spec_.robots.size()) +
                (spec_.robots.size() == 1 ? " robot)" : " robots)"));
      ok = false;
    }
    if (c.matrix_rows != n && c.matrix_rows != restricted) {
      Diagnostic& d = error(diag::matrix_size, pick(c.a_range, c.range),
                            "A of " + ctx + " has " + std::to_string(c.matrix_rows) +
                                " rows; expected " + std::to_string(n) +
                                " (the whole stacked state) or " + std::to_string(restricted) +
                                " (the rows of the " + std::to_string(c.moves.size()) +
                                (c.moves.size() == 1 ? " robot it moves)" : " robots it moves)"));
      d.notes.push_back(
          {c.value_ranges.find("moves", c.range), "the moved robots are listed here"});
      ok = false;
    }
    if (c.b.size() != c.matrix_rows) {
      error(diag::matrix_size, pick(c.b_range, c.range),
            "B of " + ctx + " has " + std::to_string(c.b.size()) + " entries; expected " +
                std::to_string(c.matrix_rows) + " (one per row of A)");
      ok = false;
    }
    if (!ok || c.a.size() != c.matrix_rows * c.matrix_cols) return;
    std::vector<std::size_t> coords;
    if (c.matrix_rows == n && n != restricted) {
      // Whole state: rows of robots it does not move must be zero.
      for (std::size_t row = 0; row < n; ++row) {
        bool zero = c.b[row] == 0;
        for (std::size_t col = 0; col < n; ++col) zero = zero && c.a[row * n + col] == 0;
        if (moved[row / 2]) {
          coords.push_back(row);
        } else if (!zero) {
          SourceRange at = row < c.a_row_ranges.size() ? c.a_row_ranges[row] : SourceRange{};
          error(diag::law_moves_unlisted_robot, pick(at, pick(c.a_range, c.range)),
                "row " + std::to_string(row + 1) + " of A/B of " + ctx + " drives " +
                    (row % 2 ? "y(" : "x(") + spec_.robots[row / 2].name +
                    "), but the controller does not move robot '" + spec_.robots[row / 2].name +
                    "'")
              .notes.push_back({c.value_ranges.find("moves", c.range),
                                "add it to 'moves' or make the row zero"});
          return;
        }
      }
      for (std::size_t row : coords) {
        c.row_coordinates.push_back(row);
        c.rows_a.insert(c.rows_a.end(), c.a.begin() + static_cast<std::ptrdiff_t>(row * n),
                        c.a.begin() + static_cast<std::ptrdiff_t>((row + 1) * n));
        c.rows_b.push_back(c.b[row]);
      }
    } else {
      // Rows of the moved robots, in the order of 'moves' (docs/errata.md E18).
      for (std::size_t i = 0; i < c.moves.size(); ++i) {
        for (std::size_t axis = 0; axis < 2; ++axis) {
          std::size_t r = 2 * i + axis;
          c.row_coordinates.push_back(2 * c.moves[i].index + axis);
          c.rows_a.insert(c.rows_a.end(), c.a.begin() + static_cast<std::ptrdiff_t>(r * n),
                          c.a.begin() + static_cast<std::ptrdiff_t>((r + 1) * n));
          c.rows_b.push_back(c.b[r]);
        }
      }
    }
    diagonal_warnings(c);
  }

  void equation_law(ControllerLaw& c, const std::vector<bool>& moved, std::size_t n,
                    bool moves_ok) {
    const std::string ctx = "controller '" + c.predicate + "'";
    bool ok = true;
    std::vector<std::pair<std::size_t, SourceRange>> driven;
    for (Equation& e : c.equations) {
      bool eq_ok = true;
      for (Equation::Term& t : e.terms) {
        if (!resolve_robot(t.coordinate.robot, ("an equation of " + ctx).c_str())) eq_ok = false;
      }
      for (const Equation::Centre& t : e.centres) {
        if (!resolve_region(t.region, pick(t.range, e.range), "an equation of " + ctx))
          eq_ok = false;
      }
      if (!eq_ok || e.terms.empty()) {
        ok = false;
        continue;
      }
      const CoordinateRef& d = e.terms[e.driven].coordinate;
      if (moves_ok && !moved[d.robot.index]) {
        error(diag::law_moves_unlisted_robot, d.robot.range,
              "this equation drives " + std::string(d.axis == Axis::X ? "x(" : "y(") +
                  d.robot.name + "), but " + ctx + " does not move robot '" + d.robot.name + "'")
            .notes.push_back({{},
                              "the first coordinate of an equation is the one it drives; add '" +
                                  d.robot.name + "' to 'moves' or reorder the terms"});
        ok = false;
        continue;
      }
      std::size_t idx = d.stacked_index();
      bool dup = false;
      for (auto& [i, r] : driven) {
        if (i == idx) {
          error(diag::duplicate_equation, e.range,
                "a second equation drives " + std::string(d.axis == Axis::X ? "x(" : "y(") +
                    d.robot.name + ")")
              .notes.push_back({r, "first equation for it here"});
          dup = true;
        }
      }
      if (dup) {
        ok = false;
        continue;
      }
      driven.emplace_back(idx, e.range);
    }
    if (!ok || !moves_ok) return;
    for (const Equation& e : c.equations) {
      c.row_coordinates.push_back(e.terms[e.driven].coordinate.stacked_index());
      std::size_t base = c.rows_a.size();
      c.rows_a.resize(base + n, 0.0);
      for (const Equation::Term& t : e.terms) {
        c.rows_a[base + t.coordinate.stacked_index()] += t.coefficient;
      }
      double b = e.constant;
      for (const Equation::Centre& t : e.centres) {
        const Point p = spec_.regions[regions_.at(t.region)].centre();
        b += t.coefficient * (t.axis == Axis::X ? p.x : p.y);
      }
      c.rows_b.push_back(b);
    }
    diagonal_warnings(c);
  }

  // Paper Sec. IV: "the main diagonal of matrix A has non-negative elements".
  void diagonal_warnings(const ControllerLaw& c) {
    const std::size_t n = spec_.dimension();
    for (std::size_t r = 0; r < c.row_coordinates.size(); ++r) {
      double d = c.rows_a[r * n + c.row_coordinates[r]];
      std::size_t coord = c.row_coordinates[r];
      SourceRange at = c.form == LawForm::Equations && r < c.equations.size()
                           ? c.equations[r].range
                           : pick(c.a_range, c.range);
      bool other = false;
      for (std::size_t k = 0; k < n; ++k) other = other || c.rows_a[r * n + k] != 0;
      if (d == 0 && other) {
        // u_i = −k(Σ_{j≠i} a_j x_j + b): the driven coordinate does not enter its own row, so
        // nothing pulls it towards the zero set; it drifts with the others (a zero diagonal
        // is allowed by Sec. IV but almost always a typo, e.g. u_R3 = −k·x_R1).  A row that
        // is zero throughout only holds the coordinate still and is not reported.
        diags_
            .warning(diag::zero_diagonal, located(at),
                     "the row of controller '" + c.predicate + "' that drives " +
                         (coord % 2 ? "y(" : "x(") + spec_.robots[coord / 2].name +
                         ") does not depend on " + (coord % 2 ? "y(" : "x(") +
                         spec_.robots[coord / 2].name +
                         "): its diagonal element is 0, so nothing pulls that coordinate to "
                         "the zero set")
            .notes.push_back(
                {{}, "the coordinate moves at a speed set by the other coordinates alone"});
      }
      if (d < 0) {
        diags_
            .warning(diag::negative_diagonal, located(at),
                     "the row of controller '" + c.predicate + "' that drives " +
                         (coord % 2 ? "y(" : "x(") + spec_.robots[coord / 2].name +
                         ") has diagonal element " + num(d) +
                         "; it pushes the robot away from the zero set")
            .notes.push_back({{}, "the paper requires a non-negative diagonal (Sec. IV)"});
      }
    }
  }

  void resolve_variable(Variable& v, const std::string& ctx, bool& ok) {
    switch (v.kind) {
      case Variable::Kind::Coordinate:
      case Variable::Kind::PointDistance:
        if (!resolve_robot(v.coordinate.robot, ctx.c_str())) ok = false;
        break;
      case Variable::Kind::RegionDistance: {
        if (!resolve_robot(v.coordinate.robot, ctx.c_str())) ok = false;
        const Region* g = resolve_region(
            v.other.name, v.other.range,
            std::string(v.kind == Variable::Kind::RegionDistance ? "a region of " : "") + ctx);
        if (g) {
          region_variable(v, *g);
        } else {
          ok = false;
        }
        break;
      }
      case Variable::Kind::RobotDistance: {
        // dist(R, NAME): a region's if NAME is one (the parsers cannot tell).
        if (!robots_.count(v.other.name) && regions_.count(v.other.name)) {
          if (!resolve_robot(v.coordinate.robot, ctx.c_str())) ok = false;
          region_variable(v, spec_.regions[regions_.at(v.other.name)]);
          break;
        }
        if (!robots_.count(v.other.name) && !regions_.empty()) {
          if (!resolve_robot(v.coordinate.robot, ctx.c_str())) ok = false;
          Diagnostic& d = error(diag::unknown_region, v.other.range,
                                "dist(" + v.coordinate.robot.name + ", " + v.other.name + ") in " +
                                    ctx + ": no robot or region '" + v.other.name + "'");
          std::vector<std::string> names;
          for (const auto& [n, i] : regions_) names.push_back(n);
          for (const auto& [n, i] : robots_) names.push_back(n);
          if (auto m = suggest(v.other.name, names))
            d.notes.push_back({{}, "did you mean '" + *m + "'?"});
          ok = false;
          break;
        }
        bool a = resolve_robot(v.coordinate.robot, ctx.c_str());
        bool b = resolve_robot(v.other, ctx.c_str());
        if (a && b && v.coordinate.robot.index == v.other.index) {
          error(diag::degenerate_distance, v.range,
                "dist(" + v.coordinate.robot.name + ", " + v.other.name + ") is always 0");
          ok = false;
        }
        if (!a || !b) ok = false;
        break;
      }
      case Variable::Kind::Timer: {
        auto it = controllers_.find(v.controller);
        if (it != controllers_.end()) v.controller_index = it->second;
        if (it == controllers_.end()) {
          const Predicate* p = predicate(v.controller);
          if (p && p->role == Role::Controller) {
            // A controller predicate whose law is missing: reported as missing-law.
          } else if (p) {
            error(diag::timer_not_controller, v.range,
                  "timer(" + v.controller + "): '" + v.controller + "' is " +
                      (p->role == Role::Observation ? "an observation" : "the global") +
                      " predicate; a timer counts the time a controller predicate is active")
                .notes.push_back({p->range, "declared here"});
          } else {
            Diagnostic& d =
                error(diag::undeclared_predicate, v.range,
                      "timer(" + v.controller + "): no controller '" + v.controller + "'");
            if (auto m = suggest(v.controller, spec_.controller_predicates())) {
              d.notes.push_back({predicate(*m)->range, "did you mean '" + *m + "'?"});
            }
          }
          ok = false;
        }
        break;
      }
    }
  }

  void resolve_expr(ObserverExpr& e, const std::string& ctx, bool& ok, std::uint32_t depth) {
    if (depth > opt_.max_depth) {
      error(diag::nesting_too_deep, e.range,
            "observer expression nested deeper than " + std::to_string(opt_.max_depth) + " levels");
      ok = false;
      return;
    }
    if (e.kind == ObserverExpr::Kind::Constraint) {
      if (e.constraint.terms.empty()) {
        error(diag::constant_observer, e.range, "this comparison has no observer quantity");
        ok = false;
      }
      for (Constraint::Term& t : e.constraint.terms) {
        resolve_variable(t.variable, ctx, ok);
        if (!std::isfinite(t.coefficient)) finite(t.coefficient, e.range, "a coefficient");
      }
      finite(e.constraint.constant, e.range, "a constant of the observer");
      return;
    }
    bool arity_ok =
        e.kind == ObserverExpr::Kind::Not ? e.children.size() == 1 : e.children.size() >= 2;
    if (!arity_ok) {
      error(diag::invalid_observer, e.range,
            "malformed observer expression (wrong number of operands)");
      ok = false;
      return;
    }
    for (ObserverExpr& c : e.children) resolve_expr(c, ctx, ok, depth + 1);
  }

  void check_observers() {
    std::set<std::string> observed;
    for (const Observer& o : spec_.observers) observed.insert(o.predicate);
    for (const Predicate& p : spec_.predicates) {
      if (p.role != Role::Observation) continue;
      if (!observed.count(p.name)) {
        error(diag::missing_observer, p.range, "observation '" + p.name + "' has no observer")
            .notes.push_back(
                {{},
                 "write it after a ':', e.g. 'observation " + p.name + ": x(R1) - x(R2) >= 0.3'"});
      }
    }
    for (Observer& o : spec_.observers) {
      bool ok = true;
      resolve_expr(o.expr, "the observer of '" + o.predicate + "'", ok, 0);
    }
  }

  void check_simulation() {
    SimulationSettings& s = spec_.sim;
    const auto& pr = s.value_ranges;
    SourceRange fb = s.range.valid() ? s.range : SourceRange{first_file(), 0, 0};
    check_parameters(ParamBlock::Simulation, s, fb, "the simulation");
    for (const ParameterConflict& c : parameter_conflicts(spec_)) {
      if (c.kind == ParameterConflict::Kind::JitterNotBelowSamplingPeriod) {
        error(diag::invalid_parameter, pr.find("sampling_jitter", fb),
              "the sampling jitter " + num(s.sampling_jitter) +
                  " is not below the sampling period " + num(s.sampling_period) +
                  " (sampling instants would leave their order)");
      }
      if (c.kind != ParameterConflict::Kind::HorizonBelowSamplingPeriod) continue;
      error(diag::invalid_parameter, pr.find("horizon", fb),
            "the horizon " + num(s.horizon) + " is shorter than one sampling period (" +
                num(s.sampling_period) + ")");
    }
    if (std::isfinite(s.min_dwell) && std::isfinite(s.horizon) && s.horizon > 0 &&
        s.min_dwell > s.horizon) {
      error(diag::invalid_parameter, pr.find("min_dwell", fb),
            "the minimum dwell time " + num(s.min_dwell) + " is longer than the horizon (" +
                num(s.horizon) + "): no controller could ever switch");
    }
  }

  // True if `name` occurs with negative polarity in f.
  static bool occurs_negated(const ltl::Formula& f, const std::string& name) {
    ltl::Formula nnf = ltl::to_nnf(f);
    // Iterative walk (formulas are DAGs; depth is bounded by the parser, but
    // be safe for formulas built in code).
    std::vector<ltl::Formula> stack{nnf};
    std::set<std::size_t> seen;
    while (!stack.empty()) {
      ltl::Formula g = stack.back();
      stack.pop_back();
      if (!seen.insert(g.id()).second) continue;
      if (g.is(ltl::Op::Not) && g[0].is(ltl::Op::Ap) && g[0].ap_name() == name) return true;
      for (const ltl::Formula& c : g.children()) stack.push_back(c);
    }
    return false;
  }

  void check_formula(const std::vector<ltl::ApOccurrence>& aps) {
    std::set<std::string> reported;
    std::vector<std::string> declared;
    for (const auto& [name, i] : predicates_) declared.push_back(name);
    for (const ltl::ApOccurrence& a : aps) {
      if (predicates_.count(a.name)) continue;
      if (!reported.insert(a.name).second) continue;
      Diagnostic& d = error(diag::undeclared_predicate, a.range,
                            "predicate '" + a.name + "' is used in the formula but not declared");
      if (auto r = robots_.find(a.name); r != robots_.end()) {
        d.notes.push_back(
            {spec_.robots[r->second].range, "'" + a.name + "' is a robot, not a predicate"});
      } else if (auto m = suggest(a.name, declared)) {
        d.notes.push_back({predicate(*m)->range, "did you mean '" + *m + "'?"});
      } else {
        d.notes.push_back({{},
                           "declare it with a role: 'observation " + a.name +
                               ": ...', 'controller " + a.name + "' or 'global " + a.name + "'"});
      }
    }
    std::vector<std::string> used_list = spec_.formula.atomic_propositions();
    std::set<std::string> used(used_list.begin(), used_list.end());
    for (const AssumptionDecl& a : spec_.assumptions)
      for (const std::string& p : a.formula.atomic_propositions()) used.insert(p);
    for (std::size_t i = 0; i < spec_.predicates.size(); ++i) {
      const Predicate& p = spec_.predicates[i];
      if (p.role == Role::Global) continue;  // □global is implied
      if (!used.count(p.name) && predicates_.at(p.name) == i) {
        diags_.warning(diag::unused_predicate, located(p.range),
                       std::string(to_string(p.role)) + " predicate '" + p.name +
                           "' is declared but not used in the formula");
      }
    }
    const std::string& g = spec_.global.predicate;
    if (!g.empty() && occurs_negated(spec_.formula, g)) {
      SourceRange at = spec_.formula_range;
      for (const ltl::ApOccurrence& a : aps) {
        if (a.name == g && preceded_by_negation(a.range)) {
          at = a.range;
          break;
        }
      }
      error(diag::negated_global, at,
            "the global predicate '" + g + "' occurs negated; it is always true (□" + g +
                " is implied), so this part of the formula can never hold")
          .notes.push_back({spec_.global.range, "declared global here"});
    }
    if (!g.empty())
      spec_.task = ltl::Formula::And({ltl::Formula::G(ltl::Formula::ap(g)), spec_.formula});
    else
      spec_.task = spec_.formula;
  }

  // An assumption talks about observations and controllers (what the
  // environment guarantees, possibly in reaction to the controllers); the
  // global predicate always holds, so there is nothing to assume about it.
  // Whether each conjunct has a deterministic automaton is decided by the
  // synthesis stage (synthesis/assumptions.h), at the same locations.
  void check_assumptions() {
    std::vector<std::string> declared;
    for (const auto& [name, i] : predicates_) declared.push_back(name);
    for (const AssumptionDecl& a : spec_.assumptions) {
      std::set<std::string> reported;
      for (const ltl::ApOccurrence& o : a.aps) {
        if (!reported.insert(o.name).second) continue;
        const Predicate* p = predicate(o.name);
        if (!p) {
          Diagnostic& d =
              error(diag::undeclared_predicate, o.range,
                    "predicate '" + o.name + "' is used in an assumption but not declared");
          if (auto m = suggest(o.name, declared))
            d.notes.push_back({predicate(*m)->range, "did you mean '" + *m + "'?"});
        } else if (p->role == Role::Global) {
          error(diag::assume_global, o.range,
                "the assumption talks about the global predicate '" + o.name +
                    "', which always holds: there is nothing to assume about it")
              .notes.push_back({p->range, "declared global here"});
        }
      }
    }
  }

  static bool preceded_by_negation(const SourceRange& r) {
    if (!r.valid()) return false;
    const std::string& s = r.file->text();
    std::size_t p = std::min(r.begin, s.size());
    while (p > 0 && (s[p - 1] == ' ' || s[p - 1] == '\t' || s[p - 1] == '(')) --p;
    if (p >= 1 && (s[p - 1] == '!' || s[p - 1] == '~')) return true;
    return p >= 2 && s.compare(p - 2, 2, "\xC2\xAC") == 0;
  }

  const Predicate* predicate(const std::string& name) const {
    auto it = predicates_.find(name);
    return it == predicates_.end() ? nullptr : &spec_.predicates[it->second];
  }

  // "Did you mean" suggestions cost an edit distance per candidate: give at
  // most kMaxSuggestions of them, over at most kMaxCandidates candidates.
  std::optional<std::string> suggest(const std::string& word,
                                     const std::vector<std::string>& candidates) {
    static constexpr std::size_t kMaxSuggestions = 100, kMaxCandidates = 2000;
    if (suggestions_ >= kMaxSuggestions || candidates.size() > kMaxCandidates) return std::nullopt;
    ++suggestions_;
    return closest_match(word, candidates);
  }

  Spec& spec_;
  Diagnostics& diags_;
  const SpecParseOptions& opt_;
  std::map<std::string, std::size_t> robots_, predicates_, controllers_, regions_;
  std::size_t suggestions_ = 0;
};

}  // namespace

bool check_spec(Spec& spec, const std::vector<ltl::ApOccurrence>* aps, Diagnostics& diags,
                const SpecParseOptions& opt) {
  std::size_t before = diags.error_count();
  Checker c(spec, diags, opt);
  c.run(aps);
  return diags.error_count() == before;
}

}  // namespace ltlc::spec
