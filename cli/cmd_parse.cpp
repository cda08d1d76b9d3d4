// `ltlc parse`: parse LTL formulas, print them normalised with their class.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/common.h"
#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"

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

// The NNF of nested <-> / xor is a DAG whose printed (tree) form can be
// exponentially long; print it only up to a size.
constexpr std::size_t kMaxPrintedNnf = 100000;

std::string nnf_text(const ltl::Formula& f, ltl::Syntax syn) {
  ltl::Formula n = ltl::to_nnf(f);
  if (n.tree_size() > kMaxPrintedNnf) {
    return "(not printed: " + std::to_string(n.tree_size()) + " nodes as a tree)";
  }
  return ltl::to_string(n, syn);
}

int run(const ParseOptions& o) {
  Diagnostics diags;
  std::vector<FormulaSource> items = collect_formula_sources(o.formulas, o.files, diags);
  if (items.empty() && !diags.has_errors()) {
    diags.error("usage", {}, "no formula given (use FORMULA, -F FILE or -F - for stdin)");
  }
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  ltl::Syntax syn = syntax_of(o.syntax);
  for (const FormulaSource& it : items) {
    ltl::ParsedFormula p = ltl::parse_formula(it.file, it.begin, it.end, diags);
    if (!p.ok()) continue;
    const ltl::Formula& f = p.formula;
    std::string printed = ltl::to_string(f, syn);
    std::string cls = ltl::to_string(f.syntactic_class());
    if (o.json) {
      nlohmann::ordered_json j;
      j["input"] = it.file->text().substr(it.begin, it.end - it.begin);
      if (it.line) {
        j["file"] = it.file->name();
        j["line"] = it.line;
      }
      j["formula"] = printed;
      j["nnf"] = nnf_text(f, syn);
      j["class"] = cls;
      j["safety"] = f.is_syntactic_safety();
      j["guarantee"] = f.is_syntactic_guarantee();
      j["obligation"] = f.is_syntactic_obligation();
      j["aps"] = f.atomic_propositions();
      j["size"] = f.tree_size();
      j["depth"] = f.depth();
      out.push_back(j);
    } else {
      std::cout << printed << "\t" << cls << "\n";
      if (o.nnf) std::cout << "  nnf: " << nnf_text(f, syn) << "\n";
    }
  }
  if (o.json)
    std::cout << out.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace) << "\n";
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
