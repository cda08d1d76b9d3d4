#include "control/formation.h"

#include <Eigen/SPQRSupport>
#include <Eigen/SparseCore>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "frontend/diagnostic.h"

namespace ltlc::control {

// Note [zero-set analysis]: restrict A to the involved coordinates J (robots with a
// non-zero row or column, in pairs), then
//  1. SPQR of A_J gives a basic least-squares solution x* and the residual ‖A_J x* + B‖;
//     consistency is residual ≤ tol·max(1, ‖B‖).
//  2. SPQR of A_Jᵀ: A_Jᵀ P = Q R, and the last |J| − rank columns of Q are an orthonormal
//     basis N of null(A_J) (= range(A_Jᵀ)^⊥).
//  3. A coordinate whose row of N vanishes is fixed by the zero set. A robot with both
//     coordinates fixed is pinned at x*. The remaining ("free") robots form a rigid
//     formation iff null(A_J) = span{t_x, t_y}, the translations of all free robots
//     together; then x_r − x_ref is the same for every zero, and is read off x*.
// The paper's matrices give rank 6 of 8 with the translation of robots 1-3 (triangle,
// robot 4 pinned at 0) or of robots 1-4 (diamond) as null space (docs/navigation.md §7, errata E14).

const char* to_string(FormationAnalysis::Status status) {
  switch (status) {
    case FormationAnalysis::Status::Ok: return "ok";
    case FormationAnalysis::Status::Inconsistent: return "inconsistent";
    case FormationAnalysis::Status::Underdetermined: return "underdetermined";
  }
  return "?";
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;

std::string format_number(double v) {
  if (std::abs(v) < 5e-13) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

FormationAnalysis analyze_zero_set(const LinearController& controller, double tolerance) {
  const Eigen::Index n = controller.A.rows();
  if (n == 0 || n % 2 != 0 || controller.A.cols() != n || controller.B.size() != n) {
    throw InvalidArgument("zero-set analysis of '" + controller.name +
                          "': A must be 2m x 2m and B 2m long");
  }
  if (!(tolerance > 0.0)) throw InvalidArgument("zero-set analysis: tolerance must be > 0");
  const Eigen::Index m = n / 2;
  FormationAnalysis out;
  out.solution = Eigen::VectorXd::Zero(n);
  // Involved robots.
  std::vector<bool> involved(static_cast<std::size_t>(m), false);
  for (Eigen::Index col = 0; col < n; ++col) {
    for (SpMat::InnerIterator it(controller.A, col); it; ++it) {
      if (it.value() != 0.0) {
        involved[static_cast<std::size_t>(it.row() / 2)] = true;
        involved[static_cast<std::size_t>(col / 2)] = true;
      }
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (controller.B(i) != 0.0) involved[static_cast<std::size_t>(i / 2)] = true;
  }
  std::vector<Eigen::Index> coord;  // involved coordinate → full index
  std::vector<Eigen::Index> local(static_cast<std::size_t>(n), -1);
  for (Eigen::Index r = 0; r < m; ++r) {
    if (!involved[static_cast<std::size_t>(r)]) continue;
    out.involved.push_back(static_cast<std::uint32_t>(r));
    for (Eigen::Index c = 0; c < 2; ++c) {
      local[static_cast<std::size_t>(2 * r + c)] = static_cast<Eigen::Index>(coord.size());
      coord.push_back(2 * r + c);
    }
  }
  const auto nj = static_cast<Eigen::Index>(coord.size());
  out.coordinates = static_cast<std::size_t>(nj);
  if (nj == 0) {
    out.summary = "no robots involved";
    return out;
  }
  // Rows of uninvolved robots are zero, so A_J keeps rows and columns J.
  std::vector<Eigen::Triplet<double>> trips;
  double max_col = 0.0;
  for (Eigen::Index col = 0; col < n; ++col) {
    double norm2 = 0.0;
    for (SpMat::InnerIterator it(controller.A, col); it; ++it) {
      const Eigen::Index lr = local[static_cast<std::size_t>(it.row())];
      const Eigen::Index lc = local[static_cast<std::size_t>(col)];
      if (lr >= 0 && lc >= 0 && it.value() != 0.0) {
        trips.emplace_back(lr, lc, it.value());
        norm2 += it.value() * it.value();
      }
    }
    max_col = std::max(max_col, std::sqrt(norm2));
  }
  SpMat AJ(nj, nj);
  AJ.setFromTriplets(trips.begin(), trips.end());
  AJ.makeCompressed();
  Eigen::VectorXd BJ(nj);
  for (Eigen::Index a = 0; a < nj; ++a) BJ(a) = controller.B(coord[static_cast<std::size_t>(a)]);
  const double rank_tol = tolerance * std::max(max_col, 1e-300);

  Eigen::VectorXd xJ = Eigen::VectorXd::Zero(nj);
  if (max_col > 0.0) {
    Eigen::SPQR<SpMat> qr;
    qr.setPivotThreshold(rank_tol);
    qr.compute(AJ);
    if (qr.info() != Eigen::Success) {
      throw InvalidArgument("zero-set analysis of '" + controller.name + "': SPQR failed");
    }
    out.rank = static_cast<std::size_t>(qr.rank());
    xJ = qr.solve(Eigen::VectorXd(-BJ));
  }
  out.residual = (AJ * xJ + BJ).norm();
  out.null_dimension = static_cast<std::size_t>(nj) - out.rank;
  for (Eigen::Index a = 0; a < nj; ++a) out.solution(coord[static_cast<std::size_t>(a)]) = xJ(a);
  const bool consistent = out.residual <= tolerance * std::max(1.0, BJ.norm());

  // Null space basis from the QR of A_Jᵀ.
  Eigen::MatrixXd N(nj, static_cast<Eigen::Index>(out.null_dimension));
  if (out.null_dimension > 0) {
    if (max_col > 0.0) {
      SpMat AT = AJ.transpose();
      Eigen::SPQR<SpMat> qrt;
      qrt.setPivotThreshold(rank_tol);
      qrt.compute(AT);
      const auto rt = qrt.rank();
      const Eigen::Index d = nj - rt;
      Eigen::MatrixXd sel = Eigen::MatrixXd::Zero(nj, d);
      for (Eigen::Index c = 0; c < d; ++c) sel(rt + c, c) = 1.0;
      N = qrt.matrixQ() * sel;
      if (d != static_cast<Eigen::Index>(out.null_dimension)) {
        // Rank estimates of A and Aᵀ disagree: report the larger null space.
        out.null_dimension = static_cast<std::size_t>(std::max<Eigen::Index>(d, N.cols()));
        out.rank = static_cast<std::size_t>(nj - d);
      }
    } else {
      N = Eigen::MatrixXd::Identity(nj, nj);
    }
  }
  // Fixed coordinates and free robots.
  const double null_tol = 1e-8;
  std::vector<bool> fixed(static_cast<std::size_t>(nj));
  for (Eigen::Index a = 0; a < nj; ++a) {
    fixed[static_cast<std::size_t>(a)] = N.cols() == 0 || N.row(a).norm() <= null_tol;
  }
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(nj, 2);
  std::vector<std::uint32_t> free_robots;
  for (std::size_t q = 0; q < out.involved.size(); ++q) {
    const bool pinned = fixed[2 * q] && fixed[2 * q + 1];
    if (!pinned) {
      free_robots.push_back(out.involved[q]);
      T(static_cast<Eigen::Index>(2 * q), 0) = 1.0;
      T(static_cast<Eigen::Index>(2 * q + 1), 1) = 1.0;
    }
  }
  if (N.cols() == 0) {
    out.translation = true;  // trivially: nothing moves
  } else if (N.cols() == 2) {
    // span N = span T ⇔ T lies in span N (both have dimension 2).
    const Eigen::MatrixXd proj = N * (N.transpose() * T);
    out.translation = (proj - T).norm() <= 1e-8 * T.norm();
  }
  if (!consistent) {
    out.status = FormationAnalysis::Status::Inconsistent;
  } else if (!out.translation) {
    out.status = FormationAnalysis::Status::Underdetermined;
  }
  out.reference = free_robots.empty() ? 0 : free_robots.front();
  std::ostringstream text;
  const Eigen::Vector2d ref =
      free_robots.empty() ? Eigen::Vector2d::Zero()
                          : Eigen::Vector2d(out.solution.segment<2>(2 * out.reference));
  bool first = true;
  for (std::size_t q = 0; q < out.involved.size(); ++q) {
    FormationMember mbr;
    mbr.robot = out.involved[q];
    mbr.pinned = fixed[2 * q] && fixed[2 * q + 1];
    const Eigen::Vector2d xr = out.solution.segment<2>(2 * mbr.robot);
    mbr.position = mbr.pinned ? xr : Eigen::Vector2d(xr - ref);
    out.members.push_back(mbr);
    if (!mbr.pinned && mbr.robot == out.reference) continue;
    if (!first) text << ", ";
    first = false;
    text << 'x' << mbr.robot + 1 << " = ";
    if (!mbr.pinned) text << 'x' << out.reference + 1 << " + ";
    text << '(' << format_number(mbr.position.x()) << ", " << format_number(mbr.position.y())
         << ')';
  }
  if (out.status != FormationAnalysis::Status::Ok) {
    text << (first ? "" : "; ") << to_string(out.status) << " (rank " << out.rank << " of "
         << nj << ", residual " << format_number(out.residual) << ')';
  }
  out.summary = text.str();
  return out;
}

}  // namespace ltlc::control
