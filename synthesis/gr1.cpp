#include "synthesis/gr1.h"

#include <algorithm>
#include <bit>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <utility>

#include "frontend/cancel.h"
#include "frontend/diagnostic.h"
#include "synthesis/guard_walk.h"

namespace ltlc::synthesis {

using automata::AccMarks;
using automata::Automaton;
using automata::Edge;

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// Note [state variables]: the product state is encoded in binary, each
// component (the guarantee, then each monitor) in its own bits, with one
// variable for the current and one for the next value of every bit, next
// right below current in the order (the usual interleaving for transition
// relations).  The variables are reused by every solve, so that thousands
// of games (the tests) do not grow BuDDy's variable count without bound; a
// solve owns them while it runs.  They are the reserved block at the top of
// BuDDy's order (automata::state_block_var), above every proposition: the
// relation then branches on the source and target state first, and below
// them only the guards of the edges between two states remain, at most a
// few nodes per edge.  With the propositions on top instead it branches on
// every letter first and repeats the state structure under each, which made
// the relation of a 10^3-state arena 4.8 M nodes instead of 17 k and its
// solve four orders of magnitude slower (docs/benchmarks.md, "The GR(1)
// solver").  That was the order whenever the propositions existed before
// the variables, as in every `ltlc compile`.  A game of more than
// kStateVarBlock / 2 state bits takes the rest from a pool of ordinary
// variables below the propositions: correct, only slower.
struct VarPool {
  std::shared_ptr<automata::PropDict> dict;
  int var(std::size_t i) {
    if (i < static_cast<std::size_t>(automata::kStateVarBlock))
      return automata::state_block_var(static_cast<int>(i));
    if (!dict) dict = std::make_shared<automata::PropDict>();
    const std::size_t k = i - automata::kStateVarBlock;
    while (dict->size() <= k) dict->intern("ltlc.state." + std::to_string(dict->size()));
    return dict->var(k);
  }
};

VarPool& pool() {
  static VarPool p;
  return p;
}

unsigned bits_for(std::size_t n) {
  return n <= 1 ? 0u : static_cast<unsigned>(std::bit_width(n - 1));
}

std::string label(const Automaton& a, StateId s) {
  if (s < a.state_names.size() && !a.state_names[s].empty()) return a.state_names[s];
  return std::to_string(s);
}

// One component of the product: an automaton with its edges' guards
// (global predicate set to true) and its state bits.
struct Component {
  const Automaton* aut = nullptr;
  std::vector<bdd> guard;  // per edge, G := 1
  unsigned bits = 0;
  std::vector<int> cur, next;  // BDD variables, most significant bit first
};

// The symbolic game and its fixpoint (Note [GR(1) fixpoint]).
class SymbolicGame {
 public:
  SymbolicGame(const Automaton& guarantee, std::span<const Automaton* const> monitors,
               const Signature& sig, bool record)
      : sig_(sig), record_(record) {
    comps_.push_back(make_component(guarantee));
    for (const Automaton* m : monitors) comps_.push_back(make_component(*m));
    unsigned total = 0;
    for (Component& c : comps_) {
      c.cur.resize(c.bits);
      c.next.resize(c.bits);
      for (unsigned b = 0; b < c.bits; ++b) {
        c.cur[b] = pool().var(2 * (total + b));
        c.next[b] = pool().var(2 * (total + b) + 1);
      }
      total += c.bits;
    }
    stats_.state_bits = total;
    pair_to_next_ = bdd_newpair();
    pair_to_cur_ = bdd_newpair();
    for (const Component& c : comps_)
      for (unsigned b = 0; b < c.bits; ++b) {
        bdd_setpair(pair_to_next_, c.cur[b], c.next[b]);
        bdd_setpair(pair_to_cur_, c.next[b], c.cur[b]);
      }
    build();
  }
  ~SymbolicGame() {
    bdd_freepair(pair_to_next_);
    bdd_freepair(pair_to_cur_);
  }
  SymbolicGame(const SymbolicGame&) = delete;
  SymbolicGame& operator=(const SymbolicGame&) = delete;

  void solve();

  const Component& component(std::size_t k) const { return comps_[k]; }
  std::size_t num_components() const { return comps_.size(); }
  std::size_t num_guarantees() const { return js_.size(); }
  std::size_t num_assumption_justice() const { return je_.size(); }
  const Gr1Stats& stats() const { return stats_; }

  // Membership of an explicit product state in a set over current variables.
  bool holds(const bdd& set, const std::vector<StateId>& tuple) const;
  bool winning(const std::vector<StateId>& tuple) const { return holds(z_, tuple); }
  // Whether the monitors' part of `tuple` is one from which the assumptions
  // can still hold (Note [assumption safety]).
  bool assumptions_alive(const std::vector<StateId>& tuple) const { return holds(alive_, tuple); }
  // The strategy's measure of a winning state for memory j: (layer r >= 1,
  // assumption index i), as r * m + i with m = max(1, #J^e); kNone if the
  // state is not in Z.
  std::uint32_t rank(unsigned j, const std::vector<StateId>& tuple) const;
  std::size_t justice_width() const { return std::max<std::size_t>(1, je_.size()); }

 private:
  Component make_component(const Automaton& a) {
    Component c;
    c.aut = &a;
    c.bits = bits_for(a.num_states());
    c.guard.reserve(a.num_edges());
    for (EdgeId e = 0; e < a.num_edges(); ++e) {
      const bdd& g = a.edge(e).cond;
      c.guard.push_back(sig_.globals.empty() ? g : bdd_restrict(g, sig_.global_cube));
    }
    return c;
  }

  bdd state_cube(const Component& c, StateId s, bool next) const {
    bdd r = bddtrue;
    for (unsigned b = 0; b < c.bits; ++b) {
      int v = next ? c.next[b] : c.cur[b];
      bool on = (s >> (c.bits - 1 - b)) & 1u;
      r &= on ? bdd_ithvar(v) : bdd_nithvar(v);
    }
    return r;
  }

  // ∨_s cur(s) ∧ f(s) over the states of c, by halving on the state bits,
  // most significant first (balanced, so that no long chain of
  // disjunctions is built).
  template <typename F>
  bdd by_state(const Component& c, F&& f) const {
    const std::size_t n = c.aut->num_states();
    std::function<bdd(std::size_t, unsigned)> go = [&](std::size_t lo, unsigned b) -> bdd {
      if (lo >= n) return bddfalse;
      if (b == c.bits) return f(static_cast<StateId>(lo));
      std::size_t half = std::size_t{1} << (c.bits - 1 - b);
      return bdd_ite(bdd_ithvar(c.cur[b]), go(lo + half, b + 1), go(lo, b + 1));
    };
    return go(0, 0);
  }

  // Edges of c (selected by `keep`) as a relation over cur, O, C, next.
  template <typename Keep>
  bdd relation(const Component& c, Keep keep) const {
    return by_state(c, [&](StateId s) {
      bdd r = bddfalse;
      for (EdgeId e : c.aut->out(s))
        if (keep(c.aut->edge(e)) && c.guard[e] != bddfalse)
          r |= c.guard[e] & state_cube(c, c.aut->edge(e).dst, true);
      return r;
    });
  }

  void build();
  bdd cpre(const bdd& target);
  bdd prime(const bdd& f) const { return bdd_replace(f, pair_to_next_); }
  void note_nodes() {
    stats_.peak_live_nodes =
        std::max<std::size_t>(stats_.peak_live_nodes, static_cast<std::size_t>(bdd_getnodenum()));
  }

  Signature sig_;
  bool record_;
  std::vector<Component> comps_;
  bddPair* pair_to_next_ = nullptr;
  bddPair* pair_to_cur_ = nullptr;
  bdd valid_ = bddtrue;  // valid encodings of every component
  bdd alive_ = bddtrue;  // monitor states from which the assumptions can hold
  bdd trans_ = bddtrue;  // the product relation (legal letters, alive targets)
  bdd legal_ = bddtrue;  // (cur, O): the environment has a legal move
  bdd quant_ = bddtrue;  // controllers and next variables
  std::vector<bdd> js_;  // system justice (edge predicates)
  std::vector<bdd> je_;  // environment justice (edge predicates)
  bdd z_ = bddfalse;
  // For each j: Y layers (cumulative), and for each layer the X of each i.
  std::vector<std::vector<bdd>> ylayers_;
  std::vector<std::vector<std::vector<bdd>>> xlayers_;
  Gr1Stats stats_;
  std::vector<std::pair<int, std::pair<std::size_t, unsigned>>> var_pos_;  // cur var -> (comp, bit)
};

void SymbolicGame::build() {
  std::vector<bdd> trans_c;
  for (std::size_t k = 0; k < comps_.size(); ++k) {
    const Component& c = comps_[k];
    valid_ &= by_state(c, [](StateId) { return bdd(bddtrue); });
    trans_c.push_back(relation(c, [](const Edge&) { return true; }));
    for (unsigned b = 0; b < c.bits; ++b) {
      quant_ &= bdd_ithvar(c.next[b]);
      var_pos_.push_back({c.cur[b], {k, b}});
    }
  }
  std::sort(var_pos_.begin(), var_pos_.end());
  // Note [assumption safety]: a letter no monitor edge allows violates an
  // assumption.  If the environment has no allowed letter under some O, it
  // broke its assumptions (the system wins there).  The system, choosing
  // after O, may only pick allowed letters, and only into monitor states
  // from which the assumptions can still hold forever (alive: the greatest
  // set with an allowed move back into it); otherwise it could win by
  // steering the environment into a contradiction of two assumptions.
  bdd ta = bddtrue, mvalid = bddtrue, mquant = sig_.observation_vars & sig_.controller_vars;
  for (std::size_t k = 1; k < comps_.size(); ++k) {
    ta &= trans_c[k];
    mvalid &= by_state(comps_[k], [](StateId) { return bdd(bddtrue); });
    for (unsigned b = 0; b < comps_[k].bits; ++b) mquant &= bdd_ithvar(comps_[k].next[b]);
  }
  alive_ = mvalid;
  for (;;) {
    check_cancel();
    bdd next = mvalid & bdd_appex(ta, prime(alive_), bddop_and, mquant);
    if (next == alive_) break;
    alive_ = next;
  }
  ta &= prime(alive_);
  bdd cquant = sig_.controller_vars;
  for (std::size_t k = 1; k < comps_.size(); ++k)
    for (unsigned b = 0; b < comps_[k].bits; ++b) cquant &= bdd_ithvar(comps_[k].next[b]);
  legal_ = bdd_exist(ta, cquant);
  trans_ = trans_c[0] & ta;
  valid_ &= alive_;
  quant_ &= sig_.controller_vars;
  stats_.transition_nodes = static_cast<std::size_t>(bdd_nodecount(trans_));
  // Justice: the guarantee's acceptance sets (a safety task has one trivial
  // condition) and the monitors' (none: one trivial condition the
  // environment always meets, so that ¬J^e is false and nothing waits).
  const Component& g = comps_[0];
  const unsigned ng = g.aut->num_acc_sets();
  if (ng == 0) js_.push_back(bddtrue);
  for (unsigned j = 0; j < ng; ++j)
    js_.push_back(relation(g, [j](const Edge& e) { return (e.acc >> j) & 1u; }));
  for (std::size_t k = 1; k < comps_.size(); ++k)
    for (unsigned l = 0; l < comps_[k].aut->num_acc_sets(); ++l)
      je_.push_back(relation(comps_[k], [l](const Edge& e) { return (e.acc >> l) & 1u; }));
  stats_.guarantee_justice = js_.size();
  stats_.assumption_justice = je_.size();
  note_nodes();
}

// CPre(P)(s) = ∀O. legal(s, O) → ∃C ∃s'. T(s, O, C, s') ∧ P(s, O, C, s').
bdd SymbolicGame::cpre(const bdd& target) {
  ++stats_.cpre_calls;
  bdd some = bdd_appex(trans_, target, bddop_and, quant_);
  note_nodes();
  return valid_ & bdd_forall(bdd_imp(legal_, some), sig_.observation_vars);
}

// Note [GR(1) fixpoint]: Z = νZ. ∧_j μY. ∨_i νX. CPre((J^s_j ∧ Z') ∨ Y' ∨
// (¬J^e_i ∧ X')), with X computed as νX. Z ∧ CPre(...) from Z (the same
// greatest fixpoint, since it lies inside the winning region, and a
// decreasing iteration).  The layers of the last outer iteration (where Z no
// longer changes) define the strategy: a state first in layer r of Y for
// memory j, and there first in the X of assumption i, has rank (r, i).
void SymbolicGame::solve() {
  z_ = valid_;
  const std::size_t m = std::max<std::size_t>(1, je_.size());
  for (;;) {
    ++stats_.outer_iterations;
    bdd zp = prime(z_);
    bdd znew = z_;
    std::vector<std::vector<bdd>> ylayers(js_.size());
    std::vector<std::vector<std::vector<bdd>>> xlayers(js_.size());
    for (std::size_t j = 0; j < js_.size(); ++j) {
      bdd start = js_[j] & zp;
      bdd y = bddfalse;
      for (;;) {
        bdd yp = prime(y);
        bdd ynew = bddfalse;
        std::vector<bdd> xs;
        for (std::size_t i = 0; i < m; ++i) {
          bdd notj = je_.empty() ? bdd(bddfalse) : !je_[i];
          bdd x = z_;
          for (;;) {
            check_cancel();  // the innermost fixpoint: one controllable predecessor each
            bdd xn = z_ & cpre(start | yp | (notj & prime(x)));
            if (xn == x) break;
            x = xn;
          }
          xs.push_back(x);
          ynew |= x;
        }
        if (ynew == y) break;
        y = ynew;
        if (record_) {
          ylayers[j].push_back(y);
          xlayers[j].push_back(std::move(xs));
        }
      }
      znew &= y;
    }
    if (znew == z_) {
      ylayers_ = std::move(ylayers);
      xlayers_ = std::move(xlayers);
      break;
    }
    z_ = znew;
  }
  stats_.winning_nodes = static_cast<std::size_t>(bdd_nodecount(z_));
  note_nodes();
}

bool SymbolicGame::holds(const bdd& set, const std::vector<StateId>& tuple) const {
  int r = set.id();
  while (r > 1) {
    int v = bdd_var(r);
    auto it = std::lower_bound(var_pos_.begin(), var_pos_.end(),
                               std::make_pair(v, std::make_pair(std::size_t{0}, 0u)));
    if (it == var_pos_.end() || it->first != v)
      throw InvalidArgument("solve_gr1: a state set depends on a non-state variable");
    const auto [k, b] = it->second;
    const Component& c = comps_[k];
    bool on = (tuple[k] >> (c.bits - 1 - b)) & 1u;
    r = on ? bdd_high(r) : bdd_low(r);
  }
  return r == 1;
}

std::uint32_t SymbolicGame::rank(unsigned j, const std::vector<StateId>& tuple) const {
  const std::vector<bdd>& ys = ylayers_[j];
  // Layers are increasing: binary search for the first that holds the state.
  std::size_t lo = 0, hi = ys.size();
  while (lo < hi) {
    std::size_t mid = (lo + hi) / 2;
    if (holds(ys[mid], tuple))
      hi = mid;
    else
      lo = mid + 1;
  }
  if (lo == ys.size()) return kNone;
  const std::vector<bdd>& xs = xlayers_[j][lo];
  std::size_t i = 0;
  while (i < xs.size() && !holds(xs[i], tuple)) ++i;
  return static_cast<std::uint32_t>((lo + 1) * justice_width() + i);
}

// ---------------------------------------------------------------------------
// The explicit product, for the kept automaton and the counter-strategy.

struct ProductEdge {
  std::vector<StateId> dst;
  bdd guard;                 // over O and C, G := 1
  bdd raw;                   // the same with the global predicate as written
  AccMarks gmarks = 0;       // the guarantee edge's marks
  std::uint64_t emarks = 0;  // bit q: environment justice q holds on this edge
  EdgeId guarantee_edge = 0;
};

class Product {
 public:
  Product(const SymbolicGame& game) : game_(game) {
    std::size_t q = 0;
    for (std::size_t k = 1; k < game.num_components(); ++k) {
      first_justice_.push_back(q);
      q += game.component(k).aut->num_acc_sets();
    }
  }

  // The edges of `tuple` whose monitor targets are alive (legal letters).
  // Note [merged monitor edges]: only the environment justice conditions in
  // `justice_mask` are told apart; monitor edges with the same target and
  // the same marks within the mask are taken as one edge (their guards
  // joined).  Told apart in full, k one-state monitors `G F o_i` split every
  // edge into 2^k (one per combination of o_i / !o_i), and a phase chain of
  // n phases had 2^(n-1) product edges per state; the strategy of a state
  // reads one justice condition (its rank's i), so it asks for that one only
  // and gets at most twice the guarantee's edges per state from such monitors.
  std::vector<ProductEdge> edges(const std::vector<StateId>& tuple,
                                 std::uint64_t justice_mask = ~std::uint64_t{0}) const {
    std::vector<ProductEdge> out;
    const Component& g = game_.component(0);
    for (EdgeId e : g.aut->out(tuple[0])) {
      if (g.guard[e] == bddfalse) continue;
      ProductEdge pe;
      pe.dst.assign(tuple.size(), 0);
      pe.dst[0] = g.aut->edge(e).dst;
      pe.guard = g.guard[e];
      pe.raw = g.aut->edge(e).cond;
      pe.gmarks = g.aut->edge(e).acc;
      pe.guarantee_edge = e;
      extend(tuple, 1, pe, justice_mask, out);
    }
    return out;
  }

  // ∃C of the letters the monitors allow from `tuple` into alive states: the
  // observations under which the environment has a legal move.
  bdd legal(const std::vector<StateId>& tuple, const Signature& sig) const {
    ProductEdge pe;
    pe.dst.assign(tuple.size(), 0);
    pe.guard = bddtrue;
    pe.raw = bddtrue;
    std::vector<ProductEdge> out;
    extend(tuple, 1, pe, 0, out);
    bdd r = bddfalse;
    for (const ProductEdge& x : out) r |= x.guard;
    return bdd_exist(r, sig.controller_vars);
  }

 private:
  void extend(const std::vector<StateId>& tuple, std::size_t k, ProductEdge& pe,
              std::uint64_t justice_mask, std::vector<ProductEdge>& out) const {
    if (k == tuple.size()) {
      if (game_.assumptions_alive(pe.dst)) out.push_back(pe);
      return;
    }
    const Component& c = game_.component(k);
    // Note [merged monitor edges]: groups by (target, marks in the mask), in
    // the order of their first edge.
    struct Group {
      StateId dst;
      std::uint64_t marks;
      bdd guard, raw;
    };
    std::vector<Group> groups;
    for (EdgeId e : c.aut->out(tuple[k])) {
      if (c.guard[e] == bddfalse) continue;
      const Edge& ed = c.aut->edge(e);
      std::uint64_t marks = 0;
      for (unsigned l = 0; l < c.aut->num_acc_sets(); ++l)
        if ((ed.acc >> l) & 1u) marks |= std::uint64_t{1} << (first_justice_[k - 1] + l);
      marks &= justice_mask;
      auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& gr) {
        return gr.dst == ed.dst && gr.marks == marks;
      });
      if (it == groups.end()) {
        groups.push_back({ed.dst, marks, c.guard[e], ed.cond});
      } else {
        it->guard |= c.guard[e];
        it->raw |= ed.cond;
      }
    }
    for (const Group& gr : groups) {
      bdd g = pe.guard & gr.guard;
      if (g == bddfalse) continue;
      ProductEdge next = pe;
      next.guard = g;
      next.raw = pe.raw & gr.raw;
      next.dst[k] = gr.dst;
      next.emarks |= gr.marks;
      extend(tuple, k + 1, next, justice_mask, out);
    }
  }

  const SymbolicGame& game_;
  std::vector<std::size_t> first_justice_;
};

// Memory update of the strategy (as degeneralization): from memory j, an
// edge carrying the acceptance sets j, j+1, ... advances past them; passing
// the last one accepts and restarts at 0.  A safety task has one set that
// every edge carries.
std::pair<unsigned, bool> advance(unsigned j, AccMarks marks, unsigned nsets) {
  if (nsets == 0) return {0, true};
  unsigned k = j;
  while (k < nsets && ((marks >> k) & 1u)) ++k;
  if (k == nsets) return {0, true};
  return {k, false};
}

// "A", "A.1.0" (the states of the monitors that have more than one), "#j"
// (the memory, with two or more acceptance sets).
std::string product_name(const Automaton& g, std::span<const Automaton* const> monitors,
                         const std::vector<StateId>& tuple, unsigned level, bool show_level) {
  std::string n = label(g, tuple[0]);
  for (std::size_t k = 1; k < tuple.size(); ++k)
    if (monitors[k - 1]->num_states() > 1) n += "." + std::to_string(tuple[k]);
  if (show_level) n += "#" + std::to_string(level);
  return n;
}

// ---------------------------------------------------------------------------
// The environment's counter-strategy (Note [counter-strategy]).

struct EnvSolution {
  std::vector<std::vector<StateId>> states;  // explicit losing-reachable product
  std::map<std::vector<StateId>, std::uint32_t> id;
  std::vector<std::vector<ProductEdge>> edges;
  std::vector<bdd> legal;
  std::vector<std::uint32_t> zlayer;  // 0: not won by the environment
  // per state: for each j (bit set if the state is in Y_j of its layer), and
  // for each (j, i) the X layer and the observation to play.
  std::vector<std::uint64_t> in_y;
  std::vector<std::vector<std::uint32_t>> xlayer;  // [s][j * m + i]
  std::vector<std::vector<ObservationBits>> witness;
};

}  // namespace

namespace {

// Note [counter-strategy]: the environment wins exactly outside Z; by
// duality its winning region is
//   μZ. ∨_j νY. ∧_i μX. EPre((¬J^s_j ∨ Z') ∧ Y' ∧ (J^e_i ∨ X'))
// with EPre(T)(s) = ∃O legal(s, O) ∧ ∀C ∀ edges enabled by (O, C): T.
// It is computed explicitly on the product reachable from the initial
// state.  The environment's strategy has memory (j, i): it keeps the
// system away from acceptance set j — a J^s_j edge drops to a lower layer
// of Z, which can happen only finitely often — while meeting its own
// justice conditions in turn (J^e_i moves i on; otherwise the X layer
// decreases).  Played against ltlc's default answers, the play is a lasso.
void solve_env(const SymbolicGame& game, const Product& prod, const Signature& sig,
               const detail::VarMap& vm, const std::vector<StateId>& init, std::size_t cap,
               EnvSolution& env) {
  std::deque<std::uint32_t> q;
  auto visit = [&](const std::vector<StateId>& t) {
    auto [it, fresh] = env.id.emplace(t, static_cast<std::uint32_t>(env.states.size()));
    if (fresh) {
      if (env.states.size() >= cap)
        throw InvalidArgument("solve_gr1: the counter-strategy needs more than " +
                              std::to_string(cap) + " product states");
      env.states.push_back(t);
      q.push_back(it->second);
    }
    return it->second;
  };
  visit(init);
  std::vector<std::vector<std::uint32_t>> dst;
  while (!q.empty()) {
    std::uint32_t s = q.front();
    q.pop_front();
    std::vector<ProductEdge> es = prod.edges(env.states[s]);
    if (env.edges.size() <= s) {
      env.edges.resize(s + 1);
      env.legal.resize(s + 1);
      dst.resize(s + 1);
    }
    env.legal[s] = prod.legal(env.states[s], sig);
    for (const ProductEdge& e : es) dst[s].push_back(visit(e.dst));
    env.edges[s] = std::move(es);
  }
  const std::size_t n = env.states.size();
  env.edges.resize(n);
  env.legal.resize(n);
  dst.resize(n);
  const std::size_t nj = game.num_guarantees();
  const std::size_t ne = game.num_assumption_justice();
  const std::size_t m = std::max<std::size_t>(1, ne);
  const unsigned ng = game.component(0).aut->num_acc_sets();
  auto js = [&](const ProductEdge& e, std::size_t j) { return ng == 0 || ((e.gmarks >> j) & 1u); };
  auto je = [&](const ProductEdge& e, std::size_t i) { return ne == 0 || ((e.emarks >> i) & 1u); };
  env.zlayer.assign(n, 0);
  env.in_y.assign(n, 0);
  env.xlayer.assign(n, std::vector<std::uint32_t>(nj * m, 0));
  env.witness.assign(n, std::vector<ObservationBits>(nj * m, 0));
  // EPre(T)(s): an observation under which every enabled edge satisfies T.
  auto epre = [&](std::uint32_t s, auto&& ok) -> std::optional<ObservationBits> {
    bdd bad = bddfalse;
    for (std::size_t k = 0; k < env.edges[s].size(); ++k)
      if (!ok(env.edges[s][k], dst[s][k])) bad |= env.edges[s][k].guard;
    bdd good = env.legal[s] & !bdd_exist(bad, sig.controller_vars);
    if (good == bddfalse) return std::nullopt;
    return detail::first_observation(good, vm);
  };
  std::vector<bool> z(n, false);
  for (std::uint32_t layer = 1;; ++layer) {
    std::vector<bool> znew = z;
    std::vector<std::uint64_t> iny(n, 0);
    std::vector<std::vector<std::uint32_t>> xl(n, std::vector<std::uint32_t>(nj * m, 0));
    std::vector<std::vector<ObservationBits>> wit(n, std::vector<ObservationBits>(nj * m, 0));
    for (std::size_t j = 0; j < nj; ++j) {
      std::vector<bool> y(n, true);
      for (;;) {
        std::vector<bool> ynew(n, true);
        for (std::size_t i = 0; i < m; ++i) {
          std::vector<bool> x(n, false);
          for (std::uint32_t xr = 1;; ++xr) {
            std::vector<std::pair<std::uint32_t, ObservationBits>> joined;
            for (std::uint32_t s = 0; s < n; ++s) {
              if (x[s]) continue;
              auto o = epre(s, [&](const ProductEdge& e, std::uint32_t d) {
                return (!js(e, j) || z[d]) && y[d] && (je(e, i) || x[d]);
              });
              if (o) joined.emplace_back(s, *o);
            }
            if (joined.empty()) break;
            for (auto [s, o] : joined) {
              x[s] = true;
              xl[s][j * m + i] = xr;
              wit[s][j * m + i] = o;
            }
          }
          for (std::uint32_t s = 0; s < n; ++s) ynew[s] = ynew[s] && x[s];
        }
        if (ynew == y) break;
        y = std::move(ynew);
      }
      for (std::uint32_t s = 0; s < n; ++s)
        if (y[s]) {
          iny[s] |= std::uint64_t{1} << j;
          znew[s] = true;
        }
    }
    bool grew = false;
    for (std::uint32_t s = 0; s < n; ++s)
      if (znew[s] && !z[s]) {
        grew = true;
        env.zlayer[s] = layer;
        env.in_y[s] = iny[s];
        env.xlayer[s] = xl[s];
        env.witness[s] = wit[s];
      }
    if (!grew) break;
    z = std::move(znew);
  }
}

}  // namespace

NonBlocking solve_gr1(const Automaton& guarantee, std::span<const Automaton* const> assumptions,
                      const Gr1Options& options, Gr1Stats* stats_out) {
  for (const Automaton* m : assumptions) {
    if (!m || m->dict() != guarantee.dict())
      throw InvalidArgument("solve_gr1: an assumption monitor does not share the task's PropDict");
    if (!m->is_deterministic())
      throw InvalidArgument("solve_gr1: assumption monitor '" + m->name + "' is not deterministic");
    if (m->initial_states().size() != 1)
      throw InvalidArgument("solve_gr1: assumption monitor '" + m->name + "' has no initial state");
  }
  if (guarantee.num_acc_sets() > 32)
    throw InvalidArgument("solve_gr1: more than 32 acceptance sets");
  // The kept automaton talks about every proposition of the task and the
  // assumptions; its signature orders them.
  NonBlocking nb(Automaton(guarantee.dict()));
  for (std::size_t ap : guarantee.aps()) nb.automaton.add_ap(ap);
  for (const Automaton* m : assumptions)
    for (std::size_t ap : m->aps()) nb.automaton.add_ap(ap);
  nb.mode = Mode::Game;
  nb.signature = signature_of(nb.automaton, options.unspecified_as);
  for (const Automaton* m : assumptions) nb.monitor_names.push_back(m->name);
  const Signature& sig = nb.signature;
  std::size_t env_justice = 0;
  for (const Automaton* m : assumptions) env_justice += m->num_acc_sets();
  if (env_justice > 64)
    throw InvalidArgument("solve_gr1: more than 64 assumption justice conditions");

  SymbolicGame game(guarantee, assumptions, sig, options.extract);
  game.solve();
  Gr1Stats st = game.stats();
  nb.rounds = st.outer_iterations;
  const unsigned ng = guarantee.num_acc_sets();
  const std::size_t nm = assumptions.size();
  // One initial product state per initial state of the guarantee.
  std::vector<std::vector<StateId>> inits;
  for (StateId q0 : guarantee.initial_states()) {
    std::vector<StateId> t(1 + nm, q0);
    for (std::size_t k = 0; k < nm; ++k) t[k + 1] = assumptions[k]->initial_states().front();
    inits.push_back(std::move(t));
  }
  const bool has_initial = !inits.empty();
  const std::vector<StateId> init_tuple = has_initial ? inits.front() : std::vector<StateId>{};
  bool any_winning = false;
  for (const auto& t : inits) any_winning = any_winning || game.winning(t);

  if (!options.extract) {
    nb.status = any_winning ? Realizability::Realizable : Realizability::MustRefine;
    if (stats_out) *stats_out = st;
    return nb;
  }

  // The kept automaton: winning product states with the strategy's memory.
  // Without monitors and with at most one acceptance set it is the input
  // automaton restricted to Z (all of its winning states, reachable or not,
  // as paper mode keeps them); otherwise the part reachable from the
  // initial state, as a degeneralization is.
  Product prod(game);
  const std::size_t m = game.justice_width();
  const bool plain = nm == 0 && ng <= 1;
  const unsigned kept_sets = ng <= 1 ? ng : 1;
  const bool show_level = ng >= 2;
  nb.automaton.set_num_acc_sets(kept_sets);
  nb.automaton.name = guarantee.name;
  std::map<std::pair<std::vector<StateId>, unsigned>, StateId> id;
  std::vector<std::pair<std::vector<StateId>, unsigned>> states;
  std::deque<StateId> q;
  auto visit = [&](const std::vector<StateId>& t, unsigned level) {
    auto [it, fresh] = id.emplace(std::make_pair(t, level), static_cast<StateId>(states.size()));
    if (fresh) {
      if (states.size() >= options.max_explicit_states)
        throw InvalidArgument("solve_gr1: the strategy needs more than " +
                              std::to_string(options.max_explicit_states) + " product states");
      states.emplace_back(t, level);
      q.push_back(it->second);
    }
    return it->second;
  };
  if (plain) {
    for (StateId s = 0; s < guarantee.num_states(); ++s)
      if (game.winning({s})) visit({s}, 0);
  } else {
    for (const auto& t : inits)
      if (game.winning(t)) visit(t, 0);
  }
  struct PendingEdge {
    StateId src, dst;
    bdd guard;
    AccMarks acc;
    bool strategy;
    std::uint32_t progress;
    EdgeId original;
  };
  std::vector<PendingEdge> pending;
  std::vector<std::uint32_t> srank;
  while (!q.empty()) {
    StateId s = q.front();
    q.pop_front();
    const auto [tuple, j] = states[s];
    const std::uint32_t r = game.rank(j, tuple);
    if (srank.size() <= s) srank.resize(s + 1, kNone);
    srank[s] = r;
    const std::size_t ri = r % m;
    const std::uint64_t reads_justice =
        game.num_assumption_justice() == 0 || r == kNone ? 0 : std::uint64_t{1} << ri;
    for (const ProductEdge& e : prod.edges(tuple, reads_justice)) {
      if (!game.winning(e.dst)) continue;
      auto [j2, accepting] = advance(j, e.gmarks, ng);
      StateId d = visit(e.dst, j2);
      const bool progress_edge = ng == 0 || ((e.gmarks >> j) & 1u);
      std::uint32_t rd = game.rank(j, e.dst);
      bool allowed;
      std::uint32_t prog;
      if (progress_edge) {
        allowed = true;
        prog = 0;
      } else {
        const bool justice_i = game.num_assumption_justice() == 0 || ((e.emarks >> ri) & 1u);
        allowed = rd / m < r / m || (!justice_i && rd <= r);
        prog = rd;
      }
      AccMarks acc = kept_sets == 0 ? 0 : ng == 1 ? e.gmarks : (accepting ? 1u : 0u);
      pending.push_back({s, d, e.raw, acc, allowed, prog, e.guarantee_edge});
    }
  }
  nb.automaton.new_states(states.size());
  for (const PendingEdge& e : pending) {
    nb.automaton.new_edge(e.src, e.dst, e.guard, e.acc);
    nb.strategy_edge.push_back(e.strategy);
    nb.progress.push_back(e.progress);
    nb.original_edge.push_back(e.original);
  }
  // Edge ids are in creation order; out() lists them per source in that
  // order, which is the order build_delta walks.
  srank.resize(states.size(), kNone);
  nb.state_rank = srank;
  for (const auto& [tuple, j] : states) {
    nb.original_state.push_back(tuple[0]);
    nb.level.push_back(j);
    nb.monitor_state.emplace_back(tuple.begin() + 1, tuple.end());
    nb.automaton.state_names.push_back(product_name(guarantee, assumptions, tuple, j, show_level));
  }
  for (const auto& t : inits)
    if (auto it = id.find({t, 0}); it != id.end()) nb.automaton.add_initial(it->second);
  nb.kept.assign(guarantee.num_states(), false);
  for (const auto& [tuple, j] : states)
    if (j == 0) nb.kept[tuple[0]] = true;
  for (StateId s = 0; s < guarantee.num_states(); ++s)
    if (!nb.kept[s]) nb.removed.push_back({s, 0, RemovalReason::Losing, std::nullopt});
  nb.status =
      nb.automaton.initial_states().empty() ? Realizability::MustRefine : Realizability::Realizable;
  st.explicit_states = states.size();

  if (nb.status == Realizability::MustRefine && has_initial) {
    // Note [counter-strategy]
    detail::VarMap vm(sig, guarantee.props());
    EnvSolution env;
    solve_env(game, prod, sig, vm, init_tuple, options.max_explicit_states, env);
    Explanation ex;
    const std::size_t nj = game.num_guarantees();
    std::uint32_t s = env.id.at(init_tuple);
    std::map<std::tuple<std::uint32_t, std::size_t, std::size_t>, std::size_t> seen;
    std::vector<ForcingStep> play;
    std::size_t j = 0;
    while (j < nj && !((env.in_y[s] >> j) & 1u)) ++j;
    std::size_t i = 0;
    ex.forcing_depth = env.zlayer[s];
    // The explicit product, as an automaton, for ltlc's default answers.
    Automaton paut(guarantee.dict());
    for (std::size_t ap : nb.automaton.aps()) paut.add_ap(ap);
    paut.new_states(env.states.size());
    std::vector<std::vector<EdgeId>> pid(env.states.size());
    for (std::uint32_t x = 0; x < env.states.size(); ++x)
      for (const ProductEdge& e : env.edges[x])
        pid[x].push_back(paut.new_edge(x, env.id.at(e.dst), e.guard, e.gmarks));
    std::vector<bdd> pguards;
    for (EdgeId e = 0; e < paut.num_edges(); ++e) pguards.push_back(paut.edge(e).cond);
    std::vector<bool> all(paut.num_edges(), true);
    std::vector<detail::Candidate> cands;
    auto end_at = [&](std::uint32_t x) {
      ex.end_state = env.states[x][0];
      ex.end_monitors.assign(env.states[x].begin() + 1, env.states[x].end());
    };
    for (;;) {
      if (env.zlayer[s] == 0 || j >= nj) {
        // Cannot happen for a losing initial state (determinacy); stop safely.
        ex.prefix = std::move(play);
        ex.ends_in = RemovalReason::Losing;
        end_at(s);
        break;
      }
      auto key = std::make_tuple(s, j, i);
      if (auto it = seen.find(key); it != seen.end()) {
        ex.prefix.assign(play.begin(), play.begin() + static_cast<std::ptrdiff_t>(it->second));
        ex.cycle.assign(play.begin() + static_cast<std::ptrdiff_t>(it->second), play.end());
        ex.ends_in = RemovalReason::Losing;
        ex.avoided_set = static_cast<unsigned>(j);
        end_at(s);
        break;
      }
      seen.emplace(key, play.size());
      ForcingStep fs;
      fs.state = env.states[s][0];
      fs.monitors.assign(env.states[s].begin() + 1, env.states[s].end());
      fs.observation = env.witness[s][j * m + i];
      detail::enabled_candidates(paut, pguards, all, {}, s, fs.observation, vm, cands);
      detail::best_choices(cands);
      if (cands.empty()) {
        play.push_back(fs);
        ex.prefix = std::move(play);
        ex.ends_in = RemovalReason::Blocked;
        end_at(s);
        break;
      }
      const detail::Candidate& c = cands.front();
      std::size_t k = static_cast<std::size_t>(std::find(pid[s].begin(), pid[s].end(), c.edge) -
                                               pid[s].begin());
      const ProductEdge& pe = env.edges[s][k];
      fs.edge = pe.guarantee_edge;
      fs.controllers = c.controllers;
      play.push_back(fs);
      const std::uint32_t d = c.successor;
      const bool justice_i = game.num_assumption_justice() == 0 || ((pe.emarks >> i) & 1u);
      if (env.zlayer[d] < env.zlayer[s]) {
        j = 0;
        while (j < nj && !((env.in_y[d] >> j) & 1u)) ++j;
        i = 0;
      } else if (justice_i) {
        i = (i + 1) % m;
      }
      s = d;
    }
    nb.explanation = std::move(ex);
  }
  if (stats_out) *stats_out = st;
  return nb;
}

}  // namespace ltlc::synthesis
