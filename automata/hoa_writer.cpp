// HOA v1 writer (automata/hoa.h).
#include <sstream>

#include "automata/hoa.h"
#include "frontend/diagnostic.h"

namespace ltlc::automata {

namespace {

struct Literal {
  std::size_t ap;  // position in aut.aps()
  bool positive;
};
using Cube = std::vector<Literal>;

// Note [canonical labels]: HOA labels are printed as an irredundant sum of
// products computed by the Minato–Morreale algorithm (S. Minato, "Fast
// generation of prime-irredundant covers from binary decision diagrams",
// IEICE Trans. Fundamentals, 1993), branching on the automaton's APs in
// AP-position order rather than in BDD variable order.  The cover therefore
// depends only on the Boolean function and the AP order, not on which BDD
// variables a PropDict happened to allocate: an automaton read back from
// its own HOA output (with fresh variables) prints the same labels.
bdd isop(const bdd& lower, const bdd& upper, std::size_t k, const std::vector<bdd>& vars,
         Cube& prefix, std::vector<Cube>& out) {
  if (lower == bddfalse) return bddfalse;
  if (upper == bddtrue) {
    out.push_back(prefix);
    return bddtrue;
  }
  // Next AP position the bounds depend on.
  while (k < vars.size()) {
    const bdd& x = vars[k];
    if (bdd_restrict(lower, x) != bdd_restrict(lower, !x) ||
        bdd_restrict(upper, x) != bdd_restrict(upper, !x))
      break;
    ++k;
  }
  if (k == vars.size()) {
    // lower != false and both are constants over the APs: upper == true.
    out.push_back(prefix);
    return bddtrue;
  }
  const bdd& x = vars[k];
  bdd l0 = bdd_restrict(lower, !x), l1 = bdd_restrict(lower, x);
  bdd u0 = bdd_restrict(upper, !x), u1 = bdd_restrict(upper, x);
  prefix.push_back({k, false});
  bdd f0 = isop(l0 & !u1, u0, k + 1, vars, prefix, out);
  prefix.back().positive = true;
  bdd f1 = isop(l1 & !u0, u1, k + 1, vars, prefix, out);
  prefix.pop_back();
  bdd lstar = (l0 & !f0) | (l1 & !f1);
  bdd fs = isop(lstar, u0 & u1, k + 1, vars, prefix, out);
  return (bdd_not(x) & f0) | (x & f1) | fs;
}

std::vector<bdd> ap_literals(const Automaton& aut) {
  std::vector<bdd> vars;
  vars.reserve(aut.aps().size());
  for (std::size_t ap : aut.aps()) vars.push_back(aut.props().literal(ap));
  return vars;
}

std::string label_of(const bdd& guard, const std::vector<bdd>& vars, const bdd& ap_set) {
  if (guard == bddtrue) return "t";
  if (guard == bddfalse) return "f";
  bdd rest = bdd_exist(guard, ap_set);
  if (rest != bddtrue && rest != bddfalse)
    throw InvalidArgument(
        "to_hoa: a guard uses a proposition that is not in the automaton's AP list");
  std::vector<Cube> cubes;
  Cube prefix;
  isop(guard, guard, 0, vars, prefix, cubes);
  std::string out;
  for (std::size_t c = 0; c < cubes.size(); ++c) {
    if (c) out += " | ";
    if (cubes[c].empty()) out += "t";
    for (std::size_t i = 0; i < cubes[c].size(); ++i) {
      if (i) out += "&";
      if (!cubes[c][i].positive) out += "!";
      out += std::to_string(cubes[c][i].ap);
    }
  }
  return out;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
  return out;
}

std::string marks_to_string(AccMarks m) {
  std::string out = "{";
  bool first = true;
  for (unsigned i = 0; i < kMaxAccSets; ++i) {
    if (!(m & (AccMarks{1} << i))) continue;
    if (!first) out += ' ';
    out += std::to_string(i);
    first = false;
  }
  return out + "}";
}

}  // namespace

std::string hoa_label(const Automaton& aut, const bdd& guard) {
  return label_of(guard, ap_literals(aut), aut.ap_varset());
}

std::string to_hoa(const Automaton& aut, const HoaOptions& opt) {
  std::ostringstream out;
  const unsigned nacc = aut.num_acc_sets();
  const bool state_acc =
      nacc == 0 || (opt.allow_state_acc && aut.prefer_state_acc && aut.is_state_based());
  out << "HOA: v1\n";
  if (!opt.tool.empty()) out << "tool: " << quote(opt.tool) << "\n";
  if (!aut.name.empty()) out << "name: " << quote(aut.name) << "\n";
  out << "States: " << aut.num_states() << "\n";
  for (StateId s : aut.initial_states()) out << "Start: " << s << "\n";
  out << "AP: " << aut.aps().size();
  for (std::size_t ap : aut.aps()) out << " " << quote(aut.props().name(ap));
  out << "\n";
  std::vector<std::size_t> controllable;
  for (std::size_t i = 0; i < aut.aps().size(); ++i)
    if (aut.props().role(aut.aps()[i]) == ApRole::Controller) controllable.push_back(i);
  if (!controllable.empty()) {
    out << "controllable-AP:";
    for (std::size_t i : controllable) out << " " << i;
    out << "\n";
  }
  if (nacc == 0) {
    out << "acc-name: all\nAcceptance: 0 t\n";
  } else {
    if (nacc == 1)
      out << "acc-name: Buchi\n";
    else
      out << "acc-name: generalized-Buchi " << nacc << "\n";
    out << "Acceptance: " << nacc << " ";
    for (unsigned i = 0; i < nacc; ++i) out << (i ? "&" : "") << "Inf(" << i << ")";
    out << "\n";
  }
  out << "properties: trans-labels explicit-labels " << (state_acc ? "state-acc" : "trans-acc");
  if (aut.is_complete()) out << " complete";
  if (aut.is_deterministic()) out << " deterministic";
  out << "\n--BODY--\n";
  const std::vector<bdd> vars = ap_literals(aut);
  const bdd ap_set = aut.ap_varset();
  for (StateId s = 0; s < aut.num_states(); ++s) {
    out << "State: " << s;
    if (s < aut.state_names.size() && !aut.state_names[s].empty())
      out << " " << quote(aut.state_names[s]);
    auto edges = aut.out(s);
    if (state_acc && nacc > 0 && !edges.empty()) {
      AccMarks m = aut.edge(edges.front()).acc & aut.all_acc();
      if (m) out << " " << marks_to_string(m);
    }
    out << "\n";
    for (EdgeId e : edges) {
      const Edge& ed = aut.edge(e);
      out << "[" << label_of(ed.cond, vars, ap_set) << "] " << ed.dst;
      AccMarks m = ed.acc & aut.all_acc();
      if (!state_acc && m) out << " " << marks_to_string(m);
      out << "\n";
    }
  }
  out << "--END--\n";
  return out.str();
}

}  // namespace ltlc::automata
