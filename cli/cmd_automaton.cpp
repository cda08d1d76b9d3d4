// `ltlc automaton`: read HOA automata (e.g. from Spot's `ltl2tgba -H`) and
// print them again (HOA, DOT), their statistics, or test a word.
#include "cli/automaton_output.h"
#include "cli/common.h"

namespace ltlc::cli {

namespace {

struct AutomatonCommandOptions {
  std::vector<std::string> files;
  AutomatonOutputOptions out;
};

int run(const AutomatonCommandOptions& o) {
  Diagnostics diags;
  if (o.files.empty()) diags.error("usage", {}, "no HOA file given (use FILE or - for stdin)");
  std::optional<ltl::Word> word = parse_accept_word(o.out, diags);
  const std::vector<AutomatonItem> items = pipeline::read_automata(o.files, diags);
  if (diags.has_errors()) {
    print_diagnostics(diags, o.out.json);
    return kExitError;
  }
  int rc = emit_automata(o.out, items, word, diags);
  print_diagnostics(diags, o.out.json);
  return rc;
}

}  // namespace

void add_automaton_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<AutomatonCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "automaton", "Read automata in HOA v1 (e.g. from ltl2tgba -H); print, measure or run them");
  sub->add_option("file", opt->files,
                  "HOA file(s), '-' for stdin; a file may hold several automata")
      ->type_name("FILE");
  add_automaton_output_options(sub, opt->out);
  sub->footer(
      "Supported HOA: every header (Alias, controllable-AP, properties, ...), state or\n"
      "transition acceptance, explicit or implicit labels, several automata per file and\n"
      "--ABORT--; acceptance conditions equivalent to generalized Buchi (t, f, Inf, and\n"
      "Fin of unused sets).  Alternation and Fin/Rabin/parity acceptance are rejected.\n"
      "Exit status: 0 success (every automaton accepts the --accept-word word),\n"
      "1 some automaton rejects the word, 2 bad input (HOA diagnostics) or usage.");
  sub->callback([opt, sub, &exit_code] {
    opt->out.word_given = sub->count("--accept-word") > 0;
    exit_code = run(*opt);
  });
}

}  // namespace ltlc::cli
