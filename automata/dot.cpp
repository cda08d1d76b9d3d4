#include "automata/dot.h"

#include <sstream>

namespace ltlc::automata {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

std::string marks(AccMarks m) {
  std::string out = "{";
  bool first = true;
  for (unsigned i = 0; i < kMaxAccSets; ++i) {
    if (!(m & (AccMarks{1} << i))) continue;
    if (!first) out += ",";
    out += std::to_string(i);
    first = false;
  }
  return out + "}";
}

std::string acceptance_text(const Automaton& aut) {
  unsigned n = aut.num_acc_sets();
  if (n == 0) return "t (every infinite run accepts)";
  std::string out;
  for (unsigned i = 0; i < n; ++i)
    out += (i ? " & " : "") + std::string("Inf(") + std::to_string(i) + ")";
  return out;
}

}  // namespace

std::string to_dot(const Automaton& aut, const DotOptions& opt) {
  std::ostringstream out;
  const bool state_acc = aut.num_acc_sets() > 0 && aut.prefer_state_acc && aut.is_state_based();
  out << "digraph \"" << escape(aut.name) << "\" {\n";
  out << "  rankdir=LR\n";
  std::string title = aut.name.empty() ? "" : aut.name + "\n";
  title += "acceptance: " + acceptance_text(aut);
  out << "  label=\"" << escape(title) << "\"\n";
  out << "  labelloc=\"t\"\n";
  out << "  node [shape=\"circle\"]\n";
  const auto& init = aut.initial_states();
  for (std::size_t i = 0; i < init.size(); ++i) {
    out << "  I" << i << " [label=\"\", style=invis, width=0]\n";
    out << "  I" << i << " -> " << init[i] << "\n";
  }
  for (StateId s = 0; s < aut.num_states(); ++s) {
    std::string label = std::to_string(s);
    if (opt.state_names && s < aut.state_names.size() && !aut.state_names[s].empty())
      label += "\n" + aut.state_names[s];
    bool accepting = false;
    if (state_acc && !aut.out(s).empty()) {
      AccMarks m = aut.edge(aut.out(s).front()).acc & aut.all_acc();
      accepting = m == aut.all_acc();
      if (m && !accepting) label += "\n" + marks(m);
    }
    out << "  " << s << " [label=\"" << escape(label) << "\"";
    if (accepting) out << ", peripheries=2";
    out << "]\n";
  }
  for (StateId s = 0; s < aut.num_states(); ++s)
    for (EdgeId id : aut.out(s)) {
      const Edge& e = aut.edge(id);
      std::string label = guard_to_string(aut, e.cond);
      AccMarks m = e.acc & aut.all_acc();
      if (!state_acc && m) label += " " + marks(m);
      out << "  " << e.src << " -> " << e.dst << " [label=\"" << escape(label) << "\"]\n";
    }
  out << "}\n";
  return out.str();
}

}  // namespace ltlc::automata
