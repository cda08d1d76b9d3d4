// Formula rewriting before translation (automata/ltl_simplify.h).
#include "automata/ltl_simplify.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace ltlc::automata {

namespace {

using ltl::Formula;
using ltl::Op;

Formula X(Formula f) { return Formula::X(std::move(f)); }
Formula F(Formula f) { return Formula::F(std::move(f)); }
Formula G(Formula f) { return Formula::G(std::move(f)); }
Formula U(Formula a, Formula b) { return Formula::U(std::move(a), std::move(b)); }
Formula W(Formula a, Formula b) { return Formula::W(std::move(a), std::move(b)); }
Formula R(Formula a, Formula b) { return Formula::R(std::move(a), std::move(b)); }
Formula M(Formula a, Formula b) { return Formula::M(std::move(a), std::move(b)); }
Formula And(std::vector<Formula> v) { return Formula::And(std::move(v)); }
Formula Or(std::vector<Formula> v) { return Formula::Or(std::move(v)); }

bool suspendable(const Formula& f) { return f.is_eventual() && f.is_universal(); }

// Note [suspendable operands of binary operators]: a suspendable q holds at
// one position iff at every one, so in a right operand it can be taken
// out: f U (g | q) = q | f U g (if q holds, f U (g | q) holds at once),
// f W (g | q) = q | f W g and f R (g | q) = q | f R g (with q, the right
// operand holds everywhere; without, it is g); f U (g & q) = q & f U g,
// f R (g & q) = q & f R g and f M (g & q) = q & f M g (without q, the right
// operand is false everywhere, and so are these).  The other two are wrong
// (f M (g | q) needs f at some point; f W (g & q) holds on G f).  In
// p0 R ((p1 W p0) | F G p4) the tableau no longer carries the R next to
// F G p4 (7 states instead of 5).  Returns `f` unchanged when `b` (f's
// right operand) has no suspendable operand of the kind the operator takes.
Formula lift_suspendable(const Formula& f, Op join) {
  const Formula& b = f[1];
  if (!b.is(join)) return f;
  std::vector<Formula> q, rest;
  for (const Formula& c : b.children()) (suspendable(c) ? q : rest).push_back(c);
  if (q.empty() || rest.empty()) return f;
  Formula inner = Formula::make(join, std::move(rest));
  q.push_back(Formula::binop(f.op(), f[0], std::move(inner)));
  return Formula::make(join, std::move(q));
}

// The operands of an n-ary node, or the formula itself.
std::vector<Formula> operands(const Formula& f, Op op) {
  if (f.is(op)) return f.children();
  return {f};
}

// Operands of `v` other than the one at `skip`.
std::vector<Formula> without(const std::vector<Formula>& v, std::size_t skip) {
  std::vector<Formula> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (i != skip) out.push_back(v[i]);
  return out;
}

bool contains(const std::vector<Formula>& v, const Formula& f) {
  return std::find(v.begin(), v.end(), f) != v.end();
}

// Note [operand grouping]: operands of one n-ary & or | sharing a shape
// are merged (F a | F b = F(a | b), G a & G b = G(a & b),
// (a U b) | (a U c) = a U (b | c), ...): buckets keyed by (shape, shared
// operand), each bucket of two or more becomes one formula.  The factories
// keep operands in canonical order, so the result does not depend on the
// order of the input's operands.
enum class Shape : std::uint8_t { F, X, GF, FG, G, ULhs, URhs, WLhs, WRhs, RLhs, RRhs, MLhs, MRhs };

struct Key {
  Shape shape;
  std::size_t shared;
  bool operator<(const Key& o) const {
    return shape != o.shape ? shape < o.shape : shared < o.shared;
  }
};

bool or_shape(const Formula& f, Key& key, Formula& part) {
  switch (f.op()) {
    case Op::Eventually:
      key = {Shape::F, 0};
      part = f[0];
      return true;
    case Op::Next:
      key = {Shape::X, 0};
      part = f[0];
      return true;
    case Op::Always:
      if (!f[0].is(Op::Eventually)) return false;
      key = {Shape::GF, 0};
      part = f[0][0];
      return true;
    case Op::Until:
      key = {Shape::ULhs, f[0].id()};
      part = f[1];
      return true;
    case Op::WeakUntil:
      key = {Shape::WLhs, f[0].id()};
      part = f[1];
      return true;
    case Op::Release:
      key = {Shape::RRhs, f[1].id()};
      part = f[0];
      return true;
    case Op::StrongRelease:
      key = {Shape::MRhs, f[1].id()};
      part = f[0];
      return true;
    default:
      return false;
  }
}

bool and_shape(const Formula& f, Key& key, Formula& part) {
  switch (f.op()) {
    case Op::Always:
      key = {Shape::G, 0};
      part = f[0];
      return true;
    case Op::Next:
      key = {Shape::X, 0};
      part = f[0];
      return true;
    case Op::Eventually:
      if (!f[0].is(Op::Always)) return false;
      key = {Shape::FG, 0};
      part = f[0][0];
      return true;
    case Op::Until:
      key = {Shape::URhs, f[1].id()};
      part = f[0];
      return true;
    case Op::WeakUntil:
      key = {Shape::WRhs, f[1].id()};
      part = f[0];
      return true;
    case Op::Release:
      key = {Shape::RLhs, f[0].id()};
      part = f[1];
      return true;
    case Op::StrongRelease:
      key = {Shape::MLhs, f[0].id()};
      part = f[1];
      return true;
    default:
      return false;
  }
}

Formula rebuild(Shape s, const Formula& shared, Formula inner) {
  switch (s) {
    case Shape::F:
      return F(std::move(inner));
    case Shape::X:
      return X(std::move(inner));
    case Shape::GF:
      return G(F(std::move(inner)));
    case Shape::FG:
      return F(G(std::move(inner)));
    case Shape::G:
      return G(std::move(inner));
    case Shape::ULhs:
      return U(shared, std::move(inner));
    case Shape::URhs:
      return U(std::move(inner), shared);
    case Shape::WLhs:
      return W(shared, std::move(inner));
    case Shape::WRhs:
      return W(std::move(inner), shared);
    case Shape::RLhs:
      return R(shared, std::move(inner));
    case Shape::RRhs:
      return R(std::move(inner), shared);
    case Shape::MLhs:
      return M(shared, std::move(inner));
    case Shape::MRhs:
      return M(std::move(inner), shared);
  }
  return inner;
}

Formula shared_operand(Shape s, const Formula& f) {
  switch (s) {
    case Shape::ULhs:
    case Shape::WLhs:
    case Shape::RLhs:
    case Shape::MLhs:
      return f[0];
    case Shape::URhs:
    case Shape::WRhs:
    case Shape::RRhs:
    case Shape::MRhs:
      return f[1];
    default:
      return Formula::tt();
  }
}

// One grouping pass; returns the node unchanged when nothing merges.
Formula group(const Formula& f) {
  const bool is_or = f.is(Op::Or);
  struct Bucket {
    Formula shared;
    std::vector<Formula> parts, originals;
  };
  std::map<Key, Bucket> buckets;
  std::vector<Formula> rest;
  for (const Formula& c : f.children()) {
    Key key{};
    Formula part;
    if (is_or ? or_shape(c, key, part) : and_shape(c, key, part)) {
      Bucket& b = buckets[key];
      if (b.originals.empty()) b.shared = shared_operand(key.shape, c);
      b.parts.push_back(part);
      b.originals.push_back(c);
    } else {
      rest.push_back(c);
    }
  }
  bool changed = false;
  for (auto& [key, b] : buckets) {
    if (b.parts.size() < 2) {
      rest.push_back(b.originals.front());
      continue;
    }
    changed = true;
    Formula inner = is_or ? Or(std::move(b.parts)) : And(std::move(b.parts));
    rest.push_back(rebuild(key.shape, b.shared, std::move(inner)));
  }
  if (!changed) return f;
  return is_or ? Or(std::move(rest)) : And(std::move(rest));
}

// Conjunctions and disjunctions with more operands are not searched for
// implications pairwise (quadratic), as in Spot's `containment_max_ops`.
constexpr std::size_t kMaxPairwiseOperands = 16;
// Recursion bound of the syntactic implication check.
constexpr int kMaxImplicationDepth = 24;
// Containment checks translate both formulas: only small ones, a bounded
// number of times per rewriting.
constexpr std::size_t kMaxContainmentSize = 40;
constexpr int kMaxContainmentChecks = 400;

}  // namespace

struct LtlSimplifier::Impl {
 public:
  Impl(std::shared_ptr<PropDict> dict, const LtlSimplifyOptions& opt)
      : dict_(std::move(dict)), opt_(opt) {}

  bool met_split_rule() const { return met_split_rule_; }
  bool met_plain_rule() const { return met_plain_rule_; }
  Formula run(const Formula& f) {
    if (!opt_.basics) return simp(ltl::to_nnf(f));
    return simp(ltl::to_nnf(fold_parity(f)));
  }
  // Syntactically, else by the containment oracle (small formulas).
  bool implies(const Formula& f, const Formula& g) {
    if (imp(f, g, 0)) return true;
    return contained(f, g);
  }
  bool implies_syntactically(const Formula& f, const Formula& g) { return imp(f, g, 0); }

 private:
  bool contained(const Formula& f, const Formula& g) {
    if (!opt_.contained || f.tree_size() > kMaxContainmentSize ||
        g.tree_size() > kMaxContainmentSize)
      return false;
    auto key = std::make_pair(f.id(), g.id());
    auto it = lcc_memo_.find(key);
    if (it != lcc_memo_.end()) return it->second;
    if (lcc_checks_ >= kMaxContainmentChecks) return false;
    ++lcc_checks_;
    keep_.push_back(f);
    keep_.push_back(g);
    bool r = opt_.contained(f, g);
    if (r) met_plain_rule_ = true;  // (without the oracle, false)
    lcc_memo_.emplace(key, r);
    return r;
  }
  bool equivalent(const Formula& f, const Formula& g) { return contained(f, g) && contained(g, f); }

  // ---- parity folding (Note [parity folding]) ----

  // Note [parity folding]: a chain of xor and <-> (and negations of them) is
  // the parity of its leaves plus one for each <-> and each negation.  The
  // negation normal form expands every xor into a disjunction of two
  // conjunctions, doubling its operands each time, after which Boolean
  // parts that cancel (p1 xor (!p1 xor X p3) = X !p3, (p0 xor !p0) <-> f =
  // f) are no longer adjacent.  So before it, the Boolean leaves of each
  // chain are combined by BDD: when their parity is a constant it is folded
  // into the chain's polarity, and a non-Boolean leaf that occurs twice
  // cancels.  Chains where neither happens are left as they are.
  Formula fold_parity(const Formula& f) {
    if (f.arity() == 0) return f;
    auto it = parity_memo_.find(f.id());
    if (it != parity_memo_.end()) return it->second;
    Formula r;
    if (f.is(Op::Xor) || f.is(Op::Equiv)) {
      std::vector<Formula> bools, rest;
      bool parity = false;
      collect_parity(f, bools, rest, parity);
      bdd b = bddfalse;
      for (const Formula& x : bools) b ^= boolean(x);
      std::sort(rest.begin(), rest.end(),
                [](const Formula& x, const Formula& y) { return x.id() < y.id(); });
      std::vector<Formula> kept;
      bool cancelled = false;
      for (std::size_t i = 0; i < rest.size(); ++i) {
        if (i + 1 < rest.size() && rest[i] == rest[i + 1]) {
          cancelled = true;
          ++i;
          continue;
        }
        kept.push_back(rest[i]);
      }
      const bool constant = b == bddtrue || b == bddfalse;
      if (!cancelled && !(constant && !bools.empty())) {
        std::vector<Formula> cs;
        for (const Formula& c : f.children()) cs.push_back(fold_parity(c));
        r = Formula::make(f.op(), std::move(cs));
      } else {
        std::vector<Formula> chain;
        if (constant) {
          parity ^= b == bddtrue;
        } else {
          Formula bp = bools[0];
          for (std::size_t i = 1; i < bools.size(); ++i) bp = Formula::Xor(bp, bools[i]);
          chain.push_back(bp);
        }
        chain.insert(chain.end(), kept.begin(), kept.end());
        if (chain.empty()) {
          r = Formula::constant(parity);
        } else {
          Formula x = chain[0];
          for (std::size_t i = 1; i < chain.size(); ++i) x = Formula::Xor(x, chain[i]);
          r = parity ? Formula::Not(x) : x;
        }
      }
    } else {
      std::vector<Formula> cs;
      for (const Formula& c : f.children()) cs.push_back(fold_parity(c));
      r = Formula::make(f.op(), std::move(cs));
    }
    keep_.push_back(f);
    parity_memo_.emplace(f.id(), r);
    return r;
  }

  // The leaves of the xor/<-> chain `f`: Boolean ones in `bools`, others in
  // `rest`; `parity` flips once per <-> and per negation.
  void collect_parity(const Formula& f, std::vector<Formula>& bools, std::vector<Formula>& rest,
                      bool& parity) {
    if (f.is(Op::Xor) || f.is(Op::Equiv)) {
      if (f.is(Op::Equiv)) parity = !parity;
      collect_parity(f[0], bools, rest, parity);
      collect_parity(f[1], bools, rest, parity);
      return;
    }
    if (f.is(Op::Not) && (f[0].is(Op::Xor) || f[0].is(Op::Equiv))) {
      parity = !parity;
      collect_parity(f[0], bools, rest, parity);
      return;
    }
    Formula g = fold_parity(f);
    if (g.is_boolean()) {
      bools.push_back(g);
    } else if (g.is(Op::Not)) {
      parity = !parity;
      rest.push_back(g[0]);
    } else {
      rest.push_back(g);
    }
  }

  // ---- negation normal form of a negation ----
  Formula neg(const Formula& f) {
    auto it = neg_memo_.find(f.id());
    if (it != neg_memo_.end()) return it->second;
    Formula r = ltl::to_nnf(Formula::Not(f));
    keep_.push_back(f);
    neg_memo_.emplace(f.id(), r);
    return r;
  }

  // ---- Boolean formulas as BDDs ----
  bdd boolean(const Formula& f) {
    auto it = bdd_memo_.find(f.id());
    if (it != bdd_memo_.end()) return it->second;
    bdd r;
    switch (f.op()) {
      case Op::True:
        r = bddtrue;
        break;
      case Op::False:
        r = bddfalse;
        break;
      case Op::Ap:
        r = dict_->literal(dict_->intern(f.ap_name()));
        break;
      case Op::Not:
        r = !boolean(f[0]);
        break;
      case Op::And:
        r = bddtrue;
        for (const Formula& c : f.children()) r &= boolean(c);
        break;
      case Op::Or:
        r = bddfalse;
        for (const Formula& c : f.children()) r |= boolean(c);
        break;
      case Op::Xor:
        r = boolean(f[0]) ^ boolean(f[1]);
        break;
      case Op::Implies:
        r = bdd_imp(boolean(f[0]), boolean(f[1]));
        break;
      case Op::Equiv:
        r = bdd_biimp(boolean(f[0]), boolean(f[1]));
        break;
      default:
        r = bddfalse;
        break;  // not Boolean: never asked
    }
    keep_.push_back(f);
    bdd_memo_.emplace(f.id(), r);
    return r;
  }

  // ---- syntactic implication (Note [syntactic implication]) ----

  // Note [syntactic implication]: f => g is proved by the recursive rules of
  // Somenzi & Bloem (CAV 2000) as extended in Spot's manual (appendix
  // "Syntactic Implications"): by the form of g (a conjunction needs every
  // operand implied; a disjunction, U, W, F one suitable operand; R and M
  // both), then by the form of f (a disjunction needs every operand to imply
  // g, a conjunction one; U, W, R, M, G, X, F by their operands), and for
  // pure eventualities and purely universal formulas by the rules that
  // strip F, G and X.  Boolean f and g are compared exactly with BDDs.  A
  // false answer proves nothing; the rewriting rules only use true ones.
  bool imp(const Formula& f, const Formula& g, int depth) {
    if (f == g || g.is_true() || f.is_false()) return true;
    if (f.is_boolean() && g.is_boolean()) return bdd_imp(boolean(f), boolean(g)) == bddtrue;
    if (depth > kMaxImplicationDepth) return false;
    auto key = std::make_pair(f.id(), g.id());
    auto it = imp_memo_.find(key);
    if (it != imp_memo_.end()) return it->second;
    keep_.push_back(f);
    keep_.push_back(g);
    bool r = imp_uncached(f, g, depth + 1);
    imp_memo_.emplace(key, r);
    return r;
  }

  bool imp_uncached(const Formula& f, const Formula& g, int d) {
    // By the form of g.
    switch (g.op()) {
      case Op::And: {
        for (const Formula& c : g.children())
          if (!imp(f, c, d)) return false;
        return true;
      }
      case Op::Or:
        for (const Formula& c : g.children())
          if (imp(f, c, d)) return true;
        break;
      case Op::Until:
      case Op::WeakUntil:
        if (imp(f, g[1], d)) return true;
        break;
      case Op::Release:
      case Op::StrongRelease:
        if (imp(f, g[0], d) && imp(f, g[1], d)) return true;
        break;
      case Op::Eventually:
        if (imp(f, g[0], d)) return true;
        break;
      default:
        break;
    }
    if (f.is_universal()) {
      if (g.is(Op::Next) && imp(f, g[0], d)) return true;
      if (g.is(Op::Always) && imp(f, g[0], d)) return true;
    }
    // By the form of f.
    switch (f.op()) {
      case Op::Or: {
        for (const Formula& c : f.children())
          if (!imp(c, g, d)) return false;
        return true;
      }
      case Op::And:
        for (const Formula& c : f.children())
          if (imp(c, g, d)) return true;
        return false;
      case Op::Next:
        if (g.is(Op::Next)) return imp(f[0], g[0], d);
        if (g.is_eventual()) return imp(f[0], g, d);
        return false;
      case Op::Eventually:
        return g.is_eventual() && imp(f[0], g, d);
      case Op::Always: {
        const Formula& a = f[0];
        if (imp(a, g, d)) return true;
        switch (g.op()) {
          case Op::Until:
          case Op::Release:
            return imp(a, g[1], d);
          case Op::WeakUntil:
            return imp(a, g[0], d) || imp(a, g[1], d);
          case Op::StrongRelease:
            return imp(a, g[0], d) && imp(a, g[1], d);
          default:
            return false;
        }
      }
      case Op::Until: {
        const Formula &f1 = f[0], &f2 = f[1];
        if (imp(f1, g, d) && imp(f2, g, d)) return true;
        switch (g.op()) {
          case Op::Until:
          case Op::WeakUntil:
            return imp(f1, g[0], d) && imp(f2, g[1], d);
          case Op::Release:
          case Op::StrongRelease:
            return imp(f1, g[1], d) && imp(f2, g[0], d) && imp(f2, g[1], d);
          case Op::Eventually:
            return imp(f2, g[0], d);
          default:
            return false;
        }
      }
      case Op::WeakUntil: {
        const Formula &f1 = f[0], &f2 = f[1];
        if (imp(f1, g, d) && imp(f2, g, d)) return true;
        switch (g.op()) {
          case Op::Until:
            return imp(f1, g[1], d) && imp(f2, g[1], d);
          case Op::WeakUntil:
            return imp(f1, g[0], d) && imp(f2, g[1], d);
          case Op::Release:
            return imp(f1, g[1], d) && imp(f2, g[0], d) && imp(f2, g[1], d);
          case Op::Eventually:
            return imp(f1, g[0], d) && imp(f2, g[0], d);
          default:
            return false;
        }
      }
      case Op::Release: {
        const Formula &f1 = f[0], &f2 = f[1];
        if (imp(f2, g, d)) return true;
        switch (g.op()) {
          case Op::WeakUntil:
            return imp(f1, g[1], d) && imp(f2, g[0], d);
          case Op::Release:
            return imp(f1, g[0], d) && imp(f2, g[1], d);
          case Op::StrongRelease:
            return imp(f2, g[0], d) && imp(f2, g[1], d);
          case Op::Eventually:
            return imp(f2, g[0], d);
          default:
            return false;
        }
      }
      case Op::StrongRelease: {
        const Formula &f1 = f[0], &f2 = f[1];
        if (imp(f2, g, d)) return true;
        switch (g.op()) {
          case Op::Until:
          case Op::WeakUntil:
            return imp(f1, g[1], d) && imp(f2, g[0], d);
          case Op::Release:
          case Op::StrongRelease:
            return imp(f1, g[0], d) && imp(f2, g[1], d);
          case Op::Eventually:
            return imp(f1, g[0], d) || imp(f2, g[0], d);
          default:
            return false;
        }
      }
      default:
        return false;
    }
  }

  // ---- the rewriting ----
  Formula simp(const Formula& f) {
    auto it = memo_.find(f.id());
    if (it != memo_.end()) return it->second;
    Formula r = f;
    if (f.arity() > 0) {
      std::vector<Formula> cs;
      cs.reserve(f.arity());
      for (const Formula& c : f.children()) cs.push_back(simp(c));
      r = Formula::make(f.op(), std::move(cs));
      // Rules may build nodes whose operands simplify further; the bound
      // guards against rules that would undo each other.
      for (int round = 0; round < 8 && r.arity() > 0; ++round) {
        Formula n = rules(r);
        if (n == r) break;
        r = resimplify(n);
      }
    }
    keep_.push_back(f);
    memo_.emplace(f.id(), r);
    return r;
  }

  // The operands of a node built by a rule, simplified (they are new
  // formulas or already simplified ones, which the memo returns at once).
  Formula resimplify(const Formula& f) {
    if (f.arity() == 0 || ++nesting_ > 64) {
      if (f.arity() > 0) --nesting_;
      return f;
    }
    std::vector<Formula> cs;
    for (const Formula& c : f.children()) cs.push_back(simp(c));
    --nesting_;
    return Formula::make(f.op(), std::move(cs));
  }

  Formula rules(const Formula& f) {
    switch (f.op()) {
      case Op::Next:
        return rule_x(f);
      case Op::Eventually:
        return rule_f(f);
      case Op::Always:
        return rule_g(f);
      case Op::Until:
        return rule_u(f);
      case Op::WeakUntil:
        return rule_w(f);
      case Op::Release:
        return rule_r(f);
      case Op::StrongRelease:
        return rule_m(f);
      case Op::And:
        return rule_and(f);
      case Op::Or:
        return rule_or(f);
      default:
        return f;
    }
  }

  Formula rule_x(const Formula& f) {
    const Formula& a = f[0];
    // X q = q for suspendable q (which covers X F G a = F G a, X G F a = G F a).
    if (opt_.event_univ && suspendable(a)) return a;
    if (a.is_false()) return a;
    if (opt_.implications && equivalent(f, a)) return a;  // X a = a (by containment)
    return f;
  }

  Formula rule_f(const Formula& f) {
    const Formula& a = f[0];
    if (opt_.event_univ && a.is_eventual()) return a;    // F e = e
    if (opt_.implications && contained(f, a)) return a;  // F a = a when F a => a
    if (!opt_.basics) return f;
    switch (a.op()) {
      case Op::Until:
        return F(a[1]);  // F(a U b) = F b
      case Op::StrongRelease:
        return F(And({a[0], a[1]}));  // F(a M b) = F(a & b)
      case Op::Next:
        return X(F(a[0]));  // F X a = X F a
      case Op::And: {
        // F(f & q) = F f & q for suspendable q (the dual of G(f | q) = G f | q):
        // q holds at one position iff at every one.
        if (!opt_.event_univ) break;
        std::vector<Formula> plain, q;
        for (const Formula& c : a.children()) (suspendable(c) ? q : plain).push_back(c);
        if (q.empty() || plain.empty()) break;
        q.push_back(F(And(std::move(plain))));
        return And(std::move(q));
      }
      case Op::Or: {
        // F(f | F g) = F(f | g); F(f | X u) = F(f | u) for purely universal u.
        std::vector<Formula> cs;
        bool changed = false;
        for (const Formula& c : a.children()) {
          if (c.is(Op::Eventually)) {
            cs.push_back(c[0]);
            changed = true;
          } else if (opt_.event_univ && c.is(Op::Next) && c[0].is_universal()) {
            cs.push_back(c[0]);
            changed = true;
          } else {
            cs.push_back(c);
          }
        }
        if (changed) return F(Or(std::move(cs)));
        break;
      }
      case Op::Always: {
        const Formula& b = a[0];
        if (b.is(Op::And)) {
          // FG(f & X g) = FG(f & g), FG(f & G g) = FG(f & g),
          // FG(f & F g1 & F g2) = FG f & GF g1 & GF g2.
          std::vector<Formula> keep, inf;
          bool changed = false;
          for (const Formula& c : b.children()) {
            if (c.is(Op::Next) || c.is(Op::Always)) {
              keep.push_back(c[0]);
              changed = true;
            } else if (c.is(Op::Eventually)) {
              inf.push_back(c[0]);
              changed = true;
            } else {
              keep.push_back(c);
            }
          }
          if (changed) {
            std::vector<Formula> out{F(G(And(std::move(keep))))};
            for (const Formula& g : inf) out.push_back(G(F(g)));
            return And(std::move(out));
          }
        }
        if (b.is(Op::Or)) {
          // FG(f | G g) = F(G f | G g).
          std::vector<Formula> plain, globals;
          // (Likewise FG(f | u) = F(G f | u) for any purely universal u.)
          for (const Formula& c : b.children())
            (c.is(Op::Always) || (opt_.event_univ && c.is_universal()) ? globals : plain)
                .push_back(c);
          if (!globals.empty() && !plain.empty()) {
            globals.push_back(G(Or(std::move(plain))));
            return F(Or(std::move(globals)));
          }
        }
        if (b.is(Op::Next)) return F(G(b[0]));  // FG X f = FG f
        break;
      }
      default:
        break;
    }
    return f;
  }

  Formula rule_g(const Formula& f) {
    const Formula& a = f[0];
    if (opt_.event_univ && a.is_universal()) return a;   // G u = u
    if (opt_.implications && contained(a, f)) return a;  // G a = a when a => G a
    if (!opt_.basics) return f;
    switch (a.op()) {
      case Op::Release:
        return G(a[1]);  // G(a R b) = G b
      case Op::WeakUntil:
        return G(Or({a[0], a[1]}));  // G(a W b) = G(a | b)
      case Op::Next:
        return X(G(a[0]));  // G X a = X G a
      case Op::And: {
        // G(f & G g) = G(f & g); for pure eventualities e:
        // G(f & X e) = G(f & e); G(f & F(g & X e)) = G(f & F g & e).
        std::vector<Formula> cs;
        bool changed = false;
        for (const Formula& c : a.children()) {
          if (c.is(Op::Always)) {
            cs.push_back(c[0]);
            changed = true;
          } else if (opt_.event_univ && c.is(Op::Next) && c[0].is_eventual()) {
            cs.push_back(c[0]);
            changed = true;
          } else if (opt_.event_univ && c.is(Op::Eventually) && c[0].is(Op::And)) {
            std::vector<Formula> inner, lifted;
            for (const Formula& e : c[0].children())
              (e.is(Op::Next) && e[0].is_eventual() ? lifted : inner).push_back(e);
            if (lifted.empty()) {
              cs.push_back(c);
              continue;
            }
            changed = true;
            cs.push_back(F(And(std::move(inner))));
            for (const Formula& e : lifted) cs.push_back(e[0]);
          } else {
            cs.push_back(c);
          }
        }
        if (changed) return G(And(std::move(cs)));
        break;
      }
      case Op::Or: {
        // G(f | GF g1 | GF g2) = G f | GF(g1 | g2); G(f | q) = G f | q.
        std::vector<Formula> plain, lifted;
        for (const Formula& c : a.children()) {
          bool gf = c.is(Op::Always) && c[0].is(Op::Eventually);
          bool q = opt_.event_univ && suspendable(c);
          (gf || q ? lifted : plain).push_back(c);
        }
        if (!lifted.empty() && !plain.empty()) {
          lifted.push_back(G(Or(std::move(plain))));
          return Or(std::move(lifted));
        }
        break;
      }
      case Op::Eventually: {
        const Formula& b = a[0];
        if (b.is(Op::Or)) {
          // GF(f | X g) = GF(f | g), GF(f | F g) = GF(f | g).
          std::vector<Formula> cs;
          bool changed = false;
          for (const Formula& c : b.children()) {
            if (c.is(Op::Next) || c.is(Op::Eventually)) {
              cs.push_back(c[0]);
              changed = true;
            } else {
              cs.push_back(c);
            }
          }
          if (changed) return G(F(Or(std::move(cs))));
        }
        if (b.is(Op::And)) {
          // GF(f & F g) = G(F f & F g); GF(f & G g) = GF f & FG g;
          // GF(f & q) = G(F f & q) for suspendable q, and GF(f & e) = G(F f & e)
          // for any pure eventuality e (GF(f & X X F g) = G(F f & F g)): e holds
          // at infinitely many positions iff at all, as F e = e.
          std::vector<Formula> plain, ev, gl, q;
          for (const Formula& c : b.children()) {
            if (opt_.event_univ && (suspendable(c) || (c.is_eventual() && !c.is(Op::Eventually))))
              q.push_back(c);
            else if (c.is(Op::Eventually))
              ev.push_back(c[0]);
            else if (c.is(Op::Always))
              gl.push_back(c[0]);
            else
              plain.push_back(c);
          }
          if (!ev.empty() || !gl.empty() || !q.empty()) {
            std::vector<Formula> inside = q;
            if (!plain.empty() || ev.empty()) inside.push_back(F(And(plain)));
            for (const Formula& e : ev) inside.push_back(F(e));
            std::vector<Formula> out{G(And(std::move(inside)))};
            if (!gl.empty()) out.push_back(F(G(And(std::move(gl)))));
            return And(std::move(out));
          }
        }
        if (b.is(Op::Next)) return G(F(b[0]));  // GF X f = GF f
        break;
      }
      default:
        break;
    }
    return f;
  }

  Formula rule_u(const Formula& f) {
    const Formula &a = f[0], &b = f[1];
    if (opt_.event_univ && b.is_eventual()) return b;  // f U e = e
    if (opt_.basics) {
      if (a.is(Op::Next) && b.is(Op::Next)) return X(U(a[0], b[0]));
      // (X f) U b = b | X(b M f) for Boolean b: the X moves out.  With
      // (X f) W b = b | X(b R f), (X f) M b = b & X(b U f) and
      // (X f) R b = b & X(b W f), from the one-step expansions (e.g.
      // g = (X f) R b = b & X(f | g), so X's operand is f | (b & X(...)),
      // i.e. b W f).  Spot applies them by default although they may
      // enlarge the formula.
      if (opt_.lift_next && a.is(Op::Next) && b.is_boolean()) {
        met_plain_rule_ = true;
        return Or({b, X(M(b, a[0]))});
      }
      if (b == G(a)) return b;  // f U G f = G f
      if (b.is(Op::Or) && contains(b.children(), G(a))) {
        // f U (g | G f) = f W g
        std::vector<Formula> rest;
        for (const Formula& c : b.children())
          if (c != G(a)) rest.push_back(c);
        return W(a, Or(std::move(rest)));
      }
      if (b.is(Op::And) && contains(b.children(), a)) {
        // f U (g & f) = g M f
        std::vector<Formula> rest;
        for (const Formula& c : b.children())
          if (c != a) rest.push_back(c);
        return M(And(std::move(rest)), a);
      }
    }
    if (opt_.event_univ && suspendable(a) && b.is(Op::Next)) return X(U(a, b[0]));
    // u U g = (u | g) & F g for a purely universal u (the dual of the rule for e R g).
    if (opt_.event_univ && a.is_universal() && !suspendable(a)) {
      if (opt_.split_release) return And({Or({a, b}), F(b)});
      met_split_rule_ = true;  // Note [split rules met]
    }
    if (opt_.event_univ) {
      // Note [suspendable operands of binary operators].
      for (Op join : {Op::Or, Op::And})
        if (Formula l = lift_suspendable(f, join); l != f) return l;
    }
    if (opt_.implications) {
      if (implies(a, b)) return b;
      if (implies(neg(a), b)) return F(b);
      // b => f U b => F b, so f U b = b when F b => b (by containment).
      if (!b.is_eventual() && contained(F(b), b)) return b;
      if (a.is_eventual() && implies(b, a)) return F(b);
      if (b.is(Op::Until) || b.is(Op::WeakUntil)) {
        if (implies(a, b[0])) return b;  // f U (g U h) = g U h, f U (g W h) = g W h
        if (b.is(Op::Until) && implies(b[0], a)) return U(a, b[1]);
      }
      if (b.is(Op::Release) || b.is(Op::StrongRelease)) {
        const Formula& inner = b[1];
        if ((inner.is(Op::Until) || inner.is(Op::WeakUntil)) && implies(a, inner[0])) return b;
        // f U (g R h) = g R h and f U (g M h) = g M h if f => h: h holds
        // wherever f does, so h holds until the point where g R h (g M h)
        // starts, and g R h (g M h) holds from the start.
        if (implies(a, b[1])) return b;
      }
      if (a.is(Op::Until) || a.is(Op::WeakUntil)) {
        if (implies(a[0], b)) return U(a[1], b);  // (f U g) U h = g U h if f => h
        if (a.is(Op::Until) && implies(a[1], b)) return Or({a, b});
      }
      if (a.is(Op::Or)) {
        // (f | g) U h = f U h if g => h
        std::vector<Formula> kept;
        for (const Formula& c : a.children())
          if (!implies(c, b)) kept.push_back(c);
        if (kept.size() < a.arity()) return U(Or(std::move(kept)), b);
      }
    }
    return f;
  }

  Formula rule_w(const Formula& f) {
    const Formula &a = f[0], &b = f[1];
    if (opt_.event_univ && a.is_universal()) return Or({a, b});  // u W g = u | g
    // e1 W e2 = G e1 | e2 for pure eventualities (f U e = e).  (The same
    // holds for any f, but keeping f W e as one obligation gives smaller
    // automata: F(p2 & X(p2 W F!p1)) has 4 states, its G-split form 5.)
    if (opt_.event_univ && b.is_eventual() &&
        ((opt_.join_eventualities && a.is_eventual()) || opt_.split_weak_until)) {
      if (opt_.join_eventualities && a.is_eventual()) met_plain_rule_ = true;
      return Or({G(a), b});
    }
    if (opt_.event_univ && b.is_eventual()) met_split_rule_ = true;  // Note [split rules met]
    if (opt_.basics) {
      if (a.is(Op::Next) && b.is(Op::Next)) return X(W(a[0], b[0]));
      if (opt_.lift_next && a.is(Op::Next) && b.is_boolean()) {
        met_plain_rule_ = true;
        return Or({b, X(R(b, a[0]))});  // (X f) W b
      }
      if (b == G(a)) return b;
      if (b.is(Op::Or) && contains(b.children(), G(a))) {
        std::vector<Formula> rest;
        for (const Formula& c : b.children())
          if (c != G(a)) rest.push_back(c);
        return W(a, Or(std::move(rest)));
      }
      if (b.is(Op::And) && contains(b.children(), a)) {
        // f W (g & f) = g R f
        std::vector<Formula> rest;
        for (const Formula& c : b.children())
          if (c != a) rest.push_back(c);
        return R(And(std::move(rest)), a);
      }
    }
    if (opt_.event_univ) {
      // Note [suspendable operands of binary operators].
      if (Formula l = lift_suspendable(f, Op::Or); l != f) return l;
    }
    if (opt_.implications) {
      if (implies(neg(a), b)) return Formula::tt();
      if (implies(a, b)) return b;
      if (b.is(Op::WeakUntil) && implies(a, b[0])) return b;
      // f W (g R h) = g R h if f => h (as for U; if f holds forever, so does h).
      if (b.is(Op::Release) && implies(a, b[1])) return b;
      if ((b.is(Op::Until) || b.is(Op::WeakUntil)) && implies(b[0], a)) return W(a, b[1]);
      if (a.is(Op::Until) || a.is(Op::WeakUntil)) {
        if (implies(a[0], b)) return W(a[1], b);
        if (implies(a[1], b)) return Or({a, b});
      }
      if (a.is(Op::Or)) {
        std::vector<Formula> kept;
        for (const Formula& c : a.children())
          if (!implies(c, b)) kept.push_back(c);
        if (kept.size() < a.arity()) return W(Or(std::move(kept)), b);
      }
    }
    return f;
  }

  Formula rule_r(const Formula& f) {
    const Formula &a = f[0], &b = f[1];
    if (opt_.event_univ && b.is_universal()) return b;  // f R u = u
    if (opt_.basics) {
      if (a.is(Op::Next) && b.is(Op::Next)) return X(R(a[0], b[0]));
      if (opt_.lift_next && a.is(Op::Next) && b.is_boolean()) {
        met_plain_rule_ = true;
        return And({b, X(W(b, a[0]))});  // (X f) R b
      }
      if (b == F(a)) return b;           // f R F f = F f
      if (b.is(Op::And) && contains(b.children(), F(a))) {
        // f R (g & F f) = f M g
        std::vector<Formula> rest;
        for (const Formula& c : b.children())
          if (c != F(a)) rest.push_back(c);
        return M(a, And(std::move(rest)));
      }
      if (b.is(Op::Or) && contains(b.children(), a)) {
        // f R (g | f) = g W f
        std::vector<Formula> rest;
        for (const Formula& c : b.children())
          if (c != a) rest.push_back(c);
        return W(Or(std::move(rest)), a);
      }
    }
    if (opt_.event_univ && suspendable(a) && b.is(Op::Next)) return X(R(a, b[0]));
    // e R g = (e & g) | G g for a pure eventuality e: e holds at one position only if at
    // the first, so either it releases g at once or it never holds (the dual of
    // e M g = e & g).  One obligation becomes two, which is smaller for some formulas
    // only: with split_release.
    if (opt_.event_univ && a.is_eventual() && !suspendable(a)) {
      if (opt_.split_release) return Or({And({a, b}), G(b)});
      met_split_rule_ = true;  // Note [split rules met]
    }
    if (opt_.event_univ) {
      // Note [suspendable operands of binary operators].
      for (Op join : {Op::Or, Op::And})
        if (Formula l = lift_suspendable(f, join); l != f) return l;
    }
    if (opt_.implications) {
      if (implies(b, a)) return b;
      if (implies(b, neg(a))) return G(b);
      // G b => f R b => b, so f R b = b when b => G b (by containment:
      // X(X G p3 M (p2 | p3)) is its own G without being purely universal).
      if (!b.is_universal() && contained(b, G(b))) return b;
      if (a.is_universal() && implies(a, b)) return G(b);
      if ((b.is(Op::Release) || b.is(Op::StrongRelease)) && implies(b[0], a)) return b;
      if (b.is(Op::Release) && implies(a, b[0])) return R(a, b[1]);
      // f R (g U h) = g U h and f R (g W h) = g W h if h => f (the duals of
      // the rules for f U (g M h) and f U (g R h)): the release comes at the
      // latest with h.
      if ((b.is(Op::Until) || b.is(Op::WeakUntil)) && implies(b[1], a)) return b;
      if (a.is(Op::Release) || a.is(Op::StrongRelease)) {
        if (implies(b, a[0])) return R(a[1], b);
        if (implies(a[1], b)) return R(And({a[0], a[1]}), b);
      }
      if (a.is(Op::And)) {
        // (f & g) R h = f R h if h => g
        std::vector<Formula> kept;
        for (const Formula& c : a.children())
          if (!implies(b, c)) kept.push_back(c);
        if (kept.size() < a.arity()) return R(And(std::move(kept)), b);
      }
    }
    return f;
  }

  Formula rule_m(const Formula& f) {
    const Formula &a = f[0], &b = f[1];
    if (opt_.event_univ && a.is_eventual()) return And({a, b});  // e M g = e & g
    // u1 M u2 = F u1 & u2 for purely universal formulas (dual of the rule
    // for W).
    if (opt_.event_univ && b.is_universal() &&
        ((opt_.join_eventualities && a.is_universal()) || opt_.split_weak_until)) {
      if (opt_.join_eventualities && a.is_universal()) met_plain_rule_ = true;
      return And({F(a), b});
    }
    if (opt_.event_univ && b.is_universal()) met_split_rule_ = true;  // Note [split rules met]
    if (opt_.basics) {
      if (a.is(Op::Next) && b.is(Op::Next)) return X(M(a[0], b[0]));
      if (opt_.lift_next && a.is(Op::Next) && b.is_boolean()) {
        met_plain_rule_ = true;
        return And({b, X(U(b, a[0]))});  // (X f) M b
      }
      if (b == F(a)) return b;
      if (b.is(Op::And) && contains(b.children(), F(a))) {
        std::vector<Formula> rest;
        for (const Formula& c : b.children())
          if (c != F(a)) rest.push_back(c);
        return M(a, And(std::move(rest)));
      }
      if (b.is(Op::Or) && contains(b.children(), a)) {
        // f M (g | f) = g U f
        std::vector<Formula> rest;
        for (const Formula& c : b.children())
          if (c != a) rest.push_back(c);
        return U(Or(std::move(rest)), a);
      }
    }
    if (opt_.event_univ) {
      // Note [suspendable operands of binary operators].
      if (Formula l = lift_suspendable(f, Op::And); l != f) return l;
    }
    if (opt_.implications) {
      if (implies(b, a)) return b;
      if (implies(b, neg(a))) return Formula::ff();
      if (b.is(Op::StrongRelease) && implies(b[0], a)) return b;
      // f M (g U h) = g U h if h => f (the dual of f W (g R h) = g R h).
      if (b.is(Op::Until) && implies(b[1], a)) return b;
      if ((b.is(Op::StrongRelease) || b.is(Op::Release)) && implies(a, b[0])) return M(a, b[1]);
      if (a.is(Op::StrongRelease) || a.is(Op::Release)) {
        if (implies(b, a[0])) return M(a[1], b);
        if (a.is(Op::StrongRelease) && implies(a[1], b)) return M(And({a[0], a[1]}), b);
      }
      if (a.is(Op::And)) {
        std::vector<Formula> kept;
        for (const Formula& c : a.children())
          if (!implies(b, c)) kept.push_back(c);
        if (kept.size() < a.arity()) return M(And(std::move(kept)), b);
      }
    }
    return f;
  }

  Formula rule_and(const Formula& f) {
    std::vector<Formula> cs = f.children();
    if (opt_.basics) {
      Formula grouped = group(f);
      if (grouped != f) return grouped;
      for (std::size_t i = 0; i < cs.size(); ++i) {
        const Formula& c = cs[i];
        for (std::size_t j = 0; j < cs.size(); ++j) {
          if (i == j) continue;
          const Formula& d = cs[j];
          // (F g) & (f U g) = f U g; (F g) & (f W g) = f U g;
          // (F f) & (f R g) = f M g; (F f) & (f M g) = f M g.
          if (c.is(Op::Eventually)) {
            if ((d.is(Op::Until) || d.is(Op::WeakUntil)) && d[1] == c[0])
              return replace2(cs, i, j, U(d[0], d[1]));
            if ((d.is(Op::Release) || d.is(Op::StrongRelease)) && d[0] == c[0])
              return replace2(cs, i, j, M(d[0], d[1]));
          }
          // (f1 U f2) & (f3 W f2) = (f1 & f3) U f2;
          // (f1 R f2) & (f1 M f3) = f1 M (f2 & f3).
          if (c.is(Op::Until) && d.is(Op::WeakUntil) && c[1] == d[1])
            return replace2(cs, i, j, U(And({c[0], d[0]}), c[1]));
          if (c.is(Op::Release) && d.is(Op::StrongRelease) && c[0] == d[0])
            return replace2(cs, i, j, M(c[0], And({c[1], d[1]})));
          // f & ((X f) W g) = g R f; f & ((X f) U g) = g M f.
          if ((d.is(Op::WeakUntil) || d.is(Op::Until)) && d[0] == X(c))
            return replace2(cs, i, j, d.is(Op::WeakUntil) ? R(d[1], c) : M(d[1], c));
          // f & (g | X(g R f)) = g R f; f & (g | X(g M f)) = g M f.
          if (d.is(Op::Or) && d.arity() == 2) {
            for (int k = 0; k < 2; ++k) {
              const Formula &g = d[k], &x = d[1 - k];
              if (x.is(Op::Next) && (x[0].is(Op::Release) || x[0].is(Op::StrongRelease)) &&
                  x[0][0] == g && x[0][1] == c)
                return replace2(cs, i, j, x[0]);
            }
          }
          // f & X(G(f & g) & h) = G f & X(G g & h).
          if (d.is(Op::Next)) {
            std::vector<Formula> inner = operands(d[0], Op::And);
            for (std::size_t k = 0; k < inner.size(); ++k) {
              if (!inner[k].is(Op::Always)) continue;
              std::vector<Formula> gs = operands(inner[k][0], Op::And);
              if (!contains(gs, c)) continue;
              std::vector<Formula> rest_g;
              for (const Formula& x : gs)
                if (x != c) rest_g.push_back(x);
              std::vector<Formula> rest_x = without(inner, k);
              rest_x.push_back(G(And(std::move(rest_g))));
              return replace2(cs, i, j, And({G(c), X(And(std::move(rest_x)))}));
            }
          }
        }
      }
    }
    if (opt_.event_univ) {
      // G(e) & q = G(e & q) for a pure eventuality e and suspendable q.
      for (std::size_t i = 0; i < cs.size(); ++i) {
        if (!cs[i].is(Op::Always) || !cs[i][0].is_eventual()) continue;
        for (std::size_t j = 0; j < cs.size(); ++j)
          if (j != i && suspendable(cs[j]) && !cs[j].is(Op::Always))
            return replace2(cs, i, j, G(And({cs[i][0], cs[j]})));
      }
      // (X f) & (FG g) = X(f & FG g): the X moves out.
      std::vector<Formula> xs, susp, rest;
      for (const Formula& c : cs) {
        if (c.is(Op::Next))
          xs.push_back(c[0]);
        else if (suspendable(c))
          susp.push_back(c);
        else
          rest.push_back(c);
      }
      if (xs.size() == 1 && !susp.empty()) {
        susp.push_back(xs[0]);
        rest.push_back(X(And(std::move(susp))));
        return And(std::move(rest));
      }
    }
    if (opt_.implications && cs.size() <= kMaxPairwiseOperands) {
      for (std::size_t i = 0; i < cs.size(); ++i)
        for (std::size_t j = 0; j < cs.size(); ++j) {
          if (i == j) continue;
          if (implies(cs[i], cs[j])) return And(without(cs, j));  // f & g = f if f => g
          if (implies(cs[i], neg(cs[j]))) return Formula::ff();
        }
    }
    return f;
  }

  Formula rule_or(const Formula& f) {
    std::vector<Formula> cs = f.children();
    if (opt_.basics) {
      Formula grouped = group(f);
      if (grouped != f) return grouped;
      for (std::size_t i = 0; i < cs.size(); ++i) {
        const Formula& c = cs[i];
        for (std::size_t j = 0; j < cs.size(); ++j) {
          if (i == j) continue;
          const Formula& d = cs[j];
          // (G f) | (f U g) = f W g; (G f) | (f W g) = f W g;
          // (G g) | (f R g) = f R g; (G g) | (f M g) = f R g.
          if (c.is(Op::Always)) {
            if ((d.is(Op::Until) || d.is(Op::WeakUntil)) && d[0] == c[0])
              return replace2o(cs, i, j, W(d[0], d[1]));
            if ((d.is(Op::Release) || d.is(Op::StrongRelease)) && d[1] == c[0])
              return replace2o(cs, i, j, R(d[0], d[1]));
          }
          // (f1 U f2) | (f1 W f3) = f1 W (f2 | f3);
          // (f1 R f2) | (f3 M f2) = (f1 | f3) R f2.
          if (c.is(Op::Until) && d.is(Op::WeakUntil) && c[0] == d[0])
            return replace2o(cs, i, j, W(c[0], Or({c[1], d[1]})));
          if (c.is(Op::Release) && d.is(Op::StrongRelease) && c[1] == d[1])
            return replace2o(cs, i, j, R(Or({c[0], d[0]}), c[1]));
          // f | ((X f) R g) = g W f; f | ((X f) M g) = g U f.
          if ((d.is(Op::Release) || d.is(Op::StrongRelease)) && d[0] == X(c))
            return replace2o(cs, i, j, d.is(Op::Release) ? W(d[1], c) : U(d[1], c));
          // f | (g & X(g W f)) = g W f; f | (g & X(g U f)) = g U f.
          if (d.is(Op::And) && d.arity() == 2) {
            for (int k = 0; k < 2; ++k) {
              const Formula &g = d[k], &x = d[1 - k];
              if (x.is(Op::Next) && (x[0].is(Op::WeakUntil) || x[0].is(Op::Until)) &&
                  x[0][0] == g && x[0][1] == c)
                return replace2o(cs, i, j, x[0]);
            }
          }
          // f | X(F f | h) = F f | X h.
          if (d.is(Op::Next)) {
            std::vector<Formula> inner = operands(d[0], Op::Or);
            if (contains(inner, F(c))) {
              std::vector<Formula> rest;
              for (const Formula& x : inner)
                if (x != F(c)) rest.push_back(x);
              return replace2o(cs, i, j, Or({F(c), X(Or(std::move(rest)))}));
            }
          }
        }
      }
    }
    if (opt_.event_univ) {
      // F f1 | ... | F fn | q1 | ... = F(f1 | ... | fn | q1 | ...) when
      // there are no other operands (suspendable q: F q = q).
      bool all_f_or_q = true, any_f = false, any_q = false;
      for (const Formula& c : cs) {
        if (c.is(Op::Eventually) && !suspendable(c))
          any_f = true;
        else if (suspendable(c))
          any_q = true;
        else
          all_f_or_q = false;
      }
      if (opt_.join_eventualities && all_f_or_q && any_f && any_q) {
        met_plain_rule_ = true;
        std::vector<Formula> inner;
        for (const Formula& c : cs)
          inner.push_back(c.is(Op::Eventually) && !suspendable(c) ? c[0] : c);
        return F(Or(std::move(inner)));
      }
      // G !a | F(a & e) = !a W (a & e) for pure eventualities e: the first
      // position where a holds precedes every other, and e, true at a later
      // one, is true there too, so F(a & e) = !a U (a & e); then
      // G f | f U g = f W g.  (G(!p0 | X(F(p1 & F p2) | G !p1)), a Dwyer et
      // al. pattern: 6 states, with the weak until 4.)
      for (std::size_t i = 0; i < cs.size(); ++i) {
        if (!cs[i].is(Op::Eventually) || !cs[i][0].is(Op::And)) continue;
        std::vector<Formula> plain;
        bool any_eventual = false;
        for (const Formula& c : cs[i][0].children()) {
          if (c.is_eventual())
            any_eventual = true;
          else
            plain.push_back(c);
        }
        if (!any_eventual || plain.empty()) continue;
        const Formula not_a = neg(And(std::move(plain)));
        for (std::size_t j = 0; j < cs.size(); ++j)
          if (j != i && cs[j].is(Op::Always) && cs[j][0] == not_a)
            return replace2o(cs, i, j, W(not_a, cs[i][0]));
      }
      // F(u) | q = F(u | q) for a purely universal u and suspendable q.
      for (std::size_t i = 0; i < cs.size(); ++i) {
        if (!cs[i].is(Op::Eventually) || !cs[i][0].is_universal()) continue;
        for (std::size_t j = 0; j < cs.size(); ++j)
          if (j != i && suspendable(cs[j]) && !cs[j].is(Op::Eventually))
            return replace2o(cs, i, j, F(Or({cs[i][0], cs[j]})));
      }
      // (X f) | (GF g) = X(f | GF g).
      std::vector<Formula> xs, susp, rest;
      for (const Formula& c : cs) {
        if (c.is(Op::Next))
          xs.push_back(c[0]);
        else if (suspendable(c))
          susp.push_back(c);
        else
          rest.push_back(c);
      }
      if (xs.size() == 1 && !susp.empty()) {
        susp.push_back(xs[0]);
        rest.push_back(X(Or(std::move(susp))));
        return Or(std::move(rest));
      }
    }
    if (opt_.implications && cs.size() <= kMaxPairwiseOperands) {
      for (std::size_t i = 0; i < cs.size(); ++i)
        for (std::size_t j = 0; j < cs.size(); ++j) {
          if (i == j) continue;
          if (implies(cs[i], cs[j])) return Or(without(cs, i));  // f | g = g if f => g
          if (implies(neg(cs[i]), cs[j])) return Formula::tt();
        }
    }
    return f;
  }

  // `cs` with operands i and j replaced by `merged` (a conjunction).
  static Formula replace2(const std::vector<Formula>& cs, std::size_t i, std::size_t j,
                          Formula merged) {
    std::vector<Formula> out;
    for (std::size_t k = 0; k < cs.size(); ++k)
      if (k != i && k != j) out.push_back(cs[k]);
    out.push_back(std::move(merged));
    return And(std::move(out));
  }
  static Formula replace2o(const std::vector<Formula>& cs, std::size_t i, std::size_t j,
                           Formula merged) {
    std::vector<Formula> out;
    for (std::size_t k = 0; k < cs.size(); ++k)
      if (k != i && k != j) out.push_back(cs[k]);
    out.push_back(std::move(merged));
    return Or(std::move(out));
  }

  std::shared_ptr<PropDict> dict_;
  LtlSimplifyOptions opt_;
  std::unordered_map<std::size_t, Formula> memo_, neg_memo_, parity_memo_;
  std::unordered_map<std::size_t, bdd> bdd_memo_;
  std::map<std::pair<std::size_t, std::size_t>, bool> imp_memo_, lcc_memo_;
  int lcc_checks_ = 0;
  // Note [split rules met]: a rule that split_weak_until or split_release decides was
  // reached with the option off.  While none is, each rule chose what it would have
  // chosen with both options on, so the rewriting with them (the same steps, given the
  // same containment answers) returns the same formula.
  bool met_split_rule_ = false;
  // Likewise for the plain rewriting (no containment oracle, lift_next and
  // join_eventualities off): a rule fired that those options allow, or the oracle
  // answered true.  While none did, every choice was the one the plain rewriting makes
  // (its rules are a subset, and without the oracle every containment is false).
  bool met_plain_rule_ = false;
  std::vector<Formula> keep_;  // keeps the memo keys' nodes (and so their ids) alive
  int nesting_ = 0;
};

LtlSimplifier::LtlSimplifier(std::shared_ptr<PropDict> dict, const LtlSimplifyOptions& opt) {
  if (!dict) throw std::invalid_argument("LtlSimplifier: null PropDict");
  impl_ = std::make_unique<Impl>(std::move(dict), opt);
}
LtlSimplifier::~LtlSimplifier() = default;
Formula LtlSimplifier::simplify(const Formula& f) { return impl_->run(f); }
bool LtlSimplifier::met_split_rule() const { return impl_->met_split_rule(); }
bool LtlSimplifier::met_plain_rule() const { return impl_->met_plain_rule(); }
bool LtlSimplifier::implies(const Formula& f, const Formula& g) {
  return impl_->implies_syntactically(f, g);
}

Formula simplify_ltl(const Formula& f, const std::shared_ptr<PropDict>& dict,
                     const LtlSimplifyOptions& opt) {
  return LtlSimplifier(dict, opt).simplify(f);
}

}  // namespace ltlc::automata
