// ltlc.load_spec and ltlc.Spec (docs/python.md, "Specs"): pipeline/source.h's readers and
// the spec's data model; diagnostics become ltlc.SpecError.
#include "python/src/spec.h"

#include "frontend/number_format.h"
#include "frontend/spec_json.h"
#include "frontend/spec_params.h"
#include "pipeline/formation_checks.h"
#include "pipeline/source.h"
#include "python/src/automaton.h"

namespace ltlc::python {

namespace {

struct PyRobot {
  std::string name;
  double radius = 0;
  std::pair<double, double> start, goal;
};

struct PyPredicate {
  std::string name, role;
};

py::array_t<double> points(const std::vector<double>& xy) {
  py::array_t<double> a({static_cast<py::ssize_t>(xy.size() / 2), py::ssize_t{2}});
  std::copy(xy.begin(), xy.end(), a.mutable_data());
  return a;
}

}  // namespace

std::vector<std::string> override_items(const py::dict& overrides) {
  std::vector<std::string> items;
  for (const auto& [k, v] : overrides) {
    const std::string key = py::str(k);
    std::string value;
    if (py::isinstance<py::bool_>(v)) {
      value = v.cast<bool>() ? "true" : "false";
    } else if (py::isinstance<py::int_>(v)) {
      value = std::string(py::str(v));
    } else if (py::isinstance<py::float_>(v)) {
      value = format_number(v.cast<double>());
    } else if (py::isinstance<py::str>(v)) {
      value = v.cast<std::string>();
    } else {
      throw py::type_error("override " + key + ": expected a number or a str, got " +
                           std::string(py::str(py::type::handle_of(v).attr("__name__"))));
    }
    items.push_back(key + "=" + value);
  }
  return items;
}

std::shared_ptr<PySpec> with_overrides(const std::shared_ptr<PySpec>& spec,
                                       const std::vector<std::string>& items) {
  if (items.empty()) return spec;
  Diagnostics diags;
  std::shared_ptr<PySpec> out = locked([&]() -> std::shared_ptr<PySpec> {
    auto copy = make_symbolic<PySpec>(spec->spec);
    if (!spec::apply_overrides(copy->spec, items, diags)) return nullptr;
    return copy;
  });
  if (!out) raise_diagnostics(exceptions().spec_error, diags);
  return out;
}

void bind_spec(py::module_& m) {
  py::class_<PyRobot>(m, "Robot", "A disk robot: name, radius, start (x, y), goal (x, y).")
      .def_readonly("name", &PyRobot::name)
      .def_readonly("radius", &PyRobot::radius)
      .def_readonly("start", &PyRobot::start)
      .def_readonly("goal", &PyRobot::goal)
      .def("__repr__", [](const PyRobot& r) {
        return "<ltlc.Robot " + r.name + " r=" + format_number(r.radius) + " start=(" +
               format_number(r.start.first) + ", " + format_number(r.start.second) + ") goal=(" +
               format_number(r.goal.first) + ", " + format_number(r.goal.second) + ")>";
      });
  py::class_<PyPredicate>(m, "Predicate",
                          "A declared atomic proposition: name and role (observation, "
                          "controller or global).")
      .def_readonly("name", &PyPredicate::name)
      .def_readonly("role", &PyPredicate::role)
      .def("__repr__",
           [](const PyPredicate& p) { return "<ltlc.Predicate " + p.name + ": " + p.role + ">"; });

  py::class_<PySpec, std::shared_ptr<PySpec>>(
      m, "Spec",
      "A checked task spec (docs/spec-language.md): the robots, the workspace, the "
      "predicates with their controllers and observers, the formula and the simulation "
      "settings.")
      .def_property_readonly("name", [](const PySpec& s) { return s.spec.name; })
      .def_property_readonly(
          "source", [](const PySpec& s) { return s.spec.source ? s.spec.source->name() : ""; },
          "The file name (or the name given to a text) the spec was read from.")
      .def_property_readonly(
          "robots",
          [](const PySpec& s) {
            std::vector<PyRobot> out;
            for (const spec::Robot& r : s.spec.robots)
              out.push_back({r.name, r.radius, {r.start.x, r.start.y}, {r.goal.x, r.goal.y}});
            return out;
          })
      .def_property_readonly("predicates",
                             [](const PySpec& s) {
                               std::vector<PyPredicate> out;
                               for (const spec::Predicate& p : s.spec.predicates)
                                 out.push_back({p.name, spec::to_string(p.role)});
                               return out;
                             })
      .def_property_readonly("observations",
                             [](const PySpec& s) { return s.spec.observation_predicates(); })
      .def_property_readonly("controllers",
                             [](const PySpec& s) { return s.spec.controller_predicates(); })
      .def_property_readonly("global_predicate",
                             [](const PySpec& s) { return s.spec.global.predicate; })
      .def_property_readonly(
          "formula",
          [](const PySpec& s) {
            return locked([&] { return make_symbolic<PyFormula>(PyFormula{s.spec.formula}); });
          },
          "The formula as written.")
      .def_property_readonly(
          "task_formula",
          [](const PySpec& s) {
            return locked([&] { return make_symbolic<PyFormula>(PyFormula{s.spec.task}); });
          },
          "G global & formula: what compile translates.")
      .def_property_readonly("formula_text", [](const PySpec& s) { return s.spec.formula_text; })
      .def_property_readonly(
          "workspace",
          [](const PySpec& s) {
            const spec::Workspace& w = s.spec.workspace;
            return py::make_tuple(py::make_tuple(w.center.x, w.center.y), w.radius);
          },
          "((cx, cy), R): the disk workspace.")
      .def_property_readonly(
          "simulation",
          [](const PySpec& s) {
            const spec::SimulationSettings& sim = s.spec.sim;
            py::dict d;
            d["sampling_period"] = sim.sampling_period;
            d["horizon"] = sim.horizon;
            d["rtol"] = sim.rtol;
            d["atol"] = sim.atol;
            d["goal_tolerance"] = sim.goal_tolerance;
            return d;
          },
          "The simulation settings.")
      .def_property_readonly("dimension", [](const PySpec& s) { return s.spec.dimension(); })
      .def_property_readonly(
          "start", [](const PySpec& s) { return points(s.spec.start_state()); },
          "The start positions, shape (m, 2).")
      .def_property_readonly(
          "goal", [](const PySpec& s) { return points(s.spec.goal_state()); },
          "The goal positions, shape (m, 2).")
      .def(
          "to_json",
          [](const PySpec& s) { return locked([&] { return spec::spec_to_json(s.spec); }); },
          "The spec's JSON form (docs/spec-language.md), which load_spec reads back.")
      .def(
          "with_overrides",
          [](const std::shared_ptr<PySpec>& s, const py::kwargs& kw) {
            return with_overrides(s, override_items(kw));
          },
          "A copy with parameters overridden as `ltlc --set` does, e.g. "
          "spec.with_overrides(k1=3, **{'gain.pf1': 4}). Raises SpecError (bad-override).")
      .def("__repr__", [](const PySpec& s) {
        return "<ltlc.Spec " + s.spec.name + ": " + std::to_string(s.spec.robots.size()) +
               " robots, " + std::to_string(s.spec.predicates.size()) + " predicates>";
      });

  m.def(
      "load_spec",
      [](const py::object& source, const std::optional<std::string>& name,
         const std::optional<py::dict>& overrides) {
        std::string path, text;
        bool is_text = false;
        if (py::isinstance<py::str>(source)) {
          text = source.cast<std::string>();
          is_text = text.find('\n') != std::string::npos;
          if (!is_text) path = text;
        } else if (py::hasattr(source, "__fspath__")) {
          path = py::str(py::module_::import("os").attr("fspath")(source));
        } else {
          throw py::type_error("load_spec expects a path or the spec's text");
        }
        Diagnostics diags;
        std::shared_ptr<PySpec> out = locked([&]() -> std::shared_ptr<PySpec> {
          std::optional<spec::Spec> sp =
              is_text ? pipeline::load_spec_text(name.value_or("<spec>"), text, diags)
                      : pipeline::load_spec(path, diags);
          if (!sp) return nullptr;
          // The zero sets of the laws, as `ltlc spec` checks them.
          pipeline::check_formations(*sp, diags);
          if (diags.has_errors()) return nullptr;
          return make_symbolic<PySpec>(std::move(*sp));
        });
        if (!out) raise_diagnostics(exceptions().spec_error, diags);
        if (overrides) out = with_overrides(out, override_items(*overrides));
        return out;
      },
      py::arg("source"), py::kw_only(), py::arg("name") = py::none(),
      py::arg("overrides") = py::none(),
      "Reads and checks a spec: a path (str without a newline, or os.PathLike) to a .ltlc "
      "file or its JSON form, or the spec's text itself (a str with a newline; `name` is "
      "used in diagnostics, default '<spec>'). `overrides` is a mapping applied as `ltlc "
      "--set`. Raises SpecError, whose diagnostics have code, line, column and message.");
}

}  // namespace ltlc::python
