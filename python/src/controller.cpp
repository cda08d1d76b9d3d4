// ltlc.Controller (docs/python.md, "Controllers for robot code"): the supervisor and the
// continuous law of a compiled task for a control loop, the same calls and numbers as the
// generated C++ header (docs/codegen.md, "The generated API"): observe(x, timers) → Δ
// step(obs) → velocity(x) = −k1∇φ + β·u2* with the corrected fading (docs/errata.md E12).
// Everything is the runtime's arithmetic over the task's tables; no lock is needed (a Task
// holds no BDD and no formula).
#include "control/blend.h"
#include "frontend/number_format.h"
#include "pipeline/closed_loop.h"
#include "python/src/task.h"

namespace ltlc::python {

namespace {

pipeline::RunOptions run_options(const std::optional<std::vector<double>>& start) {
  pipeline::RunOptions o;
  o.start = start;
  return o;
}

struct PyController {
  PyController(std::shared_ptr<PyTask> owner, const std::optional<std::vector<double>>& start,
               bool lookahead_)
      : task_owner(std::move(owner)),
        task(task_owner->task),
        model(pipeline::build_control_model(*task, run_options(start))),
        delta(task->delta.tables()),
        fader(task->blend.eps3),
        lookahead(lookahead_) {}

  std::shared_ptr<PyTask> task_owner;
  std::shared_ptr<const pipeline::Task> task;
  pipeline::ControlModel model;
  pipeline::DeltaData::Tables delta;
  runtime::SupervisorState supervisor;
  control::Fader fader;
  bool lookahead = true;
  runtime::Bits active = 0;
  std::int64_t samples = 0;  ///< steps taken
  double t = 0;              ///< time of the last step
  std::optional<Eigen::VectorXd> last_x;

  std::size_t robots() const { return task->robots.size(); }
  std::size_t timers() const { return task->law.timer_names.size(); }

  Eigen::VectorXd u2_star(const Eigen::VectorXd& x, double at) const {
    return fader.apply(at, model.bank.signal(x, active));
  }
};

}  // namespace

Eigen::VectorXd positions_of(const py::handle& x, std::size_t robots, const char* what,
                             bool* pairs) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  Array a;
  try {
    a = Array::ensure(x);
  } catch (const py::error_already_set&) {
  }
  if (!a) throw py::value_error(std::string(what) + ": expected an array of numbers");
  // forcecast would turn booleans and strings of digits into numbers: refuse those.
  const py::array given = py::array::ensure(x);
  const py::dtype dt = given ? given.dtype() : a.dtype();
  if (dt.kind() != 'f' && dt.kind() != 'i' && dt.kind() != 'u')
    throw py::value_error(std::string(what) + ": expected numbers, got dtype " +
                          dt.attr("name").cast<std::string>());
  const bool flat = a.ndim() == 1 && static_cast<std::size_t>(a.shape(0)) == 2 * robots;
  const bool two =
      a.ndim() == 2 && static_cast<std::size_t>(a.shape(0)) == robots && a.shape(1) == 2;
  if (!flat && !two) {
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(a.shape(i));
    throw py::value_error(std::string(what) + ": expected shape (" + std::to_string(robots) +
                          ", 2) or (" + std::to_string(2 * robots) + ",), got (" + shape +
                          (a.ndim() == 1 ? ",)" : ")"));
  }
  if (pairs) *pairs = two;
  return Eigen::Map<const Eigen::VectorXd>(a.data(), static_cast<Eigen::Index>(2 * robots));
}

namespace {

py::array_t<double> array_of(const Eigen::VectorXd& v, std::size_t robots, bool pairs) {
  py::array_t<double> a =
      pairs ? py::array_t<double>({static_cast<py::ssize_t>(robots), py::ssize_t{2}})
            : py::array_t<double>(static_cast<py::ssize_t>(v.size()));
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

}  // namespace

void bind_controller(py::module_& m) {
  py::class_<PyController, std::shared_ptr<PyController>>(
      m, "Controller",
      "The supervisor and continuous law of a task for robot code (task.controller()). At "
      "each sampling instant: obs = c.observe(x, timers); r = c.step(obs); between "
      "samples: u = c.velocity(x). The numbers are those of the generated C++ header "
      "(Controller::step, observe, navigation, secondary, Fader, global_control).")
      .def(
          "observe",
          [](PyController& c, const py::object& x, const py::object& timers) {
            const Eigen::VectorXd xr = positions_of(x, c.robots(), "x");
            std::vector<double> tv;
            if (timers.is_none()) {
              if (c.timers() != 0)
                throw py::value_error(
                    "this task's observers read virtual timers: call observe(x, timers) with "
                    "the " +
                    std::to_string(c.timers()) + " timers (timer_names)");
            } else {
              auto a =
                  py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(timers);
              if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != c.timers())
                throw py::value_error("timers: expected shape (" + std::to_string(c.timers()) +
                                      ",), one value per timer (timer_names)");
              tv.assign(a.data(), a.data() + a.shape(0));
            }
            tv.resize(c.timers());
            const runtime::ObserverProgram program = c.task->law.observation_program();
            std::vector<runtime::Truth> stack(program.stack_size);
            c.last_x = xr;
            return runtime::observe_bits(program, xr.data(), tv.data(), stack.data());
          },
          py::arg("x"), py::arg("timers") = py::none(),
          "The observation bits (observations order) at positions x ((m, 2) or (2m,)) with "
          "the virtual timers (required when the observers read timers). Remembers x for "
          "the next step().")
      .def(
          "step",
          [](PyController& c, const py::object& obs, const py::object& x, std::optional<double> t) {
            const runtime::Bits o = bits_of(obs, c.task->delta.observation_names, "observation");
            const double tk =
                t ? *t : decimal_multiple(c.samples, c.task->simulation.sample_period);
            std::optional<Eigen::VectorXd> xs;
            if (!x.is_none())
              xs = positions_of(x, c.robots(), "x");
            else if (c.last_x)
              xs = c.last_x;
            // The fade starts from the u2* applied just before the switch (errata E12).
            Eigen::VectorXd before =
                Eigen::VectorXd::Zero(static_cast<Eigen::Index>(2 * c.robots()));
            if (c.supervisor.started) {
              if (!xs)
                throw py::value_error(
                    "step: pass x (or call observe(x) first): the fade after a switch starts "
                    "from u2* at x");
              before = c.u2_star(*xs, tk);
            }
            const runtime::StepResult r = runtime::supervise(c.delta, c.supervisor, o, c.lookahead);
            c.active = r.controllers;
            c.fader.set_active(c.active, tk, before);
            c.t = tk;
            ++c.samples;
            return step_of(c.task->delta, r);
          },
          py::arg("observations"), py::arg("x") = py::none(), py::arg("t") = py::none(),
          "One sampling instant: the first call chooses s0 from S_{0,f}, then Δ with the "
          "applied vector as the current one and the lookahead (as Controller::step of the "
          "generated header). t defaults to k·T_s (k = steps so far); x defaults to the last "
          "observe()d positions.")
      .def(
          "velocity",
          [](PyController& c, const py::object& x, std::optional<double> t) {
            bool pairs = false;
            const Eigen::VectorXd xr = positions_of(x, c.robots(), "x", &pairs);
            const control::NavEval nav = c.model.nf.evaluate(xr);
            const Eigen::VectorXd u2 = c.u2_star(xr, t.value_or(c.t));
            const Eigen::VectorXd u = control::global_control(
                nav.phi, (xr - c.model.nf.goal()).norm(), nav.grad, u2, c.model.blend);
            return array_of(u, c.robots(), pairs);
          },
          py::arg("x"), py::arg("t") = py::none(),
          "u = −k1·σ·∇φ(x) + β·u2*(t) for the active controllers (eq. 7 with the faded "
          "secondary signal and the far-field gain σ of docs/navigation.md), in the shape of x; "
          "t defaults to the time of the last step.")
      .def(
          "navigation",
          [](PyController& c, const py::object& x) {
            bool pairs = false;
            const Eigen::VectorXd xr = positions_of(x, c.robots(), "x", &pairs);
            const control::NavEval nav = c.model.nf.evaluate(xr);
            return py::make_tuple(nav.phi, array_of(nav.grad, c.robots(), pairs), nav.feasible);
          },
          py::arg("x"),
          "(φ, ∇φ, feasible) of the navigation function at x, with γ_ref of this "
          "controller's start.")
      .def(
          "timer_rates",
          [](const PyController& c) {
            const Eigen::VectorXd r = c.model.bank.timer_rates(c.active);
            return array_of(r, 0, false);
          },
          "ẋ of the virtual timers under the active controllers (1 while a timer's "
          "controller is on).")
      .def("reset",
           [](PyController& c) {
             c.supervisor = runtime::SupervisorState{};
             c.fader = control::Fader(c.task->blend.eps3);
             c.active = 0;
             c.samples = 0;
             c.t = 0;
             c.last_x.reset();
           })
      .def_property_readonly("state", [](const PyController& c) { return c.supervisor.state; })
      .def_property_readonly(
          "state_name",
          [](const PyController& c) { return c.task->delta.state_names.at(c.supervisor.state); })
      .def_property_readonly("controllers", [](const PyController& c) { return c.active; })
      .def_property_readonly(
          "active",
          [](const PyController& c) { return names_of(c.active, c.task->delta.controller_names); })
      .def_property_readonly("started", [](const PyController& c) { return c.supervisor.started; })
      .def_property_readonly("samples", [](const PyController& c) { return c.samples; })
      .def_property_readonly("sample_period",
                             [](const PyController& c) { return c.task->simulation.sample_period; })
      .def_property_readonly("timer_names",
                             [](const PyController& c) { return c.task->law.timer_names; })
      .def_property_readonly("observations",
                             [](const PyController& c) { return c.task->delta.observation_names; })
      .def_property_readonly("controller_names",
                             [](const PyController& c) { return c.task->delta.controller_names; })
      .def("__repr__", [](const PyController& c) {
        return "<ltlc.Controller " + c.task->name + ": state " +
               c.task->delta.state_names.at(c.supervisor.state) + ", " + std::to_string(c.samples) +
               " steps>";
      });

  // Task.controller is defined here, next to the class it makes.
  py::class_<PyTask, std::shared_ptr<PyTask>> task_class =
      py::reinterpret_borrow<py::class_<PyTask, std::shared_ptr<PyTask>>>(m.attr("Task"));
  task_class.def(
      "controller",
      [](const std::shared_ptr<PyTask>& t, const py::object& start, bool lookahead) {
        if (!t->task)
          throw py::value_error(
              "the task is not realizable (the specification must be refined): no controller");
        std::optional<std::vector<double>> s;
        if (!start.is_none()) {
          const Eigen::VectorXd v = positions_of(start, t->task->robots.size(), "start");
          s = std::vector<double>(v.data(), v.data() + v.size());
        }
        return std::make_shared<PyController>(t, s, lookahead);
      },
      py::arg("start") = py::none(), py::arg("lookahead") = true,
      "A controller for a control loop; γ_ref (the navigation function's normalisation) "
      "comes from `start` (default the spec's start): pass the run's own start.");
}

}  // namespace ltlc::python
