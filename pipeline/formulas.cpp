#include "pipeline/formulas.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "automata/dot.h"
#include "automata/hoa.h"
#include "automata/word.h"
#include "frontend/formula_parse.h"

namespace ltlc::pipeline {

namespace {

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

std::string dump(const nlohmann::ordered_json& j) {
  return j.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace) + "\n";
}

std::string format_ms(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", ms);
  return buf;
}

}  // namespace

std::string parse_formulas(const std::vector<FormulaSource>& sources, ltl::Syntax syn, bool nnf,
                           bool json, Diagnostics& diags) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  std::string text;
  for (const FormulaSource& it : sources) {
    ltl::ParsedFormula p = ltl::parse_formula(it.file, it.begin, it.end, diags);
    if (!p.ok()) continue;
    const ltl::Formula& f = p.formula;
    const std::string printed = ltl::to_string(f, syn);
    const std::string cls = ltl::to_string(f.syntactic_class());
    if (json) {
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
      text += printed + "\t" + cls + "\n";
      if (nnf) text += "  nnf: " + nnf_text(f, syn) + "\n";
    }
  }
  return json ? dump(out) : text;
}

TranslateStageResult translate_formulas(const std::vector<FormulaSource>& sources,
                                        const TranslateStageOptions& options, Diagnostics& diags) {
  TranslateStageResult out;
  // Parse everything first: a bad formula anywhere means no output at all.
  std::vector<ltl::Formula> formulas;
  for (const FormulaSource& s : sources) {
    ltl::ParsedFormula p = ltl::parse_formula(s.file, s.begin, s.end, diags);
    formulas.push_back(p.formula);
  }
  if (diags.has_errors()) return out;
  auto dict = std::make_shared<automata::PropDict>();
  // Roles, as ltlsynt's --ins/--outs: outputs are controllable (HOA
  // controllable-AP), inputs are observations.
  for (const std::string& name : options.ins) {
    if (std::find(options.outs.begin(), options.outs.end(), name) != options.outs.end()) {
      diags.error("usage", {}, "proposition '" + name + "' is given both in --ins and --outs");
    }
    dict->intern(name, automata::ApRole::Observation);
  }
  for (const std::string& name : options.outs) dict->intern(name, automata::ApRole::Controller);
  if (diags.has_errors()) return out;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const FormulaSource& s = sources[i];
    const auto t0 = std::chrono::steady_clock::now();
    automata::TranslateResult r = automata::translate(formulas[i], dict, options.translate);
    const auto t1 = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    const std::string input = s.file->text().substr(s.begin, s.end - s.begin);
    if (!r.ok()) {
      for (Diagnostic d : r.diagnostics) {
        if (!d.range.valid()) d.range = {s.file, s.begin, s.end};
        // No deterministic automaton is an answer, not an input error.
        if (r.status == automata::TranslateStatus::NoDeterministic) {
          d.severity = Severity::Warning;
          out.negative = true;
        }
        diags.add(std::move(d));
      }
      continue;
    }
    out.items.push_back({input, std::move(*r.automaton), ms, r.method});
  }
  return out;
}

std::vector<AutomatonItem> read_automata(const std::vector<std::string>& files,
                                         Diagnostics& diags) {
  auto dict = std::make_shared<automata::PropDict>();
  std::vector<AutomatonItem> items;
  for (const std::string& path : files) {
    auto file = read_source(path, diags);
    if (!file) continue;
    std::vector<automata::Automaton> auts = automata::parse_hoa(file, dict, diags);
    for (std::size_t i = 0; i < auts.size(); ++i) {
      std::string input = file->name();
      if (auts.size() > 1) input += "#" + std::to_string(i + 1);
      if (!auts[i].name.empty()) input += " (" + auts[i].name + ")";
      items.push_back({input, std::move(auts[i]), std::nullopt, ""});
    }
  }
  return items;
}

AutomataOutput render_automata(const std::vector<AutomatonItem>& items, AutomatonFormat format,
                               bool json, const std::optional<ltl::Word>& word) {
  AutomataOutput result;
  std::ostringstream out;
  if (word) {
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    for (const AutomatonItem& it : items) {
      const bool ok = automata::accepts_word(it.automaton, *word);
      if (!ok) result.all_accept = false;
      if (json) {
        nlohmann::ordered_json j;
        j["input"] = it.input;
        j["word"] = ltl::to_string(*word);
        j["accepted"] = ok;
        arr.push_back(j);
      } else {
        out << (ok ? "accepted" : "rejected") << "\t" << it.input << "\n";
      }
    }
    if (json) out << dump(arr);
  } else if (format == AutomatonFormat::Stats) {
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    for (const AutomatonItem& it : items) {
      const automata::Automaton& a = it.automaton;
      const bool det = a.is_deterministic(), complete = a.is_complete();
      const bool state_based = a.prefer_state_acc && a.is_state_based();
      if (json) {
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
    if (json) out << dump(arr);
  } else if (format == AutomatonFormat::Dot) {
    for (const AutomatonItem& it : items) out << automata::to_dot(it.automaton);
  } else {
    for (const AutomatonItem& it : items) out << automata::to_hoa(it.automaton);
  }
  result.text = out.str();
  return result;
}

}  // namespace ltlc::pipeline
