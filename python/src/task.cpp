// ltlc.compile and ltlc.Task (docs/python.md, "Compiling"): pipeline::compile and its
// report (the five artifacts of `ltlc compile`), Δ stepped with the runtime over the
// task's tables, as the simulator and the generated code step it.
#include "python/src/task.h"

#include "python/src/automaton.h"
#include "python/src/interrupt.h"
#include "synthesis/delta_table.h"

namespace ltlc::python {

pipeline::CompileOptions compile_options(const std::string& mode, const std::string& policy,
                                         bool formation_checks) {
  pipeline::CompileOptions o;
  if (mode == "paper")
    o.mode = synthesis::Mode::Paper;
  else if (mode == "game")
    o.mode = synthesis::Mode::Game;
  else
    throw py::value_error("mode must be 'paper' or 'game', not '" + mode + "'");
  if (policy == "auto")
    o.policy.reset();  // synthesis::default_policy, as the command line's --policy auto
  else if (policy == "fewest-first")
    o.policy = synthesis::Policy::FewestFirst;
  else if (policy == "sticky")
    o.policy = synthesis::Policy::Sticky;
  else
    throw py::value_error("policy must be 'auto', 'fewest-first' or 'sticky', not '" + policy +
                          "'");
  o.formation_checks = formation_checks;
  return o;
}

std::shared_ptr<PyTask> compile_spec(const std::shared_ptr<PySpec>& spec,
                                     const pipeline::CompileOptions& options) {
  Diagnostics diags;
  auto out = std::make_shared<PyTask>();
  out->spec = spec;
  out->options = options;
  const bool ok = interruptible([&] {
    return locked_without_gil([&] {
      auto holder = make_symbolic<CompiledHolder>();
      holder->compiled = pipeline::compile(spec->spec, options, diags);
      if (holder->compiled.status == synthesis::PipelineStatus::Error ||
          !holder->compiled.synthesis)
        return false;
      holder->report = pipeline::compile_report(spec->spec, holder->compiled);
      if (holder->compiled.task)
        out->task = std::make_shared<const pipeline::Task>(*holder->compiled.task);
      out->warnings = holder->compiled.warnings;
      out->holder = std::move(holder);
      return true;
    });
  });
  if (!ok) raise_diagnostics(exceptions().error, diags);
  return out;
}

runtime::Bits bits_of(const py::handle& v, const std::vector<std::string>& names,
                      const char* what) {
  auto index = [&](const std::string& n) -> std::size_t {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return i;
    std::string all;
    for (const std::string& s : names) all += (all.empty() ? "" : ", ") + s;
    throw py::value_error(std::string("unknown ") + what + " '" + n + "' (the " + what +
                          "s are: " + (all.empty() ? "none" : all) + ")");
  };
  if (py::isinstance<py::bool_>(v))
    throw py::type_error(std::string(what) + "s: expected an int, a mapping or names, not a bool");
  if (py::isinstance<py::int_>(v)) {
    // A vector as an int (common.h's caster): bit i is names[i].
    const auto out_of_range = [&] {
      return py::value_error(std::string(what) + " bits " + py::str(v).cast<std::string>() +
                             " out of range: " + std::to_string(names.size()) + " " + what + "s");
    };
    runtime::Bits b = 0;
    try {
      b = v.cast<runtime::Bits>();
    } catch (const py::cast_error&) {
      throw out_of_range();
    }
    if (names.size() < runtime::kMaxBits && (b >> names.size()) != 0u) throw out_of_range();
    return b;
  }
  runtime::Bits bits = 0;
  if (py::isinstance<py::dict>(v) || py::hasattr(v, "items")) {
    for (const auto& item : v.attr("items")()) {
      const auto kv = item.cast<py::tuple>();
      const std::size_t i = index(py::str(kv[0]));
      if (py::bool_(kv[1])) bits |= runtime::Bits{1} << i;
    }
    return bits;
  }
  if (py::isinstance<py::str>(v))
    throw py::type_error(std::string(what) +
                         "s: expected an int, a mapping or a list of names, "
                         "not a str");
  for (const auto& item : py::iter(v)) bits |= runtime::Bits{1} << index(py::str(item));
  return bits;
}

std::vector<std::string> names_of(runtime::Bits bits, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < names.size(); ++i)
    if ((bits >> i) & 1u) out.push_back(names[i]);
  return out;
}

PyStep step_of(const pipeline::DeltaData& d, const runtime::StepResult& r) {
  PyStep s;
  s.next_id = r.next;
  s.next = r.next < d.state_names.size() ? d.state_names[r.next] : std::to_string(r.next);
  s.controllers = r.controllers;
  s.free = r.free;
  s.edge = r.edge;
  s.status = synthesis::to_string(static_cast<synthesis::StepStatus>(r.status));
  s.active = names_of(r.controllers, d.controller_names);
  return s;
}

namespace {

const pipeline::Task& realizable(const PyTask& t) {
  if (!t.task)
    throw py::value_error("the task is not realizable (the specification must be refined): " +
                          t.holder->compiled.explanation);
  return *t.task;
}

std::uint32_t state_of(const pipeline::DeltaData& d, const py::handle& s) {
  if (py::isinstance<py::str>(s)) {
    const std::string n = s.cast<std::string>();
    if (auto id = d.state_id(n)) return *id;
    std::string all;
    for (const std::string& x : d.state_names) all += (all.empty() ? "" : ", ") + x;
    throw py::value_error("unknown state '" + n + "' (the states are: " + all + ")");
  }
  return s.cast<std::uint32_t>();  // an out-of-range id is Δ's InvalidState, as in C++
}

}  // namespace

void bind_task(py::module_& m) {
  py::class_<PyStep>(m, "StepResult",
                     "One Δ step: next (state name) and next_id, controllers (the bit vector "
                     "to apply) and active (their names), free (bits the label leaves free), "
                     "edge (of the pruned automaton) and status ('ok', "
                     "'no-activatable-label', 'invalid-state').")
      .def_readonly("next", &PyStep::next)
      .def_readonly("next_id", &PyStep::next_id)
      .def_readonly("controllers", &PyStep::controllers)
      .def_readonly("active", &PyStep::active)
      .def_readonly("free", &PyStep::free)
      .def_readonly("edge", &PyStep::edge)
      .def_readonly("status", &PyStep::status)
      .def_property_readonly("ok", [](const PyStep& s) { return s.status == "ok"; })
      .def("__repr__", [](const PyStep& s) {
        std::string a;
        for (const std::string& n : s.active) a += (a.empty() ? "" : ", ") + n;
        return "<ltlc.StepResult " + s.status + ": next " + s.next + ", active {" + a + "}>";
      });

  py::class_<PyTask, std::shared_ptr<PyTask>>(
      m, "Task",
      "A compiled task (ltlc.compile): the automaton, the largest non-blocking "
      "sub-automaton and the driving function Δ, or, when the specification must be "
      "refined, the explanation.")
      .def_property_readonly("spec", [](const PyTask& t) { return t.spec; })
      .def_property_readonly("realizable",
                             [](const PyTask& t) { return t.holder->compiled.realizable; })
      .def_property_readonly(
          "status",
          [](const PyTask& t) {
            return t.holder->compiled.realizable ? "realizable" : "must-refine";
          },
          "'realizable' or 'must-refine' (as delta.json's status).")
      .def_property_readonly(
          "explanation",
          [](const PyTask& t) -> std::string {
            if (t.holder->compiled.realizable) return "";
            return t.holder->compiled.explanation.empty() ? t.holder->report.text
                                                          : t.holder->compiled.explanation;
          },
          "Why the specification must be refined (empty when realizable).")
      .def_property_readonly(
          "summary", [](const PyTask& t) { return t.holder->report.text; },
          "What `ltlc compile` prints.")
      .def_property_readonly(
          "report", [](const PyTask& t) { return json_loads(t.holder->report.json); },
          "The summary as `ltlc compile --json` prints it, as Python data.")
      .def_property_readonly("warnings",
                             [](const PyTask& t) { return diagnostic_list(t.warnings); })
      .def(
          "files",
          [](const PyTask& t) {
            py::dict d;
            for (const auto& [name, text] : t.holder->report.files) d[py::str(name)] = text;
            return d;
          },
          "The five files of `ltlc compile`, name → text: automaton.hoa, nonblocking.hoa, "
          "automaton.dot, delta.json, delta.md.")
      .def(
          "to_json",
          [](const PyTask& t) {
            for (const auto& [name, text] : t.holder->report.files)
              if (name == "delta.json") return text;
            return std::string();
          },
          "delta.json (schema ltlc-delta/2), byte for byte what `ltlc compile` writes.")
      .def_property_readonly(
          "delta",
          [](const PyTask& t) {
            for (const auto& [name, text] : t.holder->report.files)
              if (name == "delta.json") return json_loads(text);
            return py::object(py::none());
          },
          "Δ as Python data: delta.json parsed (states with their entries per observation "
          "valuation, the chosen controller vectors, the propositions and their roles).")
      .def_property_readonly(
          "automaton",
          [](const PyTask& t) {
            return locked([&] {
              const synthesis::CompiledTask& c = *t.holder->compiled.synthesis;
              return wrap_automaton(c.input, c.input.name, "compile");
            });
          },
          "The task formula's automaton (states named A, B, ... as in the paper's Fig. 3).")
      .def_property_readonly(
          "nonblocking",
          [](const PyTask& t) {
            return locked([&] {
              const synthesis::CompiledTask& c = *t.holder->compiled.synthesis;
              return wrap_automaton(c.nb.automaton, c.input.name, "non-blocking");
            });
          },
          "The largest non-blocking sub-automaton (paper Sec. III).")
      .def_property_readonly(
          "states", [](const PyTask& t) { return t.holder->compiled.synthesis->table.state_names; })
      .def_property_readonly(
          "observations",
          [](const PyTask& t) {
            return t.holder->compiled.synthesis->nb.signature.observation_names;
          },
          "Observation names in bit order (bit i of an observation vector).")
      .def_property_readonly(
          "controllers",
          [](const PyTask& t) {
            return t.holder->compiled.synthesis->nb.signature.controller_names;
          },
          "Controller names in bit order (bit i of a controller vector).")
      .def_property_readonly(
          "initial_observations",
          [](const PyTask& t) { return t.holder->compiled.initial_observations; },
          "O_0: the observation bits at the spec's start (timers at 0).")
      .def_property_readonly(
          "initial_state",
          [](const PyTask& t) -> py::object {
            const synthesis::DeltaTable& tab = t.holder->compiled.synthesis->table;
            if (!tab.initial) return py::none();
            return py::str(tab.state_names[*tab.initial]);
          },
          "The state chosen from S_{0,f} under O_0, or None.")
      .def_property_readonly("initial_state_id",
                             [](const PyTask& t) -> py::object {
                               const synthesis::DeltaTable& tab =
                                   t.holder->compiled.synthesis->table;
                               if (!tab.initial) return py::none();
                               return py::int_(*tab.initial);
                             })
      .def(
          "step",
          [](const PyTask& t, const py::object& state, const py::object& obs,
             const py::object& current) {
            const pipeline::DeltaData& d = realizable(t).delta;
            const std::uint32_t s = state_of(d, state);
            const runtime::Bits o = bits_of(obs, d.observation_names, "observation");
            const runtime::Bits c = bits_of(current, d.controller_names, "controller");
            return step_of(d, runtime::step(d.tables(), s, o, c));
          },
          py::arg("state"), py::arg("observations"), py::arg("current") = 0,
          "Δ(state, observations) with the controller vector `current` applied now: the "
          "answer of synthesis::step and of the generated step(). state: name or id; "
          "observations and current: int bits, a mapping name → bool, or the names that "
          "are true.")
      .def(
          "choose_initial",
          [](const PyTask& t, const py::object& obs) -> py::object {
            const pipeline::DeltaData& d = realizable(t).delta;
            const runtime::InitialChoice c = runtime::choose_initial(
                d.tables(), bits_of(obs, d.observation_names, "observation"));
            if (!c.found) return py::none();
            return py::str(d.state_names[c.state]);
          },
          py::arg("observations"),
          "Paper S_{0,f}: the first initial state with an activatable label under these "
          "observations, or None.")
      .def("__repr__", [](const PyTask& t) {
        const synthesis::CompiledTask& c = *t.holder->compiled.synthesis;
        return "<ltlc.Task " + t.spec->spec.name + ": " +
               (t.holder->compiled.realizable ? std::string("realizable")
                                              : std::string("must-refine")) +
               ", " + std::to_string(c.nb.automaton.num_states()) + " of " +
               std::to_string(c.input.num_states()) + " states kept>";
      });

  m.def(
      "compile",
      [](const std::shared_ptr<PySpec>& spec, const std::string& mode, const std::string& policy,
         bool formation_checks) {
        return compile_spec(spec, compile_options(mode, policy, formation_checks));
      },
      py::arg("spec"), py::kw_only(), py::arg("mode") = "game", py::arg("policy") = "auto",
      py::arg("formation_checks") = true,
      "Compiles a spec as `ltlc compile` (mode 'game' or 'paper', policy 'auto', 'fewest-first' or "
      "'sticky', formation_checks as compile does): the automaton, the non-blocking "
      "sub-automaton, Δ. A task that must be refined is a result (task.realizable is False, "
      "task.explanation says why), not an exception; a failed translation raises "
      "ltlc.Error. Releases the GIL.");
}

}  // namespace ltlc::python
