#pragma once
/// \file
/// Compile-time checks of a spec's linear controllers (docs/control.md):
/// the zero set {x : Ax + B = 0} of each controller, solved as sparse least
/// squares with SuiteSparseQR (control/formation.h), reported as diagnostics
/// located at the controller's declaration.

#include <string>
#include <vector>

#include "control/formation.h"
#include "frontend/diagnostic.h"
#include "frontend/spec.h"

namespace ltlc::pipeline {

struct FormationReport {
  std::string controller;
  control::FormationAnalysis analysis;
};

/// Analyses every controller of the spec. Inconsistent formations are
/// errors (`formation-inconsistent`: the controller could never reach its
/// target), rank-deficient ones warnings (`formation-underdetermined`);
/// consistent ones add nothing to `diags`.
std::vector<FormationReport> check_formations(const spec::Spec& spec, Diagnostics& diags);

}  // namespace ltlc::pipeline
