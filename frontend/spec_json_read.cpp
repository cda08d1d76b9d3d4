// Reading the JSON form of a spec (frontend/spec_json.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "frontend/diagnostic_codes.h"
#include "frontend/formula_parse.h"
#include "frontend/spec_json.h"
#include "frontend/spec_params.h"
#include "frontend/spec_parse.h"

namespace ltlc::spec {

namespace {

using Json = nlohmann::ordered_json;

// Note [json spans]: nlohmann-json does not keep source positions, so a small
// scanner of our own maps every JSON pointer ("/robots/0/radius") to the byte
// range of its value in the (already validated) text.  It recurses at most
// `max_depth` levels and skips deeper values by bracket counting, so deeply
// nested input cannot overflow the stack.
class JsonSpans {
 public:
  JsonSpans(const std::string& text, std::uint32_t max_depth) : s_(text), max_depth_(max_depth) {
    value("", 0);
  }

  std::optional<std::pair<std::size_t, std::size_t>> find(const std::string& ptr) const {
    auto it = spans_.find(ptr);
    if (it == spans_.end()) return std::nullopt;
    return it->second;
  }

 private:
  void ws() {
    while (p_ < s_.size() && (s_[p_] == ' ' || s_[p_] == '\t' || s_[p_] == '\n' || s_[p_] == '\r'))
      ++p_;
  }

  std::string string_token() {
    // At '"'; returns the unescaped content (only the escapes that matter for keys).
    std::string out;
    ++p_;
    while (p_ < s_.size() && s_[p_] != '"') {
      if (s_[p_] == '\\' && p_ + 1 < s_.size()) {
        char e = s_[p_ + 1];
        out += e == 'n' ? '\n' : e == 't' ? '\t' : e;
        p_ += 2;
        if (e == 'u') p_ += 4;
        continue;
      }
      out += s_[p_++];
    }
    if (p_ < s_.size()) ++p_;
    return out;
  }

  static std::string escape(const std::string& key) {
    std::string out;
    for (char c : key) {
      if (c == '~')
        out += "~0";
      else if (c == '/')
        out += "~1";
      else
        out += c;
    }
    return out;
  }

  void skip_nested() {
    int depth = 0;
    while (p_ < s_.size()) {
      char c = s_[p_];
      if (c == '"') {
        string_token();
        continue;
      }
      if (c == '[' || c == '{') ++depth;
      if (c == ']' || c == '}') {
        if (--depth == 0) {
          ++p_;
          return;
        }
      }
      ++p_;
    }
  }

  void value(const std::string& ptr, std::uint32_t depth) {
    ws();
    if (p_ >= s_.size()) return;
    std::size_t b = p_;
    char c = s_[p_];
    if ((c == '[' || c == '{') && depth >= max_depth_) {
      skip_nested();
    } else if (c == '{') {
      ++p_;
      for (;;) {
        ws();
        if (p_ >= s_.size()) break;
        if (s_[p_] == '}') {
          ++p_;
          break;
        }
        if (s_[p_] == ',') {
          ++p_;
          continue;
        }
        if (s_[p_] != '"') break;  // not valid JSON; nlohmann rejected it already
        std::string key = string_token();
        ws();
        if (p_ < s_.size() && s_[p_] == ':') ++p_;
        value(ptr + "/" + escape(key), depth + 1);
      }
    } else if (c == '[') {
      ++p_;
      std::size_t index = 0;
      for (;;) {
        ws();
        if (p_ >= s_.size()) break;
        if (s_[p_] == ']') {
          ++p_;
          break;
        }
        if (s_[p_] == ',') {
          ++p_;
          continue;
        }
        std::size_t before = p_;
        value(ptr + "/" + std::to_string(index++), depth + 1);
        if (p_ == before) ++p_;  // never loop on garbage
      }
    } else if (c == '"') {
      string_token();
    } else {
      while (p_ < s_.size() && s_[p_] != ',' && s_[p_] != ']' && s_[p_] != '}' && s_[p_] != ' ' &&
             s_[p_] != '\n' && s_[p_] != '\r' && s_[p_] != '\t') {
        ++p_;
      }
    }
    spans_[ptr] = {b, p_};
  }

  const std::string& s_;
  std::uint32_t max_depth_;
  std::size_t p_ = 0;
  std::map<std::string, std::pair<std::size_t, std::size_t>> spans_;
};

class JsonReader {
 public:
  JsonReader(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
             const SpecParseOptions& opt)
      : file_(file), diags_(diags), opt_(opt), spans_(file->text(), opt.max_depth + 8) {}

  std::optional<Spec> read(const Json& root) {
    if (!root.is_object()) {
      schema("", "expected a JSON object with the fields of a spec");
      return std::nullopt;
    }
    if (!root.contains("format") || root["format"] != "ltlc-spec") {
      schema("/format", "expected \"format\": \"ltlc-spec\"");
    }
    if (!root.contains("version") || !root["version"].is_number_integer() ||
        root["version"].get<long long>() != kSpecJsonVersion) {
      schema("/version", "expected \"version\": " + std::to_string(kSpecJsonVersion));
    }
    Spec s;
    s.source = file_;
    string_field(root, "", "name", s.name, true);
    s.name_range = at("/name");
    if (const Json* w = object_field(root, "", "workspace", true)) {
      s.workspace.range = at("/workspace");
      if (w->contains("shape") && (*w)["shape"] == "rectangle") {
        s.workspace.shape = WorkspaceShape::Rectangle;
        point_field(*w, "/workspace", "lower", s.workspace.lower, true);
        s.workspace.value_ranges.set("lower", at("/workspace/lower"));
        point_field(*w, "/workspace", "upper", s.workspace.upper, true);
        s.workspace.value_ranges.set("upper", at("/workspace/upper"));
      } else {
        if (w->contains("shape") && (*w)["shape"] != "disk") {
          schema("/workspace/shape", "the workspace shape is \"disk\" or \"rectangle\"");
        }
        point_field(*w, "/workspace", "center", s.workspace.center, false);
        s.workspace.value_ranges.set("center", at("/workspace/center"));
        number_field(*w, "/workspace", "radius", s.workspace.radius, true);
        s.workspace.value_ranges.set("radius", at("/workspace/radius"));
      }
    }
    if (const Json* os = array_field(root, "", "obstacles", false)) {
      for (std::size_t i = 0; i < os->size(); ++i) {
        const std::string p = "/obstacles/" + std::to_string(i);
        const Json& oj = (*os)[i];
        if (!oj.is_object()) {
          schema(p, "expected an obstacle object");
          continue;
        }
        Obstacle o;
        string_field(oj, p, "name", o.name, true);
        o.range = at(p + "/name");
        if (oj.contains("shape") && oj["shape"] != "disk") {
          schema(p + "/shape", "the only obstacle shape is \"disk\"");
        }
        point_field(oj, p, "center", o.center, true);
        o.center_range = at(p + "/center");
        number_field(oj, p, "radius", o.radius, true);
        o.radius_range = at(p + "/radius");
        s.obstacles.push_back(std::move(o));
      }
    }
    if (const Json* gs = array_field(root, "", "regions", false)) {
      for (std::size_t i = 0; i < gs->size(); ++i) {
        const std::string p = "/regions/" + std::to_string(i);
        const Json& gj = (*gs)[i];
        if (!gj.is_object()) {
          schema(p, "expected a region object");
          continue;
        }
        Region g;
        string_field(gj, p, "name", g.name, true);
        g.range = at(p + "/name");
        std::string shape;
        string_field(gj, p, "shape", shape, true);
        g.shape_range = at(p + "/shape");
        if (shape == "disk") {
          point_field(gj, p, "center", g.center, true);
          g.center_range = at(p + "/center");
          number_field(gj, p, "radius", g.radius, true);
          g.radius_range = at(p + "/radius");
        } else if (shape == "polygon") {
          g.shape = RegionShape::Polygon;
          if (const Json* vs = array_field(gj, p, "vertices", true)) {
            for (std::size_t k = 0; k < vs->size(); ++k) {
              const std::string vp = p + "/vertices/" + std::to_string(k);
              Point q;
              if (point_value((*vs)[k], vp, q)) {
                g.vertices.push_back(q);
                g.vertex_ranges.push_back(at(vp));
              }
            }
          }
        } else if (!shape.empty()) {
          schema(p + "/shape", "the region shape is \"disk\" or \"polygon\"");
          continue;
        }
        s.regions.push_back(std::move(g));
      }
    }
    if (const Json* rs = array_field(root, "", "robots", true)) {
      if (rs->empty()) schema("/robots", "expected at least one robot");
      for (std::size_t i = 0; i < rs->size(); ++i) {
        const std::string p = "/robots/" + std::to_string(i);
        const Json& rj = (*rs)[i];
        if (!rj.is_object()) {
          schema(p, "expected a robot object");
          continue;
        }
        if (s.robots.size() >= opt_.max_robots) {
          schema(p, "more than " + std::to_string(opt_.max_robots) + " robots");
          break;
        }
        Robot r;
        string_field(rj, p, "name", r.name, true);
        r.range = at(p + "/name");
        number_field(rj, p, "radius", r.radius, true);
        r.radius_range = at(p + "/radius");
        point_field(rj, p, "start", r.start, true);
        r.start_range = at(p + "/start");
        point_field(rj, p, "goal", r.goal, true);
        r.goal_range = at(p + "/goal");
        robot_dynamics(rj, p, r);
        s.robots.push_back(std::move(r));
      }
    }
    if (const Json* ps = array_field(root, "", "predicates", true)) {
      for (std::size_t i = 0; i < ps->size(); ++i) {
        const std::string p = "/predicates/" + std::to_string(i);
        const Json& pj = (*ps)[i];
        if (!pj.is_object()) {
          schema(p, "expected a predicate object");
          continue;
        }
        Predicate pr;
        string_field(pj, p, "name", pr.name, true);
        pr.range = at(p + "/name");
        std::string role;
        if (string_field(pj, p, "role", role, true)) {
          if (role == "observation")
            pr.role = Role::Observation;
          else if (role == "controller")
            pr.role = Role::Controller;
          else if (role == "global")
            pr.role = Role::Global;
          else {
            schema(p + "/role", "unknown role \"" + role +
                                    "\"; expected \"observation\", "
                                    "\"controller\" or \"global\"");
            continue;
          }
        }
        s.predicates.push_back(std::move(pr));
      }
    }
    for (const Predicate& p : s.predicates) {
      if (p.role == Role::Global && s.global.predicate.empty()) {
        s.global.predicate = p.name;
        s.global.range = p.range;
      }
    }
    if (const Json* g = object_field(root, "", "global", false)) {
      GlobalController& gc = s.global;
      std::string pred;
      if (string_field(*g, "/global", "predicate", pred, false) && pred != gc.predicate) {
        schema("/global/predicate", "\"" + pred + "\" is not the predicate with role \"global\"");
      }
      gc.range = at("/global");
      for (const Predicate& p : s.predicates) {
        if (p.role == Role::Global && p.name == gc.predicate) gc.range = p.range;
      }
      parameters(*g, "/global", ParamBlock::Global, gc);
    }
    if (const Json* cs = array_field(root, "", "controllers", false)) {
      for (std::size_t i = 0; i < cs->size(); ++i) {
        const std::string p = "/controllers/" + std::to_string(i);
        if (!(*cs)[i].is_object()) {
          schema(p, "expected a controller object");
          continue;
        }
        s.controllers.push_back(controller((*cs)[i], p));
      }
    }
    if (const Json* os = array_field(root, "", "observers", false)) {
      for (std::size_t i = 0; i < os->size(); ++i) {
        const std::string p = "/observers/" + std::to_string(i);
        const Json& oj = (*os)[i];
        if (!oj.is_object()) {
          schema(p, "expected an observer object");
          continue;
        }
        Observer o;
        string_field(oj, p, "predicate", o.predicate, true);
        o.range = at(p + "/predicate");
        if (!oj.contains("expr")) {
          schema(p, "missing field \"expr\"");
          continue;
        }
        bool ok = true;
        o.expr = expr(oj["expr"], p + "/expr", 0, ok);
        if (ok) s.observers.push_back(std::move(o));
      }
    }
    if (const Json* sim = object_field(root, "", "simulation", false)) {
      s.sim.range = at("/simulation");
      parameters(*sim, "/simulation", ParamBlock::Simulation, s.sim);
    }
    if (const Json* as = array_field(root, "", "assumptions", false)) {
      for (std::size_t i = 0; i < as->size(); ++i) {
        const std::string p = "/assumptions/" + std::to_string(i);
        if (!(*as)[i].is_string()) {
          schema(p, "an assumption must be a string (an LTL formula)");
          continue;
        }
        assumption((*as)[i].get<std::string>(), p, s);
      }
    }
    std::vector<ltl::ApOccurrence> aps;
    bool formula_ok = false;
    std::string ftext;
    if (string_field(root, "", "formula", ftext, true)) formula_ok = formula(ftext, s, aps);
    std::size_t before = diags_.error_count();
    check_spec(s, formula_ok ? &aps : nullptr, diags_, opt_);
    if (diags_.error_count() > 0 || before > 0) return std::nullopt;
    return s;
  }

 private:
  // The optional parameters of block `b` (frontend/spec_params.h) in object
  // `obj` at JSON pointer `ptr`, with the range of each value.
  template <class Owner>
  void parameters(const Json& obj, const std::string& ptr, ParamBlock b, Owner& o) {
    for (const ParamInfo* p : parameters_of(b)) {
      const std::string key(p->name);
      if constexpr (std::is_same_v<Owner, GlobalController>) {
        if (p->domain == ParamDomain::Navigation) {
          std::string kind;
          if (!string_field(obj, ptr, key.c_str(), kind, false)) continue;
          if (auto k = navigation_kind_from_string(kind)) {
            o.*p->kind = *k;
            o.kind_given = true;
          } else {
            std::string expected;
            const std::vector<std::string> choices = parameter_choices(*p);
            for (std::size_t i = 0; i < choices.size(); ++i) {
              if (i) expected += i + 1 == choices.size() ? " or " : ", ";
              expected += "\"" + choices[i] + "\"";
            }
            schema(ptr + "/" + key, "unknown " + std::string(p->meaning) + " \"" + kind +
                                        "\"; expected " + expected);
          }
          continue;
        }
      }
      number_field(obj, ptr, key.c_str(), number_of(*p, o), false);
      // Only a value that is present is "written" (ParamDomain::PositiveOrOff
      // tells a written 0 from a left-out one).
      if (obj.is_object() && obj.contains(key)) o.value_ranges.set(p->name, at(ptr + "/" + key));
    }
  }

  SourceRange at(const std::string& ptr) const {
    if (auto sp = spans_.find(ptr)) return {file_, sp->first, sp->second};
    // The closest enclosing value that exists.
    std::string p = ptr;
    while (!p.empty()) {
      p = p.substr(0, p.rfind('/'));
      if (auto sp = spans_.find(p)) return {file_, sp->first, std::min(sp->second, sp->first + 1)};
    }
    return {file_, 0, 0};
  }

  // "dynamics", "heading", "offset", "max_speed", "max_turn_rate" of a robot, as the text
  // form (docs/spec-language.md, "Robots"): unicycle fields need "dynamics": "unicycle".
  void robot_dynamics(const Json& rj, const std::string& p, Robot& r) {
    std::string dyn = "holonomic";
    if (string_field(rj, p, "dynamics", dyn, false)) {
      r.dynamics_range = at(p + "/dynamics");
      if (dyn == "unicycle") {
        r.dynamics = Dynamics::Unicycle;
      } else if (dyn != "holonomic") {
        schema(p + "/dynamics", "expected \"holonomic\" or \"unicycle\"");
        return;
      }
    }
    UnicycleParams& u = r.unicycle;
    const bool any = rj.contains("heading") || rj.contains("offset") || rj.contains("max_speed") ||
                     rj.contains("max_turn_rate");
    if (!r.is_unicycle()) {
      if (any)
        schema(p, "heading, offset, max_speed and max_turn_rate need \"dynamics\": \"unicycle\"");
      return;
    }
    number_field(rj, p, "heading", u.heading, false);
    u.heading_range = at(p + "/heading");
    if (number_field(rj, p, "offset", u.offset, false)) {
      u.offset_range = at(p + "/offset");
    } else {
      u.offset = 0.5 * r.radius;
    }
    double v = 0;
    if (number_field(rj, p, "max_speed", v, false)) {
      u.max_speed = v;
      u.max_speed_range = at(p + "/max_speed");
    }
    if (number_field(rj, p, "max_turn_rate", v, false)) {
      u.max_turn_rate = v;
      u.max_turn_rate_range = at(p + "/max_turn_rate");
    }
  }

  void schema(const std::string& ptr, const std::string& msg) {
    diags_.error(diag::json_schema, at(ptr), msg + " (at " + (ptr.empty() ? "/" : ptr) + ")");
  }

  const Json* field(const Json& obj, const std::string& ptr, const char* key, bool required) {
    if (!obj.is_object() || !obj.contains(key)) {
      if (required) schema(ptr, std::string("missing field \"") + key + "\"");
      return nullptr;
    }
    return &obj[key];
  }

  bool string_field(const Json& obj, const std::string& ptr, const char* key, std::string& out,
                    bool required) {
    const Json* v = field(obj, ptr, key, required);
    if (!v) return false;
    if (!v->is_string()) {
      schema(ptr + "/" + key, std::string("\"") + key + "\" must be a string");
      return false;
    }
    out = v->get<std::string>();
    return true;
  }

  bool number_field(const Json& obj, const std::string& ptr, const char* key, double& out,
                    bool required) {
    const Json* v = field(obj, ptr, key, required);
    if (!v) return false;
    if (!v->is_number()) {
      schema(ptr + "/" + key, std::string("\"") + key + "\" must be a number");
      return false;
    }
    out = v->get<double>();
    return true;
  }

  bool number_value(const Json& v, const std::string& ptr, double& out) {
    if (!v.is_number()) {
      schema(ptr, "expected a number");
      return false;
    }
    out = v.get<double>();
    return true;
  }

  bool point_value(const Json& v, const std::string& ptr, Point& out) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      schema(ptr, "expected a point [x, y]");
      return false;
    }
    out = {v[0].get<double>(), v[1].get<double>()};
    return true;
  }

  bool point_field(const Json& obj, const std::string& ptr, const char* key, Point& out,
                   bool required) {
    const Json* v = field(obj, ptr, key, required);
    return v && point_value(*v, ptr + "/" + key, out);
  }

  const Json* object_field(const Json& obj, const std::string& ptr, const char* key,
                           bool required) {
    const Json* v = field(obj, ptr, key, required);
    if (v && !v->is_object()) {
      schema(ptr + "/" + key, std::string("\"") + key + "\" must be an object");
      return nullptr;
    }
    return v;
  }

  const Json* array_field(const Json& obj, const std::string& ptr, const char* key, bool required) {
    const Json* v = field(obj, ptr, key, required);
    if (v && !v->is_array()) {
      schema(ptr + "/" + key, std::string("\"") + key + "\" must be an array");
      return nullptr;
    }
    return v;
  }

  bool coordinate_value(const std::string& text, const std::string& ptr, CoordinateRef& c) {
    // "x(R1)" / "y(R1)"
    if (text.size() < 4 || (text[0] != 'x' && text[0] != 'y') || text[1] != '(' ||
        text.back() != ')') {
      schema(ptr, "expected a coordinate \"x(R)\" or \"y(R)\", found \"" + text + "\"");
      return false;
    }
    c.axis = text[0] == 'x' ? Axis::X : Axis::Y;
    c.robot = {text.substr(2, text.size() - 3), 0, at(ptr)};
    return true;
  }

  ControllerLaw controller(const Json& cj, const std::string& p) {
    ControllerLaw c;
    string_field(cj, p, "predicate", c.predicate, true);
    c.range = at(p + "/predicate");
    if (const Json* mv = array_field(cj, p, "moves", true)) {
      for (std::size_t i = 0; i < mv->size(); ++i) {
        const std::string mp = p + "/moves/" + std::to_string(i);
        if (!(*mv)[i].is_string()) {
          schema(mp, "expected a robot name");
          continue;
        }
        c.moves.push_back({(*mv)[i].get<std::string>(), 0, at(mp)});
      }
      c.value_ranges.set("moves", at(p + "/moves"));
    }
    parameters(cj, p, ParamBlock::Controller, c);
    std::string form;
    string_field(cj, p, "form", form, true);
    if (form == "matrix") {
      c.form = LawForm::Matrix;
      if (const Json* a = array_field(cj, p, "A", true)) {
        c.a_range = at(p + "/A");
        c.matrix_rows = a->size();
        c.matrix_cols = a->empty() || !(*a)[0].is_array() ? 0 : (*a)[0].size();
        for (std::size_t r = 0; r < a->size(); ++r) {
          const std::string rp = p + "/A/" + std::to_string(r);
          const Json& row = (*a)[r];
          if (!row.is_array() || row.size() != c.matrix_cols) {
            schema(rp, "expected a row of " + std::to_string(c.matrix_cols) + " numbers");
            c.a.clear();
            c.matrix_rows = 0;
            break;
          }
          for (std::size_t k = 0; k < row.size(); ++k) {
            double v = 0;
            number_value(row[k], rp + "/" + std::to_string(k), v);
            c.a.push_back(v);
          }
        }
      }
      if (const Json* b = array_field(cj, p, "B", true)) {
        c.b_range = at(p + "/B");
        for (std::size_t k = 0; k < b->size(); ++k) {
          double v = 0;
          number_value((*b)[k], p + "/B/" + std::to_string(k), v);
          c.b.push_back(v);
        }
      }
    } else if (form == "equations") {
      c.form = LawForm::Equations;
      if (const Json* eqs = array_field(cj, p, "equations", true)) {
        for (std::size_t i = 0; i < eqs->size(); ++i) {
          const std::string ep = p + "/equations/" + std::to_string(i);
          const Json& ej = (*eqs)[i];
          Equation e;
          e.range = at(ep);
          number_field(ej, ep, "constant", e.constant, true);
          if (const Json* ts = array_field(ej, ep, "terms", true)) {
            for (std::size_t k = 0; k < ts->size(); ++k) {
              const std::string tp = ep + "/terms/" + std::to_string(k);
              Equation::Term t;
              std::string coord;
              number_field((*ts)[k], tp, "coefficient", t.coefficient, true);
              if (string_field((*ts)[k], tp, "coordinate", coord, true) &&
                  coordinate_value(coord, tp + "/coordinate", t.coordinate)) {
                e.terms.push_back(std::move(t));
              }
            }
          }
          if (const Json* cs = array_field(ej, ep, "centres", false)) {
            for (std::size_t k = 0; k < cs->size(); ++k) {
              const std::string tp = ep + "/centres/" + std::to_string(k);
              Equation::Centre t;
              std::string axis;
              t.range = at(tp);
              number_field((*cs)[k], tp, "coefficient", t.coefficient, true);
              if (!string_field((*cs)[k], tp, "region", t.region, true)) continue;
              if (string_field((*cs)[k], tp, "axis", axis, true) && axis != "x" && axis != "y") {
                schema(tp + "/axis", "the axis of a region centre is \"x\" or \"y\"");
                continue;
              }
              t.axis = axis == "y" ? Axis::Y : Axis::X;
              e.centres.push_back(std::move(t));
            }
          }
          if (e.terms.empty()) {
            schema(ep, "an equation needs at least one term");
            continue;
          }
          c.equations.push_back(std::move(e));
        }
      }
    } else if (form != "none" && !form.empty()) {
      schema(p + "/form", "unknown form \"" + form + "\"; expected \"matrix\" or \"equations\"");
    }
    return c;
  }

  ObserverExpr expr(const Json& j, const std::string& p, std::uint32_t depth, bool& ok) {
    ObserverExpr e;
    e.range = at(p);
    if (depth > opt_.max_depth) {
      diags_.error(
          diag::nesting_too_deep, at(p),
          "observer expression nested deeper than " + std::to_string(opt_.max_depth) + " levels");
      ok = false;
      return e;
    }
    if (!j.is_object()) {
      schema(p, "expected an observer expression object");
      ok = false;
      return e;
    }
    if (j.contains("not")) {
      e.kind = ObserverExpr::Kind::Not;
      e.children.push_back(expr(j["not"], p + "/not", depth + 1, ok));
      return e;
    }
    for (const char* key : {"and", "or"}) {
      if (!j.contains(key)) continue;
      e.kind = key[0] == 'a' ? ObserverExpr::Kind::And : ObserverExpr::Kind::Or;
      const Json& arr = j[key];
      if (!arr.is_array()) {
        schema(p + "/" + key, std::string("\"") + key + "\" must be an array of expressions");
        ok = false;
        return e;
      }
      // Fewer than two operands is reported by check_spec (invalid-observer).
      for (std::size_t i = 0; i < arr.size(); ++i) {
        e.children.push_back(expr(arr[i], p + "/" + key + "/" + std::to_string(i), depth + 1, ok));
      }
      return e;
    }
    e.kind = ObserverExpr::Kind::Constraint;
    Constraint& c = e.constraint;
    c.range = e.range;
    if (j.contains("in")) {
      // {"in": {"robot": R, "region": NAME}}: in(R, NAME), i.e. dist(R, NAME) <= 0.
      const std::string ip = p + "/in";
      const Json* ij = object_field(j, p, "in", true);
      Constraint::Term t;
      t.coefficient = 1;
      Variable& v = t.variable;
      v.kind = Variable::Kind::RegionDistance;
      v.range = at(ip);
      if (!ij || !string_field(*ij, ip, "robot", v.coordinate.robot.name, true) ||
          !string_field(*ij, ip, "region", v.other.name, true)) {
        ok = false;
        return e;
      }
      v.coordinate.robot.range = at(ip + "/robot");
      v.other.range = at(ip + "/region");
      c.terms.push_back(std::move(t));
      c.op = Comparison::LessEqual;
      c.membership = true;
      return e;
    }
    std::string op;
    if (string_field(j, p, "op", op, true)) {
      if (op == "<")
        c.op = Comparison::Less;
      else if (op == "<=")
        c.op = Comparison::LessEqual;
      else if (op == ">")
        c.op = Comparison::Greater;
      else if (op == ">=")
        c.op = Comparison::GreaterEqual;
      else {
        schema(p + "/op",
               "unknown comparison \"" + op + "\"; expected \"<\", \"<=\", \">\" or \">=\"");
        ok = false;
      }
    } else {
      ok = false;
    }
    if (!number_field(j, p, "constant", c.constant, true)) ok = false;
    if (const Json* ts = array_field(j, p, "terms", true)) {
      for (std::size_t i = 0; i < ts->size(); ++i) {
        const std::string tp = p + "/terms/" + std::to_string(i);
        Constraint::Term t;
        if (!number_field((*ts)[i], tp, "coefficient", t.coefficient, true)) ok = false;
        const Json* vj = object_field((*ts)[i], tp, "variable", true);
        if (!vj || !variable(*vj, tp + "/variable", t.variable)) {
          ok = false;
          continue;
        }
        c.terms.push_back(std::move(t));
      }
    } else {
      ok = false;
    }
    return e;
  }

  bool variable(const Json& vj, const std::string& p, Variable& v) {
    std::string kind;
    if (!string_field(vj, p, "kind", kind, true)) return false;
    v.range = at(p);
    if (kind == "x" || kind == "y") {
      v.kind = Variable::Kind::Coordinate;
      v.coordinate.axis = kind == "x" ? Axis::X : Axis::Y;
      if (!string_field(vj, p, "robot", v.coordinate.robot.name, true)) return false;
      v.coordinate.robot.range = at(p + "/robot");
      return true;
    }
    if (kind == "dist") {
      if (!string_field(vj, p, "robot", v.coordinate.robot.name, true)) return false;
      v.coordinate.robot.range = at(p + "/robot");
      if (vj.contains("point")) {
        v.kind = Variable::Kind::PointDistance;
        return point_value(vj["point"], p + "/point", v.point);
      }
      if (vj.contains("region")) {
        v.kind = Variable::Kind::RegionDistance;
        if (!string_field(vj, p, "region", v.other.name, true)) return false;
        v.other.range = at(p + "/region");
        return true;
      }
      v.kind = Variable::Kind::RobotDistance;
      if (!string_field(vj, p, "other", v.other.name, true)) return false;
      v.other.range = at(p + "/other");
      return true;
    }
    if (kind == "timer") {
      v.kind = Variable::Kind::Timer;
      if (!string_field(vj, p, "controller", v.controller, true)) return false;
      v.range = at(p + "/controller");
      return true;
    }
    schema(p + "/kind",
           "unknown variable kind \"" + kind + "\"; expected \"x\", \"y\", \"dist\" or \"timer\"");
    return false;
  }

  // The formula string is parsed in place when it has no escapes (so its
  // diagnostics point into the JSON file), else from a copy.
  bool formula(const std::string& text, Spec& s, std::vector<ltl::ApOccurrence>& aps) {
    SourceRange r = at("/formula");
    s.formula_text = text;
    std::shared_ptr<const SourceFile> src = file_;
    std::size_t b = r.begin + 1, e = r.end > 0 ? r.end - 1 : 0;
    if (e < b || file_->text().compare(b, e - b, text) != 0) {
      src = std::make_shared<const SourceFile>(file_->name() + ":/formula", text);
      b = 0;
      e = text.size();
    }
    s.formula_range = {src, b, e};
    ltl::ParseOptions po;
    po.max_depth = opt_.max_formula_depth;
    ltl::ParsedFormula pf = ltl::parse_formula(src, b, e, diags_, po);
    if (!pf.ok()) return false;
    s.formula = pf.formula;
    aps = std::move(pf.aps);
    return true;
  }

  // An assumption string, parsed like the formula (in place when it has no
  // escapes); a malformed one is reported and dropped.
  void assumption(const std::string& text, const std::string& ptr, Spec& s) {
    SourceRange r = at(ptr);
    std::shared_ptr<const SourceFile> src = file_;
    std::size_t b = r.begin + 1, e = r.end > 0 ? r.end - 1 : 0;
    if (e < b || file_->text().compare(b, e - b, text) != 0) {
      src = std::make_shared<const SourceFile>(file_->name() + ":" + ptr, text);
      b = 0;
      e = text.size();
    }
    ltl::ParseOptions po;
    po.max_depth = opt_.max_formula_depth;
    ltl::ParsedFormula pf = ltl::parse_formula(src, b, e, diags_, po);
    if (!pf.ok()) return;
    s.assumptions.push_back(
        {pf.formula, text, SourceRange{src, b, e}, std::move(pf.aps), std::move(pf.spans)});
  }

  std::shared_ptr<const SourceFile> file_;
  Diagnostics& diags_;
  const SpecParseOptions& opt_;
  JsonSpans spans_;
};

}  // namespace

std::optional<Spec> spec_from_json(const std::shared_ptr<const SourceFile>& file,
                                   Diagnostics& diags, const SpecParseOptions& opt) {
  if (!file) throw InvalidArgument("spec_from_json: null file");
  Json root;
  try {
    root = Json::parse(file->text());
  } catch (const Json::parse_error& e) {
    std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    std::string msg = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
    auto colon = msg.find(": ");
    if (colon != std::string::npos) msg = msg.substr(colon + 2);
    diags.error(diag::json_syntax,
                {file, std::min(at, file->text().size()), std::min(at + 1, file->text().size())},
                "invalid JSON: " + msg);
    return std::nullopt;
  } catch (const Json::exception& e) {
    // E.g. out_of_range.406 "number overflow parsing '1e999'": locate the number.
    std::string msg = e.what();
    std::size_t at = 0, len = 0;
    auto q1 = msg.find('\'');
    auto q2 = q1 == std::string::npos ? q1 : msg.find('\'', q1 + 1);
    if (q2 != std::string::npos) {
      std::string lit = msg.substr(q1 + 1, q2 - q1 - 1);
      if (auto p = file->text().find(lit); p != std::string::npos && !lit.empty()) {
        at = p;
        len = lit.size();
      }
    }
    auto bracket = msg.find("] ");
    if (bracket != std::string::npos) msg = msg.substr(bracket + 2);
    diags.error(
        msg.find("overflow") != std::string::npos ? diag::non_finite_number : diag::json_syntax,
        {file, at, at + len}, "invalid JSON: " + msg);
    return std::nullopt;
  }
  JsonReader r(file, diags, opt);
  try {
    return r.read(root);
  } catch (const Json::exception& e) {
    // The reader checks every type before converting; this is a safety net.
    diags.error(diag::json_schema, {file, 0, 0}, std::string("malformed spec JSON: ") + e.what());
    return std::nullopt;
  }
}

std::optional<Spec> read_spec(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
                              const SpecParseOptions& opt) {
  if (!file) throw InvalidArgument("read_spec: null file");
  const std::string& name = file->name();
  const std::string& t = file->text();
  std::size_t first = t.find_first_not_of(" \t\r\n");
  bool json = (name.size() >= 5 && name.compare(name.size() - 5, 5, ".json") == 0) ||
              (first != std::string::npos && t[first] == '{');
  return json ? spec_from_json(file, diags, opt) : parse_spec(file, diags, opt);
}

}  // namespace ltlc::spec
