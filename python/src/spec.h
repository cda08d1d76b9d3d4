#pragma once
/// \file
/// The spec wrapper, shared by the task, run and check bindings.

#include <map>
#include <memory>
#include <string>

#include "frontend/spec.h"
#include "python/src/common.h"

namespace ltlc::python {

/// Destroyed under the symbolic lock (make_symbolic): a spec holds formulas.
struct PySpec {
  explicit PySpec(spec::Spec s) : spec(std::move(s)) {}
  spec::Spec spec;
};

/// `--set` items ("NAME=VALUE") from a Python mapping; numbers in their shortest
/// round-trip form, so that the spec reads the same double.
std::vector<std::string> override_items(const py::dict& overrides);

/// A copy of `spec` with the overrides applied (SpecError `bad-override` if one does not
/// apply); `spec` itself when there are none.
std::shared_ptr<PySpec> with_overrides(const std::shared_ptr<PySpec>& spec,
                                       const std::vector<std::string>& items);

}  // namespace ltlc::python
