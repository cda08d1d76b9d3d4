#pragma once
/// \file
/// Code generation: a header-only, dependency-free C++17 controller for one
/// task (docs/codegen.md).  The generated header is three parts:
///  * the law runtime, runtime/ltlc_runtime.h, copied verbatim: Δ stepping,
///    the navigation functions φ and ∇φ, blending, fading, the linear
///    secondary laws and the observers, the same code ltlc's control library
///    instantiates;
///  * the task's tables and constants, the only part written here: Δ
///    (kRows, kCells, kChoices, kCubes, kInitialStates, one comment per row),
///    the team and the navigation function's constants, the relation tables,
///    the linear laws (synthesis/law_data.h), the timers and the observers as
///    postfix programs;
///  * the task's API over those tables, runtime/ltlc_task_api.inc, copied
///    verbatim (step, Controller, navigation, global_control, Fader, observe,
///    ...).
/// The self test is built the same way: the expected answers as tables, then
/// runtime/ltlc_selftest.inc.

#include <cstdint>
#include <string>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"
#include "synthesis/codegen_pipeline.h"

namespace ltlc::synthesis {

struct CodegenOptions {
  /// C++ namespace of the generated code ("a::b" allowed).  Empty: the spec's
  /// name made an identifier.
  std::string name_space;
  /// Default scalar of the continuous functions' template parameter: "double" or "float".
  std::string scalar = "double";
  /// Errata E6: the controllers a step leaves free take the next state's values.
  bool lookahead = true;
  /// Provenance (no paths, no time stamps: the output must not depend on where
  /// or when it was generated).
  std::string ltlc_version = "unknown";
  std::string spec_file_name;  ///< base name of the spec file
  std::string spec_sha256;     ///< hex digest of the spec file's bytes
  Mode mode = Mode::Paper;     ///< recorded in the provenance block
};

/// Problems that prevent code generation for an otherwise valid task
/// (`codegen-*` codes): an unusable navigation-function setup (the relation
/// forms support at most 6 robots), a bad namespace or scalar.
Diagnostics check_codegen(const spec::Spec& spec, const CompiledTask& task,
                          const CodegenOptions& options);

/// The header `<stem>_controller.h` (byte-identical for identical inputs).
/// Throws InvalidArgument if check_codegen reports an error.
std::string generate_controller_header(const spec::Spec& spec, const CompiledTask& task,
                                       const CodegenOptions& options);

/// `<stem>_selftest.cpp`: includes `header_name`, runs the generated step on
/// every (state, observations, current vector) case (all of them up to 2^10
/// observation valuations × 2^8 vectors per state, else the read
/// valuations and the vectors Δ produces) and compares with synthesis::step
/// and apply_lookahead answers embedded as data; exit status 1 on a mismatch.
std::string generate_selftest(const spec::Spec& spec, const CompiledTask& task,
                              const CodegenOptions& options, const std::string& header_name);

/// One expected answer of the self test (also used by the tests).
struct StepCase {
  StateId state = 0;
  ObservationBits observations = 0;
  ControllerBits current = 0;
  StepResult expected;
  ControllerBits applied = 0;  ///< apply_lookahead(expected) (= expected.controllers without lookahead)
};
/// The cases generate_selftest embeds, in a fixed order.
std::vector<StepCase> selftest_cases(const CompiledTask& task, bool lookahead);

/// `name` made a C++ identifier (non-alphanumerics → '_', "ltlc_" before a digit).
std::string cpp_identifier(const std::string& name);

}  // namespace ltlc::synthesis
