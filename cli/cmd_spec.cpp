// `ltlc spec`: check a task spec and print a readable summary or its JSON form.
#include <iostream>

#include "cli/common.h"
#include "frontend/spec_json.h"
#include "frontend/spec_parse.h"
#include "pipeline/formation_checks.h"
#include "pipeline/spec_report.h"

namespace ltlc::cli {

namespace {

struct SpecOptions {
  std::string file;
  std::string from_json;
  bool json = false;
  bool werror = false;
};

int run(const SpecOptions& o) {
  Diagnostics diags;
  if (o.file.empty() == o.from_json.empty()) {
    diags.error("usage", {}, "give exactly one of FILE or --from-json FILE.json");
    print_diagnostics(diags, o.json);
    return kExitError;
  }
  bool from_json = !o.from_json.empty();
  auto file = read_source(from_json ? o.from_json : o.file, diags);
  std::optional<spec::Spec> s;
  if (file) s = from_json ? spec::spec_from_json(file, diags) : spec::parse_spec(file, diags);
  // The zero sets of the laws (inconsistent, under-determined, overlapping formations), as
  // `ltlc compile` checks them, so that a spec `ltlc spec` accepts also compiles.
  if (s && !diags.has_errors()) pipeline::check_formations(*s, diags);
  bool failed = !s || diags.has_errors() || (o.werror && !diags.empty());
  if (!failed) {
    if (o.json)
      std::cout << spec::spec_to_json(*s) << "\n";
    else
      std::cout << pipeline::spec_summary(*s);
  }
  if (!diags.empty()) print_diagnostics(diags, o.json);
  return failed ? kExitError : kExitOk;
}

}  // namespace

void add_spec_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SpecOptions>();
  CLI::App* sub =
      app.add_subcommand("spec", "Check a task spec (.ltlc) and print a summary, or its JSON form");
  sub->add_option("file", opt->file, "The spec file ('-' for stdin)");
  sub->add_option("--from-json", opt->from_json,
                  "Read the spec's JSON form (as printed by --json) instead of the spec language");
  sub->add_flag("--json", opt->json,
                "Print the JSON form of the spec (diagnostics as JSON on stderr)");
  sub->add_flag("--Werror", opt->werror, "Treat warnings as errors");
  sub->footer(
      "The spec language is described in docs/spec-language.md; diagnostic codes in docs/cli.md.\n"
      "Exit status: 0 the spec is valid (warnings allowed), 2 it has errors or bad usage.");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
