#pragma once
/// \file
/// The codegen stage: a spec's generated controller header (and self test) as values.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "pipeline/compile.h"
#include "synthesis/codegen.h"

namespace ltlc::pipeline {

struct CodegenStageOptions {
  CompileOptions compile;
  synthesis::CodegenOptions codegen;  ///< provenance, namespace, scalar, lookahead
  bool selftest = false;
  /// File stem of the outputs (`<stem>_controller.h`, `<stem>_selftest.cpp`).
  std::string stem;
};

struct CodegenResult {
  enum class Status : std::uint8_t { Generated, MustRefine, Error } status = Status::Error;
  std::string explanation;  ///< MustRefine: why the specification must be refined
  std::vector<std::pair<std::string, std::string>> files;  ///< name, content (Generated)
};

/// Compiles `spec` and generates the header (and the self test).  Problems are appended
/// to `diags`; every file is generated before any is returned.
CodegenResult generate_code(const spec::Spec& spec, const CodegenStageOptions& options,
                            Diagnostics& diags);

}  // namespace ltlc::pipeline
