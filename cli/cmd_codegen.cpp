// `ltlc codegen`: a header-only C++17 controller (and optionally its self test) for a task.
#include <filesystem>
#include <iostream>

#include "cli/common.h"
#include "cli/stage_output.h"
#include "cli/version.h"
#include "frontend/spec_parse.h"
#include "pipeline/codegen.h"
#include "synthesis/codegen_sha256.h"

namespace ltlc::cli {

namespace {

struct CodegenCommandOptions {
  std::string file;
  std::string out_dir;
  std::string name_space;
  std::string scalar = "double";
  std::string mode = "game";
  std::string policy = "auto";
  bool no_lookahead = false;
  bool selftest = false;
  bool json = false;
};

int run(const CodegenCommandOptions& o) {
  Diagnostics diags;
  auto fail = [&] {
    print_diagnostics(diags, o.json);
    return kExitError;
  };
  if (o.out_dir.empty()) {
    diags.error("usage", {}, "give the output folder with -o DIR");
    return fail();
  }
  if (o.mode != "paper" && o.mode != "game")
    diags.error("usage", {}, "--mode must be 'paper' or 'game'");
  if (o.policy != "auto" && o.policy != "fewest-first" && o.policy != "sticky")
    diags.error("usage", {}, "--policy must be 'auto', 'fewest-first' or 'sticky'");
  if (diags.has_errors()) return fail();
  auto file = read_source(o.file, diags);
  std::optional<spec::Spec> spec;
  if (file) spec = spec::parse_spec(file, diags);
  if (!spec || diags.has_errors()) return fail();

  pipeline::CodegenStageOptions copt;
  copt.compile = compile_options(o.mode, o.policy);
  copt.codegen.name_space = o.name_space;
  copt.codegen.scalar = o.scalar;
  copt.codegen.lookahead = !o.no_lookahead;
  copt.codegen.ltlc_version = LTLC_VERSION_STRING;
  const std::filesystem::path spec_path(o.file);
  copt.codegen.spec_file_name = o.file == "-" ? "<stdin>" : spec_path.filename().string();
  copt.codegen.spec_sha256 = synthesis::sha256_hex(file->text());
  copt.selftest = o.selftest;
  copt.stem = o.file == "-" ? synthesis::cpp_identifier(spec->name) : spec_path.stem().string();
  const pipeline::CodegenResult r = pipeline::generate_code(*spec, copt, diags);
  if (r.status == pipeline::CodegenResult::Status::MustRefine) {
    print_diagnostics(diags, o.json);
    std::cerr << "ltlc codegen: the task is not realizable; the specification must be refined\n"
              << r.explanation;
    return kExitNegative;
  }
  if (r.status != pipeline::CodegenResult::Status::Generated) return fail();
  if (std::string err = write_files(o.out_dir, r.files); !err.empty()) {
    diags.error("io-error", {}, err);
    return fail();
  }
  print_diagnostics(diags, o.json);
  return kExitOk;
}

}  // namespace

void add_codegen_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<CodegenCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "codegen", "Generate a header-only C++17 controller (<stem>_controller.h) for a task");
  sub->add_option("spec", opt->file, "Input: the task spec (.ltlc; '-' for stdin)")->required();
  sub->add_option("--mode", opt->mode, "Processing: synthesis mode, 'game' (the GR(1) game) or 'paper'")
      ->capture_default_str();
  sub->add_option("--policy", opt->policy,
                  "Processing: Δ choice policy, 'auto', 'fewest-first' or 'sticky'")
      ->capture_default_str();
  sub->add_flag("--no-lookahead", opt->no_lookahead,
                "Processing: free controllers stay off instead of taking the next state's values "
                "(errata E6)");
  sub->add_option("-o,--output-dir", opt->out_dir, "Output: folder for the generated files")
      ->required();
  sub->add_option("--namespace", opt->name_space, "Output: C++ namespace (default: the task name)");
  sub->add_option("--scalar", opt->scalar,
                  "Output: default scalar of the continuous functions, 'double' or 'float'")
      ->capture_default_str();
  sub->add_flag("--selftest", opt->selftest,
                "Output: also write <stem>_selftest.cpp, which checks the generated step against "
                "ltlc's answers");
  sub->add_flag("--json", opt->json, "Output: diagnostics as JSON");
  sub->footer(
      "The generated API is described in docs/codegen.md.\n"
      "Exit status: 0 generated, 1 the task is not realizable, 2 bad input or usage.");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
