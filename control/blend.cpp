#include "control/blend.h"

#include <algorithm>
#include <cmath>

#include "frontend/diagnostic.h"

namespace ltlc::control {

double sat(double x) { return runtime::sat(x); }

double switch_ramp(double x, double a, double k) {
  if (!(k > 0.0)) throw InvalidArgument("switch function s_k: width k must be > 0");
  return runtime::switch_ramp(x, a, k);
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
  // The runtime's weights of the two reductions, which Eigen computes here.
  const runtime::BlendWeights<double> r = runtime::blend_weights_from(
      grad_phi.squaredNorm(), u2.dot(grad_phi), params.k1, params.eps1, params.eps2);
  return {r.c1, r.c2_minus, r.c2_plus, r.c2_plus_c3, r.beta};
}

Eigen::VectorXd global_control(const Eigen::VectorXd& grad_phi, const Eigen::VectorXd& u2,
                               const BlendParams& params, BlendWeights* weights) {
  const BlendWeights w = blend_weights(grad_phi, u2, params);
  if (weights != nullptr) *weights = w;
  Eigen::VectorXd u(grad_phi.size());
  runtime::global_control(grad_phi.data(), u2.data(), static_cast<std::size_t>(u.size()), params.k1,
                          w.beta, u.data());
  return u;
}

Eigen::VectorXd global_control(double phi, double goal_distance, const Eigen::VectorXd& grad_phi,
                               const Eigen::VectorXd& u2, const BlendParams& params,
                               BlendWeights* weights, double* sigma) {
  Eigen::VectorXd u;
  global_control(phi, goal_distance, grad_phi, u2, params, weights, sigma, u);
  return u;
}

void global_control(double phi, double goal_distance, const Eigen::VectorXd& grad_phi,
                    const Eigen::VectorXd& u2, const BlendParams& params, BlendWeights* weights,
                    double* sigma, Eigen::VectorXd& u) {
  const BlendWeights w = blend_weights(grad_phi, u2, params);
  if (weights != nullptr) *weights = w;
  const bool global_only = u2.isZero(0.0);
  const double s = runtime::far_field_gain(phi, grad_phi.norm(), goal_distance, global_only,
                                           params.k1, params.far_field_rate, params.far_field_phi);
  if (sigma != nullptr) *sigma = s;
  u.resize(grad_phi.size());
  // k1·σ is k1 itself when σ = 1, so runs the gain never touches are bit for bit unchanged.
  runtime::global_control(grad_phi.data(), u2.data(), static_cast<std::size_t>(u.size()),
                          params.k1 * s, w.beta, u.data());
}

Eigen::VectorXd fade(double tau, double eps3, const Eigen::VectorXd& u_minus,
                     const Eigen::VectorXd& u2) {
  Eigen::VectorXd out(u2.size());
  runtime::fade(tau, eps3, u_minus.data(), u2.data(), out.data(),
                static_cast<std::size_t>(u2.size()));
  return out;
}

Eigen::VectorXd fade_as_printed(double tau, double eps3, const Eigen::VectorXd& u_minus,
                                const Eigen::VectorXd& u2) {
  return switch_ramp(eps3 - tau, eps3, eps3) * u_minus + switch_ramp(tau, 0.0, eps3) * u2;
}

Fader::Fader(double eps3) : fader_(eps3) {
  if (!(eps3 > 0.0)) throw InvalidArgument("fading: eps3 must be > 0");
}

void Fader::set_active(runtime::Bits controllers, double t, const Eigen::VectorXd& u2_star_before) {
  fader_.set_active(controllers, t, u2_star_before);
}

Eigen::VectorXd Fader::apply(double t, const Eigen::VectorXd& u2) const {
  Eigen::VectorXd out(u2.size());
  fader_.apply(t, u2.data(), out.data(), static_cast<std::size_t>(u2.size()));
  return out;
}

}  // namespace ltlc::control
