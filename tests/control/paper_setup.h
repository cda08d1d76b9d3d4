#pragma once
// The paper's 4-robot example (Sec. V) with the parameters of docs/navigation.md §9.

#include <Eigen/Core>
#include <random>

#include "control/navigation_function.h"
#include "control/params.h"

namespace ltlc::control::testing {

inline Team paper_team() {
  Team t;
  t.radii = {0.05, 0.05, 0.05, 0.05};
  t.goals = {{0.9, 0.1}, {1.1, 0.1}, {0.9, -0.1}, {1.1, -0.1}};
  return t;
}
inline Eigen::VectorXd paper_start() {
  Eigen::VectorXd x(8);
  x << -1.1, 0.1, -0.9, 0.1, -1.1, -0.1, -0.9, -0.1;
  return x;
}
inline Workspace paper_workspace() { return Workspace{Eigen::Vector2d::Zero(), 1.5}; }
inline NavParams paper_params(NavKind kind = NavKind::Normalised) {
  NavParams p;
  p.kind = kind;
  p.k = 4;
  p.lambda = 1;
  p.h = 0.5;
  p.d_s = 0.15;
  p.gamma_ref = 16;
  return p;
}

/// The printed (A, B) of p_f1 ∧ p_St4 and of p_f2 (paper Sec. IV).
inline Eigen::MatrixXd paper_A_triangle() {
  Eigen::MatrixXd A(8, 8);
  A << 1, 0, -1, 0, 0, 0, 0, 0,  //
      0, 1, 0, -1, 0, 0, 0, 0,   //
      0, 0, 1, 0, -1, 0, 0, 0,   //
      0, 0, 0, 1, 0, -1, 0, 0,   //
      -1, 0, 0, 0, 1, 0, 0, 0,   //
      0, -1, 0, 0, 0, 1, 0, 0,   //
      0, 0, 0, 0, 0, 0, 1, 0,    //
      0, 0, 0, 0, 0, 0, 0, 1;
  return A;
}
inline Eigen::VectorXd paper_B_triangle() {
  Eigen::VectorXd B(8);
  B << -1, 1, 0, -2, 1, 1, 0, 0;
  return B;
}
inline Eigen::MatrixXd paper_A_diamond() {
  Eigen::MatrixXd A(8, 8);
  A << 1, 0, -1, 0, 0, 0, 0, 0,  //
      0, 1, 0, -1, 0, 0, 0, 0,   //
      0, 0, 1, 0, 0, 0, -1, 0,   //
      0, 0, 0, 1, 0, 0, 0, -1,   //
      0, 0, 0, 0, 1, 0, -1, 0,   //
      0, 0, 0, 0, 0, 1, 0, -1,   //
      -1, 0, 0, 0, 0, 0, 1, 0,   //
      0, -1, 0, 0, 0, 0, 0, 1;
  return A;
}
inline Eigen::VectorXd paper_B_diamond() {
  Eigen::VectorXd B(8);
  B << 1, -1, 1, 1, 1, -1, -2, 0;
  return B;
}

/// A uniformly random collision-free configuration with clearance ≥ margin.
inline Eigen::VectorXd random_free(const NavigationFunction& nf, std::mt19937_64& rng,
                                   double margin = 1e-3) {
  const auto& team = nf.team();
  const auto& ws = nf.workspace();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t m = team.size();
  Eigen::VectorXd x(static_cast<Eigen::Index>(2 * m));
  for (;;) {
    bool ok = true;
    for (std::size_t i = 0; i < m; ++i) {
      Eigen::Vector2d p;
      if (ws.rectangle) {
        const Eigen::Vector2d half =
            0.5 * (ws.upper - ws.lower) - Eigen::Vector2d::Constant(team.radii[i] + margin);
        p = ws.middle() + Eigen::Vector2d(u(rng) * half.x(), u(rng) * half.y());
      } else {
        do {
          p = Eigen::Vector2d(u(rng), u(rng));
        } while (p.norm() >= 1.0);
        p = ws.centre + (ws.radius - team.radii[i] - margin) * p;
      }
      x.segment<2>(static_cast<Eigen::Index>(2 * i)) = p;
      for (const Obstacle& o : ws.obstacles) {
        if ((p - o.centre).norm() <= team.radii[i] + o.radius + margin) ok = false;
      }
    }
    for (std::size_t i = 0; i < m && ok; ++i) {
      for (std::size_t j = i + 1; j < m && ok; ++j) {
        ok = (x.segment<2>(static_cast<Eigen::Index>(2 * i)) -
              x.segment<2>(static_cast<Eigen::Index>(2 * j)))
                 .norm() > team.radii[i] + team.radii[j] + margin;
      }
    }
    if (ok) return x;
  }
}

}  // namespace ltlc::control::testing
