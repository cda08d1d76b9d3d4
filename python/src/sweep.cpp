// ltlc.sweep and ltlc.SweepResult (docs/python.md, "Campaigns"): pipeline::run_sweep on a
// compiled task, without the GIL (a Task holds no BDD and no formula), on threads of this
// process, interruptible with Ctrl-C between samples; the summary as a dict and the runs
// as NumPy columns, the same numbers as `ltlc sweep`'s runs.jsonl and summary.json.
#include <cmath>
#include <limits>
#include <thread>

#include "frontend/diagnostic_codes.h"
#include "frontend/number_format.h"
#include "pipeline/sweep.h"
#include "pipeline/sweep_output.h"
#include "python/src/interrupt.h"
#include "python/src/task.h"

namespace ltlc::python {

namespace {

struct PySweep {
  std::shared_ptr<PyTask> task;
  std::shared_ptr<PySpec> spec;  ///< the base spec with the campaign's overrides
  std::unique_ptr<pipeline::Sweep> sweep;
  std::vector<pipeline::SampleResult> results;
};

std::vector<std::string> vary_items(const py::object& vary) {
  std::vector<std::string> out;
  if (vary.is_none()) return out;
  if (py::isinstance<py::str>(vary))
    throw py::type_error("vary must be a list or a dict, not a str");
  if (py::isinstance<py::dict>(vary)) {
    // {"k1": (1.5, 3)} uniform, {"k1": "N(2,0.2)"} or "1.5..3" as on the command line.
    for (const auto& [k, v] : vary.cast<py::dict>()) {
      const std::string name = py::str(k);
      if (py::isinstance<py::str>(v)) {
        out.push_back(name + "=" + v.cast<std::string>());
      } else {
        const auto range = v.cast<std::pair<double, double>>();
        out.push_back(name + "=" + format_number(range.first) + ".." + format_number(range.second));
      }
    }
    return out;
  }
  for (const py::handle& v : vary) out.push_back(py::str(v));
  return out;
}

template <class T, class F>
py::array_t<T> column(const PySweep& s, F f) {
  py::array_t<T> a(static_cast<py::ssize_t>(s.results.size()));
  T* p = a.mutable_data();
  for (const pipeline::SampleResult& r : s.results) *p++ = f(r);
  return a;
}

double or_nan(double v) { return std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN(); }

py::dict runs_of(const PySweep& s) {
  using R = pipeline::SampleResult;
  py::dict d;
  d["sample"] = column<std::uint64_t>(s, [](const R& r) { return r.inputs.index; });
  py::list outcome;
  for (const R& r : s.results) outcome.append(pipeline::to_string(r.outcome));
  d["outcome"] = py::array(outcome);
  const std::size_t m = s.sweep->spec->robots.size();
  py::array_t<double> start(
      {static_cast<py::ssize_t>(s.results.size()), static_cast<py::ssize_t>(m), py::ssize_t{2}});
  double* p = start.mutable_data();
  for (const R& r : s.results)
    for (std::size_t k = 0; k < 2 * m; ++k)
      *p++ = k < r.inputs.start.size() ? r.inputs.start[k] : 0;
  d["start"] = start;
  // One column per robot, NaN for a holonomic robot (it has no heading).
  py::array_t<double> heading(
      {static_cast<py::ssize_t>(s.results.size()), static_cast<py::ssize_t>(m)});
  p = heading.mutable_data();
  for (const R& r : s.results) {
    std::size_t u = 0;
    for (const spec::Robot& rb : s.sweep->spec->robots) {
      *p++ = rb.is_unicycle() && u < r.inputs.headings.size()
                 ? r.inputs.headings[u++]
                 : std::numeric_limits<double>::quiet_NaN();
    }
  }
  d["heading"] = heading;
  for (std::size_t q = 0; q < s.sweep->options.vary.size(); ++q) {
    d[py::str(s.sweep->options.vary[q].name)] = column<double>(s, [q](const R& r) {
      return q < r.inputs.parameters.size() ? r.inputs.parameters[q].second
                                            : std::numeric_limits<double>::quiet_NaN();
    });
  }
  d["start_rejections"] =
      column<std::uint32_t>(s, [](const R& r) { return r.inputs.start_rejections; });
  d["time_to_converge"] = column<double>(s, [](const R& r) {
    return r.time_to_converge >= 0 ? r.time_to_converge : std::numeric_limits<double>::quiet_NaN();
  });
  d["end_time"] = column<double>(s, [](const R& r) { return r.end_time; });
  d["min_clearance"] = column<double>(s, [](const R& r) { return or_nan(r.min_clearance); });
  d["min_wall_clearance"] =
      column<double>(s, [](const R& r) { return or_nan(r.min_wall_clearance); });
  d["min_obstacle_clearance"] =
      column<double>(s, [](const R& r) { return or_nan(r.min_obstacle_clearance); });
  d["controller_switches"] =
      column<std::uint32_t>(s, [](const R& r) { return r.controller_switches; });
  d["transitions"] = column<std::uint32_t>(s, [](const R& r) { return r.transitions; });
  d["rhs_evaluations"] = column<std::uint64_t>(s, [](const R& r) { return r.rhs_evaluations; });
  return d;
}

pipeline::StartSampling::Mode start_mode(const std::string& s) {
  if (s == "free") return pipeline::StartSampling::Mode::Free;
  if (s == "box") return pipeline::StartSampling::Mode::Box;
  if (s == "spec") return pipeline::StartSampling::Mode::Spec;
  throw py::value_error("starts must be 'free', 'box' or 'spec', not '" + s + "'");
}

}  // namespace

void bind_sweep(py::module_& m) {
  py::class_<PySweep, std::shared_ptr<PySweep>>(
      m, "SweepResult",
      "A campaign of `ltlc sweep` (docs/sweep.md): summary.json as a dict, the runs as NumPy "
      "columns (one entry per sample, in index order), runs.jsonl and the sample spec files.")
      .def_property_readonly(
          "summary",
          [](const PySweep& s) {
            return json_loads(pipeline::sweep_summary_json(*s.sweep, s.results));
          },
          "summary.json (ltlc-sweep-summary/1) as a dict: outcomes, success rate with its "
          "Wilson 95 % interval, quantiles, worst samples, failures.")
      .def_property_readonly(
          "runs", [](const PySweep& s) { return runs_of(s); },
          "The runs as NumPy columns: sample, outcome (str), start (N, m, 2), heading (N, m; "
          "radians, NaN for a holonomic robot), one column per "
          "varied parameter, start_rejections, time_to_converge (NaN: did not converge), "
          "end_time, min_clearance (NaN: none), min_wall_clearance, min_obstacle_clearance "
          "(NaN: no obstacles), controller_switches, "
          "transitions, rhs_evaluations.")
      .def_property_readonly(
          "failures",
          [](const PySweep& s) {
            std::vector<std::uint64_t> f;
            for (const auto& r : s.results)
              if (pipeline::is_failure(r)) f.push_back(r.inputs.index);
            return f;
          },
          "The indices of the samples that did not converge.")
      .def(
          "runs_jsonl",
          [](const PySweep& s) { return pipeline::runs_jsonl(*s.sweep->spec, s.results); },
          "runs.jsonl, byte for byte what `ltlc sweep` writes.")
      .def(
          "summary_json",
          [](const PySweep& s) { return pipeline::sweep_summary_json(*s.sweep, s.results); },
          "summary.json, byte for byte what `ltlc sweep` writes.")
      .def(
          "summary_text",
          [](const PySweep& s) { return pipeline::sweep_summary_text(*s.sweep, s.results); },
          "What `ltlc sweep` prints.")
      .def(
          "sample_spec",
          [](const PySweep& s, std::uint64_t i) {
            if (i >= s.results.size()) throw py::index_error("no sample " + std::to_string(i));
            std::string name;
            return pipeline::sample_spec_file(*s.sweep, s.results[i].inputs, name);
          },
          py::arg("sample"),
          "The spec file of one sample (failures/sample_<i>.ltlc of `ltlc sweep`): `ltlc run` "
          "on it, or ltlc.simulate(ltlc.load_spec(text)), reproduces that run.")
      .def("__len__", [](const PySweep& s) { return s.results.size(); })
      .def("__repr__", [](const PySweep& s) {
        std::size_t ok = 0;
        for (const auto& r : s.results) ok += !pipeline::is_failure(r);
        return "<ltlc.SweepResult " + std::to_string(ok) + " / " +
               std::to_string(s.results.size()) + " converged>";
      });

  m.def(
      "sweep",
      [](const std::shared_ptr<PySpec>& spec, std::uint64_t samples, std::uint64_t seed,
         const py::object& vary, const std::string& starts, const py::object& start_box,
         double min_separation, std::uint32_t start_tries, const std::string& headings,
         const py::object& heading_range, unsigned jobs, const std::string& mode,
         const std::string& policy, bool lookahead, const std::optional<py::dict>& overrides,
         const py::kwargs& kw) {
        std::vector<std::string> items;
        if (overrides) items = override_items(*overrides);
        for (const std::string& s : override_items(kw)) items.push_back(s);
        auto out = std::make_shared<PySweep>();
        out->spec = with_overrides(spec, items);
        pipeline::SweepOptions so;
        so.samples = samples;
        so.seed = seed;
        so.base_overrides = items;
        so.lookahead = lookahead;
        so.starts.mode = start_mode(starts);
        if (!start_box.is_none()) {
          const auto b = start_box.cast<std::vector<double>>();
          if (b.size() != 4) throw py::value_error("start_box must be (x0, x1, y0, y1)");
          so.starts.mode = pipeline::StartSampling::Mode::Box;
          so.starts.x0 = b[0];
          so.starts.x1 = b[1];
          so.starts.y0 = b[2];
          so.starts.y1 = b[3];
        } else if (so.starts.mode == pipeline::StartSampling::Mode::Box) {
          throw py::value_error("starts='box' needs start_box=(x0, x1, y0, y1)");
        }
        if (headings == "free") {
          so.headings.mode = pipeline::HeadingSampling::Mode::Free;
        } else if (headings == "spec") {
          so.headings.mode = pipeline::HeadingSampling::Mode::Spec;
        } else if (headings == "range") {
          so.headings.mode = pipeline::HeadingSampling::Mode::Range;
        } else {
          throw py::value_error("headings must be 'free', 'range' or 'spec', not '" + headings +
                                "'");
        }
        if (!heading_range.is_none()) {
          const auto b = heading_range.cast<std::vector<double>>();
          if (b.size() != 2) throw py::value_error("heading_range must be (lo, hi)");
          so.headings.mode = pipeline::HeadingSampling::Mode::Range;
          so.headings.lo = b[0];
          so.headings.hi = b[1];
        } else if (so.headings.mode == pipeline::HeadingSampling::Mode::Range) {
          throw py::value_error("headings='range' needs heading_range=(lo, hi)");
        }
        so.starts.min_separation = min_separation;
        so.starts.max_tries = start_tries;
        Diagnostics diags;
        for (const std::string& v : vary_items(vary)) {
          std::string err;
          if (auto p = pipeline::parse_varied_parameter(v, err)) {
            so.vary.push_back(*p);
          } else {
            diags.error(diag::sweep_bad_option, {}, err);
          }
        }
        // As `ltlc sweep`: no formation checks; the option errors are reported together
        // with those prepare_sweep finds.
        out->task = compile_spec(out->spec, compile_options(mode, policy, false));
        if (!out->task->task) {
          throw py::value_error("the specification must be refined:\n" +
                                out->task->holder->compiled.explanation);
        }
        std::optional<pipeline::Sweep> sw =
            pipeline::prepare_sweep(out->spec->spec, *out->task->task, so, diags);
        if (!sw || diags.has_errors()) raise_diagnostics(exceptions().error, diags);
        out->sweep = std::make_unique<pipeline::Sweep>(std::move(*sw));
        pipeline::SweepRunOptions ro;
        ro.jobs = jobs ? jobs : std::max(1u, std::thread::hardware_concurrency());
        ro.isolation = pipeline::SweepIsolation::Threads;
        SignalPoll poll;  // Ctrl-C, asked on this thread
        ro.cancelled = [&poll] { return poll(); };
        try {
          py::gil_scoped_release release;
          out->results = pipeline::run_sweep(*out->sweep, ro);
        } catch (const Cancelled&) {
          throw py::error_already_set();
        }
        return out;
      },
      py::arg("spec"), py::kw_only(), py::arg("samples"), py::arg("seed") = 0,
      py::arg("vary") = py::none(), py::arg("starts") = "free", py::arg("start_box") = py::none(),
      py::arg("min_separation") = 0.0, py::arg("start_tries") = 1000, py::arg("headings") = "free",
      py::arg("heading_range") = py::none(), py::arg("jobs") = 0, py::arg("mode") = "game",
      py::arg("policy") = "auto", py::arg("lookahead") = true, py::arg("overrides") = py::none(),
      "A Monte Carlo campaign as `ltlc sweep` (docs/sweep.md): compiles the spec once and "
      "simulates `samples` sampled starts/headings/parameters/noise seeds on `jobs` threads (0: "
      "all "
      "cores); sample i depends only on (seed, i). vary: ['k1=1.5..3', 'eps3=N(0.5,0.1)'] or "
      "{'k1': (1.5, 3), 'eps3': 'N(0.5,0.1)'}. Keyword arguments not listed are parameter "
      "overrides as `--set` (horizon=10, observation_noise=0.01); names with a dot go in "
      "`overrides`. Releases the GIL; Ctrl-C raises KeyboardInterrupt. Bad options raise "
      "ltlc.Error with the diagnostics of the command line.");
}

}  // namespace ltlc::python
