#include "cli/automaton_output.h"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "automata/dot.h"
#include "automata/hoa.h"
#include "automata/word.h"

namespace ltlc::cli {

void add_automaton_output_options(CLI::App* sub, AutomatonOutputOptions& o) {
  auto* fmt = sub->add_option_group("Output");
  fmt->add_flag("--hoa", o.hoa, "Print automata in HOA v1 (the default)");
  fmt->add_flag("--dot", o.dot, "Print automata in Graphviz DOT");
  fmt->add_flag("--stats", o.stats,
                "Print states, edges, acceptance sets, determinism (and time) per automaton");
  fmt->add_flag("--json", o.json, "With --stats or --accept-word: JSON output (and JSON diagnostics)");
  fmt->add_option("--accept-word", o.accept_word,
                  "Test whether each automaton accepts WORD (Spot syntax, e.g. "
                  "'a&!b;b;cycle{a;!a}'); exit 0 if all accept, 1 otherwise")
      ->type_name("WORD");
  fmt->add_option("-o,--output", o.output, "Write the output to FILE (atomically) instead of stdout")
      ->type_name("FILE");
}

std::optional<ltl::Word> parse_accept_word(const AutomatonOutputOptions& o, Diagnostics& diags) {
  if (o.accept_word.empty() && !o.word_given) return std::nullopt;
  auto file = std::make_shared<const SourceFile>("<word>", o.accept_word);
  ltl::ParsedWord p = ltl::parse_word(file, diags);
  if (!p.ok) return std::nullopt;
  return p.word;
}

namespace {

std::string format_ms(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", ms);
  return buf;
}

}  // namespace

int emit_automata(const AutomatonOutputOptions& o, const std::vector<OutputItem>& items,
                  const std::optional<ltl::Word>& word, Diagnostics& diags) {
  std::ostringstream out;
  int rc = kExitOk;
  if (word) {
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    for (const OutputItem& it : items) {
      bool ok = automata::accepts_word(it.automaton, *word);
      if (!ok) rc = kExitNegative;
      if (o.json) {
        nlohmann::ordered_json j;
        j["input"] = it.input;
        j["word"] = ltl::to_string(*word);
        j["accepted"] = ok;
        arr.push_back(j);
      } else {
        out << (ok ? "accepted" : "rejected") << "\t" << it.input << "\n";
      }
    }
    if (o.json) out << arr.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace) << "\n";
  } else if (o.stats) {
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    for (const OutputItem& it : items) {
      const automata::Automaton& a = it.automaton;
      bool det = a.is_deterministic(), complete = a.is_complete();
      bool state_based = a.prefer_state_acc && a.is_state_based();
      if (o.json) {
        nlohmann::ordered_json j;
        j["input"] = it.input;
        j["states"] = a.num_states();
        j["edges"] = a.num_edges();
        j["acc_sets"] = a.num_acc_sets();
        j["deterministic"] = det;
        j["complete"] = complete;
        j["state_based"] = state_based;
        if (it.time_ms) j["time_ms"] = *it.time_ms;
        j["aps"] = a.aps().size();
        if (!it.method.empty()) j["method"] = it.method;
        arr.push_back(j);
      } else {
        out << it.input << "\n  states: " << a.num_states() << ", edges: " << a.num_edges()
            << ", acceptance sets: " << a.num_acc_sets()
            << ", deterministic: " << (det ? "yes" : "no")
            << ", complete: " << (complete ? "yes" : "no");
        if (it.time_ms) out << ", time: " << format_ms(*it.time_ms) << " ms";
        out << "\n";
        if (!it.method.empty()) out << "  method: " << it.method << "\n";
      }
    }
    if (o.json) out << arr.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace) << "\n";
  } else if (o.dot) {
    for (const OutputItem& it : items) out << automata::to_dot(it.automaton);
  } else {
    for (const OutputItem& it : items) out << automata::to_hoa(it.automaton);
  }
  if (o.output.empty()) {
    std::cout << out.str() << std::flush;
  } else if (std::string err = write_file_atomic(o.output, out.str()); !err.empty()) {
    diags.error("io-error", {}, err);
    return kExitError;
  }
  return rc;
}

}  // namespace ltlc::cli
