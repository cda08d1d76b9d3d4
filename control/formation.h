#pragma once
/// \file
/// Zero-set analysis of linear secondary controllers (docs/design.md decision 9): the target
/// geometry of u = −k(Ax + B) is {x : Ax + B = 0}. `ltlc compile` reports inconsistent
/// (no zero) and under-determined (more freedom than a rigid translation) controllers.
/// Least squares and rank come from SuiteSparseQR (SPQR); see docs/control.md.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "control/params.h"

namespace ltlc::control {

/// A robot's place in the zero set.
struct FormationMember {
  std::uint32_t robot = 0;
  bool pinned = false;  ///< absolute position fixed (else relative to the reference robot)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< absolute if pinned, else x_r − x_ref
};

/// The verdict on one controller.
struct FormationAnalysis {
  enum class Status : std::uint8_t {
    Ok,              ///< consistent; null space = a rigid translation of the free robots, or 0
    Inconsistent,    ///< Ax + B = 0 has no solution (least-squares residual > tolerance)
    Underdetermined, ///< consistent, but the zero set has more freedom than a translation
  };
  Status status = Status::Ok;
  double residual = 0.0;          ///< min ‖Ax + B‖ (2-norm)
  std::size_t rank = 0;           ///< numerical rank of A (SPQR)
  std::size_t coordinates = 0;    ///< coordinates involved (2 × involved robots)
  std::size_t null_dimension = 0; ///< coordinates − rank
  bool translation = false;       ///< the null space is {translate the free robots together}
  std::vector<std::uint32_t> involved;  ///< robots with a non-zero row or column
  std::uint32_t reference = 0;          ///< the free robot offsets are relative to (lowest)
  std::vector<FormationMember> members; ///< one per involved robot, ascending
  Eigen::VectorXd solution;             ///< a least-squares zero (full 2m vector, 0 elsewhere)
  std::string summary;                  ///< one line, e.g. "x2 = x1 + (-0.1, 0.1), x4 = (0, 0)"
};
const char* to_string(FormationAnalysis::Status status);

/// Solves Ax + B = 0 in the least-squares sense over the involved coordinates with SPQR.
/// `tolerance` is relative: rank threshold tolerance·max‖A_col‖, consistency
/// residual ≤ tolerance·max(1, ‖B‖). Throws InvalidArgument on malformed input.
FormationAnalysis analyze_zero_set(const LinearController& controller, double tolerance = 1e-9);

}  // namespace ltlc::control
