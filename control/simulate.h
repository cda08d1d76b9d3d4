#pragma once
/// \file
/// The hybrid closed loop (paper Sec. IV-V, docs/design.md decision 7): at each sampling
/// instant t_k = k·T_s the observers are evaluated and the supervisor (the synthesised
/// Δ stepping function) chooses the active secondary controllers, which are then held
/// until t_{k+1}; in between, ẋ = u (eq. 1) with u = −k1∇φ + β·u2* (eq. 7) is integrated
/// with an adaptive Dormand–Prince 5(4) method (Boost.Odeint).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "control/blend.h"
#include "control/navigation_function.h"
#include "control/secondary.h"

namespace ltlc::control {

/// An observer: a predicate over the full state (robots and timers).
struct Observer {
  std::string name;
  std::function<bool(const Eigen::VectorXd& state)> holds;
};

/// What the supervisor decides at one sample.
struct SupervisorOutput {
  ControllerBits controllers = 0;  ///< bit c = secondary controller c of the bank
  std::int32_t state = -1;         ///< automaton state id, for the trace (−1 = none)
};
/// Called once per sample with the sample index, the state x(t_k) and the observation
/// bits (bit o = observers[o] holds). The synthesis stepping function plugs in here.
using Supervisor = std::function<SupervisorOutput(
    std::uint32_t sample, const Eigen::VectorXd& state, ObservationBits observations)>;

/// A robot of the team that is a unicycle (docs/control.md, "Unicycle robots"): its heading
/// is a state coordinate, and the navigation function (built with radius r + ℓ for it) acts
/// on its off-axis point.
struct UnicycleRobot {
  std::size_t robot = 0;   ///< index in the team
  double offset = 0;       ///< ℓ > 0
  double body_radius = 0;  ///< r, for the recorded clearances (the team has r + ℓ)
  double max_speed = std::numeric_limits<double>::infinity();
  double max_turn_rate = std::numeric_limits<double>::infinity();
};

struct SimulationParams {
  double sample_period = 0.01;  ///< T_s
  double horizon = 30.0;        ///< stop at t ≥ horizon
  double abs_tol = 1e-9;        ///< Dormand–Prince error tolerances
  double rel_tol = 1e-7;
  double min_step = 1e-9;  ///< step floor (docs/navigation.md §8.10); forced steps below it
  /// Forced steps allowed in one run before it stops with ToleranceUnmet: a
  /// corner of the right-hand side needs a few, tolerances that double
  /// precision cannot meet need one per min_step of simulated time.
  std::uint64_t max_forced_steps = 100000;
  /// Stiff sampling intervals (where the blend slides in a ramp) with a Rosenbrock method
  /// instead of Dormand–Prince (Note [stiff intervals] in control/simulate.cpp); false
  /// keeps Dormand–Prince throughout (the tests' second opinion).
  bool stiff_switching = true;
  double goal_tolerance = 1e-2;  ///< converged when every ‖x_i − g_i‖ ≤ this
  bool stop_at_convergence = true;
  /// Perturbations (docs/sweep.md, "Noise"), drawn with control/random.h from `seed`, so
  /// a run is a function of its inputs.  σ of Gaussian noise added to the robot
  /// coordinates the observers read at each sample (the supervisor's input; the true
  /// state is recorded).
  double observation_noise = 0;
  /// σ of a Gaussian velocity disturbance per robot coordinate, drawn at each sample and
  /// held until the next (piecewise constant, so the integrator stays smooth).
  double disturbance = 0;
  /// Sample k > 0 is taken at k·T_s + δ_k, δ_k uniform in [0, sampling_jitter); must be
  /// below T_s so that samples stay in order.
  double sampling_jitter = 0;
  std::uint64_t seed = 0;
  /// The team's unicycles, in increasing robot order (empty: every robot is holonomic).
  /// Their headings follow the timers in the state.
  std::vector<UnicycleRobot> unicycles;
};

/// One row of the trace (at a sampling instant, after the supervisor's decision).
struct TraceSample {
  double t = 0.0;
  Eigen::VectorXd x;  ///< full state (2m robot coordinates, then timers, then headings)
  std::int32_t state = -1;
  ObservationBits observations = 0;
  ControllerBits controllers = 0;
  double phi = 1.0;
  double beta = 0.0;
  double u_norm = 0.0;
};

enum class StopReason : std::uint8_t {
  Converged,       ///< every robot within goal_tolerance of its goal
  Horizon,         ///< reached the horizon
  Collision,       ///< a step could not avoid robot contact (error)
  Infeasible,      ///< left the workspace or started outside the free space (error)
  NotFinite,       ///< a NaN or infinity appeared (error)
  ToleranceUnmet,  ///< more than max_forced_steps steps forced at the floor (error)
};
const char* to_string(StopReason reason);

struct Trace {
  std::vector<TraceSample> samples;
  StopReason reason = StopReason::Horizon;
  std::string message;         ///< empty unless an error stopped the run
  double converged_at = -1.0;  ///< first sample time at which converged (−1: never)
  /// Clearances are the bodies': a unicycle's centre with its own radius r_i.
  double min_pair_clearance = 0.0;  ///< min over samples of ‖x_i − x_j‖ − r_i − r_j
  double min_wall_clearance = 0.0;  ///< min over samples of R_W − r_i − ‖x_i − c‖
  /// min over samples of ‖x_i − c_o‖ − r_i − ρ_o (+∞ without obstacles)
  double min_obstacle_clearance = std::numeric_limits<double>::infinity();
  std::uint64_t rhs_evaluations = 0;
  std::uint64_t rejected_steps = 0;  ///< error-control and free-space rejections
  std::uint64_t forced_steps = 0;    ///< steps taken at the floor without error control
  std::uint32_t controller_switches = 0;
  bool ok() const { return reason == StopReason::Converged || reason == StopReason::Horizon; }
};

/// Runs the closed loop from `x0` (2m robot coordinates followed by bank.timers() timers and
/// one heading per entry of params.unicycles; a unicycle's coordinates are its centre's).
/// A null supervisor keeps every secondary controller off (pure NF flow with gain k1).
/// Throws InvalidArgument on size mismatches and on supervisor bits naming no controller;
/// problems of the run itself are in Trace::reason / Trace::message.
/// The state the holonomic law reads: `x` (whose last entries are the headings) with each
/// unicycle's centre replaced by its
/// off-axis point (the identity without unicycles).
Eigen::VectorXd control_state(const Eigen::VectorXd& x,
                              const std::vector<UnicycleRobot>& unicycles);

/// The unicycles' commands (v, ω) for the point velocities u (2m entries, the law's output
/// at control_state), scaled together by the returned factor σ ∈ (0, 1] so that every
/// limit holds (runtime section 9).  `headings` has one entry per unicycle.
double unicycle_commands(const double* headings, const Eigen::Ref<const Eigen::VectorXd>& u,
                         const std::vector<UnicycleRobot>& unicycles,
                         std::vector<runtime::UnicycleCommand<double>>& commands);

Trace simulate(const NavigationFunction& nf, const BlendParams& blend, SecondaryBank bank,
               const std::vector<Observer>& observers, const Supervisor& supervisor,
               const Eigen::VectorXd& x0, const SimulationParams& params);

}  // namespace ltlc::control
