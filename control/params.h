#pragma once
/// \file
/// Plain parameter structs of the control layer (paper Sec. IV-V, docs/navigation.md §9).
/// They are independent of the spec language; the front end fills them in.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/ltlc_runtime.h"

namespace ltlc::control {

/// The robots: disk radii r_i and goal centres g_i (paper eq. 1, "G(g)").
struct Team {
  std::vector<double> radii;           ///< r_i > 0, one per robot
  std::vector<Eigen::Vector2d> goals;  ///< g_i, collision-free and inside the workspace
  std::size_t size() const { return radii.size(); }
};

/// A static disk obstacle (docs/navigation.md, "Obstacles").
struct Obstacle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;  ///< ρ > 0
};

/// The workspace: a disk (docs/navigation.md §1; the paper gives none) or an axis-aligned
/// rectangle (docs/navigation.md, "Rectangular workspace"), with static obstacles.
struct Workspace {
  Workspace() = default;
  /// The disk of centre c and radius r (the paper's workspace).
  Workspace(const Eigen::Vector2d& c, double r) : centre(c), radius(r) {}
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 1.5;  ///< R_W (disk)
  bool rectangle = false;
  Eigen::Vector2d lower = Eigen::Vector2d::Zero();  ///< (x0, y0) (rectangle)
  Eigen::Vector2d upper = Eigen::Vector2d::Zero();  ///< (x1, y1) (rectangle)
  std::vector<Obstacle> obstacles;
  /// Distance from p to the boundary, positive inside (outside a rectangle: the most
  /// negative side distance).
  double clearance(const Eigen::Vector2d& p) const {
    if (!rectangle) return radius - (p - centre).norm();
    return std::min(std::min(p.x() - lower.x(), upper.x() - p.x()),
                    std::min(p.y() - lower.y(), upper.y() - p.y()));
  }
  /// The centre of the disk or of the rectangle.
  Eigen::Vector2d middle() const {
    return rectangle ? Eigen::Vector2d(0.5 * (lower + upper)) : centre;
  }
};

/// Which navigation function φ to use (docs/navigation.md §3, §5 and docs/control.md).
enum class NavKind : std::uint8_t {
  Printed,  ///< refs [7],[8] as printed: raw β_ij, RVF over all relations, β_0, no scaling
  Normalised,  ///< the default: saturated β̂_ij, G/G_far, w_i, γ̂ = γ/γ_ref (docs/navigation.md §5)
  Pairwise,  ///< product of saturated pairwise RVF terms; grid neighbour search, large teams
};
const char* to_string(NavKind kind);

/// Parameters of φ (docs/navigation.md §9 gives the defaults used for the paper's example).
struct NavParams {
  NavKind kind = NavKind::Normalised;
  double k = 4.0;          ///< NF exponent k_nf (errata E9), k ≥ 1
  double lambda = 1.0;     ///< RVF λ > 0
  double h = 0.5;          ///< RVF h > 0
  double d_s = 0.15;       ///< saturation distance of centres (Normalised, Pairwise)
  double gamma_ref = 1.0;  ///< γ_ref > 0 (Normalised, Pairwise); usually γ_d(x_0)
};

/// Parameters of the blended global controller, eq. (5)-(7).
struct BlendParams {
  double k1 = 2.0;     ///< global gain
  double eps1 = 0.01;  ///< c1 cut-off: secondary control off where k1‖∇φ‖² ≤ ε1
  double eps2 = 1e-3;  ///< width of the c2± ramps
  double eps3 = 0.5;   ///< fading time (s)
  /// The far-field gain (runtime far_field_gain, docs/navigation.md "The flat far field"):
  /// the gradient term moves at least at rate·‖x − g‖ where u2 = 0 or φ > far_field_phi
  /// (0: off).
  double far_field_rate = 0.0;
  double far_field_phi = 0.99;
};

/// A secondary controller u = −gain·(A x + B) (paper Sec. IV). A and B act on the
/// robot coordinates x ∈ R^{2m} (not on virtual timer states).
struct LinearController {
  std::string name;
  Eigen::SparseMatrix<double> A;  ///< 2m × 2m
  Eigen::VectorXd B;              ///< 2m
  double gain = 6.0;              ///< k_lin
  /// Robots whose rows of A or B are non-zero (filled by make_linear_controller).
  std::vector<std::uint32_t> moved_robots;
  /// The non-zero entries of A (row-major) and B, as the runtime's law evaluates them.
  std::vector<runtime::LinearTerm> terms;
  std::vector<runtime::LinearOffset> offsets;
};

/// Builds a LinearController from a dense A and B (the paper prints dense matrices),
/// scaling B by `b_scale` (s_B, errata E14) and recording the robots it moves.
/// Throws InvalidArgument if the sizes are not 2m × 2m and 2m for m = rows/2.
LinearController make_linear_controller(std::string name, const Eigen::MatrixXd& A,
                                        const Eigen::VectorXd& B, double gain,
                                        double b_scale = 1.0);

/// γ_d(x) = Σ_i ‖x_i − g_i‖² (docs/navigation.md §3), e.g. for γ_ref = γ_d(x_0).
double goal_distance_squared(const Team& team, const Eigen::VectorXd& x);

/// Throws InvalidArgument unless the team, workspace and parameters are usable:
/// positive radii, one goal per robot, goals free and inside, k ≥ 1, λ, h, γ_ref > 0,
/// d_s > r_i + r_j for every pair (saturated kinds).
void validate(const Team& team, const Workspace& ws, const NavParams& params);

}  // namespace ltlc::control
