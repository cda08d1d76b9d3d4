// `ltlc translate`: LTL formulas to Büchi automata (HOA, DOT, stats, words).
#include "cli/automaton_output.h"
#include "cli/common.h"
#include "pipeline/formulas.h"

namespace ltlc::cli {

namespace {

struct TranslateCommandOptions {
  std::vector<std::string> formulas;  // -f and positional
  std::vector<std::string> files;     // -F
  bool ba = false;
  bool deterministic = false;
  bool prefer_deterministic = false;
  bool nondeterministic = false;
  std::size_t max_states = 100000;
  std::size_t max_edges = 100000;
  std::vector<std::string> ins, outs;  // roles: observation / controller
  AutomatonOutputOptions out;
};

int run(const TranslateCommandOptions& o) {
  Diagnostics diags;
  std::vector<FormulaSource> sources = collect_formula_sources(o.formulas, o.files, diags);
  if (sources.empty() && !diags.has_errors())
    diags.error("usage", {}, "no formula given (use -f FORMULA, -F FILE or -F - for stdin)");
  std::optional<ltl::Word> word = parse_accept_word(o.out, diags);
  pipeline::TranslateStageOptions topt;
  topt.ins = o.ins;
  topt.outs = o.outs;
  topt.translate.buchi = o.ba;
  topt.translate.max_states = o.max_states;
  topt.translate.max_edges = o.max_edges;
  topt.translate.determinism = automata::Determinism::Small;
  if (o.deterministic) topt.translate.determinism = automata::Determinism::Deterministic;
  if (o.prefer_deterministic) topt.translate.determinism = automata::Determinism::Auto;
  if (o.nondeterministic) topt.translate.determinism = automata::Determinism::Nondeterministic;
  pipeline::TranslateStageResult r = pipeline::translate_formulas(sources, topt, diags);
  if (diags.has_errors()) {
    print_diagnostics(diags, o.out.json);
    return kExitError;
  }
  const std::vector<AutomatonItem>& items = r.items;
  const bool negative = r.negative;
  int rc = emit_automata(o.out, items, word, diags);
  print_diagnostics(diags, o.out.json);
  if (rc == kExitOk && negative) rc = kExitNegative;
  return rc;
}

}  // namespace

int run_translate_formula(const char* formula) {
  TranslateCommandOptions o;
  o.formulas.emplace_back(formula);
  return run(o);
}

void add_translate_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<TranslateCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "translate", "Translate LTL formulas into Buchi automata (HOA, DOT, statistics)");
  auto* in = sub->add_option_group("Input");
  in->add_option("-f,--formula", opt->formulas, "Formula to translate (repeatable)")
      ->type_name("FORMULA");
  in->add_option("formulas", opt->formulas, "More formulas")->type_name("FORMULA");
  in->add_option("-F,--file", opt->files,
                 "Read one formula per line from FILE ('-' for stdin; "
                 "blank lines and lines starting with # are skipped)")
      ->type_name("FILE");
  auto* proc = sub->add_option_group("Processing");
  proc->add_flag("--ba", opt->ba, "State-based Buchi automaton (degeneralized, one set)");
  auto* det = proc->add_flag("--deterministic", opt->deterministic,
                             "Require a deterministic automaton; formulas that have none are "
                             "reported and make the exit status 1");
  auto* pref = proc->add_flag("--prefer-deterministic", opt->prefer_deterministic,
                              "The minimal deterministic automaton for every safety and "
                              "obligation formula, even when larger (what compile uses)");
  auto* nd = proc->add_flag("--nondeterministic", opt->nondeterministic,
                            "The simplified TGBA, never determinized");
  det->excludes(pref)->excludes(nd);
  pref->excludes(nd);
  proc->add_option("--max-states", opt->max_states,
                   "Give up (error too-many-states) when an intermediate automaton exceeds N "
                   "states")
      ->type_name("N")
      ->default_val(100000)
      ->check(CLI::PositiveNumber);
  proc->add_option("--max-edges", opt->max_edges,
                   "Give up (error too-many-states) when an intermediate automaton exceeds N "
                   "edges, or one state N letter classes")
      ->type_name("N")
      ->default_val(100000)
      ->check(CLI::PositiveNumber);
  auto* roles = sub->add_option_group("Roles");
  roles->add_option("--ins", opt->ins, "Comma-separated uncontrollable propositions (observations)")
      ->delimiter(',')
      ->type_name("AP,...");
  roles
      ->add_option("--outs", opt->outs,
                   "Comma-separated controllable propositions (listed in HOA controllable-AP)")
      ->delimiter(',')
      ->type_name("AP,...");
  add_automaton_output_options(sub, opt->out);
  sub->footer(
      "By default the smaller automaton is printed: for safety and obligation formulas the\n"
      "minimal deterministic one unless the simplified (nondeterministic) TGBA has fewer\n"
      "states; for other formulas the simplified transition-based generalized Buchi\n"
      "automaton (docs/automata.md).\n"
      "Exit status: 0 success (and every automaton accepts the --accept-word word),\n"
      "1 a negative answer (the word is rejected, or --deterministic and some formula has no\n"
      "deterministic Buchi automaton), 2 bad formula, too many states, or usage error.");
  sub->callback([opt, sub, &exit_code] {
    opt->out.word_given = sub->count("--accept-word") > 0;
    exit_code = run(*opt);
  });
}

}  // namespace ltlc::cli
