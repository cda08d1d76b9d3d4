#include "cli/automaton_output.h"

#include <iostream>

namespace ltlc::cli {

void add_automaton_output_options(CLI::App* sub, AutomatonOutputOptions& o) {
  auto* fmt = sub->add_option_group("Output");
  fmt->add_flag("--hoa", o.hoa, "Print automata in HOA v1 (the default)");
  fmt->add_flag("--dot", o.dot, "Print automata in Graphviz DOT");
  fmt->add_flag("--stats", o.stats,
                "Print states, edges, acceptance sets, determinism (and time) per automaton");
  fmt->add_flag("--json", o.json,
                "With --stats or --accept-word: JSON output (and JSON diagnostics)");
  fmt->add_option("--accept-word", o.accept_word,
                  "Test whether each automaton accepts WORD (Spot syntax, e.g. "
                  "'a&!b;b;cycle{a;!a}'); exit 0 if all accept, 1 otherwise")
      ->type_name("WORD");
  fmt->add_option("-o,--output", o.output,
                  "Write the output to FILE (atomically) instead of stdout")
      ->type_name("FILE");
}

std::optional<ltl::Word> parse_accept_word(const AutomatonOutputOptions& o, Diagnostics& diags) {
  if (o.accept_word.empty() && !o.word_given) return std::nullopt;
  auto file = std::make_shared<const SourceFile>("<word>", o.accept_word);
  ltl::ParsedWord p = ltl::parse_word(file, diags);
  if (!p.ok) return std::nullopt;
  return p.word;
}

int emit_automata(const AutomatonOutputOptions& o, const std::vector<AutomatonItem>& items,
                  const std::optional<ltl::Word>& word, Diagnostics& diags) {
  const pipeline::AutomatonFormat format = o.stats ? pipeline::AutomatonFormat::Stats
                                           : o.dot ? pipeline::AutomatonFormat::Dot
                                                   : pipeline::AutomatonFormat::Hoa;
  const pipeline::AutomataOutput out = pipeline::render_automata(items, format, o.json, word);
  if (o.output.empty()) {
    std::cout << out.text << std::flush;
  } else if (std::string err = write_file_atomic(o.output, out.text); !err.empty()) {
    diags.error("io-error", {}, err);
    return kExitError;
  }
  return out.all_accept ? kExitOk : kExitNegative;
}

}  // namespace ltlc::cli
