// `ltlc compile`: spec → automaton → largest non-blocking sub-automaton → Δ,
// written as automaton.hoa, nonblocking.hoa, automaton.dot, delta.json and
// delta.md (docs/synthesis.md).
#include "cli/common.h"
#include "cli/load_spec.h"
#include "cli/stage_output.h"
#include "pipeline/compile.h"

namespace ltlc::cli {

namespace {

struct CompileOptions {
  std::string spec;
  std::string out_dir;
  StageOptions stage;
  bool json = false;
};

int run(const CompileOptions& o) {
  Diagnostics diags;
  std::optional<spec::Spec> sp = load_stage_spec(o.spec, o.stage.sets, diags, o.json);
  if (!sp) return kExitError;
  const pipeline::Compiled compiled = pipeline::compile(*sp, compile_options(o.stage, true), diags);
  return emit_compile(*sp, compiled, o.out_dir, o.json, diags);
}

}  // namespace

void add_compile_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<CompileOptions>();
  CLI::App* sub = app.add_subcommand(
      "compile", "Compile a spec: automaton, largest non-blocking sub-automaton and Δ table");
  sub->add_option("spec", opt->spec, "The spec (.ltlc, or its JSON form; '-' for stdin)")
      ->required();
  sub->add_option("-o,--output", opt->out_dir, "Output directory")->required();
  add_stage_options(sub, opt->stage, false);
  sub->add_flag("--json", opt->json, "Print the summary as JSON (diagnostics as JSON on stderr)");
  sub->footer(
      "Writes automaton.hoa, nonblocking.hoa, automaton.dot, delta.json (schema ltlc-delta/2)\n"
      "and delta.md into the output directory, all or none.\n"
      "Exit status: 0 realizable, 1 the specification must be refined, 2 bad input or usage.");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
