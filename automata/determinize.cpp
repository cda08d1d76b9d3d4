#include "automata/determinize.h"

#include <algorithm>
#include <deque>
#include <map>
#include <tuple>

#include "automata/bdd_partition.h"
#include "automata/emptiness.h"
#include "automata/paths.h"
#include "automata/scc.h"
#include "automata/simplify.h"
#include "frontend/cancel.h"
#include "frontend/diagnostic.h"

namespace ltlc::automata {

namespace {

Automaton same_frame(const Automaton& aut) {
  Automaton res(aut.dict());
  for (std::size_t ap : aut.aps()) res.add_ap(ap);
  res.name = aut.name;
  return res;
}

// Edges of `s` merged per destination (OR of guards), in first-occurrence order.
std::vector<std::pair<StateId, bdd>> merged_out(const Automaton& aut, StateId s) {
  std::vector<std::pair<StateId, bdd>> out;
  for (EdgeId e : aut.out(s)) {
    const Edge& ed = aut.edge(e);
    if (ed.cond == bddfalse) continue;
    auto it =
        std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == ed.dst; });
    if (it == out.end())
      out.emplace_back(ed.dst, ed.cond);
    else
      it->second |= ed.cond;
  }
  return out;
}

}  // namespace

namespace {
std::optional<Automaton> powerset_within_budget(const Automaton& aut, std::size_t max_states,
                                                std::vector<std::vector<StateId>>* subsets);
}  // namespace

std::optional<Automaton> powerset(const Automaton& aut, std::size_t max_states,
                                  std::vector<std::vector<StateId>>* subsets) {
  // A subset with more letter classes than the edge budget (Note [edge budget] in
  // translate.cpp) is a construction beyond the budget, as a subset beyond max_states.
  try {
    return powerset_within_budget(aut, max_states, subsets);
  } catch (const detail::TooManyEdges&) {
    return std::nullopt;
  }
}

namespace {
std::optional<Automaton> powerset_within_budget(const Automaton& aut, std::size_t max_states,
                                                std::vector<std::vector<StateId>>* subsets) {
  const detail::ScratchScope scratch_scope;
  Automaton res = same_frame(aut);
  std::map<std::vector<StateId>, StateId> index;
  std::vector<std::vector<StateId>> sets;
  std::deque<StateId> queue;
  bool overflow = false;
  auto get = [&](std::vector<StateId> set) -> StateId {
    auto it = index.find(set);
    if (it != index.end()) return it->second;
    if (sets.size() >= max_states) {
      overflow = true;
      return 0;
    }
    StateId id = res.new_state();
    index.emplace(set, id);
    sets.push_back(std::move(set));
    queue.push_back(id);
    return id;
  };
  std::vector<StateId> init(aut.initial_states().begin(), aut.initial_states().end());
  std::sort(init.begin(), init.end());
  init.erase(std::unique(init.begin(), init.end()), init.end());
  res.set_initial(get(init));
  // One letter partition for every subset: its classes are a function of the BDD (the
  // destinations' scratch variables are numbered per subset, so the relations of
  // subsets with the same successors in the same order are the same BDD), and its memo
  // then serves the subsets after the first (with a partition per subset, the
  // construction took 14 % more instructions on the first 100 formulas of
  // bench/formulas/random.ltl).
  detail::LetterPartition partition;
  while (!queue.empty() && !overflow) {
    check_cancel();  // once per subset
    StateId id = queue.front();
    queue.pop_front();
    const std::vector<StateId> set = sets[id];
    // Partition of the letters by the set of destinations they lead to:
    // R = OR of guard & y(dst) with one scratch variable per destination;
    // the letter classes of R have cofactors OR of y(d) for d in the set.
    std::map<StateId, std::size_t> local;
    std::vector<StateId> dst_of_local;
    std::map<int, StateId> dst_of_var;
    bdd rel = bddfalse;
    for (StateId s : set) {
      for (EdgeId e : aut.out(s)) {
        const Edge& ed = aut.edge(e);
        if (ed.cond == bddfalse) continue;
        auto [it, fresh] = local.emplace(ed.dst, dst_of_local.size());
        if (fresh) {
          dst_of_local.push_back(ed.dst);
          dst_of_var.emplace(detail::scratch_var(it->second), ed.dst);
        }
        rel |= ed.cond & bdd_ithvar(detail::scratch_var(it->second));
      }
    }
    std::vector<std::pair<std::vector<StateId>, bdd>> grouped;
    for (const auto& [c, cof] : partition.classes(rel)) {
      if (cof == bddfalse) continue;
      std::vector<StateId> d;
      // The cofactor is the disjunction of the y(d) of its destinations: a chain of
      // nodes, each true on its high side, whose variables are its support (walked
      // directly; support_vars for any other shape).
      bool chain = true;
      for (bdd n = cof; n != bddfalse; n = bdd_low(n)) {
        if (n == bddtrue || bdd_high(n) != bddtrue) {
          chain = false;
          break;
        }
        d.push_back(dst_of_var.at(bdd_var(n)));
      }
      if (!chain) {
        d.clear();
        for (int v : detail::support_vars(cof)) d.push_back(dst_of_var.at(v));
      }
      std::sort(d.begin(), d.end());
      grouped.emplace_back(std::move(d), c);
    }
    for (auto& [d, c] : grouped) {
      StateId dst = get(d);
      if (overflow) break;
      res.new_edge(id, dst, c);
    }
  }
  if (overflow) return std::nullopt;
  // A subset stands for the disjunction of its states (their formulas, when
  // the automaton comes from the tableau).
  if (!aut.state_names.empty()) {
    for (const auto& set : sets) {
      std::string name;
      for (StateId q : set) {
        const std::string& part = aut.state_names[q];
        if (!name.empty()) name += " | ";
        name += set.size() > 1 && part.find(' ') != std::string::npos ? "(" + part + ")" : part;
      }
      res.state_names.push_back(name);
    }
  }
  if (subsets) *subsets = std::move(sets);
  return res;
}
}  // namespace

// Note [Moore minimisation]:
// Partition refinement (Moore 1956) with BDD-labelled edges: the signature of
// a state is its current class and, for each destination class, the OR of
// the guards leading there (letters missing from a trimmed automaton lead to
// the explicit sink added here).  Equal signatures stay together; the loop
// stops when the number of classes is stable, which yields the coarsest
// language equivalence of the DFA.
Automaton minimize_dfa(const Automaton& det, const std::vector<bool>& final,
                       std::vector<bool>* final_out) {
  if (!det.is_deterministic()) throw InvalidArgument("minimize_dfa: automaton not deterministic");
  const std::size_t n = det.num_states();
  const std::size_t sink = n;
  std::vector<std::vector<std::pair<StateId, bdd>>> succ(n + 1);
  for (StateId s = 0; s < n; ++s) {
    succ[s] = merged_out(det, s);
    bdd any = bddfalse;
    for (auto& p : succ[s]) any |= p.second;
    if (any != bddtrue) succ[s].emplace_back(static_cast<StateId>(sink), !any);
  }
  succ[sink].emplace_back(static_cast<StateId>(sink), bddtrue);
  std::vector<std::size_t> cls(n + 1);
  {
    // Initial partition: final / non-final (the sink is non-final).
    std::map<bool, std::size_t> first;
    for (std::size_t s = 0; s <= n; ++s) {
      bool f = s < n && s < final.size() && final[s];
      auto it = first.emplace(f, first.size()).first;
      cls[s] = it->second;
    }
  }
  std::size_t num_classes = 0;
  for (;;) {
    check_cancel();  // once per refinement round
    using Sig = std::pair<std::size_t, std::vector<std::pair<std::size_t, int>>>;
    std::map<Sig, std::size_t> index;
    std::vector<std::size_t> next(n + 1);
    std::vector<bdd> keep_alive;
    for (std::size_t s = 0; s <= n; ++s) {
      std::vector<std::pair<std::size_t, bdd>> byc;
      for (auto& [d, g] : succ[s]) {
        const std::size_t c = cls[d];  // (clang 14 cannot capture structured bindings)
        auto it = std::find_if(byc.begin(), byc.end(), [c](const auto& p) { return p.first == c; });
        if (it == byc.end())
          byc.emplace_back(cls[d], g);
        else
          it->second |= g;
      }
      std::sort(byc.begin(), byc.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      Sig sig{cls[s], {}};
      for (auto& [c, g] : byc) {
        sig.second.emplace_back(c, g.id());
        keep_alive.push_back(g);
      }
      next[s] = index.emplace(std::move(sig), index.size()).first->second;
    }
    // Renumber by first occurrence.
    std::vector<std::size_t> renum(index.size(), ~std::size_t{0});
    std::size_t k = 0;
    for (std::size_t s = 0; s <= n; ++s) {
      if (renum[next[s]] == ~std::size_t{0}) renum[next[s]] = k++;
      next[s] = renum[next[s]];
    }
    cls = std::move(next);
    if (index.size() == num_classes) break;
    num_classes = index.size();
  }
  Automaton res = same_frame(det);
  std::vector<bool> fin;
  const std::size_t sink_cls = cls[sink];
  if (det.initial_states().empty() || cls[det.initial()] == sink_cls) {
    res.new_state();
    res.set_initial(0);
    if (final_out) *final_out = {false};
    return res;
  }
  // New ids: classes except the sink's, by first occurrence in state order.
  std::vector<StateId> new_id(num_classes, ~StateId{0});
  std::vector<std::size_t> rep;
  for (std::size_t s = 0; s < n; ++s) {
    std::size_t c = cls[s];
    if (c == sink_cls || new_id[c] != ~StateId{0}) continue;
    new_id[c] = res.new_state();
    rep.push_back(s);
    fin.push_back(s < final.size() && final[s]);
    // A class is named after its first state (same language as the others).
    if (!det.state_names.empty()) res.state_names.push_back(det.state_names[s]);
  }
  res.set_initial(new_id[cls[det.initial()]]);
  for (std::size_t i = 0; i < rep.size(); ++i) {
    std::vector<std::pair<std::size_t, bdd>> byc;
    for (auto& [d, g] : succ[rep[i]]) {
      if (cls[d] == sink_cls) continue;
      const std::size_t c = cls[d];  // (clang 14 cannot capture structured bindings)
      auto it = std::find_if(byc.begin(), byc.end(), [c](const auto& p) { return p.first == c; });
      if (it == byc.end())
        byc.emplace_back(cls[d], g);
      else
        it->second |= g;
    }
    for (auto& [c, g] : byc) res.new_edge(static_cast<StateId>(i), new_id[c], g);
  }
  if (final_out) *final_out = std::move(fin);
  return res;
}

std::optional<Automaton> determinize_safety(const Automaton& aut, std::size_t max_states) {
  if (aut.num_acc_sets() != 0)
    throw InvalidArgument("determinize_safety: the automaton has acceptance sets");
  Automaton pruned = prune(aut);
  auto p = powerset(pruned, max_states);
  if (!p) return std::nullopt;
  Automaton res = minimize_dfa(*p, std::vector<bool>(p->num_states(), true));
  res.name = aut.name;
  return res;
}

// Note [WDBA colouring]:
// Dax, Eisinger & Klaedtke (ATVA 2007, Sec. 3-4): in the powerset automaton
// P of A, label an SCC accepting iff A accepts one lasso u·v^ω where u leads
// to a state q of the SCC and v loops on q inside it; if L(A) is an
// obligation (WDBA-recognisable) language all such lassos agree, and P with
// this labelling is a weak DBA for L(A).  Minimising a weak DBA needs
// Löding's normal form (IPL 2001): with k even and larger than the number of
// SCCs, process the SCC DAG bottom-up; m = min(k, colours of successor SCCs,
// k-1 for the implicit rejecting sink); a transient SCC gets m, an accepting
// SCC the largest even number <= m, a rejecting one the largest odd <= m.
// States with even colours are final, and DFA minimisation of P with those
// final states yields the minimal WDBA.
std::optional<Automaton> minimize_wdba(const Automaton& aut, std::size_t max_states) {
  auto p_opt = powerset(aut, max_states);
  if (!p_opt) return std::nullopt;
  const Automaton& p = *p_opt;
  const std::size_t n = p.num_states();
  const SccInfo scc(p);
  const std::size_t ncomp = scc.count();
  const std::vector<std::size_t>& comp = scc.components();
  // Components with a letter missing on some state: the implicit sink follows.
  std::vector<bool> to_sink(ncomp, false);
  for (StateId s = 0; s < n; ++s) {
    bdd any = bddfalse;
    for (EdgeId e : p.out(s)) any |= p.edge(e).cond;
    if (any != bddtrue) to_sink[comp[s]] = true;
  }
  // Acceptance of each SCC with a cycle, by one lasso word through its first state.
  const bdd vars = aut.ap_varset();
  std::vector<bool> accepting(ncomp, false);
  for (std::size_t c = 0; c < ncomp; ++c) {
    if (!scc.has_cycle(c)) continue;
    StateId q = scc.states(c).front();
    std::vector<EdgeId> prefix;
    if (q != p.initial())
      prefix = bfs_path(
                   p, p.initial(), [](const Edge&) { return true; },
                   [&](const Edge& e) { return e.dst == q; })
                   .value_or(std::vector<EdgeId>{});
    std::vector<EdgeId> cycle =
        bfs_path(
            p, q, [&](const Edge& e) { return comp[e.src] == c && comp[e.dst] == c; },
            [&](const Edge& e) { return e.dst == q; })
            .value_or(std::vector<EdgeId>{});
    if (cycle.empty() || (q != p.initial() && prefix.empty()))
      throw InvalidArgument("minimize_wdba: internal error (lasso)");
    Automaton word = same_frame(aut);
    const std::size_t len = prefix.size() + cycle.size();
    word.new_states(len);
    word.set_initial(0);
    for (std::size_t i = 0; i < len; ++i) {
      EdgeId e = i < prefix.size() ? prefix[i] : cycle[i - prefix.size()];
      bdd letter = bdd_satoneset(p.edge(e).cond, vars, bddfalse);
      StateId next = static_cast<StateId>(i + 1 < len ? i + 1 : prefix.size());
      word.new_edge(static_cast<StateId>(i), next, letter);
    }
    accepting[c] = !is_empty_product(word, aut);
  }
  // Colours, bottom-up over the SCC DAG (Kahn's order on reversed edges).
  std::vector<std::size_t> pending(ncomp, 0);
  std::vector<std::vector<std::size_t>> comp_pred(ncomp);
  for (std::size_t c = 0; c < ncomp; ++c) {
    pending[c] = scc.successors(c).size();
    for (std::size_t d : scc.successors(c)) comp_pred[d].push_back(c);
  }
  const std::size_t k = 2 * (ncomp + 2);
  std::vector<std::size_t> color(ncomp, 0);
  std::deque<std::size_t> ready;
  for (std::size_t c = 0; c < ncomp; ++c)
    if (pending[c] == 0) ready.push_back(c);
  std::size_t done = 0;
  while (!ready.empty()) {
    std::size_t c = ready.front();
    ready.pop_front();
    ++done;
    std::size_t m = to_sink[c] ? k - 1 : k;
    for (std::size_t d : scc.successors(c)) m = std::min(m, color[d]);
    if (!scc.has_cycle(c))
      color[c] = m;
    else if (accepting[c])
      color[c] = m % 2 == 0 ? m : m - 1;
    else
      color[c] = m % 2 == 1 ? m : m - 1;
    for (std::size_t pc : comp_pred[c])
      if (--pending[pc] == 0) ready.push_back(pc);
  }
  if (done != ncomp) throw InvalidArgument("minimize_wdba: internal error (SCC DAG)");
  std::vector<bool> final(n);
  for (StateId s = 0; s < n; ++s) final[s] = color[comp[s]] % 2 == 0;
  std::vector<bool> fin;
  Automaton m = minimize_dfa(p, final, &fin);
  // Acceptance: state-based, edges leaving final states; 0 sets if no
  // non-final state lies on a cycle.
  const SccInfo mscc(m);
  bool rejecting_cycle = false;
  for (const Edge& e : m.edges())
    if (e.cond != bddfalse && mscc.inner(e) && !fin[e.src]) rejecting_cycle = true;
  if (rejecting_cycle) {
    m.set_num_acc_sets(1);
    for (EdgeId e = 0; e < m.num_edges(); ++e) m.edge(e).acc = fin[m.edge(e).src] ? 1u : 0u;
    m.prefer_state_acc = true;
  }
  m.name = aut.name;
  return m;
}

Automaton complement_deterministic_weak(const Automaton& det) {
  if (!det.is_deterministic())
    throw InvalidArgument("complement_deterministic_weak: automaton not deterministic");
  if (!is_weak(det)) throw InvalidArgument("complement_deterministic_weak: automaton not weak");
  Automaton res = same_frame(det);
  res.new_states(det.num_states());
  if (det.initial_states().empty()) {
    res.new_state();
    res.set_initial(0);
    res.new_edge(0, 0, bddtrue);
    return res;
  }
  res.set_initial(det.initial());
  for (const Edge& e : det.edges())
    if (e.cond != bddfalse) res.new_edge(e.src, e.dst, e.cond, e.acc);
  std::optional<StateId> sink;
  for (StateId s = 0; s < det.num_states(); ++s) {
    bdd any = bddfalse;
    for (EdgeId e : det.out(s)) any |= det.edge(e).cond;
    if (any != bddtrue) {
      if (!sink) {
        sink = res.new_state();
      }
      res.new_edge(s, *sink, !any);
    }
  }
  if (sink) res.new_edge(*sink, *sink, bddtrue);
  // `res` still has det's acceptance sets, so the components' verdicts are det's.
  res.set_num_acc_sets(det.num_acc_sets());
  const SccInfo scc(res);
  std::vector<bool> acc_comp(scc.count(), false);
  for (std::size_t c = 0; c < scc.count(); ++c) acc_comp[c] = scc.accepting(c);
  if (sink) acc_comp[scc.of(*sink)] = false;
  res.set_num_acc_sets(1);
  for (EdgeId e = 0; e < res.num_edges(); ++e) {
    Edge& ed = res.edge(e);
    ed.acc = scc.inner(ed) && !acc_comp[scc.of(ed.src)] ? 1u : 0u;
  }
  return res;
}

}  // namespace ltlc::automata
