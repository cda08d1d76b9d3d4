#include "pipeline/codegen.h"

namespace ltlc::pipeline {

CodegenResult generate_code(const spec::Spec& spec, const CodegenStageOptions& options,
                            Diagnostics& diags) {
  CodegenResult out;
  CompileOptions c = options.compile;
  c.formation_checks = false;
  Compiled compiled = compile(spec, c, diags);
  if (compiled.status == synthesis::PipelineStatus::Unrealizable) {
    out.status = CodegenResult::Status::MustRefine;
    out.explanation = compiled.explanation;
    return out;
  }
  if (compiled.status != synthesis::PipelineStatus::Ok || !compiled.synthesis) return out;
  const synthesis::CompiledTask& task = *compiled.synthesis;
  synthesis::CodegenOptions copt = options.codegen;
  copt.mode = options.compile.mode;
  diags.append(synthesis::check_codegen(spec, task, copt));
  if (diags.has_errors()) return out;
  out.status = CodegenResult::Status::Generated;
  const std::string header_name = options.stem + "_controller.h";
  out.files.emplace_back(header_name, synthesis::generate_controller_header(spec, task, copt));
  if (options.selftest) {
    out.files.emplace_back(options.stem + "_selftest.cpp",
                           synthesis::generate_selftest(spec, task, copt, header_name));
  }
  return out;
}

}  // namespace ltlc::pipeline
