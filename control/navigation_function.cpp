#include "control/navigation_function.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "frontend/diagnostic.h"

namespace ltlc::control {

namespace {

// The grid cell of a coordinate offset, clamped to ±2^30: a trial step of the integrator
// may put a robot arbitrarily far (finite) out, where the unclamped cast would overflow.
// Clamping only merges far cells into one bucket, and the distance tests stay exact; at
// 2^30 the cell keys (cx << 32) ^ cy stay within 64 bits.
std::int64_t grid_cell(double offset, double ds) {
  constexpr double kMax = 1073741824.0;
  return static_cast<std::int64_t>(std::clamp(std::floor(offset / ds), -kMax, kMax));
}

}  // namespace

// Note [pairwise grid]: the Pairwise kind multiplies one saturated term per pair, and a
// term is exactly 1 once the centre distance reaches d_s (σ(z) = 1 for z ≥ 1). Only pairs
// closer than d_s matter, so robots are bucketed in square cells of side d_s (keys sorted,
// not hashed, for determinism) and each robot looks at the 3×3 block of cells around its
// own: two centres closer than d_s are in the same or adjacent cells. The cost is
// O(m log m + number of pairs in adjacent cells); for teams that keep their spacing
// (the only configurations a navigation function allows to persist) that is near-linear.
// The close pairs go to the runtime in lexicographic order, the order in which the
// generated code, which tests every pair, visits them: the sums are the same.
// Obstacles are fixed participants of the same grid: a (robot, obstacle) term is exactly 1
// once the gap reaches d_s, so each obstacle is entered, once, in every cell that meets
// the square around it of half-side ρ + max r_i + d_s, and a robot looks at its own cell
// only. An obstacle that would cover more than kMaxObstacleCells cells (large against d_s)
// is a candidate for every robot instead; the runtime skips the far ones exactly.

// Note [relations]: a relation is a non-empty subset of the pairs P, stored as the bitmask
// R ∈ [1, 2^{|P|}) over pair indices; its level is popcount(R). b_R is filled by the
// recurrence b_R = b_{R without its lowest pair} + β̂_{lowest pair}, so the whole RPF table
// costs one addition per relation. With |P| ≤ 15 (m ≤ 6) the table has at most 32767
// entries; m = 7 would need 2^21 − 1 and is refused.

const char* to_string(NavKind kind) {
  switch (kind) {
    case NavKind::Printed:
      return "printed";
    case NavKind::Normalised:
      return "normalised";
    case NavKind::Pairwise:
      return "pairwise";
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
  std::vector<double> goal;
  for (const Eigen::Vector2d& g : team.goals) goal.insert(goal.end(), {g.x(), g.y()});
  return runtime::goal_distance_squared(goal.data(), x.data(), team.size());
}

void validate(const Team& team, const Workspace& ws, const NavParams& params) {
  const std::size_t m = team.size();
  if (m == 0) throw InvalidArgument("navigation function: the team is empty");
  if (team.goals.size() != m) {
    throw InvalidArgument("navigation function: " + std::to_string(team.goals.size()) +
                          " goals for " + std::to_string(m) + " robots");
  }
  if (ws.rectangle) {
    if (!(ws.upper.x() > ws.lower.x()) || !(ws.upper.y() > ws.lower.y())) {
      throw InvalidArgument("navigation function: the workspace rectangle is empty");
    }
  } else if (!(ws.radius > 0.0)) {
    throw InvalidArgument("navigation function: workspace radius <= 0");
  }
  for (std::size_t o = 0; o < ws.obstacles.size(); ++o) {
    const Obstacle& ob = ws.obstacles[o];
    const std::string who = "obstacle " + std::to_string(o + 1);
    if (!(ob.radius > 0.0)) throw InvalidArgument("navigation function: " + who + " radius <= 0");
    if (!(ws.clearance(ob.centre) > ob.radius)) {
      throw InvalidArgument("navigation function: " + who + " is not inside the workspace");
    }
    for (std::size_t p = 0; p < o; ++p) {
      if (!((ob.centre - ws.obstacles[p].centre).norm() > ob.radius + ws.obstacles[p].radius)) {
        throw InvalidArgument("navigation function: obstacles " + std::to_string(p + 1) + " and " +
                              std::to_string(o + 1) + " overlap");
      }
    }
  }
  if (!(params.k >= 1.0)) throw InvalidArgument("navigation function: k must be >= 1");
  if (!(params.lambda > 0.0) || !(params.h > 0.0)) {
    throw InvalidArgument("navigation function: lambda and h must be > 0");
  }
  if (params.kind != NavKind::Printed && !(params.gamma_ref > 0.0)) {
    throw InvalidArgument("navigation function: gamma_ref must be > 0");
  }
  for (std::size_t i = 0; i < m; ++i) {
    const std::string who = "robot " + std::to_string(i + 1);
    if (!(team.radii[i] > 0.0))
      throw InvalidArgument("navigation function: " + who + " radius <= 0");
    if (!(ws.clearance(team.goals[i]) > team.radii[i])) {
      throw InvalidArgument("navigation function: the goal of " + who +
                            " is not inside the workspace");
    }
    for (std::size_t o = 0; o < ws.obstacles.size(); ++o) {
      if (!((team.goals[i] - ws.obstacles[o].centre).norm() >
            team.radii[i] + ws.obstacles[o].radius)) {
        throw InvalidArgument("navigation function: the goal of " + who + " touches obstacle " +
                              std::to_string(o + 1));
      }
    }
    for (std::size_t j = i + 1; j < m; ++j) {
      const double rr = team.radii[i] + team.radii[j];
      if (!((team.goals[i] - team.goals[j]).norm() > rr)) {
        throw InvalidArgument("navigation function: the goals of robots " + std::to_string(i + 1) +
                              " and " + std::to_string(j + 1) + " collide");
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
                          "6 robots; use the pairwise form for " +
                          std::to_string(m));
  }
  for (std::size_t i = 0; i < m; ++i) {
    goal_.insert(goal_.end(), {team_.goals[i].x(), team_.goals[i].y()});
    radius_.push_back(team_.radii[i]);
    if (workspace_.rectangle) {
      // β_0i at the centre: ((x1 − x0)/2 − r_i)²((y1 − y0)/2 − r_i)² (w_i = 1 there).
      const double a = 0.5 * (workspace_.upper.x() - workspace_.lower.x()) - team_.radii[i];
      const double b = 0.5 * (workspace_.upper.y() - workspace_.lower.y()) - team_.radii[i];
      wall_.push_back(0.0);
      ln_wall_.push_back(2.0 * std::log(a) + 2.0 * std::log(b));
    } else {
      const double rw = workspace_.radius - team_.radii[i];
      wall_.push_back(rw * rw);
      ln_wall_.push_back(std::log(wall_.back()));
    }
  }
  const double ds = params_.d_s;
  double r_max = 0.0;
  for (double r : team_.radii) r_max = std::max(r_max, r);
  for (std::uint32_t o = 0; o < workspace_.obstacles.size(); ++o) {
    obstacle_centre_.insert(obstacle_centre_.end(), {workspace_.obstacles[o].centre.x(),
                                                     workspace_.obstacles[o].centre.y()});
  }
  for (std::uint32_t i = 0; i < m; ++i) {
    for (std::uint32_t o = 0; o < workspace_.obstacles.size(); ++o) {
      const double c = team_.radii[i] + workspace_.obstacles[o].radius;
      obstacle_pairs_.push_back({i, o, c * c, (c + ds) * (c + ds) - c * c});
    }
  }
  if (params_.kind == NavKind::Pairwise) {
    constexpr std::int64_t kMaxObstacleCells = 64;
    for (std::uint32_t o = 0; o < workspace_.obstacles.size(); ++o) {
      const Obstacle& ob = workspace_.obstacles[o];
      const double reach = ob.radius + r_max + ds;
      const auto cell = [&](double v, double origin) {
        return static_cast<std::int64_t>(std::floor((v - origin) / ds));
      };
      const std::int64_t ax = cell(ob.centre.x() - reach, workspace_.centre.x());
      const std::int64_t bx = cell(ob.centre.x() + reach, workspace_.centre.x());
      const std::int64_t ay = cell(ob.centre.y() - reach, workspace_.centre.y());
      const std::int64_t by = cell(ob.centre.y() + reach, workspace_.centre.y());
      if ((bx - ax + 1) * (by - ay + 1) > kMaxObstacleCells) {
        obstacle_everywhere_.push_back(o);
        continue;
      }
      for (std::int64_t cx = ax; cx <= bx; ++cx) {
        for (std::int64_t cy = ay; cy <= by; ++cy) {
          obstacle_cells_.push_back({(cx << 32) ^ (cy & 0xffffffffLL), o});
        }
      }
    }
    std::sort(obstacle_cells_.begin(), obstacle_cells_.end());
    return;
  }
  for (std::uint32_t i = 0; i < m; ++i) {
    for (std::uint32_t j = i + 1; j < m; ++j) {
      const double rr = team_.radii[i] + team_.radii[j];
      pairs_.push_back({i, j, rr * rr, params_.d_s * params_.d_s - rr * rr});
    }
  }
  const std::size_t np = pairs_.size();
  relation_count_ = (std::size_t{1} << np) - 1;
  level_size_.assign(np + 1, 0);
  relation_level_.assign(relation_count_ + 1, 0);
  relation_low_.assign(relation_count_ + 1, 0);
  for (std::size_t R = 1; R <= relation_count_; ++R) {
    const auto bits = static_cast<std::uint32_t>(R);
    relation_level_[R] = static_cast<std::uint8_t>(std::popcount(bits));
    relation_low_[R] = static_cast<std::uint8_t>(std::countr_zero(bits));
    ++level_size_[relation_level_[R]];
  }
  if (params_.kind == NavKind::Normalised) {
    // G_far = Π_R g_R at β̂ ≡ 1.
    Work<double> w(m, np, relation_count_);
    ln_g_far_ = runtime::relation_far_value(model(pairs_.data(), np, nullptr, 0), w.view());
  }
}

runtime::NavModel<NavigationFunction::Pair> NavigationFunction::model(
    const Pair* pairs, std::size_t num_pairs, const Pair* obstacle_pairs,
    std::size_t num_obstacle_pairs) const {
  const double ds = params_.d_s;
  return {static_cast<runtime::NavKind>(params_.kind),
          robots(),
          workspace_.centre.x(),
          workspace_.centre.y(),
          goal_.data(),
          wall_.data(),
          ln_wall_.data(),
          params_.k,
          params_.lambda,
          1.0 / params_.h,
          ds * ds,
          ln_g_far_,
          std::log(1.0 + params_.lambda / 2.0),
          pairs,
          num_pairs,
          relation_level_.data(),
          relation_low_.data(),
          level_size_.data(),
          relation_count_,
          obstacle_pairs,
          num_obstacle_pairs,
          obstacle_centre_.data(),
          workspace_.rectangle,
          workspace_.lower.x(),
          workspace_.lower.y(),
          workspace_.upper.x(),
          workspace_.upper.y(),
          radius_.data()};
}

std::vector<NavigationFunction::Pair> NavigationFunction::close_obstacle_pairs(
    std::span<const double> x) const {
  const std::size_t m = robots();
  const double ds = params_.d_s;
  std::vector<Pair> out;
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (!std::isfinite(x[c])) return obstacle_pairs_;  // the runtime reports the state infeasible
  }
  const std::size_t nobs = workspace_.obstacles.size();
  std::vector<std::uint32_t> found;
  for (std::size_t i = 0; i < m; ++i) {
    found = obstacle_everywhere_;
    const std::int64_t cx = grid_cell(x[2 * i] - workspace_.centre.x(), ds);
    const std::int64_t cy = grid_cell(x[2 * i + 1] - workspace_.centre.y(), ds);
    const std::int64_t k = (cx << 32) ^ (cy & 0xffffffffLL);
    for (auto it = std::lower_bound(obstacle_cells_.begin(), obstacle_cells_.end(),
                                    std::pair<std::int64_t, std::uint32_t>{k, 0});
         it != obstacle_cells_.end() && it->first == k; ++it) {
      found.push_back(it->second);
    }
    std::sort(found.begin(), found.end());
    for (std::uint32_t o : found) {
      const Pair& p = obstacle_pairs_[i * nobs + o];
      const double dx = x[2 * i] - obstacle_centre_[2 * o];
      const double dy = x[2 * i + 1] - obstacle_centre_[2 * o + 1];
      // Contact pairs are kept so that the runtime reports the state infeasible.
      if (dx * dx + dy * dy < p.contact + p.beta_s) out.push_back(p);
    }
  }
  return out;
}

std::vector<NavigationFunction::Pair> NavigationFunction::close_pairs(
    std::span<const double> x) const {
  const std::size_t m = robots();
  const double ds = params_.d_s;
  std::vector<Pair> out;
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (!std::isfinite(x[c])) return out;  // the runtime reports the state infeasible
  }
  std::vector<std::pair<std::int64_t, std::uint32_t>> cells(m);
  auto key = [](std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffffLL); };
  std::vector<std::int64_t> cxs(m), cys(m);
  for (std::size_t i = 0; i < m; ++i) {
    cxs[i] = grid_cell(x[2 * i] - workspace_.centre.x(), ds);
    cys[i] = grid_cell(x[2 * i + 1] - workspace_.centre.y(), ds);
    cells[i] = {key(cxs[i], cys[i]), static_cast<std::uint32_t>(i)};
  }
  std::sort(cells.begin(), cells.end());
  for (std::size_t i = 0; i < m; ++i) {
    for (std::int64_t ox = -1; ox <= 1; ++ox) {
      for (std::int64_t oy = -1; oy <= 1; ++oy) {
        const std::int64_t k = key(cxs[i] + ox, cys[i] + oy);
        auto lo = std::lower_bound(cells.begin(), cells.end(),
                                   std::pair<std::int64_t, std::uint32_t>{k, 0});
        for (auto it = lo; it != cells.end() && it->first == k; ++it) {
          const std::uint32_t j = it->second;
          if (j <= i) continue;
          const double ddx = x[2 * i] - x[2 * j];
          const double ddy = x[2 * i + 1] - x[2 * j + 1];
          if (ddx * ddx + ddy * ddy < ds * ds) {
            const double rr = team_.radii[i] + team_.radii[j];
            out.push_back({static_cast<std::uint32_t>(i), j, rr * rr, ds * ds - rr * rr});
          }
        }
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const Pair& a, const Pair& b) { return std::pair(a.i, a.j) < std::pair(b.i, b.j); });
  return out;
}

Eigen::VectorXd NavigationFunction::goal() const {
  return Eigen::Map<const Eigen::VectorXd>(goal_.data(), static_cast<Eigen::Index>(goal_.size()));
}

NavEval NavigationFunction::evaluate(const Eigen::VectorXd& x) const {
  NavEval out;
  out.grad = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dimension()));
  const auto v = run<double>(std::span<const double>(x.data(), static_cast<std::size_t>(x.size())),
                             out.grad.data(), nullptr);
  out.phi = v.phi;
  out.feasible = v.feasible;
  return out;
}

double NavigationFunction::evaluate(const double* x, double* grad, bool& feasible) const {
  const auto v = run<double>(std::span<const double>(x, dimension()), grad, nullptr);
  feasible = v.feasible;
  return v.phi;
}

double NavigationFunction::value(const Eigen::VectorXd& x) const {
  return run<double>(std::span<const double>(x.data(), static_cast<std::size_t>(x.size())), nullptr,
                     nullptr)
      .phi;
}

LogTermsT<double> NavigationFunction::log_terms(const Eigen::VectorXd& x) const {
  return log_terms_generic<double>(
      std::span<const double>(x.data(), static_cast<std::size_t>(x.size())));
}

std::vector<std::pair<double, double>> NavigationFunction::relation_values(
    const Eigen::VectorXd& x) const {
  if (params_.kind == NavKind::Pairwise) {
    throw InvalidArgument("relation_values: the pairwise form has no relations");
  }
  std::vector<double> g(relation_count_ + 1, 0.0);
  std::vector<double> b(relation_count_ + 1, 0.0);
  const std::span<const double> xs(x.data(), static_cast<std::size_t>(x.size()));
  if (xs.size() != dimension()) throw_nav_dimension_mismatch(xs.size(), dimension());
  Work<double> w(robots(), pairs_.size(), relation_count_);
  const auto v = runtime::navigation<double, Pair>(
      model(pairs_.data(), pairs_.size(), obstacle_pairs_.data(), obstacle_pairs_.size()),
      xs.data(), params_.gamma_ref, w.view(), nullptr, g.data());
  std::vector<std::pair<double, double>> dump;
  if (!v.feasible) return dump;
  for (std::size_t R = 1; R <= relation_count_; ++R) dump.emplace_back(w.b[R], g[R]);
  return dump;
}

LinearController make_linear_controller(std::string name, const Eigen::MatrixXd& A,
                                        const Eigen::VectorXd& B, double gain, double b_scale) {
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
  for (Eigen::Index r = 0; r < n; ++r) {
    for (Eigen::Index k = 0; k < n; ++k) {
      if (A(r, k) != 0.0) {
        c.terms.push_back({static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(k), A(r, k)});
      }
    }
    if (c.B(r) != 0.0) c.offsets.push_back({static_cast<std::uint32_t>(r), c.B(r)});
  }
  for (Eigen::Index i = 0; i < n / 2; ++i) {
    const bool moved =
        A.row(2 * i).any() || A.row(2 * i + 1).any() || B(2 * i) != 0.0 || B(2 * i + 1) != 0.0;
    if (moved) c.moved_robots.push_back(static_cast<std::uint32_t>(i));
  }
  return c;
}

template NavEvalT<double> NavigationFunction::evaluate_generic<double>(std::span<const double>,
                                                                       bool) const;
template LogTermsT<double> NavigationFunction::log_terms_generic<double>(
    std::span<const double>) const;

}  // namespace ltlc::control
