#include "verify/monitor.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <map>
#include <set>

#include "automata/emptiness.h"
#include "frontend/diagnostic.h"

namespace ltlc::verify {

using automata::Automaton;
using automata::EdgeId;
using automata::StateId;

const char* to_string(Ltl3 v) {
  switch (v) {
    case Ltl3::Unknown:
      return "?";
    case Ltl3::Top:
      return "top";
    case Ltl3::Bottom:
      return "bottom";
  }
  return "?";
}

std::vector<bool> live_states(const Automaton& aut) {
  const std::size_t n = aut.num_states();
  std::vector<std::size_t> comp;
  std::size_t ncomp = automata::strongly_connected_components(aut, comp);
  std::vector<automata::AccMarks> marks(ncomp, 0);
  std::vector<bool> has_cycle(ncomp, false);
  for (const automata::Edge& e : aut.edges()) {
    if (e.cond == bddfalse) continue;
    if (comp[e.src] == comp[e.dst]) {
      has_cycle[comp[e.src]] = true;
      marks[comp[e.src]] |= e.acc;
    }
  }
  std::vector<bool> live_comp(ncomp, false);
  for (std::size_t c = 0; c < ncomp; ++c) {
    live_comp[c] = has_cycle[c] && (marks[c] & aut.all_acc()) == aut.all_acc();
  }
  // Tarjan numbers components in reverse topological order: an edge goes to
  // a component with a smaller or equal number, so one pass in increasing
  // order propagates liveness backwards.
  std::vector<std::vector<StateId>> members(ncomp);
  for (StateId s = 0; s < n; ++s) members[comp[s]].push_back(s);
  for (std::size_t c = 0; c < ncomp; ++c) {
    if (live_comp[c]) continue;
    for (StateId s : members[c]) {
      for (EdgeId e : aut.out(s)) {
        const automata::Edge& ed = aut.edge(e);
        if (ed.cond != bddfalse && comp[ed.dst] != c && live_comp[comp[ed.dst]])
          live_comp[c] = true;
      }
    }
  }
  std::vector<bool> live(n);
  for (StateId s = 0; s < n; ++s) live[s] = live_comp[comp[s]];
  return live;
}

Ltl3Monitor::Ltl3Monitor(const Automaton& pos, const Automaton* neg, std::vector<std::string> aps)
    : pos_(&pos), neg_(neg), aps_(std::move(aps)) {
  if (aps_.size() > kMaxLetterAps)
    throw InvalidArgument("Ltl3Monitor: more than " + std::to_string(kMaxLetterAps) +
                          " propositions");
  if (neg_ && neg_->dict() != pos_->dict()) {
    throw InvalidArgument("Ltl3Monitor: the automata of φ and ¬φ must share a PropDict");
  }
  const automata::PropDict& dict = pos_->props();
  int max_var = -1;
  for (std::size_t i = 0; i < dict.size(); ++i) max_var = std::max(max_var, dict.var(i));
  bit_of_var_.assign(static_cast<std::size_t>(max_var + 1), -1);
  for (std::size_t b = 0; b < aps_.size(); ++b) {
    auto idx = dict.find(aps_[b]);
    if (idx) bit_of_var_[static_cast<std::size_t>(dict.var(*idx))] = static_cast<int>(b);
  }
  auto check_aps = [&](const Automaton& aut) {
    for (std::size_t ap : aut.aps()) {
      if (std::find(aps_.begin(), aps_.end(), dict.name(ap)) == aps_.end()) {
        throw InvalidArgument("Ltl3Monitor: proposition '" + dict.name(ap) +
                              "' is not in the letter");
      }
    }
  };
  check_aps(*pos_);
  pos_live_ = live_states(*pos_);
  if (neg_) {
    check_aps(*neg_);
    neg_live_ = live_states(*neg_);
  }
  safety_top_ = !neg_ && pos_->num_acc_sets() == 0 && aps_.size() <= 16;
  dense_ = aps_.size() <= 10;
  std::vector<StateId> p, q;
  for (StateId s : pos_->initial_states()) {
    if (s < pos_->num_states() && pos_live_[s]) p.push_back(s);
  }
  if (neg_) {
    for (StateId s : neg_->initial_states()) {
      if (s < neg_->num_states() && neg_live_[s]) q.push_back(s);
    }
  }
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  std::sort(q.begin(), q.end());
  q.erase(std::unique(q.begin(), q.end()), q.end());
  intern(std::move(p), std::move(q));
}

bool Ltl3Monitor::eval(const bdd& guard, Letter a) const {
  // Walk the BDD from the root; no node is allocated, so no GC can move it.
  int r = guard.id();
  while (r > 1) {
    int v = bdd_var(r);
    int b = static_cast<std::size_t>(v) < bit_of_var_.size()
                ? bit_of_var_[static_cast<std::size_t>(v)]
                : -1;
    bool value = b >= 0 && a.test(static_cast<std::size_t>(b));
    r = value ? bdd_high(r) : bdd_low(r);
  }
  return r == 1;
}

std::vector<StateId> Ltl3Monitor::successors(const Automaton& aut, const std::vector<bool>& live,
                                             const std::vector<StateId>& from, Letter a) const {
  std::vector<StateId> out;
  for (StateId s : from) {
    for (EdgeId e : aut.out(s)) {
      const automata::Edge& ed = aut.edge(e);
      if (live[ed.dst] && eval(ed.cond, a)) out.push_back(ed.dst);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Ltl3Monitor::MacroId Ltl3Monitor::intern(std::vector<StateId> pos, std::vector<StateId> neg) {
  std::string key;
  key.reserve(4 * (pos.size() + neg.size() + 1));
  auto put = [&](std::uint32_t v) { key.append(reinterpret_cast<const char*>(&v), sizeof v); };
  for (StateId s : pos) put(s);
  put(std::numeric_limits<std::uint32_t>::max());
  for (StateId s : neg) put(s);
  if (auto it = index_.find(key); it != index_.end()) return it->second;
  Macro m;
  m.pos = std::move(pos);
  m.neg = std::move(neg);
  if (m.pos.empty())
    m.verdict = Ltl3::Bottom;
  else if (neg_ && m.neg.empty())
    m.verdict = Ltl3::Top;
  else if (safety_top_ && universal(m.pos))
    m.verdict = Ltl3::Top;
  if (dense_) m.dense.assign(std::size_t{1} << aps_.size(), std::numeric_limits<MacroId>::max());
  MacroId id = static_cast<MacroId>(macros_.size());
  macros_.push_back(std::move(m));
  index_.emplace(std::move(key), id);
  return id;
}

// Note [safety universality]: for an automaton without acceptance sets,
// trimmed to live states, every infinite run is accepting, and by König's
// lemma a word has an infinite run iff each of its prefixes has a run.  So
// the language from a set S of states is universal iff no subset reachable
// from S in the subset construction is empty.  The exploration enumerates
// all 2^k letters per subset; it is cached per subset and only done when
// the monitor has no automaton for ¬φ.
bool Ltl3Monitor::universal(const std::vector<StateId>& from) {
  auto key_of = [](const std::vector<StateId>& s) {
    return std::string(reinterpret_cast<const char*>(s.data()), s.size() * sizeof(StateId));
  };
  if (auto it = universal_.find(key_of(from)); it != universal_.end()) return it->second;
  std::set<std::vector<StateId>> seen{from};
  std::deque<std::vector<StateId>> queue{from};
  const Letter letters = Letter{1} << aps_.size();
  bool result = true;
  constexpr std::size_t kMaxSubsets = 4096;
  while (!queue.empty() && result) {
    std::vector<StateId> s = std::move(queue.front());
    queue.pop_front();
    for (Letter a = 0; a < letters && result; ++a) {
      std::vector<StateId> t = successors(*pos_, pos_live_, s, a);
      if (t.empty())
        result = false;
      else if (seen.insert(t).second) {
        if (seen.size() > kMaxSubsets) {
          result = false;  // too big to decide: report ? (sound)
          break;
        }
        queue.push_back(std::move(t));
      }
    }
  }
  universal_[key_of(from)] = result;
  return result;
}

// Note [lazy subsets]: a macro-state is the pair (subset of A_φ, subset of
// A_¬φ).  Its successor on a letter is computed once and stored in a dense
// table (at most 10 propositions: 1024 entries per macro-state) or a hash
// map; a one-entry cache in front catches the common case of a letter
// repeated over many samples.  The number of macro-states is bounded by the
// automata, not by the trace, so memory does not grow with the trace.
Ltl3Monitor::MacroId Ltl3Monitor::step(MacroId m, Letter a) {
  if (m == last_from_ && a == last_letter_) return last_to_;
  MacroId to;
  if (dense_ && macros_[m].dense[a.w[0]] != std::numeric_limits<MacroId>::max()) {
    to = macros_[m].dense[a.w[0]];
  } else if (auto it = dense_ ? sparse_.end() : sparse_.find({m, a}); it != sparse_.end()) {
    to = it->second;
  } else {
    std::vector<StateId> p = successors(*pos_, pos_live_, macros_[m].pos, a);
    std::vector<StateId> q;
    if (neg_) q = successors(*neg_, neg_live_, macros_[m].neg, a);
    to = intern(std::move(p), std::move(q));
    if (dense_)
      macros_[m].dense[a.w[0]] = to;
    else {
      if (sparse_.size() > (std::size_t{1} << 22)) sparse_.clear();
      sparse_.emplace(std::make_pair(std::uint64_t{m}, a), to);
    }
  }
  last_from_ = m;
  last_letter_ = a;
  last_to_ = to;
  return to;
}

std::vector<Ltl3Monitor::Allowed> Ltl3Monitor::allowed(MacroId m) const {
  std::vector<Allowed> out;
  for (StateId s : macros_[m].pos) {
    for (EdgeId e : pos_->out(s)) {
      const automata::Edge& ed = pos_->edge(e);
      if (ed.cond == bddfalse || !pos_live_[ed.dst]) continue;
      out.push_back({s, e, automata::guard_to_string(*pos_, ed.cond)});
    }
  }
  return out;
}

bool Ltl3Monitor::accepting_step(MacroId m, Letter a) const {
  const automata::AccMarks all = pos_->all_acc();
  for (StateId s : macros_[m].pos)
    for (EdgeId e : pos_->out(s)) {
      const automata::Edge& ed = pos_->edge(e);
      if (pos_live_[ed.dst] && (ed.acc & all) == all && eval(ed.cond, a)) return true;
    }
  return false;
}

std::optional<NearestAssignment> Ltl3Monitor::nearest_assignment(const bdd& guard, Letter a,
                                                                 Letter flippable) const {
  if (guard == bddfalse) return std::nullopt;
  // Note [nearest guard]: dynamic program over the BDD: the cost of a node
  // is the fewest letter bits to flip to reach `true` from it; variables
  // skipped on a path are unconstrained and cost nothing.
  constexpr std::size_t kInf = std::numeric_limits<std::size_t>::max() / 2;
  std::map<int, std::size_t> cost;
  auto bit_of = [&](int v) {
    return static_cast<std::size_t>(v) < bit_of_var_.size()
               ? bit_of_var_[static_cast<std::size_t>(v)]
               : -1;
  };
  auto value_of = [&](int v) {
    int b = bit_of(v);
    return b >= 0 && a.test(static_cast<std::size_t>(b));
  };
  // Flipping a bit outside `flippable` is impossible (infinite cost).
  auto flip_cost = [&](int v) {
    int b = bit_of(v);
    return b < 0 || ((flippable >> b) & 1) ? std::size_t{1} : kInf;
  };
  std::function<std::size_t(int)> dist = [&](int r) -> std::size_t {
    if (r == 0) return kInf;
    if (r == 1) return 0;
    if (auto it = cost.find(r); it != cost.end()) return it->second;
    int v = bdd_var(r);
    bool val = value_of(v);
    std::size_t lo = dist(bdd_low(r)), hi = dist(bdd_high(r));
    std::size_t c = std::min(std::min(kInf, lo + (val ? flip_cost(v) : 0)),
                             std::min(kInf, hi + (val ? 0 : flip_cost(v))));
    cost[r] = c;
    return c;
  };
  NearestAssignment na;
  na.distance = dist(guard.id());
  if (na.distance >= kInf) return std::nullopt;
  int r = guard.id();
  while (r > 1) {
    int v = bdd_var(r);
    bool val = value_of(v);
    std::size_t lo = std::min(kInf, dist(bdd_low(r)) + (val ? flip_cost(v) : 0));
    std::size_t hi = std::min(kInf, dist(bdd_high(r)) + (val ? 0 : flip_cost(v)));
    bool take_high = hi < lo || (hi == lo && val);  // ties: keep the value read
    if (take_high != val && bit_of(v) >= 0) na.flips.push_back(static_cast<std::size_t>(bit_of(v)));
    r = take_high ? bdd_high(r) : bdd_low(r);
  }
  std::sort(na.flips.begin(), na.flips.end());
  return na;
}

std::optional<std::pair<Ltl3Monitor::Allowed, NearestAssignment>> Ltl3Monitor::nearest(
    MacroId m, Letter a, Letter flippable) const {
  std::optional<std::pair<Allowed, NearestAssignment>> best;
  for (const Allowed& al : allowed(m)) {
    auto na = nearest_assignment(pos_->edge(al.edge).cond, a, flippable);
    if (!na) continue;
    if (!best || na->distance < best->second.distance) best = std::make_pair(al, *na);
  }
  return best;
}

std::string Ltl3Monitor::state_label(StateId s) const {
  std::string out = std::to_string(s);
  if (s < pos_->state_names.size() && !pos_->state_names[s].empty()) {
    out += " (" + pos_->state_names[s] + ")";
  }
  return out;
}

}  // namespace ltlc::verify
