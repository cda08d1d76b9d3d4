#include "synthesis/guard_walk.h"

#include <algorithm>
#include <bit>
#include <unordered_set>

namespace ltlc::synthesis::detail {

VarMap::VarMap(const Signature& sig, const automata::PropDict& dict) {
  int max_var = -1;
  for (std::size_t i = 0; i < dict.size(); ++i) max_var = std::max(max_var, dict.var(i));
  kind_.assign(static_cast<std::size_t>(max_var + 1), Other);
  bit_.assign(static_cast<std::size_t>(max_var + 1), 0);
  for (std::size_t i = 0; i < sig.observations.size(); ++i) {
    int v = dict.var(sig.observations[i]);
    kind_[v] = Obs;
    bit_[v] = static_cast<std::uint8_t>(i);
  }
  for (std::size_t i = 0; i < sig.controllers.size(); ++i) {
    int v = dict.var(sig.controllers[i]);
    kind_[v] = Ctrl;
    bit_[v] = static_cast<std::uint8_t>(i);
  }
}

bool evaluate(int root, const VarMap& vm, ObservationBits o, ControllerBits c) {
  while (root > 1) {
    int v = bdd_var(root);
    switch (vm.kind(v)) {
      case VarMap::Obs: root = (o >> vm.bit(v) & 1u) ? bdd_high(root) : bdd_low(root); break;
      case VarMap::Ctrl: root = (c >> vm.bit(v) & 1u) ? bdd_high(root) : bdd_low(root); break;
      case VarMap::Other:
        return evaluate(bdd_low(root), vm, o, c) || evaluate(bdd_high(root), vm, o, c);
    }
  }
  return root == 1;
}

// A walk over the nodes rather than bdd_support: BuDDy's bdd_support keeps a
// buffer that is only released by bdd_done (a leak report under ASan).
ObservationBits support_observations(const bdd& g, const VarMap& vm) {
  ObservationBits r = 0;
  static thread_local std::vector<int> stack;
  static thread_local std::unordered_set<int> seen;
  stack.assign(1, g.id());
  seen.clear();
  while (!stack.empty()) {
    int n = stack.back();
    stack.pop_back();
    if (n <= 1 || !seen.insert(n).second) continue;
    int v = bdd_var(n);
    if (vm.kind(v) == VarMap::Obs) r |= ObservationBits{1} << vm.bit(v);
    stack.push_back(bdd_low(n));
    stack.push_back(bdd_high(n));
  }
  return r;
}

ObservationBits first_observation(const bdd& f, const VarMap& vm) {
  ObservationBits r = 0;
  int n = f.id();
  while (n > 1) {
    int v = bdd_var(n);
    int lo = bdd_low(n);
    if (lo != 0) {
      n = lo;
    } else {
      if (vm.kind(v) == VarMap::Obs) r |= ObservationBits{1} << vm.bit(v);
      n = bdd_high(n);
    }
  }
  return r;
}

void enabled_candidates(const automata::Automaton& aut, const std::vector<bdd>& guards,
                        const std::vector<bool>& allowed, const std::vector<std::uint32_t>& progress,
                        StateId s, ObservationBits o, const VarMap& vm, std::vector<Candidate>& out) {
  out.clear();
  for (EdgeId e : aut.out(s)) {
    if (!allowed[e]) continue;
    const automata::Edge& ed = aut.edge(e);
    std::uint32_t p = progress.empty() ? 0 : progress[e];
    for_each_cube(guards[e].id(), vm, o, 0, 0, [&](ControllerBits mask, ControllerBits value) {
      out.push_back({value, mask, value, ed.dst, e, p});
    });
  }
  // Stable: edges in id order, paths in canonical order.
  std::stable_sort(out.begin(), out.end(),
                   [](const Candidate& a, const Candidate& b) { return a.progress < b.progress; });
}

void best_choices(std::vector<Candidate>& cands) {
  if (cands.empty()) return;
  unsigned best = runtime::kMaxBits;
  for (const Candidate& c : cands) best = std::min(best, runtime::popcount(c.controllers));
  std::erase_if(cands,
                [best](const Candidate& c) { return runtime::popcount(c.controllers) != best; });
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
    if (a.progress != b.progress) return a.progress < b.progress;
    if (a.controllers != b.controllers) return lex_less(a.controllers, b.controllers);
    return a.edge < b.edge;
  });
}

}  // namespace ltlc::synthesis::detail
