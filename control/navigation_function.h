#pragma once
/// \file
/// Multi-robot navigation functions φ : F → [0, 1] (paper Sec. IV, refs [7],[8];
/// the construction and its numerics are specified in shared/research/mrnf.md).
///
///   φ = γ̂ / (γ̂^k + Ĝ)^{1/k},   evaluated as exp(ln γ̂ − ln Ĝ/k − softplus(ln r)/k),
///   r = γ̂^k/Ĝ, with ln Ĝ a sum of logarithms (never a product: mrnf.md §8.1).
///
/// Three obstacle functions Ĝ (NavKind):
///  * Printed:    G·β_0 with G = Π_R g_R over all 2^{|P|}−1 relations (mrnf.md §3).
///  * Normalised: (Π_R g_R(β̂)/G_far)·Π_i w_i, saturated proximities (mrnf.md §5; default).
///  * Pairwise:   Π_{pairs closer than d_s} ĝ_1(β̂_ij)/ĝ_1(1) · Π_i w_i (docs/control.md).
///
/// Every kind returns φ = 1, ∇φ = 0 and feasible = false outside the open free space
/// (any β_ij ≤ 0 or β_0i ≤ 0, or a non-finite coordinate).

#include <Eigen/Core>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "control/dual.h"
#include "control/params.h"

namespace ltlc::control {

/// φ, ∇φ ∈ R^{2m} and the free-space flag of one evaluation.
struct NavEval {
  double phi = 1.0;
  Eigen::VectorXd grad;
  bool feasible = false;
};

/// The same for a generic scalar (Dual numbers in the tests).
template <class T>
struct NavEvalT {
  T phi = T(1.0);
  std::vector<T> grad;  ///< empty unless requested
  bool feasible = false;
  std::uint32_t close_pairs = 0;  ///< Pairwise: pairs closer than d_s (0 for the other kinds)
};

/// The logarithmic pieces of φ at x, for tests and measurements.
template <class T>
struct LogTermsT {
  bool feasible = false;
  T ln_gamma_hat = T(0.0);  ///< ln(γ_d/γ_ref); −∞ at the goal
  T ln_G = T(0.0);          ///< Σ_R ln g_R, or Σ_{close p} ln(ĝ_1(β̂_p)/ĝ_1(1)) (Pairwise)
  T ln_G_far = T(0.0);      ///< the normalising constant subtracted from ln_G (0 for Printed)
  T ln_workspace = T(0.0);  ///< Σ_i ln β_0i (Printed) or Σ_i ln w_i
  T ln_G_hat() const { return ln_G - ln_G_far + ln_workspace; }
};

/// A navigation function for one team, workspace and parameter set. Construction
/// precomputes the relations (bitmasks over pairs, mrnf.md §8.7); evaluation is const
/// and thread-safe.
class NavigationFunction {
 public:
  /// Validates (see validate()) and precomputes. Printed/Normalised need m ≤ 6
  /// (2^15 − 1 relations); Pairwise has no limit. Throws InvalidArgument.
  NavigationFunction(Team team, Workspace workspace, NavParams params);

  const Team& team() const { return team_; }
  const Workspace& workspace() const { return workspace_; }
  const NavParams& params() const { return params_; }
  std::size_t robots() const { return team_.size(); }
  std::size_t dimension() const { return 2 * team_.size(); }
  /// Number of relations 2^{|P|} − 1 (0 for Pairwise).
  std::size_t relation_count() const { return relation_count_; }
  /// ln G_far: ln Π_R g_R at β̂ ≡ 1 (Normalised); 0 for Printed, and 0 for Pairwise,
  /// whose ln_G is already relative (Σ over close pairs of ln(ĝ_1(β̂)/ĝ_1(1))).
  double log_g_far() const { return ln_g_far_; }
  /// The goal configuration g stacked as x.
  Eigen::VectorXd goal() const;

  /// φ, ∇φ and feasibility in one call.
  NavEval evaluate(const Eigen::VectorXd& x) const;
  /// φ alone (cheaper: no gradient pass).
  double value(const Eigen::VectorXd& x) const;
  LogTermsT<double> log_terms(const Eigen::VectorXd& x) const;
  /// (b_R, g_R) for every relation in bitmask order (Printed/Normalised; tests).
  std::vector<std::pair<double, double>> relation_values(const Eigen::VectorXd& x) const;

  /// Generic-scalar evaluation (x has 2m entries). The gradient is computed only if
  /// `want_gradient`; it is the hand-written chain rule of mrnf.md §6, not autodiff.
  template <class T>
  NavEvalT<T> evaluate_generic(std::span<const T> x, bool want_gradient) const;
  template <class T>
  LogTermsT<T> log_terms_generic(std::span<const T> x) const;

 private:
  template <class T>
  struct Work;
  template <class T>
  bool pair_terms(std::span<const T> x, Work<T>& w) const;
  template <class T>
  void relation_obstacle(Work<T>& w, bool want_gradient,
                         std::vector<std::pair<double, double>>* dump) const;
  template <class T>
  void pairwise_obstacle(Work<T>& w, bool want_gradient) const;
  template <class T>
  bool evaluate_logs(std::span<const T> x, Work<T>& w, bool want_gradient,
                     std::vector<std::pair<double, double>>* dump) const;

  Team team_;
  Workspace workspace_;
  NavParams params_;
  std::vector<std::uint32_t> pair_i_, pair_j_;  ///< the pairs P, lexicographic
  std::vector<double> beta_s_;                  ///< d_s² − (r_i + r_j)² per pair
  std::vector<double> contact_;                 ///< (r_i + r_j)² per pair
  std::vector<double> wall_;                    ///< (R_W − r_i)² per robot
  std::vector<std::uint32_t> level_size_;       ///< C(|P|, l), l = 0..|P|
  std::size_t relation_count_ = 0;
  double ln_g_far_ = 0.0;
};

// ---------------------------------------------------------------------------------------
// Implementation (templates). Notation follows mrnf.md §6.

/// Throws InvalidArgument (out of line to keep the templates light).
[[noreturn]] void throw_nav_dimension_mismatch(std::size_t got, std::size_t want);

namespace detail {

/// ln(e^a + e^b), stable for large |a − b| and for a or b = −∞.
template <class T>
T log_add_exp(const T& a, const T& b) {
  using std::exp;
  using std::log1p;
  if (value_of(a) == -std::numeric_limits<double>::infinity()) return b;
  if (value_of(b) == -std::numeric_limits<double>::infinity()) return a;
  if (value_of(a) >= value_of(b)) return a + log1p(exp(b - a));
  return b + log1p(exp(a - b));
}

/// softplus(y) = ln(1 + e^y), stable for ±large y; softplus(−∞) = 0.
template <class T>
T softplus(const T& y) {
  using std::exp;
  using std::log1p;
  if (value_of(y) > 0.0) return y + log1p(exp(-y));
  return log1p(exp(y));
}

/// The C² saturation σ(z) = 1 − (1 − min(z,1))³ (mrnf.md §5.2) and σ′.
template <class T>
T saturate(const T& z) {
  if (value_of(z) >= 1.0) return T(1.0);
  T u = T(1.0) - z;
  return T(1.0) - u * u * u;
}
template <class T>
T saturate_slope(const T& z) {
  if (value_of(z) >= 1.0) return T(0.0);
  T u = T(1.0) - z;
  return T(3.0) * u * u;
}

}  // namespace detail

template <class T>
struct NavigationFunction::Work {
  // pair level
  std::vector<T> bh;     ///< β̂_p (Printed: β_p)
  std::vector<T> dbh;    ///< dβ̂_p/dβ_p
  std::vector<T> dx, dy; ///< x_i − x_j per pair
  std::vector<std::uint32_t> close;  ///< Pairwise: indices of close pairs into pi/pj
  std::vector<std::uint32_t> pi, pj; ///< Pairwise: the close pairs themselves
  // obstacle
  T ln_G = T(0.0);
  std::vector<T> weight;  ///< W_p = ∂ ln G / ∂ β̂_p
  // workspace
  std::vector<T> qx, qy, beta0;
  T ln_ws = T(0.0);
};

template <class T>
bool NavigationFunction::pair_terms(std::span<const T> x, Work<T>& w) const {
  const std::size_t m = robots();
  for (std::size_t c = 0; c < 2 * m; ++c) {
    if (!std::isfinite(value_of(x[c]))) return false;
  }
  // Workspace: β_0i = (R_W − r_i)² − ‖x_i − c‖² (mrnf.md 3.7).
  w.qx.resize(m);
  w.qy.resize(m);
  w.beta0.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    w.qx[i] = x[2 * i] - T(workspace_.centre.x());
    w.qy[i] = x[2 * i + 1] - T(workspace_.centre.y());
    w.beta0[i] = T(wall_[i]) - (w.qx[i] * w.qx[i] + w.qy[i] * w.qy[i]);
    if (!(value_of(w.beta0[i]) > 0.0)) return false;
  }
  const bool saturated = params_.kind != NavKind::Printed;
  auto add_pair = [&](std::size_t p, std::uint32_t i, std::uint32_t j) -> bool {
    T dx = x[2 * i] - x[2 * j];
    T dy = x[2 * i + 1] - x[2 * j + 1];
    T beta = dx * dx + dy * dy - T(contact_[p]);
    if (!(value_of(beta) > 0.0)) return false;
    w.dx[p] = dx;
    w.dy[p] = dy;
    if (saturated) {
      T z = beta / T(beta_s_[p]);
      w.bh[p] = detail::saturate(z);
      w.dbh[p] = detail::saturate_slope(z) / T(beta_s_[p]);
    } else {
      w.bh[p] = beta;
      w.dbh[p] = T(1.0);
    }
    return true;
  };
  if (params_.kind != NavKind::Pairwise) {
    const std::size_t np = pair_i_.size();
    w.bh.resize(np);
    w.dbh.resize(np);
    w.dx.resize(np);
    w.dy.resize(np);
    for (std::size_t p = 0; p < np; ++p) {
      if (!add_pair(p, pair_i_[p], pair_j_[p])) return false;
    }
    return true;
  }
  // Pairwise: Note [pairwise grid] in navigation_function.cpp. Cells of side d_s hold
  // robots sorted by cell key; a pair closer than d_s lies in the same or a neighbouring
  // cell. Contact (distance ≤ r_i + r_j < d_s) is detected by the same search.
  const double ds = params_.d_s;
  std::vector<std::pair<std::int64_t, std::uint32_t>> cells(m);
  auto key = [](std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffffLL); };
  std::vector<std::int64_t> cxs(m), cys(m);
  for (std::size_t i = 0; i < m; ++i) {
    cxs[i] = static_cast<std::int64_t>(std::floor(value_of(w.qx[i]) / ds));
    cys[i] = static_cast<std::int64_t>(std::floor(value_of(w.qy[i]) / ds));
    cells[i] = {key(cxs[i], cys[i]), static_cast<std::uint32_t>(i)};
  }
  std::sort(cells.begin(), cells.end());
  w.pi.clear();
  w.pj.clear();
  for (std::size_t i = 0; i < m; ++i) {
    for (std::int64_t ox = -1; ox <= 1; ++ox) {
      for (std::int64_t oy = -1; oy <= 1; ++oy) {
        const std::int64_t k = key(cxs[i] + ox, cys[i] + oy);
        auto lo = std::lower_bound(cells.begin(), cells.end(),
                                   std::pair<std::int64_t, std::uint32_t>{k, 0});
        for (auto it = lo; it != cells.end() && it->first == k; ++it) {
          const std::uint32_t j = it->second;
          if (j <= i) continue;
          const double ddx = value_of(x[2 * i]) - value_of(x[2 * j]);
          const double ddy = value_of(x[2 * i + 1]) - value_of(x[2 * j + 1]);
          if (ddx * ddx + ddy * ddy < ds * ds) {
            w.pi.push_back(static_cast<std::uint32_t>(i));
            w.pj.push_back(j);
          }
        }
      }
    }
  }
  // Deterministic order (i, j) so that sums do not depend on the cell layout.
  std::vector<std::size_t> order(w.pi.size());
  for (std::size_t q = 0; q < order.size(); ++q) order[q] = q;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(w.pi[a], w.pj[a]) < std::pair(w.pi[b], w.pj[b]);
  });
  std::vector<std::uint32_t> pi(order.size()), pj(order.size());
  for (std::size_t q = 0; q < order.size(); ++q) {
    pi[q] = w.pi[order[q]];
    pj[q] = w.pj[order[q]];
  }
  w.pi = std::move(pi);
  w.pj = std::move(pj);
  const std::size_t nc = w.pi.size();
  w.bh.resize(nc);
  w.dbh.resize(nc);
  w.dx.resize(nc);
  w.dy.resize(nc);
  // contact_ / beta_s_ are per pair only for the relation kinds; recompute here.
  for (std::size_t q = 0; q < nc; ++q) {
    const std::uint32_t i = w.pi[q], j = w.pj[q];
    const double rr = team_.radii[i] + team_.radii[j];
    T dx = x[2 * i] - x[2 * j];
    T dy = x[2 * i + 1] - x[2 * j + 1];
    T beta = dx * dx + dy * dy - T(rr * rr);
    if (!(value_of(beta) > 0.0)) return false;
    const double bs = ds * ds - rr * rr;
    T z = beta / T(bs);
    w.dx[q] = dx;
    w.dy[q] = dy;
    w.bh[q] = detail::saturate(z);
    w.dbh[q] = detail::saturate_slope(z) / T(bs);
  }
  return true;
}

template <class T>
void NavigationFunction::relation_obstacle(Work<T>& w, bool want_gradient,
                                           std::vector<std::pair<double, double>>* dump) const {
  using std::exp;
  using std::log;
  const std::size_t np = pair_i_.size();
  const std::size_t nrel = relation_count_;
  const T lambda(params_.lambda);
  const double inv_h = 1.0 / params_.h;
  // RPF b_R = Σ_{p∈R} β̂_p by the lowest-bit recurrence; S_l = Σ_{R∈L_l} ln b_R.
  std::vector<T> b(nrel + 1), lnb(nrel + 1);
  std::vector<T> S(np + 1, T(0.0));
  b[0] = T(0.0);
  for (std::size_t R = 1; R <= nrel; ++R) {
    const auto low = static_cast<std::size_t>(std::countr_zero(static_cast<std::uint32_t>(R)));
    b[R] = b[R & (R - 1)] + w.bh[low];
    lnb[R] = log(b[R]);
    S[std::popcount(static_cast<std::uint32_t>(R))] += lnb[R];
  }
  // RVF g_R = b + λρ, ρ = b/(b + C), C = B_{R^c}^{1/h} = exp((S_l − ln b)/h) (mrnf.md 3.5,
  // §6.3-6.4), all through L = ln(b + C) so that C may over- or underflow harmlessly.
  std::vector<T> a_coef, tau_b;  // (∂g/∂b)/g and τ_R/b_R
  std::vector<T> kappa;
  if (want_gradient) {
    a_coef.resize(nrel + 1);
    tau_b.resize(nrel + 1);
    kappa.assign(np + 1, T(0.0));
  }
  T ln_G(0.0);
  for (std::size_t R = 1; R <= nrel; ++R) {
    const int l = std::popcount(static_cast<std::uint32_t>(R));
    const bool single = level_size_[static_cast<std::size_t>(l)] == 1;
    const T lnC = single ? T(0.0) : (S[static_cast<std::size_t>(l)] - lnb[R]) * T(inv_h);
    const T L = detail::log_add_exp(lnb[R], lnC);
    const T rho = exp(lnb[R] - L);
    const T one_minus_rho = exp(lnC - L);
    const T g = b[R] + lambda * rho;
    ln_G += log(g);
    if (dump != nullptr) dump->emplace_back(value_of(b[R]), value_of(g));
    if (want_gradient) {
      const T inv_bc = exp(-L);  // 1/(b + C)
      a_coef[R] = (T(1.0) + lambda * one_minus_rho * inv_bc) / g;
      if (single) {
        tau_b[R] = T(0.0);
      } else {
        const T tau = -lambda * rho * one_minus_rho * T(inv_h) / g;
        tau_b[R] = -lambda * one_minus_rho * inv_bc * T(inv_h) / g;
        kappa[static_cast<std::size_t>(l)] += tau;
      }
    }
  }
  w.ln_G = ln_G;
  if (!want_gradient) return;
  // Pair weights (mrnf.md §6.5): ω_R = a_R − τ_R/b_R + κ_l/b_R, W_p = Σ_{R∋p} ω_R.
  w.weight.assign(np, T(0.0));
  for (std::size_t R = 1; R <= nrel; ++R) {
    const auto l = static_cast<std::size_t>(std::popcount(static_cast<std::uint32_t>(R)));
    const T omega = a_coef[R] - tau_b[R] + kappa[l] / b[R];
    for (auto bits = static_cast<std::uint32_t>(R); bits != 0; bits &= bits - 1) {
      w.weight[static_cast<std::size_t>(std::countr_zero(bits))] += omega;
    }
  }
}

template <class T>
void NavigationFunction::pairwise_obstacle(Work<T>& w, bool want_gradient) const {
  using std::log;
  // ĝ_1(b) = b + λ b/(b + 1): the RVF of a level with a single relation (C = 1).
  const T lambda(params_.lambda);
  const std::size_t nc = w.pi.size();
  T ln_G(0.0);
  if (want_gradient) w.weight.assign(nc, T(0.0));
  for (std::size_t q = 0; q < nc; ++q) {
    const T b = w.bh[q];
    const T bp1 = b + T(1.0);
    const T g = b + lambda * b / bp1;
    ln_G += log(g);
    if (want_gradient) w.weight[q] = (T(1.0) + lambda / (bp1 * bp1)) / g;
  }
  // Relative to the far value: pairs beyond d_s have ĝ_1(1)/ĝ_1(1) = 1 and are skipped.
  const double far = std::log(1.0 + params_.lambda / 2.0);
  w.ln_G = ln_G - T(static_cast<double>(nc) * far);
}


template <class T>
bool NavigationFunction::evaluate_logs(std::span<const T> x, Work<T>& w, bool want_gradient,
                                       std::vector<std::pair<double, double>>* dump) const {
  using std::log;
  if (!pair_terms(x, w)) return false;
  if (params_.kind == NavKind::Pairwise) {
    pairwise_obstacle(w, want_gradient);
  } else {
    relation_obstacle(w, want_gradient, dump);
  }
  // Workspace: ln β_0i (Printed) or ln w_i = ln β_0i − ln (R_W − r_i)² (mrnf.md §5.2).
  const bool normalised = params_.kind != NavKind::Printed;
  T ln_ws(0.0);
  for (std::size_t i = 0; i < robots(); ++i) {
    ln_ws += log(w.beta0[i]);
    if (normalised) ln_ws -= T(std::log(wall_[i]));
  }
  w.ln_ws = ln_ws;
  return true;
}

template <class T>
LogTermsT<T> NavigationFunction::log_terms_generic(std::span<const T> x) const {
  using std::log;
  LogTermsT<T> out;
  Work<T> w;
  if (!evaluate_logs(x, w, false, nullptr)) return out;
  out.feasible = true;
  T gamma(0.0);
  for (std::size_t i = 0; i < robots(); ++i) {
    const T ex = x[2 * i] - T(team_.goals[i].x());
    const T ey = x[2 * i + 1] - T(team_.goals[i].y());
    gamma += ex * ex + ey * ey;
  }
  const double gamma_ref = params_.kind == NavKind::Printed ? 1.0 : params_.gamma_ref;
  out.ln_gamma_hat = value_of(gamma) == 0.0 ? T(-std::numeric_limits<double>::infinity())
                                            : log(gamma / T(gamma_ref));
  out.ln_G = w.ln_G;
  out.ln_G_far = T(ln_g_far_);
  out.ln_workspace = w.ln_ws;
  return out;
}

template <class T>
NavEvalT<T> NavigationFunction::evaluate_generic(std::span<const T> x,
                                                 bool want_gradient) const {
  using std::exp;
  using std::log;
  if (x.size() != dimension()) throw_nav_dimension_mismatch(x.size(), dimension());
  NavEvalT<T> out;
  const std::size_t n = dimension();
  if (want_gradient) out.grad.assign(n, T(0.0));
  Work<T> w;
  if (!evaluate_logs(x, w, want_gradient, nullptr)) return out;  // φ = 1, ∇φ = 0
  out.feasible = true;
  out.close_pairs = static_cast<std::uint32_t>(
      params_.kind == NavKind::Pairwise ? w.pi.size() : 0);
  const double gamma_ref = params_.kind == NavKind::Printed ? 1.0 : params_.gamma_ref;
  const T k(params_.k);
  // γ̂ and ∇γ̂ = 2(x − g)/γ_ref.
  T gamma(0.0);
  std::vector<T> dgamma(n);
  for (std::size_t i = 0; i < robots(); ++i) {
    const T ex = x[2 * i] - T(team_.goals[i].x());
    const T ey = x[2 * i + 1] - T(team_.goals[i].y());
    gamma += ex * ex + ey * ey;
    dgamma[2 * i] = T(2.0 / gamma_ref) * ex;
    dgamma[2 * i + 1] = T(2.0 / gamma_ref) * ey;
  }
  const T gamma_hat = gamma / T(gamma_ref);
  const T ln_G_hat = w.ln_G - T(ln_g_far_) + w.ln_ws;
  // φ = exp(ln γ̂ − ln Ĝ/k − softplus(ln r)/k), ln r = k ln γ̂ − ln Ĝ (mrnf.md §8.2).
  T sp(0.0);
  if (value_of(gamma_hat) == 0.0) {
    out.phi = T(0.0);
  } else {
    const T ln_gamma_hat = log(gamma_hat);
    sp = detail::softplus(k * ln_gamma_hat - ln_G_hat);
    out.phi = exp(ln_gamma_hat - ln_G_hat / k - sp / k);
    if (value_of(out.phi) > 1.0) out.phi = T(1.0);  // rounding only
  }
  if (!want_gradient) return out;
  // ∇ ln Ĝ = Σ_p W_p ∇β̂_p + Σ_i ∇ ln β_0i (mrnf.md §6.5-6.6).
  std::vector<T> dlnG(n, T(0.0));
  const bool pairwise = params_.kind == NavKind::Pairwise;
  const std::size_t npairs = pairwise ? w.pi.size() : pair_i_.size();
  for (std::size_t p = 0; p < npairs; ++p) {
    const std::size_t i = pairwise ? w.pi[p] : pair_i_[p];
    const std::size_t j = pairwise ? w.pj[p] : pair_j_[p];
    const T c = T(2.0) * w.weight[p] * w.dbh[p];
    const T gx = c * w.dx[p];
    const T gy = c * w.dy[p];
    dlnG[2 * i] += gx;
    dlnG[2 * i + 1] += gy;
    dlnG[2 * j] -= gx;
    dlnG[2 * j + 1] -= gy;
  }
  for (std::size_t i = 0; i < robots(); ++i) {
    const T c = T(-2.0) / w.beta0[i];
    dlnG[2 * i] += c * w.qx[i];
    dlnG[2 * i + 1] += c * w.qy[i];
  }
  // ∇φ = Ĝ^{−1/k}(1 + r)^{−1/k−1} (∇γ̂ − (γ̂/k)∇ ln Ĝ), finite at γ̂ = 0 (mrnf.md §6.7).
  const T factor = exp(-ln_G_hat / k - (T(1.0) + T(1.0) / k) * sp);
  for (std::size_t c = 0; c < n; ++c) {
    out.grad[c] = factor * (dgamma[c] - gamma_hat / k * dlnG[c]);
  }
  return out;
}

extern template NavEvalT<double> NavigationFunction::evaluate_generic<double>(
    std::span<const double>, bool) const;
extern template LogTermsT<double> NavigationFunction::log_terms_generic<double>(
    std::span<const double>) const;

}  // namespace ltlc::control
