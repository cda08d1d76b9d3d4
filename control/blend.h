#pragma once
/// \file
/// The blended global controller "G" of paper Sec. IV: u = −k1∇φ + β·u2* (eq. 5/7), the
/// switch functions of eqs. (3)-(4), and the fading function of eq. (6) as corrected in
/// docs/errata.md E12.

#include <Eigen/Core>

#include "control/params.h"
#include "runtime/ltlc_runtime.h"

namespace ltlc::control {

/// sat(x) of eq. (3): clamp(x, −1, 1).
double sat(double x);
/// s_k(x, a) = ½(sat((2/k)(x − a) − 1) + 1) of eq. (4), i.e. clamp((x − a)/k, 0, 1):
/// a ramp from 0 at x = a to 1 at x = a + k. Throws InvalidArgument if k ≤ 0.
double switch_ramp(double x, double a, double k);

/// The weights of eq. (5) at one point.
struct BlendWeights {
  double c1 = 0.0;          ///< s_{ε1/2}(k1‖∇φ‖² − ε1/2, ε1/2)
  double c2_minus = 0.0;    ///< s_{ε2}(−u2·∇φ, 0)
  double c2_plus = 0.0;     ///< s_{ε2}(u2·∇φ, 0)
  double c2_plus_c3 = 0.0;  ///< c2+·c3, guarded (errata E11, docs/navigation.md §8.5)
  double beta = 0.0;        ///< c1·(c2− + c2+·c3)
};

/// β of eq. (5) for gradient ∇φ and secondary signal u2. Never divides unless
/// u2·∇φ > 0 and c1 > 0, so it is finite for every finite input.
BlendWeights blend_weights(const Eigen::VectorXd& grad_phi, const Eigen::VectorXd& u2,
                           const BlendParams& params);

/// u = −k1∇φ + β·u2 (eq. 7 with u2 = u2*). `weights`, if given, receives the weights.
Eigen::VectorXd global_control(const Eigen::VectorXd& grad_phi, const Eigen::VectorXd& u2,
                               const BlendParams& params, BlendWeights* weights = nullptr);

/// u = −k1·σ·∇φ + β·u2 with the far-field gain σ = runtime::far_field_gain of
/// docs/navigation.md, "The flat far field", at φ and ‖x − g‖ = goal_distance (σ = 1, the
/// function above, where the gradient term is faster than far_field_rate·‖x − g‖ or the
/// gain does not act).  β is that of k1.
Eigen::VectorXd global_control(double phi, double goal_distance, const Eigen::VectorXd& grad_phi,
                               const Eigen::VectorXd& u2, const BlendParams& params,
                               BlendWeights* weights = nullptr, double* sigma = nullptr);
/// The same into `u` (resized to ∇φ's size; no allocation once it has that size).
void global_control(double phi, double goal_distance, const Eigen::VectorXd& grad_phi,
                    const Eigen::VectorXd& u2, const BlendParams& params, BlendWeights* weights,
                    double* sigma, Eigen::VectorXd& u);

/// Corrected eq. (6): u2*(τ) = (1 − τ/ε3)·u⁻ + (τ/ε3)·u2 for 0 ≤ τ ≤ ε3, u2 afterwards
/// (weights s_{ε3}(ε3 − τ, 0) and s_{ε3}(τ, 0)).
Eigen::VectorXd fade(double tau, double eps3, const Eigen::VectorXd& u_minus,
                     const Eigen::VectorXd& u2);
/// Eq. (6) exactly as printed, with old-signal weight s_{ε3}(ε3 − τ, ε3) = 0 for all
/// τ ≥ 0 (errata E12). Kept only to document and test the difference.
Eigen::VectorXd fade_as_printed(double tau, double eps3, const Eigen::VectorXd& u_minus,
                                const Eigen::VectorXd& u2);

/// Tracks t_Tr and u⁻ (errata E12): a fade starts whenever the *set of active secondary
/// controllers* changes, from the u2* that was applied just before the change.  The
/// runtime's state machine (runtime/ltlc_runtime.h, section 5) over Eigen vectors.
class Fader {
 public:
  explicit Fader(double eps3);
  /// Declares the active set `controllers` from time t on. If it differs from the
  /// previous set, t_Tr = t and u⁻ = u2*(t⁻) (the output just before, frozen).
  /// The first call only records the set (no fade from nothing).
  void set_active(runtime::Bits controllers, double t, const Eigen::VectorXd& u2_star_before);
  /// u2*(t) for the current controllers' raw signal u2(t).
  Eigen::VectorXd apply(double t, const Eigen::VectorXd& u2) const;
  /// The same into `out` (n entries; may alias u2).
  void apply(double t, const double* u2, double* out, std::size_t n) const {
    fader_.apply(t, u2, out, n);
  }
  runtime::Bits active() const { return fader_.active(); }
  bool fading(double t) const { return fader_.fading(t); }
  double switch_time() const { return fader_.switch_time(); }
  std::uint32_t switch_count() const { return fader_.switch_count(); }

 private:
  runtime::Fader<double, Eigen::VectorXd, runtime::Bits> fader_;
};

}  // namespace ltlc::control
