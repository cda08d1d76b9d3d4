#pragma once
/// \file
/// The compiled task wrapper, shared by the run, check and controller bindings.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/compile.h"
#include "pipeline/task.h"
#include "python/src/common.h"
#include "python/src/spec.h"

namespace ltlc::python {

/// One compilation: destroyed under the symbolic lock (it holds the automata).
struct CompiledHolder {
  pipeline::Compiled compiled;
  pipeline::CompileReport report;
};

struct PyTask {
  std::shared_ptr<PySpec> spec;
  std::shared_ptr<CompiledHolder> holder;
  /// Free of BDDs and formulas: simulations and controllers use it without the lock.
  /// Null when the task must be refined.
  std::shared_ptr<const pipeline::Task> task;
  pipeline::CompileOptions options;
  Diagnostics warnings;
};

/// Compiles under the lock without the GIL; raises ltlc.Error when compilation fails
/// (not when the task must be refined: that is a result).
std::shared_ptr<PyTask> compile_spec(const std::shared_ptr<PySpec>& spec,
                                     const pipeline::CompileOptions& options);
pipeline::CompileOptions compile_options(const std::string& mode, const std::string& policy,
                                         bool formation_checks);

/// Bit vector from a Python int, a mapping name → bool or an iterable of the names that
/// are true; ValueError on unknown names or bits out of range.
runtime::Bits bits_of(const py::handle& v, const std::vector<std::string>& names, const char* what);
std::vector<std::string> names_of(runtime::Bits bits, const std::vector<std::string>& names);

/// Robot coordinates from numbers of shape (m, 2) or (2m,) (`pairs`: it was (m, 2));
/// ValueError naming `what` for another shape or a non-numeric dtype.
Eigen::VectorXd positions_of(const py::handle& x, std::size_t robots, const char* what,
                             bool* pairs = nullptr);

/// One Δ step as Python sees it.
struct PyStep {
  std::uint32_t next_id = 0;
  std::string next;
  runtime::Bits controllers = 0, free = 0;
  std::uint32_t edge = 0;
  std::string status;
  std::vector<std::string> active;  ///< names of the controllers set in `controllers`
};
PyStep step_of(const pipeline::DeltaData& d, const runtime::StepResult& r);

}  // namespace ltlc::python
