// A control loop around the generated controller of the paper's task
// (Loizou & Kyriakopoulos, CDC 2004, Sec. V): four disk robots, ẋ = u,
// sampled supervisor (observe → Controller::step) every T_s, and between
// samples u = −k1∇φ + β·u2* with the faded secondary signal, integrated with
// fixed-step RK4.  Prints a short summary; exit status 0 on convergence.
#include <cmath>
#include <cstdio>

#include "loizou2004_controller.h"

namespace {

using X = std::array<double, paper::kDimension>;

struct Loop {
  paper::Controller supervisor;
  paper::Fader<double> fader;
  paper::Bits active = 0;
  double gamma_ref = 1;  // γ_ref of this run: paper::reference_gamma of its start

  X u2_star(const X& x, double t) const { return fader.apply(t, paper::secondary(active, x)); }
  X rhs(const X& x, double t) const {
    const paper::NavResult<double> nav = paper::navigation(x, gamma_ref);
    return paper::global_control(nav.grad, u2_star(x, t));
  }
};

X axpy(const X& a, double h, const X& b) {
  X c{};
  for (std::size_t i = 0; i < a.size(); ++i) c[i] = a[i] + h * b[i];
  return c;
}

}  // namespace

int main() {
  const double sample_period = paper::kSamplePeriod, horizon = paper::kHorizon,
               tolerance = paper::kGoalTolerance;
  const int substeps = 4;
  const double dt = sample_period / substeps;
  X x{};
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = paper::kStart[i];
  Loop loop;
  loop.gamma_ref = paper::reference_gamma(x);
  double min_clearance = 1e9, converged_at = -1;
  unsigned transitions = 0, switches = 0;
  paper::State last_state = paper::State::S0;
  for (int k = 0; k * sample_period < horizon; ++k) {
    const double t = k * sample_period;
    // Sampling instant: observers, then Δ (paper Sec. III).
    const paper::State before = loop.supervisor.state();
    const X u_before = loop.u2_star(x, t);
    const paper::StepResult r = loop.supervisor.step(paper::observe(x));
    if (r.status != paper::Status::Ok) {
      std::printf("supervisor error at t = %.2f\n", t);
      return 2;
    }
    if (k > 0 && before != r.next) ++transitions;
    if (k > 0 && r.controllers != loop.active) ++switches;
    last_state = r.next;
    loop.active = r.controllers;
    loop.fader.set_active(loop.active, t, u_before);
    // Continuous evolution until the next sample.
    for (int s = 0; s < substeps; ++s) {
      const double t0 = t + s * dt;
      const X k1 = loop.rhs(x, t0);
      const X k2 = loop.rhs(axpy(x, dt / 2, k1), t0 + dt / 2);
      const X k3 = loop.rhs(axpy(x, dt / 2, k2), t0 + dt / 2);
      const X k4 = loop.rhs(axpy(x, dt, k3), t0 + dt);
      for (std::size_t i = 0; i < x.size(); ++i)
        x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    double worst = 0;
    for (std::size_t i = 0; i < paper::kNumRobots; ++i) {
      worst = std::fmax(worst, std::hypot(x[2 * i] - paper::kGoal[2 * i],
                                          x[2 * i + 1] - paper::kGoal[2 * i + 1]));
      for (std::size_t j = i + 1; j < paper::kNumRobots; ++j) {
        const double d = std::hypot(x[2 * i] - x[2 * j], x[2 * i + 1] - x[2 * j + 1]);
        min_clearance =
            std::fmin(min_clearance, d - paper::kRobotRadius[i] - paper::kRobotRadius[j]);
      }
    }
    if (worst <= tolerance && converged_at < 0) converged_at = t + sample_period;
    if (converged_at >= 0) break;
  }
  std::printf("task %s (ltlc %s, spec %.12s...)\n", paper::kTaskName, paper::kLtlcVersion,
              paper::kSpecSha256);
  std::printf("  tables %zu bytes, %zu states; final state %s\n", paper::kTableBytes,
              paper::kNumStates, paper::kStateNames[static_cast<std::size_t>(last_state)]);
  std::printf("  %u automaton transitions, %u controller switches, min pair clearance %.4f\n",
              transitions, switches, min_clearance);
  if (converged_at < 0) {
    std::printf("  not converged within %.0f s\n", horizon);
    return 1;
  }
  std::printf("  converged (every robot within %.2f of its goal) at t = %.2f s\n", tolerance,
              converged_at);
  return 0;
}
