#pragma once
/// \file
/// The readable summary of a checked spec that `ltlc spec` prints.

#include <string>

#include "frontend/spec.h"

namespace ltlc::pipeline {

/// The workspace, the robots, every predicate with its law or observer (each row of a
/// law as the equation of its zero set), the simulation settings and the task formula.
std::string spec_summary(const spec::Spec& s);

}  // namespace ltlc::pipeline
