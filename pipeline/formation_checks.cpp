#include "pipeline/formation_checks.h"

namespace ltlc::pipeline {

namespace {

// Pairs of robots whose relative position the zero set fixes (both pinned, or both placed
// relative to the reference robot) and that it puts closer than r_i + r_j: the navigation
// function keeps them apart, so the law can never reach its zero set and holds them
// pressed against each other instead.
void overlap_warnings(const spec::Spec& spec, const spec::ControllerLaw& c,
                      const control::FormationAnalysis& a, Diagnostics& diags) {
  const std::size_t m = a.members.size();
  for (std::size_t p = 0; p < m; ++p) {
    for (std::size_t q = p + 1; q < m; ++q) {
      const control::FormationMember& u = a.members[p];
      const control::FormationMember& v = a.members[q];
      if (u.pinned != v.pinned) continue;  // a translation apart: no fixed distance
      const double d = (u.position - v.position).norm();
      const spec::Robot& ru = spec.robots[u.robot];
      const spec::Robot& rv = spec.robots[v.robot];
      const double need = ru.radius + rv.radius;
      if (d >= need) continue;
      diags
          .warning("formation-overlap", c.range,
                   "the zero set of controller '" + c.predicate + "' puts robots '" + ru.name +
                       "' and '" + rv.name + "' " + spec::format_number(d) +
                       " apart, less than the sum of their radii " + spec::format_number(need))
          .notes.push_back({c.range,
                            "the robots can never reach this formation: the navigation function "
                            "keeps them apart and the law pushes them together; " +
                                a.summary});
    }
  }
}

}  // namespace

std::vector<FormationReport> check_formations(const spec::Spec& spec, Diagnostics& diags) {
  std::vector<FormationReport> out;
  const std::size_t dim = spec.dimension();
  for (const spec::ControllerLaw& c : spec.controllers) {
    spec::LinearLaw law = spec::controller_matrix(spec, c.predicate);
    Eigen::MatrixXd A(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(dim));
    Eigen::VectorXd B(static_cast<Eigen::Index>(dim));
    for (std::size_t r = 0; r < dim; ++r) {
      B[static_cast<Eigen::Index>(r)] = law.b[r];
      for (std::size_t k = 0; k < dim; ++k)
        A(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = law.a[r * dim + k];
    }
    control::LinearController lc =
        control::make_linear_controller(c.predicate, A, B, law.gain, 1.0);
    FormationReport rep{c.predicate, control::analyze_zero_set(lc)};
    const auto& a = rep.analysis;
    using Status = control::FormationAnalysis::Status;
    if (a.status == Status::Inconsistent) {
      diags
          .error("formation-inconsistent", c.range,
                 "the law of controller '" + c.predicate +
                     "' has no zero: Ax + B = 0 is inconsistent (least-squares residual " +
                     spec::format_number(a.residual) + ", rank " + std::to_string(a.rank) + " of " +
                     std::to_string(a.coordinates) + ")")
          .notes.push_back(
              {c.range, "the controller would push the robots forever; check A and B"});
    } else if (a.status == Status::Underdetermined) {
      diags.warning("formation-underdetermined", c.range,
                    "the zero set of controller '" + c.predicate + "' has " +
                        std::to_string(a.null_dimension) + " free directions (rank " +
                        std::to_string(a.rank) + " of " + std::to_string(a.coordinates) +
                        "): more freedom than a rigid translation; " + a.summary);
    }
    if (a.status == Status::Ok) overlap_warnings(spec, c, a, diags);
    out.push_back(std::move(rep));
  }
  return out;
}

}  // namespace ltlc::pipeline
