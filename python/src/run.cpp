// ltlc.simulate and ltlc.Run (docs/python.md, "Simulating"): pipeline::simulate_task on
// the compiled task, without the GIL and without the symbolic lock (a Task holds no BDD
// and no formula), interruptible with Ctrl-C through the run's progress callback; the
// trace as NumPy arrays and the artifacts of `ltlc simulate` as text.

#include <cmath>
#include <limits>

#include "pipeline/run_output.h"
#include "pipeline/simulate.h"
#include "python/src/interrupt.h"
#include "python/src/task.h"

namespace ltlc::python {

namespace {

struct PyRun {
  std::shared_ptr<PyTask> task;
  pipeline::SimulationResult result;
  Diagnostics diagnostics;
  std::string explanation;  ///< must refine: why
};

const char* status_name(pipeline::SimulationStatus s) {
  using S = pipeline::SimulationStatus;
  switch (s) {
    case S::Converged:
      return "converged";
    case S::NotConverged:
      return "not-converged";
    case S::MustRefine:
      return "must-refine";
    case S::Failed:
      return "failed";
    case S::Error:
      break;
  }
  return "error";
}

const control::Trace& trace_of(const PyRun& r) {
  static const control::Trace empty;
  return r.result.run ? r.result.run->trace : empty;
}

py::array_t<double> column(const PyRun& r,
                           const std::function<double(const control::TraceSample&)>& f) {
  const control::Trace& tr = trace_of(r);
  py::array_t<double> a(static_cast<py::ssize_t>(tr.samples.size()));
  double* p = a.mutable_data();
  for (const control::TraceSample& s : tr.samples) *p++ = f(s);
  return a;
}

std::vector<double> start_of(const py::object& start, std::size_t robots) {
  const Eigen::VectorXd v = positions_of(start, robots, "start");
  return std::vector<double>(v.data(), v.data() + v.size());
}

// {robot: θ} → one heading per unicycle in robot order, the others the task's.
std::vector<double> headings_of(const py::dict& given, const pipeline::Task& task) {
  std::vector<double> out;
  std::size_t used = 0;
  for (const pipeline::TaskRobot& r : task.robots) {
    const py::str name(r.name);
    if (!given.contains(name)) {
      if (r.unicycle) out.push_back(r.heading);
      continue;
    }
    if (!r.unicycle)
      throw py::value_error("robot '" + r.name + "' has no heading: it is holonomic");
    const double v = given[name].cast<double>();
    if (!std::isfinite(v))
      throw py::value_error("the heading of robot '" + r.name + "' must be finite");
    out.push_back(v);
    ++used;
  }
  if (used != given.size()) {
    for (const auto& [k, v] : given) {
      const std::string n = py::str(k);
      bool found = false;
      for (const pipeline::TaskRobot& r : task.robots) found = found || r.name == n;
      if (!found) throw py::value_error("no robot '" + n + "' in the task (in headings)");
    }
  }
  return out;
}

std::shared_ptr<PyRun> run_task(const std::shared_ptr<PyTask>& task, bool lookahead,
                                std::optional<double> horizon, const py::object& start,
                                const py::object& progress,
                                const std::optional<py::dict>& headings = std::nullopt) {
  auto out = std::make_shared<PyRun>();
  out->task = task;
  if (!task->task) {
    out->result.status = pipeline::SimulationStatus::MustRefine;
    out->explanation = task->holder->compiled.explanation;
    out->result.summary_text = "the specification must be refined:\n" + out->explanation;
    return out;
  }
  pipeline::RunOptions ropt;
  ropt.lookahead = lookahead;
  ropt.horizon = horizon;
  if (!start.is_none()) ropt.start = start_of(start, task->task->robots.size());
  if (headings) ropt.headings = headings_of(*headings, *task->task);
  if (horizon && !(*horizon > 0)) throw py::value_error("horizon must be positive");
  // Ctrl-C and the progress callback, at most every 50 ms (SignalPoll).
  SignalPoll poll;
  const bool has_progress = !progress.is_none();
  ropt.progress = [&](double t, double h) {
    if (!poll.due()) return;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw Cancelled{};
    if (has_progress) {
      try {
        progress(t, h);
      } catch (py::error_already_set& e) {
        e.restore();
        throw Cancelled{};
      }
    }
  };
  const pipeline::Task& t = *task->task;
  try {
    py::gil_scoped_release release;
    out->result = pipeline::simulate_task(t, ropt, out->diagnostics);
  } catch (const Cancelled&) {
    throw py::error_already_set();
  }
  if (out->result.status == pipeline::SimulationStatus::Error)
    raise_diagnostics(exceptions().error, out->diagnostics);
  return out;
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<PyRun, std::shared_ptr<PyRun>>(
      m, "Run",
      "One closed-loop run (paper Fig. 2): the trace as NumPy arrays (one row per sampling "
      "instant), summary.json as a dict and the artifacts of `ltlc simulate`.")
      .def_property_readonly(
          "status", [](const PyRun& r) { return status_name(r.result.status); },
          "'converged', 'not-converged', 'failed' (collision, infeasible, NaN, Δ blocked: "
          "see diagnostics) or 'must-refine' (nothing was simulated: see explanation).")
      .def_property_readonly(
          "ok",
          [](const PyRun& r) { return r.result.status == pipeline::SimulationStatus::Converged; })
      .def_property_readonly("task", [](const PyRun& r) { return r.task; })
      .def_property_readonly("explanation", [](const PyRun& r) { return r.explanation; })
      .def_property_readonly("diagnostics",
                             [](const PyRun& r) { return diagnostic_list(r.diagnostics); })
      .def_property_readonly(
          "summary",
          [](const PyRun& r) -> py::object {
            if (r.result.summary_json.empty()) return py::none();
            return json_loads(r.result.summary_json);
          },
          "summary.json (schema ltlc-summary/1) as a dict; None when nothing was simulated.")
      .def_property_readonly("summary_json", [](const PyRun& r) { return r.result.summary_json; })
      .def_property_readonly(
          "summary_text", [](const PyRun& r) { return r.result.summary_text; },
          "What `ltlc simulate` prints.")
      .def_property_readonly(
          "t", [](const PyRun& r) { return column(r, [](const auto& s) { return s.t; }); },
          "Sample times t_k = k·T_s, shape (n,).")
      .def_property_readonly(
          "positions",
          [](const PyRun& r) {
            const control::Trace& tr = trace_of(r);
            const std::size_t robots = r.task->task ? r.task->task->robots.size() : 0;
            py::array_t<double> a({static_cast<py::ssize_t>(tr.samples.size()),
                                   static_cast<py::ssize_t>(robots), py::ssize_t{2}});
            double* p = a.mutable_data();
            for (const control::TraceSample& s : tr.samples)
              for (std::size_t i = 0; i < 2 * robots; ++i) *p++ = s.x[static_cast<Eigen::Index>(i)];
            return a;
          },
          "Robot centres, shape (n, m, 2), robots in spec order.")
      .def_property_readonly(
          "headings",
          [](const PyRun& r) {
            // The headings follow the robot coordinates and the timers in the state, one
            // per unicycle (control/simulate.h); a holonomic robot has none: NaN.
            const control::Trace& tr = trace_of(r);
            const std::size_t robots = r.task->task ? r.task->task->robots.size() : 0;
            std::size_t unicycles = 0;
            for (std::size_t i = 0; i < robots; ++i) unicycles += r.task->task->robots[i].unicycle;
            py::array_t<double> a(
                {static_cast<py::ssize_t>(tr.samples.size()), static_cast<py::ssize_t>(robots)});
            double* p = a.mutable_data();
            for (const control::TraceSample& s : tr.samples) {
              auto h = static_cast<Eigen::Index>(s.x.size()) - static_cast<Eigen::Index>(unicycles);
              for (std::size_t i = 0; i < robots; ++i)
                *p++ = r.task->task->robots[i].unicycle ? s.x[h++]
                                                        : std::numeric_limits<double>::quiet_NaN();
            }
            return a;
          },
          "Robot headings θ in radians, shape (n, m), robots in spec order; NaN for a "
          "holonomic robot (it has none). With positions, the whole state of a unicycle.")
      .def_property_readonly(
          "timers",
          [](const PyRun& r) {
            const control::Trace& tr = trace_of(r);
            const std::size_t dim = r.task->task ? r.task->task->dimension() : 0;
            const std::size_t k = r.task->task ? r.task->task->law.timer_names.size() : 0;
            py::array_t<double> a(
                {static_cast<py::ssize_t>(tr.samples.size()), static_cast<py::ssize_t>(k)});
            double* p = a.mutable_data();
            for (const control::TraceSample& s : tr.samples)
              for (std::size_t i = 0; i < k; ++i)
                *p++ = dim + i < static_cast<std::size_t>(s.x.size())
                           ? s.x[static_cast<Eigen::Index>(dim + i)]
                           : 0.0;
            return a;
          },
          "The virtual timers (timer_names), shape (n, T).")
      .def_property_readonly("timer_names",
                             [](const PyRun& r) {
                               return r.task->task ? r.task->task->law.timer_names
                                                   : std::vector<std::string>{};
                             })
      .def_property_readonly("robots",
                             [](const PyRun& r) {
                               std::vector<std::string> n;
                               if (r.task->task)
                                 for (const auto& x : r.task->task->robots) n.push_back(x.name);
                               return n;
                             })
      .def_property_readonly(
          "state",
          [](const PyRun& r) {
            const control::Trace& tr = trace_of(r);
            py::array_t<std::int32_t> a(static_cast<py::ssize_t>(tr.samples.size()));
            std::int32_t* p = a.mutable_data();
            for (const control::TraceSample& s : tr.samples) *p++ = s.state;
            return a;
          },
          "The automaton state id in which each sample's letter is read (state_names), "
          "shape (n,).")
      .def_property_readonly("state_names",
                             [](const PyRun& r) {
                               return r.task->task ? r.task->task->delta.state_names
                                                   : std::vector<std::string>{};
                             })
      .def_property_readonly(
          "predicates",
          [](const PyRun& r) {
            py::dict d;
            if (!r.task->task || !r.result.run) return d;
            const pipeline::Task& t = *r.task->task;
            const std::vector<std::uint8_t> v = pipeline::trace_predicates(t, *r.result.run);
            const std::size_t n = r.result.run->trace.samples.size(), c = t.columns.size();
            for (std::size_t k = 0; k < c; ++k) {
              py::array_t<bool> a(static_cast<py::ssize_t>(n));
              bool* p = a.mutable_data();
              for (std::size_t i = 0; i < n; ++i) p[i] = v[i * c + k] != 0;
              d[py::str(t.columns[k].name)] = a;
            }
            return d;
          },
          "One Boolean column per spec predicate (trace.csv's), name → shape (n,).")
      .def_property_readonly(
          "phi", [](const PyRun& r) { return column(r, [](const auto& s) { return s.phi; }); },
          "The navigation function φ at each sample.")
      .def_property_readonly(
          "beta", [](const PyRun& r) { return column(r, [](const auto& s) { return s.beta; }); },
          "The blending weight β of eq. (5).")
      .def_property_readonly(
          "u_norm",
          [](const PyRun& r) { return column(r, [](const auto& s) { return s.u_norm; }); },
          "‖u‖ at each sample.")
      .def_property_readonly(
          "transitions",
          [](const PyRun& r) {
            py::list out;
            if (!r.result.run) return out;
            const auto& names = r.task->task->delta.state_names;
            for (const pipeline::Transition& x : r.result.run->transitions) {
              py::dict d;
              d["sample"] = x.sample;
              d["t"] = x.t;
              d["from"] = names[x.from];
              d["to"] = names[x.to];
              out.append(d);
            }
            return out;
          },
          "The automaton's state changes: sample, t, from, to.")
      .def(
          "trace_csv",
          [](const PyRun& r) {
            auto f = r.result.files.find("trace.csv");
            return f == r.result.files.end() ? std::string() : f->second;
          },
          "trace.csv, byte for byte what `ltlc simulate` writes (docs/control.md).")
      .def(
          "figure_svg",
          [](const PyRun& r) {
            auto f = r.result.files.find("figure.svg");
            return f == r.result.files.end() ? std::string() : f->second;
          },
          "figure.svg: snapshots of the run like the paper's Fig. 4.")
      .def(
          "animation_html",
          [](const PyRun& r) {
            auto f = r.result.files.find("animation.html");
            return f == r.result.files.end() ? std::string() : f->second;
          },
          "animation.html: a self-contained page that plays the run.")
      .def(
          "files",
          [](const PyRun& r) {
            py::dict d;
            for (const auto& [name, text] : r.result.files) d[py::str(name)] = text;
            return d;
          },
          "The four files of `ltlc simulate`, name → text.")
      .def("__repr__", [](const PyRun& r) {
        return "<ltlc.Run " + std::string(status_name(r.result.status)) + ", " +
               std::to_string(trace_of(r).samples.size()) + " samples>";
      });

  m.def(
      "simulate",
      [](const py::object& what, const std::string& mode, const std::string& policy, bool lookahead,
         std::optional<double> horizon, const py::object& start,
         const std::optional<py::dict>& overrides, const py::object& progress,
         const std::optional<py::dict>& headings, const py::kwargs& kw) {
        std::shared_ptr<PyTask> task;
        std::vector<std::string> items;
        if (overrides) items = override_items(*overrides);
        for (const std::string& s : override_items(kw)) items.push_back(s);
        if (py::isinstance<PyTask>(what)) {
          if (!items.empty())
            throw py::value_error(
                "parameter overrides need a spec (they change the task): pass the spec, or "
                "compile spec.with_overrides(...)");
          task = what.cast<std::shared_ptr<PyTask>>();
        } else if (py::isinstance<PySpec>(what)) {
          // As `ltlc simulate`: no formation checks.
          task = compile_spec(with_overrides(what.cast<std::shared_ptr<PySpec>>(), items),
                              compile_options(mode, policy, false));
        } else {
          throw py::type_error("simulate expects an ltlc.Spec or an ltlc.Task");
        }
        return run_task(task, lookahead, horizon, start, progress, headings);
      },
      py::arg("spec"), py::kw_only(), py::arg("mode") = "game", py::arg("policy") = "auto",
      py::arg("lookahead") = true, py::arg("horizon") = py::none(), py::arg("start") = py::none(),
      py::arg("overrides") = py::none(), py::arg("progress") = py::none(),
      py::arg("headings") = py::none(),
      "Simulates the closed loop of a spec (compiled first, as `ltlc simulate`) or of a "
      "compiled task. Keyword arguments not listed are parameter overrides as `--set` "
      "(k1=3); names with a dot go in `overrides` ({'gain.pf1': 4}). horizon and start "
      "(shape (m, 2) or (2m,)) change this run only, and so does headings ({'R1': 0.5}: "
      "start headings of unicycle robots, radians; the others keep the spec's). progress(t, "
      "horizon) is called at most "
      "every 50 ms. Releases the GIL; Ctrl-C raises KeyboardInterrupt. A task that must be "
      "refined gives a Run with status 'must-refine'.");
}

}  // namespace ltlc::python
