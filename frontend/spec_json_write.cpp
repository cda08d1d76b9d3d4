// Writing the JSON form of a spec (frontend/spec_json.h).
#include <algorithm>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "frontend/formula_print.h"
#include "frontend/spec_json.h"
#include "frontend/spec_params.h"

namespace ltlc::spec {

namespace {

using Json = nlohmann::ordered_json;

// ---------------------------------------------------------------- writing

Json point_json(Point p) { return Json::array({p.x, p.y}); }

std::string coordinate_name(const CoordinateRef& c) {
  return std::string(c.axis == Axis::X ? "x(" : "y(") + c.robot.name + ")";
}

Json variable_json(const Variable& v) {
  Json j;
  switch (v.kind) {
    case Variable::Kind::Coordinate:
      j["kind"] = v.coordinate.axis == Axis::X ? "x" : "y";
      j["robot"] = v.coordinate.robot.name;
      break;
    case Variable::Kind::RobotDistance:
      j["kind"] = "dist";
      j["robot"] = v.coordinate.robot.name;
      j["other"] = v.other.name;
      break;
    case Variable::Kind::PointDistance:
      j["kind"] = "dist";
      j["robot"] = v.coordinate.robot.name;
      j["point"] = point_json(v.point);
      break;
    case Variable::Kind::RegionDistance:
      j["kind"] = "dist";
      j["robot"] = v.coordinate.robot.name;
      j["region"] = v.other.name;
      break;
    case Variable::Kind::Timer:
      j["kind"] = "timer";
      j["controller"] = v.controller;
      break;
  }
  return j;
}

// Iterative over the expression tree would be overkill: depth is bounded by
// the readers (SpecParseOptions::max_depth).
Json expr_json(const ObserverExpr& e) {
  Json j;
  switch (e.kind) {
    case ObserverExpr::Kind::Constraint: {
      if (e.constraint.membership && e.constraint.terms.size() == 1) {
        const Variable& v = e.constraint.terms[0].variable;
        j["in"] = Json{{"robot", v.coordinate.robot.name}, {"region", v.other.name}};
        break;
      }
      j["op"] = to_string(e.constraint.op);
      Json terms = Json::array();
      for (const Constraint::Term& t : e.constraint.terms) {
        terms.push_back(
            Json{{"coefficient", t.coefficient}, {"variable", variable_json(t.variable)}});
      }
      j["terms"] = terms;
      j["constant"] = e.constraint.constant;
      break;
    }
    case ObserverExpr::Kind::Not:
      j["not"] = expr_json(e.children.at(0));
      break;
    case ObserverExpr::Kind::And:
    case ObserverExpr::Kind::Or: {
      Json arr = Json::array();
      for (const ObserverExpr& c : e.children) arr.push_back(expr_json(c));
      j[e.kind == ObserverExpr::Kind::And ? "and" : "or"] = arr;
      break;
    }
  }
  return j;
}

// The parameters of block `b` (frontend/spec_params.h), in table order.
template <class Owner>
void add_parameters(Json& j, ParamBlock b, const Owner& o) {
  for (const ParamInfo* p : parameters_of(b)) {
    const std::string key(p->name);
    if constexpr (std::is_same_v<Owner, GlobalController>) {
      if (p->domain == ParamDomain::Navigation) {
        j[key] = to_string(o.*p->kind);
        continue;
      }
    }
    // Left out means off; a written 0 would read back as an error.
    if (p->domain == ParamDomain::PositiveOrOff && number_of(*p, o) == 0) continue;
    j[key] = number_of(*p, o);
  }
}

// Like Json::dump(2), but arrays of scalars (points, matrix rows, vectors)
// stay on one line so that matrices read as matrices.
void write_compact(const Json& j, std::string& out, int indent) {
  auto scalar_array = [](const Json& a) {
    return std::all_of(a.begin(), a.end(), [](const Json& e) { return !e.is_structured(); });
  };
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out += pad + Json(it.key()).dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace) +
             ": ";
      write_compact(it.value(), out, indent + 2);
    }
    out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}";
  } else if (j.is_array()) {
    if (j.empty()) {
      out += "[]";
    } else if (scalar_array(j)) {
      out += "[";
      for (std::size_t i = 0; i < j.size(); ++i) {
        if (i) out += ", ";
        out += j[i].dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace);
      }
      out += "]";
    } else {
      out += "[\n";
      for (std::size_t i = 0; i < j.size(); ++i) {
        if (i) out += ",\n";
        out += pad;
        write_compact(j[i], out, indent + 2);
      }
      out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "]";
    }
  } else {
    out += j.dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace);
  }
}

}  // namespace

std::string spec_to_json(const Spec& s) {
  Json j;
  j["format"] = "ltlc-spec";
  j["version"] = kSpecJsonVersion;
  j["name"] = s.name;
  if (s.workspace.shape == WorkspaceShape::Rectangle) {
    j["workspace"] = Json{{"shape", "rectangle"},
                          {"lower", point_json(s.workspace.lower)},
                          {"upper", point_json(s.workspace.upper)}};
  } else {
    j["workspace"] = Json{{"shape", "disk"},
                          {"center", point_json(s.workspace.center)},
                          {"radius", s.workspace.radius}};
  }
  // Written only when present, so the JSON of a spec without them is unchanged.
  if (!s.obstacles.empty()) {
    Json obstacles = Json::array();
    for (const Obstacle& o : s.obstacles) {
      obstacles.push_back(Json{{"name", o.name},
                               {"shape", "disk"},
                               {"center", point_json(o.center)},
                               {"radius", o.radius}});
    }
    j["obstacles"] = obstacles;
  }
  if (!s.regions.empty()) {
    Json regions = Json::array();
    for (const Region& g : s.regions) {
      if (g.shape == RegionShape::Disk) {
        regions.push_back(Json{{"name", g.name},
                               {"shape", "disk"},
                               {"center", point_json(g.center)},
                               {"radius", g.radius}});
      } else {
        Json vs = Json::array();
        for (const Point& p : g.vertices) vs.push_back(point_json(p));
        regions.push_back(Json{{"name", g.name}, {"shape", "polygon"}, {"vertices", vs}});
      }
    }
    j["regions"] = regions;
  }
  Json robots = Json::array();
  for (const Robot& r : s.robots) {
    Json rj{{"name", r.name},
            {"radius", r.radius},
            {"start", point_json(r.start)},
            {"goal", point_json(r.goal)}};
    // Holonomic robots keep the form they had before unicycles existed.
    if (r.is_unicycle()) {
      rj["dynamics"] = "unicycle";
      rj["heading"] = r.unicycle.heading;
      rj["offset"] = r.unicycle.offset;
      if (r.unicycle.max_speed) rj["max_speed"] = *r.unicycle.max_speed;
      if (r.unicycle.max_turn_rate) rj["max_turn_rate"] = *r.unicycle.max_turn_rate;
    }
    robots.push_back(std::move(rj));
  }
  j["robots"] = robots;
  Json preds = Json::array();
  for (const Predicate& p : s.predicates)
    preds.push_back(Json{{"name", p.name}, {"role", to_string(p.role)}});
  j["predicates"] = preds;
  const GlobalController& g = s.global;
  Json gj{{"predicate", g.predicate}};
  add_parameters(gj, ParamBlock::Global, g);
  j["global"] = gj;
  Json ctrls = Json::array();
  for (const ControllerLaw& c : s.controllers) {
    Json cj;
    cj["predicate"] = c.predicate;
    Json moves = Json::array();
    for (const RobotRef& r : c.moves) moves.push_back(r.name);
    cj["moves"] = moves;
    add_parameters(cj, ParamBlock::Controller, c);
    if (c.form == LawForm::Matrix) {
      cj["form"] = "matrix";
      Json a = Json::array();
      for (std::size_t r = 0; r < c.matrix_rows; ++r) {
        Json row = Json::array();
        for (std::size_t col = 0; col < c.matrix_cols && r * c.matrix_cols + col < c.a.size();
             ++col) {
          row.push_back(c.a[r * c.matrix_cols + col]);
        }
        a.push_back(row);
      }
      cj["A"] = a;
      cj["B"] = c.b;
    } else if (c.form == LawForm::Equations) {
      cj["form"] = "equations";
      Json eqs = Json::array();
      for (const Equation& e : c.equations) {
        Json terms = Json::array();
        for (const Equation::Term& t : e.terms) {
          terms.push_back(
              Json{{"coefficient", t.coefficient}, {"coordinate", coordinate_name(t.coordinate)}});
        }
        Json ej{{"text", to_string(e)}, {"terms", terms}, {"constant", e.constant}};
        if (!e.centres.empty()) {
          Json cs = Json::array();
          for (const Equation::Centre& t : e.centres) {
            cs.push_back(Json{{"coefficient", t.coefficient},
                              {"region", t.region},
                              {"axis", t.axis == Axis::X ? "x" : "y"}});
          }
          ej["centres"] = cs;
        }
        eqs.push_back(ej);
      }
      cj["equations"] = eqs;
    } else {
      cj["form"] = "none";
    }
    // Resolved rows over the stacked state (informational; not read back):
    // row r of `A` drives stacked coordinate `coordinates[r]`.
    Json coords = Json::array(), ra = Json::array(), rb = Json::array();
    std::size_t n = s.dimension();
    for (std::size_t r = 0; r < c.row_coordinates.size(); ++r) {
      coords.push_back(c.row_coordinates[r]);
      Json row = Json::array();
      for (std::size_t col = 0; col < n && r * n + col < c.rows_a.size(); ++col) {
        row.push_back(c.rows_a[r * n + col]);
      }
      ra.push_back(row);
      rb.push_back(r < c.rows_b.size() ? c.rows_b[r] : 0.0);
    }
    cj["rows"] = Json{{"coordinates", coords}, {"A", ra}, {"B", rb}};
    ctrls.push_back(cj);
  }
  j["controllers"] = ctrls;
  Json obs = Json::array();
  for (const Observer& o : s.observers) {
    obs.push_back(
        Json{{"predicate", o.predicate}, {"text", to_string(o.expr)}, {"expr", expr_json(o.expr)}});
  }
  j["observers"] = obs;
  Json sim = Json::object();
  add_parameters(sim, ParamBlock::Simulation, s.sim);
  j["simulation"] = sim;
  if (!s.assumptions.empty()) {
    Json as = Json::array();
    for (const AssumptionDecl& a : s.assumptions) as.push_back(ltl::to_string(a.formula));
    j["assumptions"] = as;
  }
  j["formula"] = ltl::to_string(s.formula);
  j["task"] = ltl::to_string(s.task);
  std::string out;
  write_compact(j, out, 0);
  return out;
}

}  // namespace ltlc::spec
