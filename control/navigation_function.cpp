#include "control/navigation_function.h"

#include <string>

#include "frontend/diagnostic.h"

namespace ltlc::control {

// Note [pairwise grid]: the Pairwise kind multiplies one saturated term per pair, and a
// term is exactly 1 once the centre distance reaches d_s (σ(z) = 1 for z ≥ 1). Only pairs
// closer than d_s matter, so robots are bucketed in square cells of side d_s (keys sorted,
// not hashed, for determinism) and each robot looks at the 3×3 block of cells around its
// own: two centres closer than d_s are in the same or adjacent cells. The cost is
// O(m log m + number of pairs in adjacent cells); for teams that keep their spacing
// (the only configurations a navigation function allows to persist) that is near-linear.

// Note [relations]: a relation is a non-empty subset of the pairs P (mrnf.md 3.3), stored
// as the bitmask R ∈ [1, 2^{|P|}) over pair indices; its level is popcount(R). b_R is
// filled by the recurrence b_R = b_{R without its lowest pair} + β̂_{lowest pair}, so the
// whole RPF table costs one addition per relation. With |P| ≤ 15 (m ≤ 6) the table has at
// most 32767 entries; m = 7 would need 2^21 − 1 and is refused.

const char* to_string(NavKind kind) {
  switch (kind) {
    case NavKind::Printed: return "printed";
    case NavKind::Normalised: return "normalised";
    case NavKind::Pairwise: return "pairwise";
  }
  return "?";
}

void throw_nav_dimension_mismatch(std::size_t got, std::size_t want) {
  throw InvalidArgument("navigation function: state has " + std::to_string(got) +
                        " coordinates, expected " + std::to_string(want));
}

double goal_distance_squared(const Team& team, const Eigen::VectorXd& x) {
  if (static_cast<std::size_t>(x.size()) != 2 * team.size()) {
    throw_nav_dimension_mismatch(static_cast<std::size_t>(x.size()), 2 * team.size());
  }
  double s = 0.0;
  for (std::size_t i = 0; i < team.size(); ++i) {
    s += (x.segment<2>(static_cast<Eigen::Index>(2 * i)) - team.goals[i]).squaredNorm();
  }
  return s;
}

void validate(const Team& team, const Workspace& ws, const NavParams& params) {
  const std::size_t m = team.size();
  if (m == 0) throw InvalidArgument("navigation function: the team is empty");
  if (team.goals.size() != m) {
    throw InvalidArgument("navigation function: " + std::to_string(team.goals.size()) +
                          " goals for " + std::to_string(m) + " robots");
  }
  if (!(ws.radius > 0.0)) throw InvalidArgument("navigation function: workspace radius <= 0");
  if (!(params.k >= 1.0)) throw InvalidArgument("navigation function: k must be >= 1");
  if (!(params.lambda > 0.0) || !(params.h > 0.0)) {
    throw InvalidArgument("navigation function: lambda and h must be > 0");
  }
  if (params.kind != NavKind::Printed && !(params.gamma_ref > 0.0)) {
    throw InvalidArgument("navigation function: gamma_ref must be > 0");
  }
  for (std::size_t i = 0; i < m; ++i) {
    const std::string who = "robot " + std::to_string(i + 1);
    if (!(team.radii[i] > 0.0)) throw InvalidArgument("navigation function: " + who + " radius <= 0");
    if (!((team.goals[i] - ws.centre).norm() < ws.radius - team.radii[i])) {
      throw InvalidArgument("navigation function: the goal of " + who +
                            " is not inside the workspace");
    }
    for (std::size_t j = i + 1; j < m; ++j) {
      const double rr = team.radii[i] + team.radii[j];
      if (!((team.goals[i] - team.goals[j]).norm() > rr)) {
        throw InvalidArgument("navigation function: the goals of robots " +
                              std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                              " collide");
      }
      if (params.kind != NavKind::Printed && !(params.d_s > rr)) {
        throw InvalidArgument("navigation function: d_s must exceed r_i + r_j (robots " +
                              std::to_string(i + 1) + ", " + std::to_string(j + 1) + ")");
      }
    }
  }
}

NavigationFunction::NavigationFunction(Team team, Workspace workspace, NavParams params)
    : team_(std::move(team)), workspace_(std::move(workspace)), params_(params) {
  validate(team_, workspace_, params_);
  const std::size_t m = team_.size();
  if (params_.kind != NavKind::Pairwise && m > 6) {
    throw InvalidArgument("navigation function: the " + std::string(to_string(params_.kind)) +
                          " form enumerates 2^(m(m-1)/2) - 1 relations and supports at most "
                          "6 robots; use the pairwise form for " + std::to_string(m));
  }
  for (std::size_t i = 0; i < m; ++i) {
    const double rw = workspace_.radius - team_.radii[i];
    wall_.push_back(rw * rw);
  }
  if (params_.kind == NavKind::Pairwise) return;
  for (std::uint32_t i = 0; i < m; ++i) {
    for (std::uint32_t j = i + 1; j < m; ++j) {
      pair_i_.push_back(i);
      pair_j_.push_back(j);
      const double rr = team_.radii[i] + team_.radii[j];
      contact_.push_back(rr * rr);
      beta_s_.push_back(params_.d_s * params_.d_s - rr * rr);
    }
  }
  const std::size_t np = pair_i_.size();
  relation_count_ = (std::size_t{1} << np) - 1;
  level_size_.assign(np + 1, 0);
  for (std::size_t R = 1; R <= relation_count_; ++R) {
    ++level_size_[static_cast<std::size_t>(std::popcount(static_cast<std::uint32_t>(R)))];
  }
  if (params_.kind == NavKind::Normalised) {
    // G_far = Π_R g_R at β̂ ≡ 1 (mrnf.md §5.2, item 2).
    Work<double> w;
    w.bh.assign(np, 1.0);
    relation_obstacle(w, false, nullptr);
    ln_g_far_ = w.ln_G;
  }
}

Eigen::VectorXd NavigationFunction::goal() const {
  Eigen::VectorXd g(static_cast<Eigen::Index>(dimension()));
  for (std::size_t i = 0; i < robots(); ++i) {
    g.segment<2>(static_cast<Eigen::Index>(2 * i)) = team_.goals[i];
  }
  return g;
}

NavEval NavigationFunction::evaluate(const Eigen::VectorXd& x) const {
  const auto r = evaluate_generic<double>(
      std::span<const double>(x.data(), static_cast<std::size_t>(x.size())), true);
  NavEval out;
  out.phi = r.phi;
  out.feasible = r.feasible;
  out.grad = Eigen::Map<const Eigen::VectorXd>(r.grad.data(),
                                               static_cast<Eigen::Index>(r.grad.size()));
  return out;
}

double NavigationFunction::value(const Eigen::VectorXd& x) const {
  return evaluate_generic<double>(
             std::span<const double>(x.data(), static_cast<std::size_t>(x.size())), false)
      .phi;
}

LogTermsT<double> NavigationFunction::log_terms(const Eigen::VectorXd& x) const {
  if (static_cast<std::size_t>(x.size()) != dimension()) {
    throw_nav_dimension_mismatch(static_cast<std::size_t>(x.size()), dimension());
  }
  return log_terms_generic<double>(
      std::span<const double>(x.data(), static_cast<std::size_t>(x.size())));
}

std::vector<std::pair<double, double>> NavigationFunction::relation_values(
    const Eigen::VectorXd& x) const {
  if (params_.kind == NavKind::Pairwise) {
    throw InvalidArgument("relation_values: the pairwise form has no relations");
  }
  if (static_cast<std::size_t>(x.size()) != dimension()) {
    throw_nav_dimension_mismatch(static_cast<std::size_t>(x.size()), dimension());
  }
  std::vector<std::pair<double, double>> dump;
  Work<double> w;
  if (!pair_terms(std::span<const double>(x.data(), dimension()), w)) return dump;
  relation_obstacle(w, false, &dump);
  return dump;
}

LinearController make_linear_controller(std::string name, const Eigen::MatrixXd& A,
                                        const Eigen::VectorXd& B, double gain,
                                        double b_scale) {
  const Eigen::Index n = A.rows();
  if (n == 0 || n % 2 != 0 || A.cols() != n || B.size() != n) {
    throw InvalidArgument("linear controller '" + name + "': A must be 2m x 2m and B 2m long");
  }
  if (!(gain > 0.0)) throw InvalidArgument("linear controller '" + name + "': gain must be > 0");
  LinearController c;
  c.name = std::move(name);
  c.A = A.sparseView();
  c.A.makeCompressed();
  c.B = b_scale * B;
  c.gain = gain;
  for (Eigen::Index i = 0; i < n / 2; ++i) {
    const bool moved = A.row(2 * i).any() || A.row(2 * i + 1).any() || B(2 * i) != 0.0 ||
                       B(2 * i + 1) != 0.0;
    if (moved) c.moved_robots.push_back(static_cast<std::uint32_t>(i));
  }
  return c;
}

template NavEvalT<double> NavigationFunction::evaluate_generic<double>(std::span<const double>,
                                                                       bool) const;
template LogTermsT<double> NavigationFunction::log_terms_generic<double>(
    std::span<const double>) const;

}  // namespace ltlc::control
