// `ltlc parse`: parse LTL formulas, print them normalised with their class.
#include <iostream>

#include "cli/common.h"
#include "frontend/formula_print.h"
#include "pipeline/formulas.h"

namespace ltlc::cli {

namespace {

struct ParseOptions {
  std::vector<std::string> formulas;
  std::vector<std::string> files;
  bool json = false;
  bool nnf = false;
  std::string syntax = "spot";
};

ltl::Syntax syntax_of(const std::string& s) {
  if (s == "unicode") return ltl::Syntax::Unicode;
  if (s == "spin") return ltl::Syntax::Spin;
  if (s == "lbt") return ltl::Syntax::Lbt;
  return ltl::Syntax::Spot;
}

int run(const ParseOptions& o) {
  Diagnostics diags;
  std::vector<FormulaSource> items = collect_formula_sources(o.formulas, o.files, diags);
  if (items.empty() && !diags.has_errors()) {
    diags.error("usage", {}, "no formula given (use FORMULA, -F FILE or -F - for stdin)");
  }
  std::cout << pipeline::parse_formulas(items, syntax_of(o.syntax), o.nnf, o.json, diags);
  print_diagnostics(diags, o.json);
  return diags.has_errors() ? kExitError : kExitOk;
}

}  // namespace

void add_parse_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<ParseOptions>();
  CLI::App* sub = app.add_subcommand(
      "parse", "Parse LTL formulas; print each normalised with its syntactic class");
  sub->add_option("formula", opt->formulas, "Formula(s) to parse (Spot syntax or Unicode)");
  sub->add_option("-F,--file", opt->files, "Read one formula per line from FILE ('-' for stdin)");
  sub->add_flag("--json", opt->json, "Machine-readable output (diagnostics as JSON on stderr)");
  sub->add_flag("--nnf", opt->nnf, "Also print the negation normal form");
  sub->add_option("--syntax", opt->syntax, "Output syntax")
      ->check(CLI::IsMember({"spot", "unicode", "spin", "lbt"}))
      ->default_str("spot");
  sub->footer(
      "Output: one line per formula, `<formula>\\t<class>`; class is one of boolean, safety,\n"
      "guarantee, obligation, recurrence, persistence, reactivity.\n"
      "Exit status: 0 all formulas parsed, 2 a formula has errors or bad usage.");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
