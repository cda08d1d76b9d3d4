#pragma once
/// \file
/// Multi-robot navigation functions φ : F → [0, 1] (paper Sec. IV, refs [7],[8];
/// the construction and its numerics are in docs/navigation.md).
///
///   φ = γ̂ / (γ̂^k + Ĝ)^{1/k},   evaluated as exp(ln γ̂ − ln Ĝ/k − softplus(ln r)/k),
///   r = γ̂^k/Ĝ, with ln Ĝ a sum of logarithms (never a product).
///
/// Three obstacle functions Ĝ (NavKind):
///  * Printed:    G·β_0 with G = Π_R g_R over all 2^{|P|}−1 relations.
///  * Normalised: (Π_R g_R(β̂)/G_far)·Π_i w_i, saturated proximities (the default).
///  * Pairwise:   Π_{pairs closer than d_s} ĝ_1(β̂_ij)/ĝ_1(1) · Π_i w_i.
///
/// Static obstacles add one factor per (robot, obstacle) pair, and a rectangular workspace
/// replaces β_0i by the product of the side distances (docs/navigation.md, "Obstacles",
/// "Rectangular workspace").
///
/// Every kind returns φ = 1, ∇φ = 0 and feasible = false outside the open free space
/// (any β_ij ≤ 0, β_0i ≤ 0 or robot–obstacle contact, or a non-finite coordinate).

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "control/dual.h"
#include "control/params.h"
#include "runtime/ltlc_runtime.h"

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

/// A navigation function for one team, workspace and parameter set: the runtime's
/// (runtime/ltlc_runtime.h, section 6) with ltlc's validation, the precomputed pair and
/// relation tables (Note [relations] in navigation_function.cpp) and, for the pairwise form,
/// a grid neighbour search (Note [pairwise grid]).  Evaluation is const and thread-safe.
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
  /// The same without allocating: φ returned, ∇φ into `grad` (dimension() entries), the
  /// feasibility into `feasible`; x has dimension() entries.
  double evaluate(const double* x, double* grad, bool& feasible) const;
  /// φ alone (cheaper: no gradient pass).
  double value(const Eigen::VectorXd& x) const;
  LogTermsT<double> log_terms(const Eigen::VectorXd& x) const;
  /// (b_R, g_R) for every relation in bitmask order (Printed/Normalised; tests).
  std::vector<std::pair<double, double>> relation_values(const Eigen::VectorXd& x) const;

  /// Generic-scalar evaluation (x has 2m entries). The gradient is computed only if
  /// `want_gradient`; it is the runtime's hand-written chain rule, not autodiff.
  template <class T>
  NavEvalT<T> evaluate_generic(std::span<const T> x, bool want_gradient) const;
  template <class T>
  LogTermsT<T> log_terms_generic(std::span<const T> x) const;

 private:
  using Pair = runtime::NavPair<std::uint32_t>;
  template <class T>
  struct Work;
  /// The runtime's view of this function; `pairs` replaces the pair table (Pairwise: the
  /// candidates of the grid search).
  runtime::NavModel<Pair> model(const Pair* pairs, std::size_t num_pairs,
                                const Pair* obstacle_pairs, std::size_t num_obstacle_pairs) const;
  /// Pairwise: the pairs whose centres are closer than d_s, in lexicographic order.
  std::vector<Pair> close_pairs(std::span<const double> x) const;
  /// Pairwise: the (robot, obstacle) pairs whose gap is below d_s, in lexicographic order
  /// (Note [pairwise grid]).
  std::vector<Pair> close_obstacle_pairs(std::span<const double> x) const;
  template <class T>
  runtime::NavValue<T> run(std::span<const T> x, T* grad, T* relation_g) const;

  Team team_;
  Workspace workspace_;
  NavParams params_;
  std::vector<double> goal_;                  ///< g stacked like x
  std::vector<double> wall_, ln_wall_;        ///< (R_W − r_i)² and its logarithm per robot
  std::vector<Pair> pairs_;                   ///< the pairs P, lexicographic (relation kinds)
  std::vector<std::uint8_t> relation_level_;  ///< |R| per relation bitmask (index 0 unused)
  std::vector<std::uint8_t> relation_low_;    ///< lowest pair of R
  std::vector<std::uint32_t> level_size_;     ///< C(|P|, l), l = 0..|P|
  std::size_t relation_count_ = 0;
  double ln_g_far_ = 0.0;
  std::vector<Pair> obstacle_pairs_;     ///< every (robot, obstacle) pair, lexicographic
  std::vector<double> obstacle_centre_;  ///< (x, y) per obstacle
  std::vector<double> radius_;           ///< r_i
  /// Pairwise: obstacles by grid cell (key, obstacle), sorted, and the obstacles too large
  /// to bucket, which are candidates for every robot.
  std::vector<std::pair<std::int64_t, std::uint32_t>> obstacle_cells_;
  std::vector<std::uint32_t> obstacle_everywhere_;
};

// ---------------------------------------------------------------------------------------
// Implementation (templates).

/// Throws InvalidArgument (out of line to keep the templates light).
[[noreturn]] void throw_nav_dimension_mismatch(std::size_t got, std::size_t want);

template <class T>
struct NavigationFunction::Work {
  std::vector<T> qx, qy, beta0, bh, dbh, dx, dy, weight, level_sum, kappa, b, part, dgamma, dlnG;
  std::vector<std::uint32_t> close;
  /// The sizes reset() last gave the arrays (the constructor's count as unknown).
  std::size_t robots_ = ~std::size_t{0}, pairs_ = 0, relations_ = 0;
  Work() = default;
  Work(std::size_t robots, std::size_t pairs, std::size_t relations)
      : qx(robots),
        qy(robots),
        beta0(robots),
        bh(pairs + 1),
        dbh(pairs + 1),
        dx(pairs + 1),
        dy(pairs + 1),
        weight(pairs + 1),
        level_sum(pairs + 1),
        kappa(pairs + 1),
        b(relations + 1),
        part(relations + 1),
        dgamma(2 * robots),
        dlnG(2 * robots),
        close(pairs + 1) {}
  /// The same sizes, reusing the storage: an evaluation allocates nothing once a thread
  /// has done one.  Not zero-filled: runtime::navigation writes every entry it reads
  /// (the relation terms start their accumulators themselves), and the fill was 8 % of a
  /// closed loop's instructions.
  void reset(std::size_t robots, std::size_t pairs, std::size_t relations) {
    // The sizes of the previous evaluation are usually the ones asked for (a closed loop
    // evaluates one function throughout): fifteen resizes were 3 % of its instructions.
    if (robots == robots_ && pairs == pairs_ && relations == relations_) return;
    robots_ = robots;
    pairs_ = pairs;
    relations_ = relations;
    for (auto* v : {&qx, &qy, &beta0}) v->resize(robots);
    for (auto* v : {&bh, &dbh, &dx, &dy, &weight, &level_sum, &kappa}) v->resize(pairs + 1);
    for (auto* v : {&b, &part}) v->resize(relations + 1);
    for (auto* v : {&dgamma, &dlnG}) v->resize(2 * robots);
    close.resize(pairs + 1);
  }
  runtime::NavWork<T> view() {
    return {qx.data(),    qy.data(), beta0.data(),  bh.data(),     dbh.data(),
            dx.data(),    dy.data(), weight.data(), close.data(),  level_sum.data(),
            kappa.data(), b.data(),  part.data(),   dgamma.data(), dlnG.data()};
  }
};

template <class T>
runtime::NavValue<T> NavigationFunction::run(std::span<const T> x, T* grad, T* relation_g) const {
  if (x.size() != dimension()) throw_nav_dimension_mismatch(x.size(), dimension());
  std::vector<Pair> candidates, obstacle_candidates;
  const Pair* pairs = pairs_.data();
  std::size_t num_pairs = pairs_.size();
  const Pair* obstacle_pairs = obstacle_pairs_.data();
  std::size_t num_obstacle_pairs = obstacle_pairs_.size();
  if (params_.kind == NavKind::Pairwise) {
    std::vector<double> values(x.size());
    for (std::size_t c = 0; c < x.size(); ++c) values[c] = value_of(x[c]);
    candidates = close_pairs(values);
    pairs = candidates.data();
    num_pairs = candidates.size();
    if (!obstacle_pairs_.empty()) {
      obstacle_candidates = close_obstacle_pairs(values);
      obstacle_pairs = obstacle_candidates.data();
      num_obstacle_pairs = obstacle_candidates.size();
    }
  }
  // One work area per thread, reused across evaluations and functions (a closed loop
  // evaluates φ tens of thousands of times; allocating 15 arrays each time was a tenth
  // of its cost).  Evaluations do not nest, and each thread has its own.
  thread_local Work<T> w;
  w.reset(robots(), num_pairs, relation_count_);
  return runtime::navigation<T, Pair>(model(pairs, num_pairs, obstacle_pairs, num_obstacle_pairs),
                                      x.data(), params_.gamma_ref, w.view(), grad, relation_g);
}

template <class T>
LogTermsT<T> NavigationFunction::log_terms_generic(std::span<const T> x) const {
  const runtime::NavValue<T> v = run<T>(x, nullptr, nullptr);
  LogTermsT<T> out;
  if (!v.feasible) return out;
  out.feasible = true;
  out.ln_gamma_hat = v.ln_gamma_hat;
  out.ln_G = v.ln_G;
  out.ln_G_far = v.ln_G_far;
  out.ln_workspace = v.ln_workspace;
  return out;
}

template <class T>
NavEvalT<T> NavigationFunction::evaluate_generic(std::span<const T> x, bool want_gradient) const {
  NavEvalT<T> out;
  if (want_gradient) out.grad.assign(dimension(), T(0.0));
  const runtime::NavValue<T> v = run<T>(x, want_gradient ? out.grad.data() : nullptr, nullptr);
  out.phi = v.phi;
  out.feasible = v.feasible;
  out.close_pairs = v.close_pairs;
  return out;
}

extern template NavEvalT<double> NavigationFunction::evaluate_generic<double>(
    std::span<const double>, bool) const;
extern template LogTermsT<double> NavigationFunction::log_terms_generic<double>(
    std::span<const double>) const;

}  // namespace ltlc::control
