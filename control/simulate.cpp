#include "control/simulate.h"

#include <Eigen/LU>
#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "control/random.h"
#include "frontend/diagnostic.h"
#include "frontend/number_format.h"
#include "runtime/ltlc_runtime.h"

namespace ltlc::control {

// Note [hybrid time model]: the supervisor runs only at t_k = k·T_s (docs/navigation.md §8.12), so
// the right-hand side is smooth in t between samples except at the corners of the ramps
// (c1, c2±, c3, fading). Dormand–Prince error control handles those by shrinking the
// step; below `min_step` a step is forced without error control (docs/navigation.md §8.10) so that
// a corner cannot stall the run. A trial step whose stages or end point leave the open free space
// is rejected and halved (docs/navigation.md §8.6); if that reaches the floor the run stops with a
// Collision / Infeasible error rather than stepping through an obstacle.

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::Converged:
      return "converged";
    case StopReason::Horizon:
      return "horizon";
    case StopReason::Collision:
      return "collision";
    case StopReason::Infeasible:
      return "infeasible";
    case StopReason::NotFinite:
      return "not-finite";
    case StopReason::ToleranceUnmet:
      return "tolerance-unmet";
  }
  return "?";
}

namespace {

using State = std::vector<double>;

struct Clearance {
  double pair = std::numeric_limits<double>::infinity();
  double wall = std::numeric_limits<double>::infinity();
  double obstacle = std::numeric_limits<double>::infinity();  ///< min ‖x_i − c_o‖ − r_i − ρ_o
  std::uint32_t pi = 0, pj = 0, wi = 0, oi = 0, oo = 0;
  bool finite = true;
};

// `radii` are the bodies' (a unicycle's r, not the r + ℓ the navigation function sees).
Clearance clearance(const NavigationFunction& nf, const std::vector<double>& radii,
                    const Eigen::VectorXd& x) {
  Clearance c;
  const std::size_t m = radii.size();
  for (Eigen::Index a = 0; a < static_cast<Eigen::Index>(2 * m); ++a) {
    if (!std::isfinite(x(a))) c.finite = false;
  }
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d xi = x.segment<2>(static_cast<Eigen::Index>(2 * i));
    // The disk's expression in this order keeps the recorded clearances bit-identical.
    const Workspace& ws = nf.workspace();
    const double w =
        ws.rectangle ? ws.clearance(xi) - radii[i] : ws.radius - radii[i] - (xi - ws.centre).norm();
    if (w < c.wall) {
      c.wall = w;
      c.wi = static_cast<std::uint32_t>(i);
    }
    for (std::size_t o = 0; o < ws.obstacles.size(); ++o) {
      const double d = (xi - ws.obstacles[o].centre).norm() - radii[i] - ws.obstacles[o].radius;
      if (d < c.obstacle) {
        c.obstacle = d;
        c.oi = static_cast<std::uint32_t>(i);
        c.oo = static_cast<std::uint32_t>(o);
      }
    }
    // O(m²): clearance is diagnostics at samples only.
    for (std::size_t j = i + 1; j < m; ++j) {
      const double d =
          (xi - x.segment<2>(static_cast<Eigen::Index>(2 * j))).norm() - radii[i] - radii[j];
      if (d < c.pair) {
        c.pair = d;
        c.pi = static_cast<std::uint32_t>(i);
        c.pj = static_cast<std::uint32_t>(j);
      }
    }
  }
  return c;
}

/// The vectors of one right-hand-side evaluation, sized once per run: allocating them
/// per evaluation (the gradient, the raw and faded u2, u, the law's scratch) was about a
/// tenth of a closed loop's instructions.
struct RhsScratch {
  Eigen::VectorXd moved, grad, raw, u2, u, ax;
  explicit RhsScratch(Eigen::Index n) : grad(n), raw(n), u2(n), u(n), ax(n) {}
};

/// The closed-loop right-hand side for a held controller set.
struct ClosedLoop {
  const NavigationFunction* nf;
  const BlendParams* blend;
  const SecondaryBank* bank;
  const Fader* fader;
  ControllerBits active = 0;
  bool infeasible_seen = false;
  std::uint64_t* evaluations;
  const Eigen::VectorXd* disturbance = nullptr;  ///< added to the robots' velocities
  /// Whether the state of the latest evaluation is feasible.  A pointer, like
  /// `evaluations`: odeint takes the system by value, so a flag in the object would be
  /// set in its copy.
  bool* last_feasible = nullptr;
  const Eigen::VectorXd* goal = nullptr;                  ///< g, for the far-field gain
  const std::vector<UnicycleRobot>* unicycles = nullptr;  ///< never null
  std::uint32_t* last_piece = nullptr;                    ///< piece() of the latest evaluation
  RhsScratch* scratch = nullptr;                          ///< never null; shared by the copies

  /// u into scratch->u and the diagnostics at one state of `size` entries, allocating
  /// nothing (holonomic robots); returns φ, and the feasibility into `feasible`.  With
  /// unicycles the law reads their off-axis points, and u is those points' velocity.
  double control_into(const double* state, std::size_t size, double t, bool& feasible,
                      BlendWeights* w, double* far_gain) const {
    RhsScratch& s = *scratch;
    const double* x = state;
    if (!unicycles->empty()) {
      s.moved = control_state(
          Eigen::Map<const Eigen::VectorXd>(state, static_cast<Eigen::Index>(size)), *unicycles);
      x = s.moved.data();
    }
    const auto n = static_cast<Eigen::Index>(nf->dimension());
    const double phi = nf->evaluate(x, s.grad.data(), feasible);
    bank->signal(x, active, s.raw.data(), s.ax.data());
    fader->apply(t, s.raw.data(), s.u2.data(), static_cast<std::size_t>(n));
    const double d =
        blend->far_field_rate > 0 ? (Eigen::Map<const Eigen::VectorXd>(x, n) - *goal).norm() : 0.0;
    global_control(phi, d, s.grad, s.u2, *blend, w, far_gain, s.u);
    return phi;
  }

  /// u and the diagnostics at one state, as new vectors (once per sample).
  Eigen::VectorXd control(const Eigen::VectorXd& state, double t, NavEval* nav_out, BlendWeights* w,
                          double* far_gain = nullptr) const {
    bool feasible = false;
    const double phi = control_into(state.data(), static_cast<std::size_t>(state.size()), t,
                                    feasible, w, far_gain);
    if (nav_out != nullptr) {
      nav_out->phi = phi;
      nav_out->feasible = feasible;
      nav_out->grad = scratch->grad;
    }
    return scratch->u;
  }

  void operator()(const State& xs, State& dxdt, double t) {
    dxdt.resize(xs.size());
    eval(xs.data(), xs.size(), dxdt.data(), t);
  }

  /// ẋ = f(t, x) for a state of `size` entries.
  void eval(const double* xs, std::size_t size, double* dxdt, double t) {
    ++*evaluations;
    BlendWeights w;
    double far_gain = 1.0;
    bool feasible = false;
    control_into(xs, size, t, feasible, &w, &far_gain);
    if (!feasible) infeasible_seen = true;
    if (last_feasible != nullptr) *last_feasible = feasible;
    if (last_piece != nullptr) *last_piece = piece(w, far_gain, t);
    derivative(xs, scratch->u, dxdt, size);
  }

  /// Which smooth piece of f a point lies in: for each kink of the blend (the ramps of c1,
  /// c2−, c2+ and c3, the far-field gain's max(1, ·), the end of a fade), the side of it.
  /// Inside one piece f is as smooth as φ and the secondary laws (Note [stiff intervals]).
  std::uint32_t piece(const BlendWeights& w, double far_gain, double t) const {
    const auto side = [](double v) -> std::uint32_t { return v <= 0.0 ? 0 : v >= 1.0 ? 1 : 2; };
    std::uint32_t r = side(w.c1) | side(w.c2_minus) << 2 | side(w.c2_plus) << 4;
    if (w.c2_plus > 0.0) r |= side(w.c2_plus_c3 / w.c2_plus) << 6;
    if (far_gain > 1.0) r |= 1u << 8;
    if (fader->fading(t)) r |= 1u << 9;
    return r;
  }

  void derivative(const double* x, const Eigen::VectorXd& u, State& dxdt) const {
    derivative(x, u, dxdt.data(), dxdt.size());
  }

  /// ẋ at state `x` from u: the robots' velocities (plus the disturbance), then the timer
  /// rates, then the unicycles' turn rates.
  void derivative(const double* x, const Eigen::VectorXd& u, double* dxdt, std::size_t size) const {
    const auto n = static_cast<Eigen::Index>(nf->dimension());
    const auto timers = static_cast<Eigen::Index>(bank->timers());
    Eigen::Map<Eigen::VectorXd> dx(dxdt, static_cast<Eigen::Index>(size));
    dx.head(n) = u;
    if (disturbance != nullptr) dx.head(n) += *disturbance;
    if (timers > 0) bank->timer_rates(active, dxdt + n);
    if (!unicycles->empty()) steer(x, dx);
  }

  /// The point velocities in dx.head(n) become the unicycles' (v, ω) (runtime section 9),
  /// all scaled by one factor σ ≤ 1 for the limits (holonomic robots too, so that the
  /// stacked velocity keeps its direction: docs/control.md, "Unicycle robots").
  void steer(const double* x, Eigen::Map<Eigen::VectorXd>& dx) const {
    const auto n = static_cast<Eigen::Index>(nf->dimension());
    const auto first_heading = n + static_cast<Eigen::Index>(bank->timers());
    std::vector<runtime::UnicycleCommand<double>> cmds;
    const double sigma = unicycle_commands(x + first_heading, dx.head(n), *unicycles, cmds);
    if (sigma < 1.0) dx.head(n) *= sigma;
    for (std::size_t j = 0; j < unicycles->size(); ++j) {
      const auto a = static_cast<Eigen::Index>(2 * (*unicycles)[j].robot);
      const auto h = first_heading + static_cast<Eigen::Index>(j);
      double rates[3];
      runtime::unicycle_rates<double>(cmds[j], x[h], rates);
      dx(a) = rates[0];
      dx(a + 1) = rates[1];
      dx(h) = rates[2];
    }
  }
};

// Note [stiff intervals]: where the blend weight β of eq. (5) sits inside one of its ramps,
// β is a linear function of p = u2·∇φ with slope 1/ε2 (c2±) or of the budget over p (c3),
// and the closed loop is a high-gain feedback on p: the trajectory slides along the thin
// layer 0 < −p < ε2, and the Jacobian of the right-hand side has an eigenvalue of about
// −(∇p·u2)/ε2, 10⁴ s⁻¹ for the paper's ε2 = 10⁻³ (docs/control.md, "Stiff sliding in the
// blend").  The motion along the layer is slow and smooth, but an explicit method's step is
// bounded by its stability region (Dormand–Prince: |hλ| ≲ 3.3), not by the tolerance: it
// sat at h ≈ 3.5·10⁻⁴ s with every fourth step rejected, 200 evaluations per sampling
// interval where 6 do elsewhere.  Such intervals are integrated with an L-stable
// Rosenbrock method (RODAS below, order 4 with an order-3 error estimate, the same
// tolerances), whose Jacobian is taken by forward differences.  An interval that cost
// Dormand–Prince more than kStiffEntry evaluations is checked at the next sample: if the
// Jacobian's |λ|max (power iterations) times Dormand–Prince's mean step in that interval
// exceeds kStiffEntryRadius, the steps were stability-limited and RODAS takes the following
// intervals; otherwise the check waits kStiffCooldown intervals.  RODAS hands back once
// |λ|max times its own step is below kStiffExitRadius (an explicit step of that size is
// stable again and cheaper).  A RODAS step that crosses a kink of f (StiffLoop::left_piece)
// is discarded, and Dormand–Prince finishes that interval.
constexpr std::uint64_t kStiffEntry = 48;
constexpr double kStiffEntryRadius = 2.0;
constexpr double kStiffExitRadius = 6.0;
constexpr int kStiffCooldown = 16;

/// The closed loop as the Rosenbrock stepper sees it: f with the latest evaluation kept,
/// since a step starts where the previous step's end point was already evaluated for its
/// feasibility.
struct StiffLoop {
  StiffLoop(ClosedLoop* l, const Fader* fd) : loop(l), fader(fd) {}
  ClosedLoop* loop;
  const Fader* fader;
  Eigen::VectorXd x_last, f_last;
  double t_last = 0.0;
  bool have_last = false;
  bool feasible_last = true;
  std::uint32_t piece_last = 0;
  std::uint32_t piece_start = 0;  ///< ClosedLoop::piece at the start of the step
  bool left_piece = false;        ///< an evaluation of this step lay in another piece
  double radius = 0.0;            ///< the spectral radius of the latest Jacobian, estimated
  Eigen::VectorXd x_jacobian, dfdt_last;
  Eigen::MatrixXd J_last;
  double t_jacobian = 0.0;
  bool have_jacobian = false;

  void remember(const Eigen::VectorXd& x, double t, const Eigen::VectorXd& f, bool feasible,
                std::uint32_t piece) {
    x_last = x;
    f_last = f;
    t_last = t;
    feasible_last = feasible;
    piece_last = piece;
    have_last = true;
  }
  /// Starts a step at the remembered point.
  void start_step() {
    piece_start = piece_last;
    left_piece = false;
  }
  /// f(t, x) of a point of the trajectory (a stage or an end point).
  void f(const Eigen::VectorXd& x, double t, Eigen::VectorXd& dxdt) {
    if (have_last && t == t_last && x == x_last) {
      dxdt = f_last;
      if (!feasible_last) loop->infeasible_seen = true;
      *loop->last_feasible = feasible_last;
      if (piece_last != piece_start) left_piece = true;
      return;
    }
    dxdt.resize(x.size());
    loop->eval(x.data(), static_cast<std::size_t>(x.size()), dxdt.data(), t);
    if (*loop->last_piece != piece_start) left_piece = true;
    remember(x, t, dxdt, *loop->last_feasible, *loop->last_piece);
  }
  /// J = ∂f/∂x and ∂f/∂t by forward differences (steps √ε·max(1, |x_j|)) from f0 = f(t, x);
  /// ∂f/∂t is 0 outside a fade, the only time dependence of f.  The probes are not points
  /// of the trajectory, so they leave the feasibility flags alone.
  void jacobian(const Eigen::VectorXd& x, double t, const Eigen::VectorXd& f0, Eigen::MatrixXd& J,
                Eigen::VectorXd& dfdt) {
    if (have_jacobian && t == t_jacobian && x == x_jacobian) {
      J = J_last;
      dfdt = dfdt_last;
      return;
    }
    const bool seen = loop->infeasible_seen;
    const bool last_feasible = *loop->last_feasible;
    const Eigen::Index n = x.size();
    const auto size = static_cast<std::size_t>(n);
    constexpr double kRootEps = 1.4901161193847656e-8;
    J.resize(n, n);
    Eigen::VectorXd xp = x;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double saved = xp(j);
      xp(j) = saved + kRootEps * std::max(1.0, std::abs(saved));
      const double d = xp(j) - saved;
      loop->eval(xp.data(), size, J.col(j).data(), t);
      if (*loop->last_piece != piece_start) left_piece = true;
      J.col(j) = (J.col(j) - f0) / d;
      xp(j) = saved;
    }
    dfdt.setZero(n);
    if (fader->fading(t)) {
      const double d = kRootEps * std::max(1.0, std::abs(t));
      loop->eval(x.data(), size, dfdt.data(), t + d);
      if (*loop->last_piece != piece_start) left_piece = true;
      dfdt = (dfdt - f0) / d;
    }
    // |λ|max by a few power iterations: the stiff eigenvalue of a sliding layer is
    // far from the others, so they converge fast; a complex pair only makes the
    // estimate oscillate within a small factor.
    Eigen::VectorXd v = Eigen::VectorXd::Constant(n, 1.0 / std::sqrt(static_cast<double>(n)));
    radius = 0.0;
    for (int it = 0; it < 12; ++it) {
      Eigen::VectorXd w = J * v;
      const double r = w.norm();
      if (!(r > 0.0) || !std::isfinite(r)) break;
      radius = r;
      v = w / r;
    }
    x_jacobian = x;
    t_jacobian = t;
    J_last = J;
    dfdt_last = dfdt;
    have_jacobian = true;
    loop->infeasible_seen = seen;
    *loop->last_feasible = last_feasible;
  }
};

/// One step of RODAS (Hairer & Wanner, "Solving Ordinary Differential Equations II",
/// Sec. VI.4): a stiffly accurate, L-stable Rosenbrock method of order 4 with an embedded
/// order-3 solution, in the form without Jacobian-vector products: with M = I/(γh) − J,
///   M g_i = f(t + c_i h, x + Σ_{j<i} a_ij g_j) + d_i h ∂f/∂t + Σ_{j<i} c_ij g_j / h,
/// x₁ = x + Σ a_6j g_j + g_6, and g_6 is the error estimate.
class Rodas {
 public:
  /// Steps from (t, x), f0 = f(t, x), by h into `out`; returns the error in the RMS norm
  /// weighted by atol + rtol·max(|x_i|, |out_i|) (≤ 1: acceptable).
  double step(StiffLoop& s, const Eigen::VectorXd& x, const Eigen::VectorXd& f0, double t, double h,
              double atol, double rtol, Eigen::VectorXd& out) {
    const Eigen::Index n = x.size();
    s.jacobian(x, t, f0, J_, dfdt_);
    M_ = -J_;
    M_.diagonal().array() += 1.0 / (kGamma * h);
    lu_.compute(M_);
    g1_ = lu_.solve(f0 + h * kD1 * dfdt_);
    y_ = x + kA21 * g1_;
    s.f(y_, t + kC2 * h, fy_);
    g2_ = lu_.solve(fy_ + h * kD2 * dfdt_ + (kC21 / h) * g1_);
    y_ = x + kA31 * g1_ + kA32 * g2_;
    s.f(y_, t + kC3 * h, fy_);
    g3_ = lu_.solve(fy_ + h * kD3 * dfdt_ + (kC31 * g1_ + kC32 * g2_) / h);
    y_ = x + kA41 * g1_ + kA42 * g2_ + kA43 * g3_;
    s.f(y_, t + kC4 * h, fy_);
    g4_ = lu_.solve(fy_ + h * kD4 * dfdt_ + (kC41 * g1_ + kC42 * g2_ + kC43 * g3_) / h);
    y_ = x + kA51 * g1_ + kA52 * g2_ + kA53 * g3_ + kA54 * g4_;
    s.f(y_, t + h, fy_);
    g5_ = lu_.solve(fy_ + (kC51 * g1_ + kC52 * g2_ + kC53 * g3_ + kC54 * g4_) / h);
    y_ += g5_;
    s.f(y_, t + h, fy_);
    err_ = lu_.solve(fy_ + (kC61 * g1_ + kC62 * g2_ + kC63 * g3_ + kC64 * g4_ + kC65 * g5_) / h);
    out = y_ + err_;
    double sum = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double sc = atol + rtol * std::max(std::abs(x(i)), std::abs(out(i)));
      sum += (err_(i) / sc) * (err_(i) / sc);
    }
    return std::sqrt(sum / static_cast<double>(n));
  }

 private:
  static constexpr double kGamma = 0.25;
  static constexpr double kD1 = 0.25, kD2 = -0.1043, kD3 = 0.1035, kD4 = 0.3620000000000023e-01;
  static constexpr double kC2 = 0.386, kC3 = 0.21, kC4 = 0.63;
  static constexpr double kC21 = -0.5668800000000000e+01, kA21 = 0.1544000000000000e+01;
  static constexpr double kC31 = -0.2430093356833875e+01, kC32 = -0.2063599157091915e+00;
  static constexpr double kA31 = 0.9466785280815826e+00, kA32 = 0.2557011698983284e+00;
  static constexpr double kC41 = -0.1073529058151375e+00, kC42 = -0.9594562251023355e+01,
                          kC43 = -0.2047028614809616e+02;
  static constexpr double kA41 = 0.3314825187068521e+01, kA42 = 0.2896124015972201e+01,
                          kA43 = 0.9986419139977817e+00;
  static constexpr double kC51 = 0.7496443313967647e+01, kC52 = -0.1024680431464352e+02,
                          kC53 = -0.3399990352819905e+02, kC54 = 0.1170890893206160e+02;
  static constexpr double kA51 = 0.1221224509226641e+01, kA52 = 0.6019134481288629e+01,
                          kA53 = 0.1253708332932087e+02, kA54 = -0.6878860361058950e+00;
  static constexpr double kC61 = 0.8083246795921522e+01, kC62 = -0.7981132988064893e+01,
                          kC63 = -0.3152159432874371e+02, kC64 = 0.1631930543123136e+02,
                          kC65 = -0.6058818238834054e+01;
  Eigen::MatrixXd J_, M_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd dfdt_, g1_, g2_, g3_, g4_, g5_, y_, fy_, err_;
};

StopReason classify(const Clearance& c) {
  if (!c.finite) return StopReason::NotFinite;
  if (c.pair <= 0.0 || c.obstacle <= 0.0) return StopReason::Collision;
  return StopReason::Infeasible;
}

std::string describe(const Clearance& c, double t) {
  char buf[160];
  if (!c.finite) {
    std::snprintf(buf, sizeof buf, "non-finite state at t = %.6g", t);
  } else if (c.pair <= 0.0) {
    std::snprintf(buf, sizeof buf, "robots %u and %u collide at t = %.6g", c.pi + 1, c.pj + 1, t);
  } else if (c.obstacle <= 0.0) {
    std::snprintf(buf, sizeof buf, "robot %u touches obstacle %u at t = %.6g", c.oi + 1, c.oo + 1,
                  t);
  } else {
    std::snprintf(buf, sizeof buf, "robot %u leaves the workspace at t = %.6g", c.wi + 1, t);
  }
  return buf;
}

}  // namespace

double unicycle_commands(const double* headings, const Eigen::Ref<const Eigen::VectorXd>& u,
                         const std::vector<UnicycleRobot>& unicycles,
                         std::vector<runtime::UnicycleCommand<double>>& commands) {
  const std::size_t k = unicycles.size();
  commands.resize(k);
  std::vector<double> vmax(k), wmax(k);
  for (std::size_t j = 0; j < k; ++j) {
    const UnicycleRobot& r = unicycles[j];
    const auto a = static_cast<Eigen::Index>(2 * r.robot);
    commands[j] = runtime::unicycle_command(u(a), u(a + 1), headings[j], r.offset);
    vmax[j] = r.max_speed;
    wmax[j] = r.max_turn_rate;
  }
  const double sigma = runtime::unicycle_scale(commands.data(), vmax.data(), wmax.data(), k);
  for (runtime::UnicycleCommand<double>& c : commands) {
    c.v *= sigma;
    c.omega *= sigma;
  }
  return sigma;
}

Eigen::VectorXd control_state(const Eigen::VectorXd& x,
                              const std::vector<UnicycleRobot>& unicycles) {
  Eigen::VectorXd p = x;
  if (unicycles.empty()) return p;
  const Eigen::Index first_heading = x.size() - static_cast<Eigen::Index>(unicycles.size());
  for (std::size_t j = 0; j < unicycles.size(); ++j) {
    const auto a = static_cast<Eigen::Index>(2 * unicycles[j].robot);
    runtime::off_axis_point(x(a), x(a + 1), x(first_heading + static_cast<Eigen::Index>(j)),
                            unicycles[j].offset, p.data() + a);
  }
  return p;
}

Trace simulate(const NavigationFunction& nf, const BlendParams& blend, SecondaryBank bank,
               const std::vector<Observer>& observers, const Supervisor& supervisor,
               const Eigen::VectorXd& x0, const SimulationParams& params) {
  namespace odeint = boost::numeric::odeint;
  const auto n = static_cast<Eigen::Index>(nf.dimension());
  if (bank.robots() != nf.robots()) {
    throw InvalidArgument("simulate: the controller bank and the navigation function differ in m");
  }
  const std::vector<UnicycleRobot>& unicycles = params.unicycles;
  if (x0.size() != n + static_cast<Eigen::Index>(bank.timers() + unicycles.size())) {
    throw InvalidArgument("simulate: the initial state must have 2m + timers + unicycles entries");
  }
  std::vector<double> body = nf.team().radii;
  for (std::size_t j = 0; j < unicycles.size(); ++j) {
    const UnicycleRobot& r = unicycles[j];
    if (r.robot >= nf.robots() || (j > 0 && r.robot <= unicycles[j - 1].robot) ||
        !(r.offset > 0.0) || !(r.body_radius > 0.0) || !(r.max_speed > 0.0) ||
        !(r.max_turn_rate > 0.0)) {
      throw InvalidArgument(
          "simulate: unicycles need increasing robot indices, offsets, radii and limits > 0");
    }
    body[r.robot] = r.body_radius;
  }
  if (!(params.sample_period > 0.0) || !(params.horizon >= 0.0) || !(params.min_step > 0.0)) {
    throw InvalidArgument("simulate: sample period and step floor must be > 0");
  }
  if (observers.size() > runtime::kMaxBits)
    throw InvalidArgument("simulate: at most " + std::to_string(runtime::kMaxBits) + " observers");
  if (!(params.observation_noise >= 0.0) || !(params.disturbance >= 0.0) ||
      !(params.sampling_jitter >= 0.0) || !(params.sampling_jitter < params.sample_period)) {
    throw InvalidArgument(
        "simulate: noise levels must be >= 0 and the sampling jitter below the sample period");
  }
  // The sampling instants (Note [hybrid time model]), late by the jitter if any.
  auto sample_time = [&](std::int64_t k) {
    const double t = decimal_multiple(k, params.sample_period);
    if (params.sampling_jitter == 0.0 || k == 0) return t;
    return t +
           params.sampling_jitter * uniform01(random_bits(params.seed, RandomStream::SamplingJitter,
                                                          static_cast<std::uint64_t>(k)));
  };
  Eigen::VectorXd disturbance = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd observed;

  Trace trace;
  Fader fader(blend.eps3);
  std::uint64_t evaluations = 0;
  bool end_feasible = true;
  const Eigen::VectorXd goal = nf.goal();
  std::uint32_t last_piece = 0;
  RhsScratch scratch(n);
  ClosedLoop loop{&nf,
                  &blend,
                  &bank,
                  &fader,
                  0,
                  false,
                  &evaluations,
                  params.disturbance > 0.0 ? &disturbance : nullptr,
                  &end_feasible,
                  &goal,
                  &unicycles,
                  &last_piece,
                  &scratch};
  Eigen::VectorXd x = x0;
  // The state the law reads (off-axis points for unicycles; x itself otherwise).
  auto law_state = [&](const Eigen::VectorXd& s) {
    return unicycles.empty() ? s : control_state(s, unicycles);
  };
  {
    const Clearance c = clearance(nf, body, x);
    trace.min_pair_clearance = c.pair;
    trace.min_wall_clearance = c.wall;
    trace.min_obstacle_clearance = c.obstacle;
    if (!c.finite || c.pair <= 0.0 || c.wall <= 0.0 || c.obstacle <= 0.0) {
      trace.reason = classify(c);
      trace.message = "initial state outside the free space: " + describe(c, 0.0);
      return trace;
    }
    if (!unicycles.empty() && !nf.evaluate(law_state(x).head(n)).feasible) {
      // The bodies are free but a disk of radius r + ℓ around an off-axis point is not.
      trace.reason = StopReason::Infeasible;
      trace.message =
          "initial state outside the free space of the off-axis points (radius r + offset): "
          "reduce the offset or turn the unicycle";
      return trace;
    }
  }
  odeint::runge_kutta_dopri5<State> rk;
  auto stepper = odeint::make_controlled(params.abs_tol, params.rel_tol, rk);
  const auto samples =
      static_cast<std::uint32_t>(std::floor(params.horizon / params.sample_period + 1e-9)) + 1;
  double dt = params.sample_period / 4.0;
  // Note [stiff intervals].
  Rodas rodas;
  StiffLoop stiff_loop(&loop, &fader);
  bool stiff_rejected = false;
  bool stiff = false;
  int cooldown = 0;
  bool check_stiff = false;
  std::uint64_t explicit_cost = 0;
  double dt_stiff = params.sample_period;
  auto tolerance_unmet = [&](double t) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "the integrator cannot meet rtol = %g, atol = %g: %llu steps were "
                  "forced at the %g s floor by t = %.6g; loosen the tolerances",
                  params.rel_tol, params.abs_tol,
                  static_cast<unsigned long long>(trace.forced_steps), params.min_step, t);
    trace.reason = StopReason::ToleranceUnmet;
    trace.message = buf;
    trace.rhs_evaluations = evaluations;
    return trace;
  };
  auto cannot_stay_free = [&](const Eigen::Ref<const Eigen::VectorXd>& xt, double t_trial) {
    const Clearance cc = clearance(nf, body, xt);
    trace.reason = cc.finite && cc.pair > 0.0 && cc.wall > 0.0 && cc.obstacle > 0.0
                       ? StopReason::Collision
                       : classify(cc);
    trace.message = "cannot stay in the free space: " + describe(cc, t_trial);
    trace.rhs_evaluations = evaluations;
    return trace;
  };
  for (std::uint32_t k = 0; k < samples; ++k) {
    // t_k = k·T_s as the decimal it is (frontend/number_format.h): 2.01, not 2.0100000000000002.
    const double tk = sample_time(k);
    // Observers and supervisor at the sample (zero-order hold on the controller set).
    // With observation noise the observers read perturbed robot coordinates.
    const Eigen::VectorXd* seen = &x;
    if (params.observation_noise > 0.0) {
      observed = x;
      for (Eigen::Index j = 0; j < n; ++j) {
        observed(j) +=
            params.observation_noise * standard_normal(params.seed, RandomStream::ObservationNoise,
                                                       k, static_cast<std::uint64_t>(j));
      }
      seen = &observed;
    }
    ObservationBits obs = 0;
    for (std::size_t o = 0; o < observers.size(); ++o) {
      if (observers[o].holds(*seen)) obs |= ObservationBits{1} << o;
    }
    if (params.disturbance > 0.0) {
      for (Eigen::Index j = 0; j < n; ++j) {
        disturbance(j) =
            params.disturbance * standard_normal(params.seed, RandomStream::Disturbance, k,
                                                 static_cast<std::uint64_t>(j));
      }
    }
    SupervisorOutput sup = supervisor ? supervisor(k, x, obs) : SupervisorOutput{};
    if (bank.size() < runtime::kMaxBits && (sup.controllers >> bank.size()) != 0) {
      throw InvalidArgument("simulate: the supervisor activated controller bits beyond the " +
                            std::to_string(bank.size()) + " controllers of the bank");
    }
    if (k == 0) {
      bank.on_switch(0, sup.controllers, law_state(x));
      fader.set_active(sup.controllers, tk, Eigen::VectorXd::Zero(n));
    } else if (sup.controllers != loop.active) {
      // u⁻ = the u2* applied just before the switch (errata E12).
      const Eigen::VectorXd xl = law_state(x);
      const Eigen::VectorXd before = fader.apply(tk, bank.signal(xl, loop.active));
      bank.on_switch(loop.active, sup.controllers, xl);
      fader.set_active(sup.controllers, tk, before);
      ++trace.controller_switches;
    }
    loop.active = sup.controllers;
    TraceSample row;
    row.t = tk;
    row.x = x;
    row.state = sup.state;
    row.observations = obs;
    row.controllers = sup.controllers;
    // u at the sample serves the trace row and, below, the first derivative of the
    // interval: the right-hand side at (t_k, x) with the new controller set is
    // exactly this u, so it is evaluated once.
    Eigen::VectorXd u_k;
    std::uint32_t piece_k = 0;
    {
      NavEval nav;
      BlendWeights w;
      double far_gain = 1.0;
      u_k = loop.control(x, tk, &nav, &w, &far_gain);
      piece_k = loop.piece(w, far_gain, tk);
      row.phi = nav.phi;
      row.beta = w.beta;
      row.u_norm = u_k.norm();
    }
    trace.samples.push_back(std::move(row));
    const Clearance c = clearance(nf, body, x);
    trace.min_pair_clearance = std::min(trace.min_pair_clearance, c.pair);
    trace.min_wall_clearance = std::min(trace.min_wall_clearance, c.wall);
    trace.min_obstacle_clearance = std::min(trace.min_obstacle_clearance, c.obstacle);
    // Convergence is the law's: a unicycle's off-axis point reaches the goal.
    const Eigen::VectorXd xg = law_state(x);
    double worst = 0.0;
    for (std::size_t i = 0; i < nf.robots(); ++i) {
      const auto s = static_cast<Eigen::Index>(2 * i);
      worst = std::max(worst, (xg.segment<2>(s) - goal.segment<2>(s)).norm());
    }
    if (worst <= params.goal_tolerance) {
      if (trace.converged_at < 0.0) trace.converged_at = tk;
      if (params.stop_at_convergence) {
        trace.reason = StopReason::Converged;
        break;
      }
    }
    if (k + 1 == samples) {
      trace.reason = trace.converged_at >= 0.0 ? StopReason::Converged : StopReason::Horizon;
      break;
    }
    // Integrate to the next sample.
    const double t_next = sample_time(std::int64_t{k} + 1);
    State xs(x.data(), x.data() + x.size());
    // The right-hand side changed at the sample (new controller set): the FSAL derivative
    // of the previous interval is stale, so start from a fresh one and pass it explicitly.
    State dxs(xs.size()), trial(xs.size()), dtrial(xs.size());
    double t = tk;
    loop.derivative(x.data(), u_k, dxs);
    const std::uint64_t evaluations_before = evaluations;
    if (check_stiff) {
      // The previous interval was expensive: is it stability (Note [stiff intervals])?
      check_stiff = false;
      Eigen::VectorXd xj = Eigen::Map<const Eigen::VectorXd>(xs.data(), x.size());
      Eigen::VectorXd fj = Eigen::Map<const Eigen::VectorXd>(dxs.data(), x.size());
      Eigen::MatrixXd J;
      Eigen::VectorXd dfdt;
      stiff_loop.remember(xj, tk, fj, true, piece_k);
      stiff_loop.start_step();
      stiff_loop.jacobian(xj, tk, fj, J, dfdt);
      // Dormand–Prince's mean trial step in that interval (six evaluations a step).
      const double h_explicit = params.sample_period * 6.0 /
                                static_cast<double>(std::max<std::uint64_t>(explicit_cost, 6));
      if (stiff_loop.radius * h_explicit > kStiffEntryRadius) {
        stiff = true;
        dt_stiff = params.sample_period;
      } else {
        cooldown = kStiffCooldown;
      }
    }
    const bool stiff_interval = stiff;
    if (stiff) {
      // Note [stiff intervals]: the same interval with the Rosenbrock method, for as long
      // as its steps stay in the smooth piece of f they start in.
      Eigen::VectorXd xr = Eigen::Map<const Eigen::VectorXd>(xs.data(), x.size());
      Eigen::VectorXd fr = Eigen::Map<const Eigen::VectorXd>(dxs.data(), x.size());
      Eigen::VectorXd xo;
      std::uint32_t piece_r = piece_k;
      bool crossed = false;
      while (t < t_next) {
        const double h = std::min(dt_stiff, t_next - t);
        const bool last = h == t_next - t;
        loop.infeasible_seen = false;
        stiff_loop.remember(xr, t, fr, true, piece_r);
        stiff_loop.start_step();
        const double err = rodas.step(stiff_loop, xr, fr, t, h, params.abs_tol, params.rel_tol, xo);
        const double t_end = last ? t_next : t + h;
        bool free = !loop.infeasible_seen;
        Eigen::VectorXd fo;
        if (free && !stiff_loop.left_piece) {
          // The end point's feasibility and piece; its f is the next step's first stage.
          stiff_loop.f(xo, t_end, fo);
          free = end_feasible;
        }
        if (stiff_loop.left_piece) {
          // A kink inside the step: the Jacobian does not describe it, nor does the error
          // estimate.  Dormand–Prince's error control takes the rest of the interval.
          ++trace.rejected_steps;
          crossed = true;
          break;
        }
        bool accepted = true;
        if (h <= params.min_step) {
          if (trace.forced_steps >= params.max_forced_steps) return tolerance_unmet(t);
          ++trace.forced_steps;
        } else {
          // The step-size rule of Hairer & Wanner (IV.8) for an order-3 estimate; a
          // non-finite error halves the step.
          accepted = err <= 1.0;
          const double fac =
              std::isfinite(err) ? std::clamp(std::pow(err, 0.25) / 0.9, 1.0 / 6.0, 5.0) : 2.0;
          double next = h / fac;
          if (accepted && stiff_rejected) next = std::min(next, h);
          stiff_rejected = !accepted;
          dt_stiff = std::max(next, params.min_step);
        }
        if (accepted && free) {
          std::swap(xr, xo);
          fr = fo;
          piece_r = last_piece;
          t = t_end;
          continue;
        }
        ++trace.rejected_steps;
        if (!free) {
          if (h <= params.min_step) return cannot_stay_free(xo, t + h);
          dt_stiff = std::max(h / 2.0, params.min_step);
        }
      }
      std::copy(xr.data(), xr.data() + xr.size(), xs.begin());
      std::copy(fr.data(), fr.data() + fr.size(), dxs.begin());
      if (!crossed && stiff_loop.radius * dt_stiff < kStiffExitRadius) stiff = false;
    }
    while (t < t_next) {
      const double h = std::min(dt, t_next - t);
      const bool last = h == t_next - t;
      double t_trial = t;
      loop.infeasible_seen = false;
      bool accepted = false;
      if (h <= params.min_step) {
        if (trace.forced_steps >= params.max_forced_steps) return tolerance_unmet(t);
        rk.do_step(loop, xs, dxs, t_trial, trial, dtrial, h);
        t_trial += h;
        accepted = true;
        ++trace.forced_steps;
      } else {
        double h_io = h;
        accepted = stepper.try_step(loop, xs, dxs, t_trial, trial, dtrial, h_io) == odeint::success;
        dt = accepted ? std::max(h_io, params.min_step) : h_io;
      }
      const Eigen::Map<const Eigen::VectorXd> xt(trial.data(),
                                                 static_cast<Eigen::Index>(trial.size()));
      // Dormand–Prince's last evaluation (the FSAL derivative) is the right-hand side at
      // the trial point itself, so its feasibility is the end point's, without another
      // evaluation of the navigation function.
      const bool free = !accepted || (!loop.infeasible_seen && end_feasible);
      if (accepted && free) {
        std::swap(xs, trial);
        std::swap(dxs, dtrial);
        t = last ? t_next : t_trial;
        continue;
      }
      ++trace.rejected_steps;
      if (!free) {
        if (h <= params.min_step) return cannot_stay_free(xt, t_trial);
        dt = std::max(h / 2.0, params.min_step);
      }
    }
    if (!stiff_interval) {
      if (cooldown > 0) {
        --cooldown;
      } else if (params.stiff_switching && evaluations - evaluations_before > kStiffEntry) {
        check_stiff = true;
        explicit_cost = evaluations - evaluations_before;
      }
    }
    x = Eigen::Map<const Eigen::VectorXd>(xs.data(), static_cast<Eigen::Index>(xs.size()));
    if (!x.allFinite()) {
      trace.reason = StopReason::NotFinite;
      trace.message = "non-finite state at t = " + std::to_string(t_next);
      trace.rhs_evaluations = evaluations;
      return trace;
    }
  }
  trace.rhs_evaluations = evaluations;
  return trace;
}

}  // namespace ltlc::control
