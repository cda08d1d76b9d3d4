// `ltlc codegen`: a header-only C++17 controller (and optionally its self test) for a task.
#include <filesystem>
#include <iostream>

#include "cli/common.h"
#include "cli/version.h"
#include "frontend/spec_parse.h"
#include "synthesis/codegen.h"
#include "synthesis/codegen_pipeline.h"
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
  synthesis::PipelineOptions popt;
  if (o.mode == "paper") popt.mode = synthesis::Mode::Paper;
  else if (o.mode == "game") popt.mode = synthesis::Mode::Game;
  else diags.error("usage", {}, "--mode must be 'paper' or 'game'");
  if (o.policy == "fewest-first") popt.policy = synthesis::Policy::FewestFirst;
  else if (o.policy == "sticky") popt.policy = synthesis::Policy::Sticky;
  else if (o.policy != "auto") diags.error("usage", {}, "--policy must be 'auto', 'fewest-first' or 'sticky'");
  if (diags.has_errors()) return fail();

  auto file = read_source(o.file, diags);
  std::optional<spec::Spec> spec;
  if (file) spec = spec::parse_spec(file, diags);
  if (!spec || diags.has_errors()) return fail();

  synthesis::PipelineResult pr = synthesis::compile_task(*spec, popt, diags);
  if (pr.status == synthesis::PipelineStatus::Error) return fail();
  if (pr.status == synthesis::PipelineStatus::Unrealizable) {
    print_diagnostics(diags, o.json);
    std::cerr << "ltlc codegen: the task is not realizable; the specification must be refined\n"
              << pr.explanation;
    return kExitNegative;
  }

  synthesis::CodegenOptions copt;
  copt.name_space = o.name_space;
  copt.scalar = o.scalar;
  copt.lookahead = !o.no_lookahead;
  copt.ltlc_version = LTLC_VERSION_STRING;
  const std::filesystem::path spec_path(o.file);
  copt.spec_file_name = o.file == "-" ? "<stdin>" : spec_path.filename().string();
  copt.spec_sha256 = synthesis::sha256_hex(file->text());
  copt.mode = popt.mode;
  diags.append(synthesis::check_codegen(*spec, *pr.task, copt));
  if (diags.has_errors()) return fail();

  const std::string stem = o.file == "-" ? synthesis::cpp_identifier(spec->name)
                                         : spec_path.stem().string();
  const std::string header_name = stem + "_controller.h";
  const std::filesystem::path dir(o.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    diags.error("io-error", {}, "cannot create " + dir.string() + ": " + ec.message());
    return fail();
  }
  // Generate everything before writing anything: no partial output on error.
  const std::string header = synthesis::generate_controller_header(*spec, *pr.task, copt);
  std::string selftest;
  if (o.selftest) selftest = synthesis::generate_selftest(*spec, *pr.task, copt, header_name);
  if (std::string err = write_file_atomic(dir / header_name, header); !err.empty()) {
    diags.error("io-error", {}, err);
    return fail();
  }
  if (o.selftest) {
    if (std::string err = write_file_atomic(dir / (stem + "_selftest.cpp"), selftest);
        !err.empty()) {
      diags.error("io-error", {}, err);
      return fail();
    }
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
  sub->add_option("--namespace", opt->name_space,
                  "Output: C++ namespace (default: the task name)");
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
