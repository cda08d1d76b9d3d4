#include "control/blend.h"

#include <algorithm>
#include <cmath>

#include "frontend/diagnostic.h"

namespace ltlc::control {

double sat(double x) { return std::clamp(x, -1.0, 1.0); }

double switch_ramp(double x, double a, double k) {
  if (!(k > 0.0)) throw InvalidArgument("switch function s_k: width k must be > 0");
  return 0.5 * (sat((2.0 / k) * (x - a) - 1.0) + 1.0);
}

// Note [guarded c3]: eq. (5) prints c3 = s_1(N/p, 0) with N = k1‖∇φ‖² − ε1/2 and
// p = u2·∇φ, undefined at p = 0 (an orthogonal u2, u2 = 0, or ∇φ = 0). c3 only appears
// as c2+·c3 and c2+ = 0 for p ≤ 0, so the product is defined as 0 there (errata E11);
// for p > 0, s_1(N/p, 0) = clamp(N/p, 0, 1) equals 1 when N ≥ p and max(N, 0)/p otherwise,
// which needs no division in the first case and divides by p > 0 in the second.
BlendWeights blend_weights(const Eigen::VectorXd& grad_phi, const Eigen::VectorXd& u2,
                           const BlendParams& params) {
  if (grad_phi.size() != u2.size()) {
    throw InvalidArgument("blend_weights: gradient and u2 differ in size");
  }
  BlendWeights w;
  const double g2 = grad_phi.squaredNorm();
  const double budget = params.k1 * g2 - params.eps1 / 2.0;  // N
  const double p = u2.dot(grad_phi);
  w.c1 = switch_ramp(budget, params.eps1 / 2.0, params.eps1 / 2.0);
  w.c2_minus = switch_ramp(-p, 0.0, params.eps2);
  w.c2_plus = switch_ramp(p, 0.0, params.eps2);
  if (p > 0.0 && w.c1 > 0.0) {
    const double c3 = budget >= p ? 1.0 : std::max(budget, 0.0) / p;
    w.c2_plus_c3 = w.c2_plus * c3;
  }
  w.beta = w.c1 * (w.c2_minus + w.c2_plus_c3);
  return w;
}

Eigen::VectorXd global_control(const Eigen::VectorXd& grad_phi, const Eigen::VectorXd& u2,
                               const BlendParams& params, BlendWeights* weights) {
  const BlendWeights w = blend_weights(grad_phi, u2, params);
  if (weights != nullptr) *weights = w;
  Eigen::VectorXd u = -params.k1 * grad_phi;
  if (w.beta != 0.0) u += w.beta * u2;
  return u;
}

Eigen::VectorXd fade(double tau, double eps3, const Eigen::VectorXd& u_minus,
                     const Eigen::VectorXd& u2) {
  const double w_old = switch_ramp(eps3 - tau, 0.0, eps3);
  const double w_new = switch_ramp(tau, 0.0, eps3);
  if (w_old == 0.0) return u2;
  return w_old * u_minus + w_new * u2;
}

Eigen::VectorXd fade_as_printed(double tau, double eps3, const Eigen::VectorXd& u_minus,
                                const Eigen::VectorXd& u2) {
  return switch_ramp(eps3 - tau, eps3, eps3) * u_minus + switch_ramp(tau, 0.0, eps3) * u2;
}

Fader::Fader(double eps3) : eps3_(eps3) {
  if (!(eps3 > 0.0)) throw InvalidArgument("fading: eps3 must be > 0");
}

void Fader::set_active(std::uint64_t controllers, double t,
                       const Eigen::VectorXd& u2_star_before) {
  if (!initialised_) {
    initialised_ = true;
    active_ = controllers;
    return;
  }
  if (controllers == active_) return;
  active_ = controllers;
  has_switched_ = true;
  t_tr_ = t;
  u_minus_ = u2_star_before;
  ++switches_;
}

Eigen::VectorXd Fader::apply(double t, const Eigen::VectorXd& u2) const {
  if (!has_switched_) return u2;
  return fade(t - t_tr_, eps3_, u_minus_, u2);
}

}  // namespace ltlc::control
