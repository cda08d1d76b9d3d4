#include "automata/translate.h"

#include <algorithm>
#include <bit>
#include <deque>
#include <map>
#include <memory_resource>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "automata/bdd_partition.h"
#include "automata/degeneralize.h"
#include "automata/determinize.h"
#include "automata/emptiness.h"
#include "automata/ltl_simplify.h"
#include "automata/simplify.h"
#include "frontend/cancel.h"
#include "frontend/formula_print.h"
#include "frontend/formula_rewrite.h"

namespace ltlc::automata {

const char* to_string(TranslateStatus s) {
  switch (s) {
    case TranslateStatus::Ok:
      return "ok";
    case TranslateStatus::TooManyStates:
      return "too-many-states";
    case TranslateStatus::NoDeterministic:
      return "no-deterministic-automaton";
    case TranslateStatus::TooManyAccSets:
      return "too-many-acceptance-sets";
  }
  return "ok";
}

namespace {

using ltl::Formula;
using ltl::Op;

// Minato–Morreale irredundant sum-of-products (S. Minato, "Fast generation of
// prime-irredundant covers from binary decision diagrams", IEICE 1993):
// returns a cover C with lower <= C <= upper and appends its cubes.
class Isop {
 public:
  struct Result {
    bdd cover;
    std::vector<bdd> cubes;
  };

  // Note [shared covers]: a cover is a function of its BDDs alone (BuDDy's variable
  // numbers are its levels, and nothing reorders them), and the tableaux of a process
  // expand over the same scratch variables (Note [scratch variables] in
  // bdd_partition.cpp), so their cofactors recur from one tableau to the next: the
  // containment oracle's, the variants' and the formulas' of a batch.  So the tableaux
  // share one memo, emptied when it has grown past kMaxShared entries (only between two
  // states' expansions, when no reference into it is held).  Every cover is the one a
  // fresh memo computes (Translate.SharedCoversChangeNoAutomaton compares).
  static Isop& shared() {
    // Leaked on purpose, like the formulas' unique table: it holds BDDs, which must not be
    // released after BuDDy is shut down at exit.
    static Isop* isop = new Isop();
    return *isop;
  }
  // Empties the memo if it has grown past its bound; no reference from run() may be in use.
  void bound() {
    if (memo_.size() > kMaxShared) memo_.clear();
  }

  const Result& run(const bdd& lower, const bdd& upper) {
    auto key = std::make_pair(lower.id(), upper.id());
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second.res;
    Result r;
    if (lower == bddfalse) {
      r.cover = bddfalse;
    } else if (upper == bddtrue) {
      r.cover = bddtrue;
      r.cubes.push_back(bddtrue);
    } else {
      int lv = lower == bddtrue ? bdd_varnum() : bdd_var2level(bdd_var(lower));
      int uv = bdd_var2level(bdd_var(upper));
      int level = std::min(lv, uv);
      int v = bdd_level2var(level);
      bdd l0 = cof(lower, v, false), l1 = cof(lower, v, true);
      bdd u0 = cof(upper, v, false), u1 = cof(upper, v, true);
      // (References into memo_, which is node-based: they stay valid as it grows;
      // copying the sub-results copied every cube of them once more.)
      const Result& r0 = run(l0 & !u1, u0);
      const Result& r1 = run(l1 & !u0, u1);
      bdd lnew = (l0 & !r0.cover) | (l1 & !r1.cover);
      const Result& rs = run(lnew, u0 & u1);
      bdd x = bdd_ithvar(v);
      r.cover = (bdd_nithvar(v) & r0.cover) | (x & r1.cover) | rs.cover;
      for (const bdd& c : r0.cubes) r.cubes.push_back(bdd_nithvar(v) & c);
      for (const bdd& c : r1.cubes) r.cubes.push_back(x & c);
      for (const bdd& c : rs.cubes) r.cubes.push_back(c);
    }
    auto [pos, fresh] = memo_.emplace(key, Entry{lower, upper, std::move(r)});
    (void)fresh;
    return pos->second.res;
  }

 private:
  static bdd cof(const bdd& f, int v, bool high) {
    if (f == bddtrue || f == bddfalse || bdd_var(f) != v) return f;
    return high ? bdd_high(f) : bdd_low(f);
  }
  struct Entry {
    bdd lower, upper;  // keep the keys' nodes alive
    Result res;
  };
  struct KeyHash {
    std::size_t operator()(const std::pair<int, int>& k) const noexcept {
      return static_cast<std::size_t>(static_cast<unsigned>(k.first)) * 0x9e3779b97f4a7c15ULL ^
             static_cast<unsigned>(k.second);
    }
  };
  std::unordered_map<std::pair<int, int>, Entry, KeyHash> memo_;
  static constexpr std::size_t kMaxShared = std::size_t{1} << 15;
};

// Note [shared covers]: off only in tests, to compare with the memo of each tableau.
bool shared_covers = true;
// Note [variant tableaux]: likewise.
bool shared_variant_tableaux = true;
// Note [promises per goal]: on only in tests, which check the tableaux with promises per
// goal of every candidate against the evaluator.
bool goal_promises_everywhere = false;
// Note [split rules met] (ltl_simplify.cpp; its use in translate()): off only in tests,
// like shared_covers.
bool split_prediction = true;

// Conservative syntactic implication x => y (used to drop redundant
// conjuncts of successor states; a `false` answer is always safe).  With
// `eventual`, also F b => y and a U b => y for y = F c when b => y: true
// implications, but ones whose implying side does not carry the implied
// eventuality's promise, so they may only be used where the language alone
// matters (Note [dominated moves]), not for dropping conjuncts (Note
// [dropping implied obligations]).
//
// Note [implication memo]: successor conjunctions share their conjuncts, and the
// dominance test of Note [dominated moves] compares every pair of a state's targets,
// so the same pairs of conjuncts come up again and again below the top-level pair
// (fam_kr-n n = 8: most of the product's construction time was spent there).  The
// result is a function of (x, y, eventual, depth), so the calls one and two levels
// below the top are memoised, keyed by the formulas' ids and the depth; the caller
// keeps x and y, and so their subformulas, alive while the memo lives (ImpliesCache).
struct ImpliesMemoKey {
  std::size_t x, y;
  int depth;
  bool operator==(const ImpliesMemoKey&) const = default;
};
struct ImpliesMemoHash {
  std::size_t operator()(const ImpliesMemoKey& k) const noexcept {
    return (k.x * 0x9e3779b97f4a7c15ULL ^ k.y) * 31 + static_cast<std::size_t>(k.depth);
  }
};
using ImpliesMemo = std::pmr::unordered_map<ImpliesMemoKey, bool, ImpliesMemoHash>;

bool implies_rec(const Formula& x, const Formula& y, bool eventual, int depth, ImpliesMemo* memo);

// Note [conjunct shortcut] below; off only in the test that compares the two
// (detail::implies_for_testing).
thread_local bool use_conjunct_shortcut = true;

bool implies(const Formula& x, const Formula& y, bool eventual, int depth = 0,
             ImpliesMemo* memo = nullptr) {
  if (memo == nullptr || depth < 1 || depth > 2) return implies_rec(x, y, eventual, depth, memo);
  const ImpliesMemoKey key{x.id(), y.id(), depth};
  auto it = memo->find(key);
  if (it != memo->end()) return it->second;
  const bool r = implies_rec(x, y, eventual, depth, memo);
  memo->emplace(key, r);
  return r;
}

bool implies_rec(const Formula& x, const Formula& y, bool eventual, int depth, ImpliesMemo* memo) {
  if (x == y || y.is_true() || x.is_false()) return true;
  if (depth > 8) return false;
  ++depth;
  if (y.is(Op::And)) {
    for (const Formula& c : y.children()) {
      // (Note [conjunct shortcut]: a conjunct c of both implies(x, c) finds below without
      // its memo lookup, when that call gets past its depth test.)
      if (use_conjunct_shortcut && depth <= 8 && x.is(Op::And) && !c.is(Op::And) &&
          std::find(x.children().begin(), x.children().end(), c) != x.children().end())
        continue;
      if (!implies(x, c, eventual, depth, memo)) return false;
    }
    return true;
  }
  if (x.is(Op::Or)) {
    for (const Formula& c : x.children())
      if (!implies(c, y, eventual, depth, memo)) return false;
    return true;
  }
  if (x.is(Op::And)) {
    // Note [conjunct shortcut]: y among x's conjuncts implies y at once, as the loop
    // below finds after a memo lookup per conjunct before it (the dominance tests of Note
    // [dominated moves] compare conjunctions that share most of their conjuncts: fam_kr-n
    // n = 8 spent a tenth of its time in those lookups).  (A scan by identity: the
    // conjuncts are sorted, but by a structural comparison.)
    if (use_conjunct_shortcut &&
        std::find(x.children().begin(), x.children().end(), y) != x.children().end())
      return true;
    for (const Formula& c : x.children())
      if (implies(c, y, eventual, depth, memo)) return true;
  }
  if (y.is(Op::Or))
    for (const Formula& c : y.children())
      if (implies(x, c, eventual, depth, memo)) return true;
  // Note [operand-wise implications]: an operator implies the same operator (or a weaker
  // one: M => R, U => W) on weaker operands, and G a implies what G of a weaker formula
  // implies (a' R b, a W b', X b).  The implying side requires, step by step, what the
  // implied one requires (the same obligations on the operands, and an eventuality only
  // where the implied one has one with a weaker goal), so dropping the implied conjunct
  // keeps every obligation and promise (Note [dropping implied obligations]).
  // `G p2 & (!p3 R p2)` is then one state, `G p2`.
  const bool operandwise =
      (x.op() == y.op() || (x.is(Op::StrongRelease) && y.is(Op::Release)) ||
       (x.is(Op::Until) && y.is(Op::WeakUntil))) &&
      (x.is(Op::Release) || x.is(Op::StrongRelease) || x.is(Op::Until) ||
       x.is(Op::WeakUntil));
  if (operandwise && implies(x[0], y[0], eventual, depth, memo) &&
      implies(x[1], y[1], eventual, depth, memo))
    return true;
  switch (x.op()) {
    case Op::Always:  // G a => a, G a => G b if a => b
      if (implies(x[0], y, eventual, depth, memo)) return true;
      if (y.is(Op::Always) && implies(x[0], y[0], eventual, depth, memo)) return true;
      // G a => c R b if a => b, G a => a W c, G a => X b if G a => b
      if (y.is(Op::Release) && implies(x[0], y[1], eventual, depth, memo)) return true;
      if (y.is(Op::WeakUntil) && implies(x[0], y[0], eventual, depth, memo)) return true;
      if (y.is(Op::Next) && implies(x, y[0], eventual, depth, memo)) return true;
      break;
    case Op::Next:  // X a => X b if a => b
      if (y.is(Op::Next) && implies(x[0], y[0], eventual, depth, memo)) return true;
      break;
    case Op::Release:        // a R b => b
    case Op::StrongRelease:  // a M b => b
      if (implies(x[1], y, eventual, depth, memo)) return true;
      break;
    case Op::Until:  // a U b => F b
      if (y.is(Op::Eventually) && implies(x[1], y[0], eventual, depth, memo)) return true;
      if (eventual && y.is(Op::Eventually) && implies(x[1], y, eventual, depth, memo)) return true;
      break;
    case Op::Eventually:  // F b => F c if b => c (fulfilling F b fulfils F c); if b => F c
      if (y.is(Op::Eventually) && implies(x[0], y[0], eventual, depth, memo)) return true;
      if (eventual && y.is(Op::Eventually) && implies(x[0], y, eventual, depth, memo)) return true;
      break;
    default:
      break;
  }
  switch (y.op()) {
    case Op::Eventually:  // b => F b
      return implies(x, y[0], eventual, depth, memo);
    case Op::Until:
    case Op::WeakUntil:  // b => a U b, b => a W b
      return implies(x, y[1], eventual, depth, memo);
    default:
      return false;
  }
}

// implies() on the top-level pairs, memoised for one tableau: successor
// conjunctions share most of their conjuncts.  The keys hold the formulas,
// so their ids (node addresses) cannot be reused while cached.
class ImpliesCache {
 public:
  explicit ImpliesCache(bool eventual = false) : eventual_(eventual) {}
  bool operator()(const Formula& x, const Formula& y) {
    // Looked up by the ids (a lookup copied both formulas into a key before); the entry
    // holds the formulas.
    const auto key = std::make_pair(x.id(), y.id());
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second.result;
    bool r = implies(x, y, eventual_, 0, &inner_);
    memo_.emplace(key, Entry{x, y, r});
    return r;
  }

 private:
  struct Hash {
    std::size_t operator()(const std::pair<std::size_t, std::size_t>& p) const noexcept {
      return p.first * 0x9e3779b97f4a7c15ULL ^ p.second;
    }
  };
  struct Entry {
    Formula x, y;  // keep the keys' ids from being reused
    bool result;
  };
  bool eventual_;
  // Both memos only grow and go together (fam_kr-n n = 8: half a million entries below
  // the dominance tests' pairs), so their entries come from one monotonic arena, as in
  // Note [partition arena] (bdd_partition.h); declared first, destroyed last.
  std::pmr::monotonic_buffer_resource arena_;
  std::pmr::unordered_map<std::pair<std::size_t, std::size_t>, Entry, Hash> memo_{&arena_};
  ImpliesMemo inner_{&arena_};  // Note [implication memo]: below the pairs of memo_
};

// Note [dropping implied obligations]: a successor's conjunct implied by
// another one is dropped, but only by the conservative rules above, in
// which the implying conjunct keeps track of the dropped one's
// eventualities (G F a and F a share the promise of F a; a U b fulfils F b
// when it is fulfilled).  A general implication check would be unsound
// here: X F a implies F a, yet replacing F a by a later X F a at every
// step (as G(... X X F a) regenerates it) defers the eventuality forever
// without ever postponing it, and the run would be accepted.
Formula make_conjunction(std::vector<Formula> parts, ImpliesCache& implied) {
  Formula f = Formula::And(std::move(parts));
  if (!f.is(Op::And)) return f;
  const auto& cs = f.children();
  std::vector<bool> dropped(cs.size(), false);
  bool any = false;
  for (std::size_t i = 0; i < cs.size(); ++i)
    for (std::size_t j = 0; j < cs.size() && !dropped[i]; ++j)
      if (j != i && !dropped[j] && implied(cs[j], cs[i])) {
        dropped[i] = true;
        any = true;
      }
  if (!any) return f;
  std::vector<Formula> kept;
  for (std::size_t i = 0; i < cs.size(); ++i)
    if (!dropped[i]) kept.push_back(cs[i]);
  return Formula::And(std::move(kept));
}

enum class TableauError { None, TooManyStates, TooManyAccSets };

// Note [promises per goal]: the tableau has one promise per eventuality e (P(e), an
// acceptance set), or with `goal_promises` one per *goal*, as Spot's ltl2tgba_fm keys its
// promises: e = F b and e = a U b postpone the goal of b, e = a M b the goal of a & b,
// where the goal g of a formula x is a formula with x => F g and g => x at every position
// (goal_of: through U, F, M and disjunctions, so that `(c U !b) U d`, `F !b` and
// `c U !b` all promise F !b).  Edges not postponing any eventuality of a goal are in its
// set.  Sound: an eventuality never fulfilled is postponed at every step from some point,
// so its goal's set is missed from there.  Complete: the run of the tableau's
// completeness argument postpones e only where e's goal is false, and so where g is
// false (g => goal); if g holds infinitely often that run is in g's set infinitely
// often, and if not, no eventuality with goal g can be pending (true) after the last g,
// since e => F g.  Sharing a set lets the simulations see that edges fulfilling one goal
// fulfil every eventuality with that goal: `G(F X X c U (b U X c))`, where both U promise
// F X c, has 6 states and 3 sets with promises per eventuality, and Spot's 5 states and 2
// sets with promises per goal; on the 5 500 formulas of the seed sets of issue #18, 12
// states fewer (docs/automata.md, "Promises per goal").  Neither kind is always smaller
// (`p0 & Xp1 & ((((p4 M p2) R p1) U (Fp0 U Gp4)) M p2)`: 13 states against 14), so
// translate() builds the second as one more variant (Note [rewriting variants]) where two
// eventualities share a goal.  The goal, as F g, is also what Note [dominated moves]
// reads of a promise: a postponement of an eventuality whose goal is a Boolean g false on
// every letter of a class is forced (`G!(((a <-> b) M (Xb W 0)) R ((b M Gd) R b))`, the
// language G F !b: 6 states before, 1 with the postponement of `F !d U !b` under b forced
// as that of `F !b` is).
Formula goal_of(const Formula& x) {
  switch (x.op()) {
    case Op::Until:
      return goal_of(x[1]);
    case Op::Eventually:
      return goal_of(x[0]);
    case Op::StrongRelease:
      return goal_of(Formula::And({x[0], x[1]}));
    case Op::Or: {
      std::vector<Formula> cs;
      for (const Formula& c : x.children()) cs.push_back(goal_of(c));
      return Formula::Or(std::move(cs));
    }
    default:
      return x;
  }
}

// The promise of an eventuality under Note [promises per goal]: F g for its goal g.
Formula promise_key(const Formula& e) { return Formula::F(goal_of(e)); }

// Whether two eventualities of the NNF formula `f` have the same promise under Note
// [promises per goal] (otherwise its tableau is the same with either kind of promise).
bool shares_goals(const Formula& f) {
  std::unordered_set<std::size_t> seen;
  std::unordered_set<Formula> keys;
  std::vector<const Formula*> stack{&f};
  while (!stack.empty()) {
    const Formula* g = stack.back();
    stack.pop_back();
    if (!seen.insert(g->id()).second) continue;
    if ((g->is(Op::Until) || g->is(Op::Eventually) || g->is(Op::StrongRelease)) &&
        !keys.insert(promise_key(*g)).second)
      return true;
    for (const Formula& c : g->children()) stack.push_back(&c);
  }
  return false;
}

// Subsets the Small and Auto modes may spend on a deterministic automaton
// that is only a preference (Deterministic mode uses max_states).
constexpr std::size_t kSmallBudget = 4096;
// Subsets per state of the nondeterministic automaton that a determinisation which is
// kept only when no larger may explore (the powerset before Moore minimisation is rarely
// more than a few times the minimal automaton).
constexpr std::size_t kSubsetsPerState = 4;
// Subsets every such budget allows whatever the size of the automaton.
constexpr std::size_t kSmallSlack = 16;

// Note [symbolic expansion]:
// For a formula in negation normal form, tr(f) is a BDD over proposition
// variables, next variables N(g) ("g must hold in the next state") and
// promise variables P(e) ("the eventuality e is postponed"):
//   tr(X g)   = N(g)
//   tr(F b)   = tr(b) | N(F b) & P(F b)
//   tr(G b)   = tr(b) & N(G b)
//   tr(a U b) = tr(b) | tr(a) & N(a U b) & P(a U b)
//   tr(a W b) = tr(b) | tr(a) & N(a W b)
//   tr(a R b) = tr(b) & (tr(a) | N(a R b))
//   tr(a M b) = tr(b) & (tr(a) | N(a M b) & P(a M b))
// (Couvreur FM'99, Sec. 3; Duret-Lutz & Poitrenaud MASCOTS'04).  tr is
// monotone in the N and P variables, so each cube of an irredundant cover,
// read as "letters of its proposition part, go to the conjunction of the g
// with N(g) in the cube, postponing the e with P(e) in the cube", is a
// transition, and every model is covered by a transition with no more
// obligations and no more postponements.  The edge belongs to the
// acceptance set of e iff it does not postpone e: a run is accepting iff no
// eventuality is postponed forever.
class Tableau {
 public:
  // Without `named`, states get no names (the containment oracle only asks for
  // emptiness, and printing every state formula was a twentieth of its work).
  Tableau(std::shared_ptr<PropDict> dict, std::size_t max_states, bool rewrite = true,
          bool named = true)
      : dict_(std::move(dict)),
        max_states_(max_states),
        rewrite_(rewrite),
        named_(named),
        aut_(dict_),
        simplifier_(dict_) {}

  // `prepared`, if given, is the formula to start from (already rewritten
  // and in negation normal form); `original` names the automaton.
  TableauError build(const Formula& original, const Formula* prepared = nullptr) {
    for (const std::string& ap : original.atomic_propositions()) aut_.add_ap(ap);
    if (named_) aut_.name = ltl::to_string(original);
    Formula init = prepared   ? *prepared
                   : rewrite_ ? simplifier_.simplify(original)
                              : ltl::to_nnf(original);
    StateId s0 = state_of(init);
    aut_.set_initial(s0);
    std::vector<std::tuple<StateId, StateId, AccMarks, bdd>> edges;  // promised marks
    while (!queue_.empty()) {
      if (error_ != TableauError::None) return error_;
      StateId s = queue_.front();
      queue_.pop_front();
      const std::vector<Move>* out = moves(s);
      if (out == nullptr) return error_;
      for (const Move& m : *out) edges.emplace_back(s, m.dst, m.promised, m.guard);
      detail::check_edge_budget(edges.size());
    }
    aut_.set_num_acc_sets(num_eventualities_);
    const AccMarks all = aut_.all_acc();
    for (auto& [s, d, p, g] : edges) aut_.new_edge(s, d, g, all & ~p);
    return TableauError::None;
  }

  // Note [tableau in context]: the product of the formula's tableau with
  // `context`, explored from the pair of initial states, where the tableau
  // side is expanded only in the states the product reaches: letters that
  // the context forbids never create tableau states.  Acceptance sets: the
  // context's, then one per eventuality.  The result is in `product()`.
  TableauError build_in_context(const Formula& original, const Formula& prepared,
                                const Automaton& context) {
    Automaton& prod = product_;
    for (std::size_t ap : context.aps()) prod.add_ap(ap);
    for (const std::string& ap : original.atomic_propositions()) prod.add_ap(ap);
    prod.name = ltl::to_string(original);
    const unsigned kc = context.num_acc_sets();
    const bool named = !context.state_names.empty();
    std::map<std::pair<StateId, StateId>, StateId> index;
    std::deque<std::pair<StateId, StateId>> todo;
    auto get = [&](StateId f, StateId c) -> std::optional<StateId> {
      auto it = index.find({f, c});
      if (it != index.end()) return it->second;
      check_cancel();  // once per product state
      if (index.size() >= max_states_) {
        error_ = TableauError::TooManyStates;
        return std::nullopt;
      }
      StateId id = prod.new_state();
      index.emplace(std::make_pair(f, c), id);
      const std::string& fn = aut_.state_names[f];
      const std::string cn = named ? context.state_names[c] : std::string("true");
      auto paren = [](const std::string& n) {
        return n.find(' ') != std::string::npos ? "(" + n + ")" : n;
      };
      prod.state_names.push_back(cn == "true" ? fn : paren(fn) + " & " + paren(cn));
      todo.emplace_back(f, c);
      return id;
    };
    // Note [expansion in context]: the tableau's states are expanded under the letters
    // the context allows in the product state (the union of the context state's guards):
    // tr(f) & care is computed with care conjoined at every leaf, so no intermediate BDD
    // covers letters the context forbids.  Unrestricted, the expansion of a disjunction
    // of k terms `a_i & S_i` (S_i over the next-state and promise variables of term i)
    // needs a node per subset of the true a_i with the propositions above the scratch
    // variables, and has as many letter classes (fam_kr-n n = 6: 2^12 per state, and the
    // BDD node cap exhausted); the context of fam_kr-n's last conjunct allows one a_i at
    // a time.  States are then identified by their formula only (Note [canonical
    // states] needs the unrestricted expansion); the simplification merges the
    // equivalent ones.
    in_context_ = true;
    StateId f0 = state_of(prepared);
    if (error_ != TableauError::None) return error_;
    for (StateId c0 : context.initial_states()) {
      auto id = get(f0, c0);
      if (!id) return error_;
      prod.add_initial(*id);
    }
    struct Pending {
      StateId src, dst;
      bdd guard;
      AccMarks promised, context_marks;
    };
    std::vector<Pending> edges;
    while (!todo.empty()) {
      auto [f, c] = todo.front();
      todo.pop_front();
      const StateId src = index.at({f, c});
      bdd care = bddfalse;
      for (EdgeId ce : context.out(c)) care |= context.edge(ce).cond;
      const std::vector<Move>* out = moves_under(f, care);
      if (out == nullptr) return error_;
      for (const Move& m : *out) {
        for (EdgeId ce : context.out(c)) {
          const Edge& e = context.edge(ce);
          bdd g = m.guard & e.cond;
          if (g == bddfalse) continue;
          auto dst = get(m.dst, e.dst);
          if (!dst) return error_;
          edges.push_back({src, *dst, g, m.promised, e.acc});
          detail::check_edge_budget(edges.size());
        }
      }
    }
    if (kc + num_eventualities_ > kMaxAccSets) return TableauError::TooManyAccSets;
    prod.set_num_acc_sets(kc + num_eventualities_);
    const AccMarks all_t = num_eventualities_ >= kMaxAccSets
                               ? ~AccMarks{0}
                               : ((AccMarks{1} << num_eventualities_) - 1);
    for (const Pending& e : edges)
      prod.new_edge(e.src, e.dst, e.guard,
                    e.context_marks | (kc >= kMaxAccSets ? 0 : ((all_t & ~e.promised) << kc)));
    return TableauError::None;
  }

  Automaton& automaton() { return aut_; }
  Automaton& product() { return product_; }
  // Note [promises per goal]: one promise (acceptance set) per goal instead of per
  // eventuality; set before build().
  void set_goal_promises(bool on) { goal_promises_ = on; }
  // The most BDD nodes the expansions of the states build() creates may have in all
  // (Note [expansion budget]); beyond it, build() stops with TooManyStates.
  void set_expansion_budget(std::size_t nodes) { expansion_budget_ = nodes; }

 private:
  struct Scratch {
    Formula f;
    bool is_promise = false;
    unsigned acc = 0;
  };

  // One transition of a formula state: letters, destination, postponed
  // eventualities.
  struct Move {
    StateId dst;
    AccMarks promised;
    bdd guard;
  };

  // The transitions of formula state `s` (memoised), or nullptr on error.
  const std::vector<Move>* moves(StateId s) {
    if (s < moves_.size() && moves_[s]) return &*moves_[s];
    std::optional<std::vector<Move>> out = moves_of(expansions_[s]);
    if (!out) return nullptr;
    if (moves_.size() <= s) moves_.resize(s + 1);
    moves_[s] = std::move(*out);
    return &*moves_[s];
  }

  // The transitions of formula state `s` on the letters of `care` (Note [expansion in
  // context]), memoised per (state, care), or nullptr on error.
  const std::vector<Move>* moves_under(StateId s, const bdd& care) {
    auto key = std::make_pair(s, care.id());
    auto it = moves_under_.find(key);
    if (it != moves_under_.end()) return &it->second.second;
    care_ = care;
    bdd e = tr(formulas_[s]);
    care_ = bddtrue;
    if (error_ != TableauError::None) return nullptr;
    std::optional<std::vector<Move>> out = moves_of(e);
    if (!out) return nullptr;
    auto [pos, fresh] = moves_under_.emplace(key, std::make_pair(care, std::move(*out)));
    (void)fresh;
    return &pos->second.second;
  }

  // Note [dominated moves]: within one letter class, a cube whose destination formula
  // implies another cube's destination (`implies` with eventual rules) and which
  // postpones a superset of its eventualities is dropped: its edge is a little brother
  // of the other (Somenzi & Bloem, CAV 2000), removed before its destination is built.
  // The language is kept: every accepted word has a run that, at each step, goes to
  // obligations true on the rest of the word and postpones only eventualities whose goal
  // (Note [promises per goal]) is false now (the run the tableau's completeness argument
  // builds); replacing a step of it by a dominating one keeps both properties, since the
  // dominating destination is implied and its postponements are among the step's or
  // have a goal false now, so every eventuality postponed forever would have a goal
  // false forever while true.
  // fam_kr-n: at `d`, every pending F(d & F a_i) may either be fulfilled (go to F a_i)
  // or postponed, 2^k moves for k pending ones; only fulfilling all is kept.
  std::optional<std::vector<Move>> moves_of(const bdd& e) {
    std::vector<Move> out;
    std::map<std::pair<StateId, AccMarks>, std::size_t> out_index;
    std::vector<std::pair<Formula, AccMarks>> targets;
    std::vector<std::size_t> kept;
    isop_->bound();  // (no cover of an earlier call is in use)
    for (const auto& [guard, cof] : partition_.classes(e)) {
      const Isop::Result& cover = isop_->run(cof, cof);
      targets.clear();
      for (const bdd& cube : cover.cubes) {
        auto target = resolve_cube(cube);
        if (error_ != TableauError::None) return std::nullopt;
        if (std::find(targets.begin(), targets.end(), target) == targets.end())
          targets.push_back(std::move(target));
      }
      // Survivors: a target dominated by a kept one is dropped, a kept one dominated by
      // a new one goes (so every dropped target has a kept dominator, directly or
      // through a chain, and equivalent targets keep the first).
      kept.clear();
      for (std::size_t t = 0; t < targets.size(); ++t) {
        bool dominated = false;
        for (std::size_t k : kept)
          if (dominates(targets[k], targets[t], guard)) {
            dominated = true;
            break;
          }
        if (dominated) continue;
        std::erase_if(kept,
                      [&](std::size_t k) { return dominates(targets[t], targets[k], guard); });
        kept.push_back(t);
      }
      std::sort(kept.begin(), kept.end());
      for (std::size_t t : kept) {
        StateId d = state_of(targets[t].first);
        if (error_ != TableauError::None) return std::nullopt;
        auto [it, fresh] = out_index.emplace(std::make_pair(d, targets[t].second), out.size());
        if (fresh)
          out.push_back({d, targets[t].second, guard});
        else
          out[it->second].guard |= guard;
      }
    }
    return out;
  }

  // Whether move `a` dominates move `b` on the letters `guard` (Note [dominated moves]):
  // b's destination implies a's, and each promise a makes is made by b too, or is some
  // F p (the goal of its eventualities, Note [promises per goal]) with p Boolean, false
  // on every letter of `guard`, that a's destination implies (so F p holds now while p
  // does not): `c U p` postponed under !p as well as `F p`.
  // (The test on the shape of the extra postponements comes first: it needs neither a
  // BDD nor the implication cache, and on fam_kr-n it settles most pairs, whose
  // implication tests and cache entries took a fifth of the translation.)
  bool dominates(const std::pair<Formula, AccMarks>& a, const std::pair<Formula, AccMarks>& b,
                 const bdd& guard) {
    const AccMarks extra = a.second & ~b.second;
    for (AccMarks x = extra; x != 0; x &= x - 1) {
      const Formula& e = promise_formula_[static_cast<unsigned>(std::countr_zero(x))];
      if (!e.is(Op::Eventually) || !e[0].is_boolean()) return false;
    }
    if (!dominates_(b.first, a.first)) return false;
    for (AccMarks x = extra; x != 0; x &= x - 1) {
      const Formula& e = promise_formula_[static_cast<unsigned>(std::countr_zero(x))];
      if ((guard & tr(e[0])) != bddfalse || !dominates_(a.first, e)) return false;
    }
    return true;
  }

  // Destination formula and postponed eventualities of a cube over scratch variables.
  std::pair<Formula, AccMarks> resolve_cube(const bdd& cube) {
    auto memo = cube_memo_.find(cube.id());
    if (memo != cube_memo_.end()) return memo->second.second;
    std::vector<Formula> next;
    AccMarks promised = 0;
    for (bdd c = cube; c != bddtrue;) {
      int v = bdd_var(c);
      bool positive = bdd_low(c) == bddfalse;
      auto it = scratch_of_var_.find(v);
      if (it == scratch_of_var_.end())
        throw InvalidArgument("translate: internal error (proposition in a cofactor)");
      if (positive) {
        const Scratch& sc = scratch_[it->second];
        if (sc.is_promise)
          promised |= AccMarks{1} << sc.acc;
        else
          next.push_back(sc.f);
      }
      c = positive ? bdd_high(c) : bdd_low(c);
    }
    auto result = std::make_pair(make_conjunction(std::move(next), implied_), promised);
    cube_memo_.emplace(cube.id(), std::make_pair(cube, result));
    return result;
  }

  StateId state_of(const Formula& f) {
    auto it = state_index_.find(f);
    if (it != state_index_.end()) return it->second;
    // Note [canonical states]: two state formulas with the same expansion
    // tr(f) have the same edges (same letters, successors and postponed
    // eventualities), so they are one state (as Spot's formula_canonizer).
    check_cancel();  // once per new tableau state
    bdd expansion = bddtrue;
    if (!in_context_) {
      expansion = tr(f);
      if (error_ != TableauError::None) return 0;
      expansion_nodes_ += static_cast<std::size_t>(bdd_nodecount(expansion));
      if (expansion_nodes_ > expansion_budget_) {
        error_ = TableauError::TooManyStates;
        return 0;
      }
      auto same = state_of_expansion_.find(expansion.id());
      if (same != state_of_expansion_.end()) {
        state_index_.emplace(f, same->second);
        return same->second;
      }
    }
    if (formulas_.size() >= max_states_) {
      error_ = TableauError::TooManyStates;
      return 0;
    }
    StateId s = aut_.new_state();
    state_index_.emplace(f, s);
    if (!in_context_) state_of_expansion_.emplace(expansion.id(), s);
    expansions_.push_back(expansion);
    formulas_.push_back(f);
    if (named_) aut_.state_names.push_back(ltl::to_string(f));
    queue_.push_back(s);
    return s;
  }

  // The promise variable of eventuality `e` (Note [promises per goal]).
  bdd promise(const Formula& e) {
    if (!goal_promises_) return scratch(e, true);
    return scratch(promise_key(e), true, &e);
  }

  // `first`: the eventuality a new promise is recorded for (Note [dominated moves]), if not
  // `f` itself.
  bdd scratch(const Formula& f, bool promise, const Formula* first = nullptr) {
    auto& table = promise ? promise_var_ : next_var_;
    auto it = table.find(f);
    if (it != table.end()) return bdd_ithvar(it->second);
    Scratch sc{f, promise, 0};
    if (promise) {
      if (num_eventualities_ >= kMaxAccSets) {
        error_ = TableauError::TooManyAccSets;
        return bddfalse;
      }
      sc.acc = num_eventualities_++;
      promise_formula_.push_back(promise_key(first ? *first : f));
    }
    int v = detail::scratch_var(scratch_.size());
    scratch_of_var_.emplace(v, scratch_.size());
    scratch_.push_back(sc);
    table.emplace(f, v);
    return bdd_ithvar(v);
  }

  // tr(f) & care_ (care_ is true outside moves_under), memoised per care set.
  bdd tr(const Formula& f) {
    auto& memo = care_ == bddtrue ? memo_ : care_memo_[care_.id()];
    auto it = memo.find(f);
    if (it != memo.end()) return it->second;
    bdd r;
    switch (f.op()) {
      case Op::False:
        r = bddfalse;
        break;
      case Op::True:
        r = care_;
        break;
      case Op::Ap:
        r = care_ & dict_->literal(dict_->intern(f.ap_name()));
        break;
      case Op::Not:
        if (!f[0].is(Op::Ap)) throw InvalidArgument("translate: formula not in NNF");
        r = care_ & !dict_->literal(dict_->intern(f[0].ap_name()));
        break;
      // A poll per operand: one state's expansion can take seconds by itself (the
      // whole tableau of `F p0 & ... & F p29` spends them in its initial state's
      // conjunction, until the node cap stops it), and Ctrl-C must not wait for it.
      // (Every tr(c) is below care_, so the conjunction starts from the first operand's
      // instead of from care_: one BDD traversal of care_ less per conjunction.)
      case Op::And: {
        bool first = true;
        for (const Formula& c : f.children()) {
          check_cancel();
          if (first)
            r = tr(c);
          else
            r &= tr(c);
          first = false;
        }
        if (first) r = care_;
        break;
      }
      case Op::Or:
        r = bddfalse;
        for (const Formula& c : f.children()) {
          check_cancel();
          r |= tr(c);
        }
        break;
      case Op::Next:
        r = care_ & scratch(f[0], false);
        break;
      case Op::Eventually:
        r = tr(f[0]) | (care_ & scratch(f, false) & promise(f));
        break;
      case Op::Always:
        r = tr(f[0]) & scratch(f, false);
        break;
      case Op::Until:
        r = tr(f[1]) | (tr(f[0]) & scratch(f, false) & promise(f));
        break;
      case Op::WeakUntil:
        r = tr(f[1]) | (tr(f[0]) & scratch(f, false));
        break;
      case Op::Release:
        r = tr(f[1]) & (tr(f[0]) | scratch(f, false));
        break;
      case Op::StrongRelease:
        r = tr(f[1]) & (tr(f[0]) | (scratch(f, false) & promise(f)));
        break;
      default:
        throw InvalidArgument("translate: formula not in NNF");
    }
    // (tr may have added to care_memo_: look the memo up again.)
    (care_ == bddtrue ? memo_ : care_memo_[care_.id()]).emplace(f, r);
    return r;
  }

  std::shared_ptr<PropDict> dict_;
  std::size_t max_states_;
  bool rewrite_;
  bool named_ = true;
  Automaton aut_;
  Automaton product_{dict_};
  std::deque<std::optional<std::vector<Move>>> moves_;  // deque: stable references
  std::unordered_map<Formula, StateId> state_index_;
  LtlSimplifier simplifier_;
  ImpliesCache implied_;
  std::unordered_map<int, StateId> state_of_expansion_;  // keyed by BDD id
  std::vector<bdd> expansions_;                          // keeps those ids alive
  std::vector<Formula> formulas_;
  std::deque<StateId> queue_;
  std::unordered_map<Formula, bdd> memo_;
  // Note [expansion in context]: the letters the current expansion is restricted to, the
  // expansions per care set (keyed by the care set's BDD id, kept alive by moves_under_'s
  // values), and the transitions per (state, care set).
  bdd care_ = bddtrue;
  bool in_context_ = false;
  std::unordered_map<int, std::unordered_map<Formula, bdd>> care_memo_;
  std::map<std::pair<StateId, int>, std::pair<bdd, std::vector<Move>>> moves_under_;
  detail::LetterPartition partition_;
  ImpliesCache dominates_{true};
  std::vector<Formula> promise_formula_;  // by acceptance set: F of its goal
  std::unordered_map<int, std::pair<bdd, std::pair<Formula, AccMarks>>> cube_memo_;
  Isop own_isop_;
  Isop* isop_ = shared_covers ? &Isop::shared() : &own_isop_;  // Note [shared covers]
  std::unordered_map<Formula, int> next_var_, promise_var_;
  std::map<int, std::size_t> scratch_of_var_;
  std::vector<Scratch> scratch_;
  unsigned num_eventualities_ = 0;
  std::size_t expansion_nodes_ = 0;
  std::size_t expansion_budget_ = static_cast<std::size_t>(-1);
  TableauError error_ = TableauError::None;
  bool goal_promises_ = false;
};

}  // namespace

namespace detail {
bool implies_for_testing(const ltl::Formula& x, const ltl::Formula& y, bool eventual,
                         bool conjunct_shortcut) {
  const bool previous = use_conjunct_shortcut;
  use_conjunct_shortcut = conjunct_shortcut;
  ImpliesMemo memo;
  const bool r = implies(x, y, eventual, 0, &memo);
  use_conjunct_shortcut = previous;
  return r;
}
}  // namespace detail

namespace {

void fail(TranslateResult& res, TranslateStatus st, std::string message) {
  res.status = st;
  res.diagnostics.error(to_string(st), SourceRange{}, std::move(message));
}

}  // namespace

void detail::set_shared_covers(bool on) { shared_covers = on; }
void detail::set_shared_variant_tableaux(bool on) { shared_variant_tableaux = on; }
void detail::set_goal_promises_everywhere(bool on) { goal_promises_everywhere = on; }
void detail::set_split_prediction(bool on) { split_prediction = on; }

namespace {

// The simplified automaton of one prepared (rewritten, NNF) formula in
// `context` (Note [tableau in context]), or nullopt beyond `max_states` or
// kMaxAccSets acceptance sets.  A result without acceptance sets (a safety
// property) becomes its minimal deterministic automaton when that is no
// larger: products of deterministic parts stay small.
std::optional<Automaton> part_in_context(const Formula& part, const Automaton& context,
                                         const std::shared_ptr<PropDict>& dict,
                                         std::size_t max_states, bool backward_pruning,
                                         bool* backward_pruned, bool backward_first,
                                         bool goal_promises) {
  Tableau t(dict, max_states, false);
  t.set_goal_promises(goal_promises);
  if (t.build_in_context(part, part, context) != TableauError::None) return std::nullopt;
  Automaton a = simplify(t.product(), backward_pruning, backward_pruned, backward_first);
  if (a.num_acc_sets() == 0) {
    // The deterministic automaton is kept only when it is no larger, so the subset
    // construction may stop once it has explored a few times as many subsets as `a` has
    // states (a budget of kSmallBudget made a phase chain of n phases, n states, build
    // all 2^n - 1 subsets here before giving up; docs/automata.md, "Phase chains").
    const std::size_t budget =
        std::min({max_states, kSmallBudget, kSubsetsPerState * a.num_states() + kSmallSlack});
    auto det = determinize_safety(a, budget);
    if (det && det->num_states() <= a.num_states()) {
      Automaton d = std::move(*det);
      d.name = a.name;
      return d;
    }
  }
  return a;
}

// Distinct eventualities (U, F, M subformulas) of an NNF formula: each is
// one acceptance set, and pending ones multiply the tableau's states.
std::size_t eventualities(const Formula& f) {
  std::unordered_set<std::size_t> seen, ev;
  std::vector<const Formula*> stack{&f};
  while (!stack.empty()) {
    const Formula* g = stack.back();
    stack.pop_back();
    if (!seen.insert(g->id()).second) continue;
    if (g->is(Op::Until) || g->is(Op::Eventually) || g->is(Op::StrongRelease)) ev.insert(g->id());
    for (const Formula& c : g->children()) stack.push_back(&c);
  }
  return ev.size();
}

// Rank of a conjunct in the product order: invariants first (they restrict
// the letters every later product explores), then the rest with the fewest
// eventualities first (the product is pruned before the hardest part).
int conjunct_rank(const Formula& f) {
  if (f.is_boolean()) return 0;
  if (f.is_syntactic_safety()) return 1;
  return 2;
}

// Note [conjunctions]: a conjunction is also translated part by part: the
// parts, invariants first, are added one at a time, each by its tableau in
// the context of the automaton of the parts before it (Note [tableau in
// context]), which is simplified (and determinized when it is a safety
// property) before the next part.  Letters the earlier parts forbid never
// create tableau states of the later ones, and states that cannot reach
// acceptance go as soon as the parts that kill them are in (fam_kr-n: the
// tableau of the whole formula explores thousands of such states, and its
// largest conjunct alone is exponential; fam_gh-r: seven 3-state parts,
// reduced after each step).  translate() keeps the smaller
// of this and the tableau of the whole formula.  nullopt when an
// intermediate product exceeds `max_states` or kMaxAccSets acceptance sets.
// `*backward_pruned` and `backward_first` as for simplify().
std::optional<Automaton> translate_conjunction(const Formula& prepared, const Formula& original,
                                               const std::shared_ptr<PropDict>& dict,
                                               std::size_t max_states, bool backward_pruning,
                                               bool* backward_pruned, bool backward_first,
                                               bool goal_promises) {
  std::vector<Formula> parts = prepared.children();
  std::vector<std::tuple<int, std::size_t, std::size_t, std::size_t>> key;
  for (std::size_t i = 0; i < parts.size(); ++i)
    key.emplace_back(conjunct_rank(parts[i]), eventualities(parts[i]), parts[i].tree_size(), i);
  std::sort(key.begin(), key.end());
  std::vector<Formula> ordered;
  for (auto& k : key) ordered.push_back(parts[std::get<3>(k)]);
  parts = std::move(ordered);
  // The context starts as the automaton of `true`.
  std::optional<Automaton> acc;
  {
    Automaton top(dict);
    top.new_state();
    top.set_initial(0);
    top.new_edge(0, 0, bddtrue);
    top.state_names = {"true"};
    acc = std::move(top);
  }
  for (const Formula& p : parts) {
    acc = part_in_context(p, *acc, dict, max_states, backward_pruning, backward_pruned,
                          backward_first, goal_promises);
    if (!acc) return std::nullopt;
  }
  // The formula's proposition order (the product lists the parts' ones).
  Automaton out(dict);
  for (const std::string& ap : original.atomic_propositions()) out.add_ap(ap);
  for (std::size_t ap : acc->aps()) out.add_ap(ap);
  out.set_num_acc_sets(acc->num_acc_sets());
  out.name = ltl::to_string(original);
  out.state_names = acc->state_names;
  out.new_states(acc->num_states());
  for (StateId s : acc->initial_states()) out.add_initial(s);
  for (const Edge& e : acc->edges()) out.new_edge(e.src, e.dst, e.cond, e.acc);
  return canonical(out);
}

}  // namespace

namespace {

// Note [containment checks]: the rewriting may ask whether L(f) ⊆ L(g)
// for small subformulas; the answer is the emptiness of A(f) x A(!g),
// both the pruned, unrewritten tableaux (cached per formula).  A tableau
// over its budget answers "unknown", which the rules read as false.
//
// Note [containment cache]: the rewriting variants of one formula ask most
// questions again, and the formulas of a batch share small subformulas, so
// the tableaux and the emptiness answers are also kept by an OracleCache that
// outlives one translation (one per PropDict: the automata's guards are over
// its variables).  The answers must be those a fresh oracle would give, and a
// fresh oracle's answers depend on its budget (what it has spent so far in
// this translation), so the cache replays the spending: a reused tableau
// costs what building it cost, and it is reused only when building it now
// would give the same result (a tableau of n states is built by any budget of
// at least n; a failed one only by the same budget).  Emptiness of a product
// is the same whenever its operands are, and the budget test before it is
// made as without the cache.
class OracleCache {
 public:
  struct Entry {
    std::optional<Automaton> aut;  // pruned; none if the build failed
    TableauError error = TableauError::None;
    std::size_t states = 0;  // tableau states built (all of them, or up to the budget)
    std::size_t budget = 0;  // the budget it was built with
  };
  // The process's cache for `dict`, emptied when another dict comes or it has grown past
  // its bound; null while an oracle of an enclosing translation uses it (the caller then
  // keeps a cache of its own).
  static OracleCache* shared(const std::shared_ptr<PropDict>& dict) {
    // Leaked on purpose, like the formulas' unique table: it holds BDDs, which must not
    // be released after BuDDy is shut down at exit.
    static OracleCache* cache = new OracleCache();
    if (cache->in_use_) return nullptr;
    // (A build that fits one edge budget may throw TooManyEdges under a smaller one.)
    if (cache->dict_ != dict || cache->edge_budget_ != detail::edge_budget() ||
        cache->tableaux_.size() + cache->empty_.size() > kMaxEntries) {
      cache->tableaux_.clear();
      cache->empty_.clear();
      cache->negations_.clear();
      cache->dict_ = dict;
      cache->edge_budget_ = detail::edge_budget();
    }
    return cache;
  }
  // Marks the cache used by one oracle for its lifetime.
  void acquire() { in_use_ = true; }
  void release() { in_use_ = false; }
  Entry* entry(const Formula& f) {
    auto it = tableaux_.find(f);
    return it == tableaux_.end() ? nullptr : &it->second;
  }
  // (Entries are never replaced while a translation points to them: a translation
  // looks a formula up here once, then in its own map.)
  Entry& store(const Formula& f, Entry e) { return tableaux_[f] = std::move(e); }
  const Formula& negation(const Formula& g) {
    auto it = negations_.find(g);
    if (it == negations_.end()) it = negations_.emplace(g, ltl::to_nnf(Formula::Not(g))).first;
    return it->second;
  }
  std::optional<bool> empty(const Formula& f, const Formula& g) const {
    auto it = empty_.find({f, g});
    if (it == empty_.end()) return std::nullopt;
    return it->second;
  }
  void set_empty(const Formula& f, const Formula& g, bool e) {
    empty_.emplace(std::make_pair(f, g), e);
  }

 private:
  // Bound on the tableaux and answers kept (each tableau has at most 256 states).
  static constexpr std::size_t kMaxEntries = 1u << 14;
  struct PairHash {
    std::size_t operator()(const std::pair<Formula, Formula>& p) const noexcept {
      return p.first.id() * 0x9e3779b97f4a7c15ULL ^ p.second.id();
    }
  };
  std::shared_ptr<PropDict> dict_;
  std::size_t edge_budget_ = 0;
  bool in_use_ = false;
  std::unordered_map<Formula, Entry> tableaux_;
  std::unordered_map<Formula, Formula> negations_;
  std::unordered_map<std::pair<Formula, Formula>, bool, PairHash> empty_;
};

class ContainmentOracle {
 public:
  explicit ContainmentOracle(std::shared_ptr<PropDict> dict) : dict_(std::move(dict)) {
    if (OracleCache* c = OracleCache::shared(dict_)) {
      shared_ = c;
      shared_->acquire();
    } else {
      own_.emplace();
      shared_ = &*own_;
    }
  }
  ~ContainmentOracle() {
    if (!own_) shared_->release();
  }
  ContainmentOracle(const ContainmentOracle&) = delete;
  ContainmentOracle& operator=(const ContainmentOracle&) = delete;
  // Note [split rules met] (ltl_simplify.cpp; translate()): whether the questions asked
  // so far, asked again twice, get the same answers.  They do when no answer so far was
  // the budget's and the budget covers two more rounds of their products: every tableau
  // they need is then kept (cache_), and only the products are paid again.
  bool can_repeat_twice() const {
    return !refused_ && spent_ + 2 * products_ <= kTotalBudget;
  }
  bool operator()(const Formula& f, const Formula& g) {
    const Automaton* a = automaton(f);
    const Formula& not_g = shared_->negation(g);
    const Automaton* ng = a ? automaton(not_g) : nullptr;
    if (!a || !ng || a->num_acc_sets() + ng->num_acc_sets() > kMaxAccSets) return false;
    // The product's size is paid from the same budget (the product was once built whole;
    // its emptiness is now decided on the fly, Note [product emptiness] in emptiness.cpp).
    const std::size_t size = a->num_states() * ng->num_states();
    if (size > kTotalBudget - std::min(spent_, kTotalBudget)) {
      refused_ = true;
      return false;
    }
    spent_ += size;
    products_ += size;
    if (std::optional<bool> known = shared_->empty(f, not_g)) return *known;
    const bool e = is_empty_product(*a, *ng);
    shared_->set_empty(f, not_g, e);
    return e;
  }

 private:
  static constexpr std::size_t kBudget = 256;
  // Tableau states the oracle may build in one translation, over all its checks.  The
  // checks are a refinement of the rewriting, and each one that ends over kBudget costs
  // kBudget tableau states for nothing: on a phase chain (docs/automata.md, "Phase
  // chains") every suffix's negation is exponential, and 400 such checks took 5 s
  // before the translation proper began.  Beyond this total the oracle answers
  // "unknown" (false), as for a tableau over its budget.
  static constexpr std::size_t kTotalBudget = 2048;
  const Automaton* automaton(const Formula& f) {
    auto it = cache_.find(f);
    if (it != cache_.end()) return it->second;
    if (spent_ >= kTotalBudget) {
      refused_ = true;
      return nullptr;  // not cached: the answer is the budget's
    }
    const std::size_t budget = std::min(kBudget, kTotalBudget - spent_);
    // Note [containment cache]: what building the tableau with this budget would give.
    // The tableau is explored in the same order whatever the budget, and the build
    // stops with TooManyStates exactly when it is about to create state `budget` + 1:
    // a tableau of n states is built by a budget b >= n, and a budget b < n stops
    // after b states, as does any b <= B for a build that stopped at budget B.
    const Automaton* a = nullptr;
    std::size_t charged = 0;
    OracleCache::Entry* known = shared_->entry(f);
    if (known && known->error == TableauError::None && known->states <= budget) {
      a = &*known->aut;
      charged = known->states;
    } else if (known &&
               (known->error == TableauError::None ||
                (known->error == TableauError::TooManyStates && budget <= known->budget))) {
      charged = budget;
    } else if (known && known->error == TableauError::TooManyAccSets && budget == known->budget) {
      charged = known->states;
    } else {
      OracleCache::Entry fresh;
      Tableau t(dict_, budget, false, false);
      fresh.error = t.build(f, &f);
      fresh.states = t.automaton().num_states();
      fresh.budget = budget;
      if (fresh.error == TableauError::None) fresh.aut = prune(t.automaton());
      known = &shared_->store(f, std::move(fresh));
      a = known->aut ? &*known->aut : nullptr;
      charged = known->states;
    }
    spent_ += std::max<std::size_t>(1, charged);
    cache_.emplace(f, a);
    return a;
  }
  std::shared_ptr<PropDict> dict_;
  OracleCache* shared_ = nullptr;
  std::optional<OracleCache> own_;
  std::unordered_map<Formula, const Automaton*> cache_;
  std::size_t spent_ = 0;
  std::size_t products_ = 0;  // of spent_, the products' sizes
  bool refused_ = false;      // an answer was the budget's
};

}  // namespace

namespace {

// Note [expansion budget] (build_tgba): BDD nodes of the whole formula's expansions, per
// edge of the part-by-part automaton, and in addition.
constexpr std::size_t kExpansionNodesPerEdge = 64;
constexpr std::size_t kExpansionNodesSlack = 4096;

// Formulas up to this size are translated from every rewriting variant,
// unless the first variant's TGBA has more than kMaxVariantStates states:
// the variants differ on small automata (on the 500 random formulas of
// bench/formulas/random.ltl, whose automata have at most 55 states), never
// on the parametrised families, where each costs as much as the first
// (fam_and-f n = 8: 2.7 s per variant).
constexpr std::size_t kMaxVariantSize = 60;
constexpr std::size_t kMaxVariantStates = 128;
// The candidate simplified backward simulation first (Note [simulation order]) is built
// for formulas up to this size: on bench/formulas/random.ltl it takes 8 states off
// (2 823 instead of 2 831) for about 10 % more CPU time, and no formula of the fresh
// seed sets it made smaller had more nodes, while up to 60 it doubled the time of
// fam_ccj-alpha n <= 7 (0.29 s to 0.60 s) and slowed fam_gh-r by 60 %.  The same order
// for the other variants took 2 more states off 2 000 fresh formulas for three times
// the added CPU time.
constexpr std::size_t kMaxBackwardFirstSize = 30;

struct TgbaCandidate {
  std::optional<Automaton> aut;
  TableauError error = TableauError::None;
  bool composed = false;
  // Whether a backward simulation with pruning removed letters (simplify()'s
  // `backward_pruned`): while it did not, the candidate is the one without pruning.
  bool backward_pruned = false;
  // Not built: no smaller than an earlier candidate (Note [variant tableaux]).
  bool dominated = false;
};

// Note [variant tableaux]: where no part-by-part construction competes (`prepared` is
// not a conjunction), a variant's candidate is simplify() of the whole formula's tableau,
// and that tableau is a function of `prepared` (the budgets are the translation's).  So
// the tableaux built so far are kept for the variants after them: the plain rewriting's
// variant without backward pruning starts from the tableau of the one with it.  And
// simplify()'s result is a function of its input apart from the state names, which only
// name (Note [simulation memo] in simplify.cpp): a candidate whose tableau is, but for
// the names, the one of an earlier candidate with the same pruning and simulation order
// has an automaton of the same size, which does not beat the best one so far (a later
// candidate must be strictly smaller), so it is not simplified; nor is its
// backward_pruned flag computed again.  (On the first 100 formulas of bench/formulas/random.ltl in a batch: 869.1 M
// instructions before, 842.2 M after.)
// (Translate.SharedVariantTableauxChangeNoAutomaton compares with the path without.)
struct VariantTableaux {
  struct Built {
    Formula prepared;
    Automaton tableau;
    bool backward_pruning;
    bool backward_first;
    bool goal_promises;
    bool simplified = false;  // (tableau, backward_pruning, backward_first) was simplified
    bool backward_pruned = false;
  };
  std::vector<Built> built;
};

// The simplified TGBA of `prepared` (a rewritten form of `f`): the smaller
// of the tableau of the whole formula and, for a conjunction, its
// part-by-part translation (Note [conjunctions]).  With `variants`, a candidate that
// cannot beat an earlier one comes back without an automaton and with `dominated` set
// (Note [variant tableaux]).
TgbaCandidate build_tgba(const Formula& f, const Formula& prepared,
                         const std::shared_ptr<PropDict>& dict, const TranslateOptions& opt,
                         bool backward_pruning, bool backward_first, bool goal_promises,
                         VariantTableaux* variants = nullptr) {
  goal_promises = goal_promises || goal_promises_everywhere;
  TgbaCandidate out;
  if (variants && !(opt.simplify && prepared.is(Op::And))) {
    const VariantTableaux::Built* same_prepared = nullptr;
    for (const VariantTableaux::Built& b : variants->built)
      if (b.prepared == prepared && b.goal_promises == goal_promises) same_prepared = &b;
    std::optional<Automaton> fresh;
    if (!same_prepared) {
      Tableau t(dict, opt.max_states, opt.rewrite);
      t.set_goal_promises(goal_promises);
      const TableauError err = t.build(f, &prepared);
      if (err != TableauError::None) {
        out.error = err;
        return out;
      }
      fresh = std::move(t.automaton());
    }
    const Automaton& tab = same_prepared ? same_prepared->tableau : *fresh;
    for (const VariantTableaux::Built& b : variants->built)
      if (b.simplified && b.backward_pruning == backward_pruning &&
          b.backward_first == backward_first && same_automaton_but_names(b.tableau, tab)) {
        out.dominated = true;
        out.backward_pruned = b.backward_pruned;
        return out;
      }
    out.aut = opt.simplify ? simplify(tab, backward_pruning, &out.backward_pruned, backward_first)
                           : canonical(tab);
    Automaton kept = fresh ? std::move(*fresh) : same_prepared->tableau;
    variants->built.push_back(
        {prepared, std::move(kept), backward_pruning, backward_first, goal_promises, true,
         out.backward_pruned});
    return out;
  }
  std::optional<Automaton> composed;
  if (opt.simplify && prepared.is(Op::And)) {
    try {
      composed = translate_conjunction(prepared, f, dict, opt.max_states, backward_pruning,
                                       &out.backward_pruned, backward_first, goal_promises);
    } catch (const detail::TooManyEdges&) {
      composed.reset();  // the tableau of the whole formula may still fit
    }
  }
  // Note [expansion budget]: what the whole formula's tableau costs is the size of its
  // expansions tr(φ) (BDD nodes, summed over the states it creates), and that grows
  // much faster than its edges where the part-by-part construction wins through its
  // context: fam_kr-n n = 7 sums 4.6·10⁶ nodes in 1 219 states before the edge budget
  // stops it, more than half of the translation's time.  On the 740 formulas of
  // bench/formulas/ but fam_kr-n, every whole tableau that was kept (all of them ties
  // with the part-by-part automaton) summed at most 23 nodes per edge of the
  // part-by-part automaton, plus 16 (fam_gh-r), and at most 61 265 in all (fam_gh-q
  // n = 8, 1 394 states); the budget allows 64 per edge plus 4 096 and then gives up
  // as beyond the state budget.
  // (The tableau of the whole formula is rarely smaller once it has explored more states
  // than the part-by-part automaton has, plus a slack: the simplification merges, but the
  // product already removed what cannot reach acceptance.  On the 596 formulas of
  // bench/formulas/ random, dac, eh, sb, paper and the families but fam_kr-n, no whole
  // tableau that was kept, or tied, had more than that; with 4 times as many states
  // fam_kr-n n = 5 spent half of its time on a whole tableau that hit the budget.)
  const std::size_t tableau_budget =
      composed ? std::min(opt.max_states, 64 + composed->num_states()) : opt.max_states;
  Tableau t(dict, tableau_budget, opt.rewrite);
  t.set_goal_promises(goal_promises);
  std::optional<Automaton> whole;
  TableauError err = TableauError::None;
  try {
    // Likewise its edges (and letter classes): where the whole tableau was kept or tied,
    // it had at most 3 times the part-by-part automaton's edges on those formulas;
    // fam_kr-n n = 7 spent more than half of its time on whole-formula expansions of
    // thousands of letter classes each (Note [expansion in context]).
    std::optional<detail::EdgeBudgetScope> edge_cap;
    if (composed)
      edge_cap.emplace(std::min(detail::edge_budget(), 4 * composed->num_edges() + 256));
    // And the size of its expansions (Note [expansion budget]).
    if (composed)
      t.set_expansion_budget(kExpansionNodesPerEdge * composed->num_edges() + kExpansionNodesSlack);
    err = t.build(f, &prepared);
  } catch (const detail::TooManyEdges&) {
    // Beyond the edge budget, as beyond the state budget: the part-by-part
    // automaton, if any, is the answer.
    if (!composed) throw;
    err = TableauError::TooManyStates;
  } catch (const BddError&) {
    // Beyond the BDD node cap, likewise (the whole formula's expansions are not
    // restricted by a context, Note [expansion in context]).
    if (!composed) throw;
    err = TableauError::TooManyStates;
  }
  if (err == TableauError::None)
    whole = opt.simplify ? simplify(t.automaton(), backward_pruning, &out.backward_pruned,
                                    backward_first)
                         : canonical(t.automaton());
  else if (!composed) {
    out.error = err;
    return out;
  }
  out.composed = composed && (!whole || composed->num_states() < whole->num_states() ||
                              (composed->num_states() == whole->num_states() &&
                               composed->num_edges() < whole->num_edges()));
  out.aut = out.composed ? std::move(composed) : std::move(whole);
  return out;
}

}  // namespace

std::optional<Automaton> translate_tableau(const ltl::Formula& f,
                                           const std::shared_ptr<PropDict>& dict,
                                           std::size_t max_states, bool rewrite) {
  if (!dict) throw InvalidArgument("translate: null PropDict");
  Tableau t(dict, max_states, rewrite);
  t.set_goal_promises(goal_promises_everywhere);
  if (t.build(f) != TableauError::None) return std::nullopt;
  return std::move(t.automaton());
}

// Note [determinization policy]:
//  * 0 acceptance sets after simplification means every infinite run
//    accepts: the language is a safety language, and the subset construction
//    of the pruned automaton, with every subset accepting, recognises it
//    exactly (König's lemma: a word has an infinite run iff all its prefixes
//    have runs).  Moore minimisation then gives one state per non-empty
//    residual, a lower bound for any deterministic automaton: minimal.
//  * Otherwise, for syntactic obligation formulas (and for every formula when
//    determinism is requested), the WDBA construction of Dax, Eisinger &
//    Klaedtke (ATVA 2007) is applied and its result is kept only if it is
//    equivalent to the TGBA, checked by two emptiness tests: W x A(!f) and
//    A(f) x complement(W).  The construction is correct whenever the language
//    is WDBA-recognisable, so a failed check *proves* that the language is
//    not an obligation; it does not prove that no deterministic Büchi
//    automaton exists (recurrence languages such as G F p have one).
TranslateResult translate(const ltl::Formula& f, const std::shared_ptr<PropDict>& dict,
                          const TranslateOptions& opt) {
  if (!dict) throw InvalidArgument("translate: null PropDict");
  const detail::ScratchScope scratch_scope;
  // Note [simulation memo] (simplify.cpp): the variants' simplifications share automata.
  const SimulationMemoScope simulation_memo;
  TranslateResult res;
  const std::string text = ltl::to_string(f);
  // Note [edge budget]: max_states alone does not bound the work: `F p1 & ... & F p200`
  // has one initial state but 2^200 letter classes to expand, and `F p1 & ... & F p13`
  // has 2^13 states but 3^13 edges (minutes of simulation).  Every construction counts
  // its edges (and the tableau the letter classes of each state) against max_edges and
  // gives up with TooManyStates beyond it.
  detail::EdgeBudgetScope edge_budget_scope(opt.max_edges);
  // And the BDDs themselves: `G p1 | ... | G p200` has a symbolic expansion of 2^200
  // nodes (the propositions come before the next-state variables in the order), so the
  // node table is capped for the translation (at least at its current size; BuDDy's
  // error becomes a BddError, reported below).  The cap is lifted afterwards: other users
  // of BuDDy (the GR(1) solver) size their own work.
  const detail::BddNodeCapScope node_cap(std::max<std::size_t>(opt.max_bdd_nodes, 1));
  try {
    // Propositions are registered in the formula's order before anything
    // else interns them (the rewriting does, for its BDDs): guards print in
    // that order.
    for (const std::string& ap : f.atomic_propositions()) dict->intern(ap);
    // Note [rewriting variants]: rules that pay off on some formulas cost
    // a state on others (f W e = G f | e: one obligation or two), so small
    // formulas are translated from each variant of the rewriting and the
    // smallest automaton is kept.
    ContainmentOracle oracle(dict);
    struct Variant {
      Formula prepared;
      bool backward_pruning;
      bool backward_first = false;
      bool goal_promises = false;
    };
    std::vector<Variant> candidates;
    if (opt.rewrite) {
      LtlSimplifyOptions rewriting;
      rewriting.contained = [&oracle](const Formula& a, const Formula& b) { return oracle(a, b); };
      bool met_split_rule = true, met_plain_rule = true;
      const Formula full_form = [&] {
        LtlSimplifier full(dict, rewriting);
        Formula r = full.simplify(f);
        met_split_rule = full.met_split_rule();
        met_plain_rule = full.met_plain_rule();
        return r;
      }();
      candidates.push_back({full_form, true});
      if (f.tree_size() <= kMaxVariantSize) {
        auto add = [&](const Formula& v, bool backward_pruning, bool backward_first = false) {
          for (const Variant& c : candidates)
            if (c.prepared == v && c.backward_pruning == backward_pruning &&
                c.backward_first == backward_first)
              return;
          candidates.push_back({v, backward_pruning, backward_first});
        };
        auto rewrite = [&](const LtlSimplifyOptions& o) { return LtlSimplifier(dict, o).simplify(f); };
        // Note [split rules met] (ltl_simplify.cpp): where the full rewriting met no rule
        // that the split options decide, and its containment questions would get the
        // same answers twice more (the two split rewritings ask them again, from this
        // oracle), both split rewritings are the full one, which is not added again.
        // (On bench/formulas/random.ltl, 447 of the 500 formulas; the test
        // Translate.SplitPredictionChangesNoAutomaton compares with the path without.)
        const bool splits_are_full =
            split_prediction && !met_split_rule && oracle.can_repeat_twice();
        if (!splits_are_full) {
          LtlSimplifyOptions split = rewriting;
          split.split_weak_until = true;
          add(rewrite(split), true);
          LtlSimplifyOptions split_release = split;
          split_release.split_release = true;
          add(rewrite(split_release), true);
        }
        // The rewriting without containment checks, without moving X out
        // of U/W/R/M and without joining eventualities, and the automaton
        // simplification without backward little brothers: each of those
        // enlarges some formula's automaton (!F((p4 -> (F(G(p0 | p1) M
        // Gp1) W 0)) W (0 R Gp3)): 2 states without the rewriting rules,
        // 3 with them), so small formulas never lose by them.
        LtlSimplifyOptions plain;
        plain.lift_next = false;
        plain.join_eventualities = false;
        // (Likewise: where the full rewriting fired no rule that these options turn off
        // and the oracle never answered true, the plain rewriting is the full one.)
        const Formula plain_form =
            split_prediction && !met_plain_rule ? full_form : rewrite(plain);
        add(plain_form, true);
        add(plain_form, false);
        // And the full rewriting simplified with the backward simulation first in each
        // round (Note [simulation order] in simplify.cpp), for formulas up to
        // kMaxBackwardFirstSize: last, so that it only wins when strictly smaller.
        if (f.tree_size() <= kMaxBackwardFirstSize) add(full_form, true, true);
        // And the full rewriting with one promise per goal (Note [promises per goal]),
        // when that differs from one per eventuality.
        if (shares_goals(full_form)) candidates.push_back({full_form, true, false, true});
      }
    } else {
      candidates.push_back({ltl::to_nnf(f), true});
    }
    std::optional<TgbaCandidate> best;
    // Note [variants without pruning]: a variant without backward pruning whose formula
    // was already translated with it, by a construction whose backward simulations
    // pruned nothing, would be built by the same steps with the same results (simplify()'s
    // `backward_pruned`): an automaton no smaller than one already compared, or the same
    // error, so it is not built again (the plain rewriting's two variants: on the first
    // 100 formulas of bench/formulas/random.ltl, 192 candidate constructions instead of
    // 297).
    // prepared, simulation order, backward_pruned (with pruning)
    std::vector<std::tuple<Formula, bool, bool, bool>> built;
    VariantTableaux variant_tableaux;  // Note [variant tableaux]
    for (const Variant& v : candidates) {
      if (best && best->error == TableauError::None && best->aut->num_states() > kMaxVariantStates)
        break;
      if (!v.backward_pruning &&
          std::find(built.begin(), built.end(),
                    std::make_tuple(v.prepared, v.backward_first, v.goal_promises, false)) != built.end())
        continue;
      TgbaCandidate c =
          build_tgba(f, v.prepared, dict, opt, v.backward_pruning, v.backward_first, v.goal_promises,
                     shared_variant_tableaux && candidates.size() > 1 ? &variant_tableaux : nullptr);
      if (v.backward_pruning)
        built.emplace_back(v.prepared, v.backward_first, v.goal_promises, c.backward_pruned);
      if (c.dominated) continue;
      if (c.error != TableauError::None) {
        if (!best) best = std::move(c);
        continue;
      }
      if (!best || best->error != TableauError::None ||
          c.aut->num_states() < best->aut->num_states() ||
          (c.aut->num_states() == best->aut->num_states() &&
           c.aut->num_edges() < best->aut->num_edges()))
        best = std::move(c);
    }
    switch (best->error) {
      case TableauError::None:
        break;
      case TableauError::TooManyStates:
        fail(res, TranslateStatus::TooManyStates,
             "the automaton of '" + text + "' has more than " + std::to_string(opt.max_states) +
                 " states (raise --max-states)");
        return res;
      case TableauError::TooManyAccSets:
        fail(res, TranslateStatus::TooManyAccSets,
             "'" + text + "' has more than " + std::to_string(kMaxAccSets) +
                 " eventualities (U, F, M subformulas)");
        return res;
    }
    const bool use_composed = best->composed;
    Automaton tgba = std::move(*best->aut);
    res.method = use_composed ? "tableau of each conjunct, product" : "tableau";
    Automaton out = tgba;
    const ltl::FormulaClass cls = f.syntactic_class();
    // Note [bounded determinization]: with bound_determinization (Auto), a deterministic
    // automaton larger than `limit` is not wanted, and its subset construction may stop
    // early: the powerset before minimisation is rarely more than a few times the minimal
    // automaton.  A phase chain of n phases has n TGBA states and 2^n - 1 deterministic
    // ones (docs/automata.md, "Phase chains").
    const bool bounded = opt.bound_determinization && opt.determinism == Determinism::Auto &&
                         !tgba.is_deterministic();
    const std::size_t limit = bounded ? opt.bound_determinization->factor * tgba.num_states() +
                                            opt.bound_determinization->slack
                                      : opt.max_states;
    const std::size_t bounded_budget = std::min(opt.max_states, kSubsetsPerState * limit + 16);
    // Note [small determinization budget]: in Small mode a deterministic automaton is kept
    // only when it has no more states than the TGBA, so its subset construction may stop
    // once it has explored kSubsetsPerState times as many subsets (plus slack): the
    // powerset before minimisation is rarely larger than that when the minimal automaton
    // is no larger than the TGBA.  A budget of kSmallBudget made fam_tv-uu n = 8 (a
    // 40-state TGBA) and the phase chain with F-goals (n = 6: an 11-state TGBA, a
    // 324-state WDBA) build thousands of subsets to discard them.
    const std::size_t small_budget = std::min(
        {opt.max_states, kSmallBudget, kSubsetsPerState * tgba.num_states() + kSmallSlack});
    auto skip = [&](const std::string& what) {
      res.determinization_skipped = true;
      res.method = what + ": nondeterministic (the deterministic automaton has more than " +
                   std::to_string(limit) + " states)";
    };
    if (opt.determinism != Determinism::Nondeterministic) {
      const bool small = opt.determinism == Determinism::Small;
      if (tgba.num_acc_sets() == 0) {
        auto det = determinize_safety(tgba, small     ? small_budget
                                            : bounded ? bounded_budget
                                                      : opt.max_states);
        if (bounded && (!det || det->num_states() > limit)) {
          skip("safety");
          det.reset();  // `out` stays the TGBA
        } else if (small && (!det || det->num_states() > tgba.num_states())) {
          res.method = det ? "safety: nondeterministic (smaller than the minimal deterministic "
                             "automaton, " +
                                 std::to_string(det->num_states()) + " states)"
                           : "safety: nondeterministic (the subset construction exceeded " +
                                 std::to_string(small_budget) + " subsets)";
          det.reset();  // `out` stays the TGBA
        } else if (!det) {
          fail(res, TranslateStatus::TooManyStates,
               "the deterministic automaton of the safety formula '" + text + "' has more than " +
                   std::to_string(opt.max_states) + " states (raise --max-states)");
          res.automaton = tgba;
          return res;
        }
        if (det) {
          out = std::move(*det);
          out.name = tgba.name;
          res.minimal_deterministic = true;
          res.method = "safety: minimal deterministic (subset construction + Moore minimisation)";
        }
      } else {
        // Every formula is tried, as Spot's postprocessor does at its high
        // level: the construction is exact on obligation languages, which
        // need not be syntactic obligations (X(F!Xa xor F(a W Xb)) R !Ga has
        // a 2-state WDBA), and the equivalence check below rejects the rest.
        const bool try_wdba = true;
        const bool syntactic_obligation = cls <= ltl::FormulaClass::Obligation;
        bool wdba_ok = false;
        bool wdba_too_big = false;
        if (try_wdba) {
          // Auto and Small bound the powerset (kSmallBudget subsets):
          // beyond it the TGBA is kept.  Deterministic mode uses max_states.
          std::size_t budget = opt.determinism == Determinism::Deterministic ? opt.max_states
                               : bounded ? std::min(bounded_budget, kSmallBudget)
                               : small   ? small_budget
                                         : std::min<std::size_t>(opt.max_states, kSmallBudget);
          auto w = minimize_wdba(tgba, budget);
          if (bounded && (!w || w->num_states() > limit)) {
            skip(syntactic_obligation ? "obligation" : "tableau");
          } else if (!w) {
            wdba_too_big = true;
          } else {
            Tableau neg(dict, opt.max_states, opt.rewrite);
            if (neg.build(ltl::Formula::Not(f)) == TableauError::None) {
              // (Only the emptiness of the product matters, which any automaton of
              // the language gives: pruned, not simplified, which cost 6 % of a batch
              // of random formulas.)
              Automaton an = prune(neg.automaton());
              wdba_ok = is_empty_product(*w, an) &&
                        is_empty_product(tgba, complement_deterministic_weak(*w));
            } else {
              wdba_too_big = true;
            }
            if (wdba_ok && small && w->num_states() > tgba.num_states()) {
              res.method =
                  "obligation: nondeterministic (smaller than the minimal weak "
                  "deterministic automaton, " +
                  std::to_string(w->num_states()) + " states)";  // `out` stays the TGBA
            } else if (wdba_ok) {
              out = std::move(*w);
              out.name = tgba.name;
              res.minimal_deterministic = true;
              res.method = "obligation: minimal weak deterministic (WDBA minimisation)";
            }
          }
        }
        if (try_wdba && !wdba_ok && !res.determinization_skipped &&
            (syntactic_obligation || opt.determinism == Determinism::Deterministic))
          res.method = wdba_too_big ? "tableau (WDBA construction over budget)"
                                    : "tableau (the WDBA is not equivalent: not an obligation)";
        if (!wdba_ok && opt.determinism == Determinism::Deterministic) {
          if (tgba.is_deterministic()) {
            res.method = "the simplified TGBA is deterministic";
          } else {
            std::string why;
            if (wdba_too_big) {
              why = "the weak deterministic construction exceeded " +
                    std::to_string(opt.max_states) + " states";
            } else {
              why =
                  "its language is not an obligation property (the weak deterministic "
                  "automaton built by powerset construction is not equivalent), and the "
                  "translation is not deterministic";
              if (cls == ltl::FormulaClass::Persistence)
                why +=
                    "; the formula is in the syntactic persistence class, like F G p, "
                    "whose languages have no deterministic Büchi automaton unless they are "
                    "also recurrence properties";
              else
                why += "; ltlc does not determinize recurrence properties";
            }
            fail(res, TranslateStatus::NoDeterministic,
                 "no deterministic automaton for '" + text + "': " + why);
            res.automaton = tgba;
            return res;
          }
        }
      }
    }
    if (opt.buchi) {
      out = degeneralize(out);
      res.method += " + degeneralization";
    }
    res.automaton = canonical(out);
  } catch (const detail::TooManyEdges&) {
    res = TranslateResult{};
    fail(res, TranslateStatus::TooManyStates,
         "the automaton of '" + text + "' has more than " + std::to_string(opt.max_edges) +
             " edges (raise --max-edges)");
  } catch (const BddError& e) {
    res = TranslateResult{};
    fail(res, TranslateStatus::TooManyStates,
         std::string("translation of '") + text + "' ran out of BDD resources (more than " +
             std::to_string(opt.max_bdd_nodes) + " BDD nodes, or memory): " + e.what());
  }
  return res;
}

}  // namespace ltlc::automata
