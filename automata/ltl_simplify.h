#pragma once
/// \file
/// Language-preserving rewriting of LTL formulas before translation
/// (docs/automata.md, "Formula rewriting").  The rules are those of Spot's
/// manual ("Spot's Temporal Logic Formulas", chapters on simplifications:
/// basic simplifications, simplifications for eventual and universal
/// formulas, simplifications based on implications), which collect rules of
/// Somenzi & Bloem (CAV 2000), Etessami & Holzmann (CONCUR 2000), Tauriainen
/// (TR 2003) and Babiak et al. (TACAS 2012).  Implications are proved
/// syntactically (Somenzi & Bloem's rules, extended), Boolean ones with BDDs.

#include <functional>
#include <memory>

#include "automata/automaton.h"
#include "frontend/formula.h"

namespace ltlc::automata {

struct LtlSimplifyOptions {
  /// The basic rules (F(a U b) = F b, GF(a | X b) = GF(a | b), ...).
  bool basics = true;
  /// Rules for pure eventualities and purely universal formulas
  /// (G(a & X F b) = G(a & F b), X q = q for suspendable q, ...).
  bool event_univ = true;
  /// Rules that need f => g (a & b = a if a => b, a U b = F b if !a => b, ...).
  bool implications = true;
  /// Also rewrite f W e = G f | e for any f when e is a pure eventuality, and
  /// f M u = F f & u when u is purely universal (by default only when both
  /// operands are): one obligation becomes two, which is smaller for some
  /// formulas and larger for others (translate() tries both).
  bool split_weak_until = false;
  /// Also rewrite e R g = (e & g) | G g for a pure eventuality e and
  /// u U g = (u | g) & F g for a purely universal u: like split_weak_until,
  /// two obligations instead of one (translate() tries it as a variant).
  bool split_release = false;
  /// e1 W e2 = G e1 | e2 for pure eventualities, its dual u1 M u2 = F u1 & u2,
  /// and F f1 | ... | F fn | q1 | ... = F(f1 | ... | fn | q1 | ...) for
  /// suspendable q: smaller on most formulas, not on all.
  bool join_eventualities = true;
  /// The rules that move X out of U, W, R, M with a Boolean right operand
  /// ((X f) U b = b | X(b M f), ...), which may enlarge the formula.
  bool lift_next = true;
  /// Language containment checks (Tauriainen, TR 2003; Spot's "containment
  /// checks"): when set, f => g is also proved by this oracle, which must
  /// answer true only if L(f) ⊆ L(g) (both in negation normal form), and X f,
  /// F f, G f are replaced by f when equivalent.  Used on small formulas
  /// only (kMaxContainmentSize nodes), at most kMaxContainmentChecks times.
  std::function<bool(const ltl::Formula&, const ltl::Formula&)> contained;
};

/// A rewriter with its caches; one per translation (formulas are
/// single-threaded, and the caches hold references to them).
class LtlSimplifier {
 public:
  /// Boolean implication checks use BDD variables of `dict` (the formulas'
  /// propositions are interned in it).
  explicit LtlSimplifier(std::shared_ptr<PropDict> dict, const LtlSimplifyOptions& opt = {});
  ~LtlSimplifier();
  LtlSimplifier(const LtlSimplifier&) = delete;
  LtlSimplifier& operator=(const LtlSimplifier&) = delete;

  /// The simplified form of `f` (any formula; the result is in negation
  /// normal form and has the same models).
  ltl::Formula simplify(const ltl::Formula& f);
  /// Whether a rule that `split_weak_until` or `split_release` decides was reached with
  /// that option off (Note [split rules met] in ltl_simplify.cpp): while it was not, the
  /// rewriting with both options on takes the same steps, and with the same containment
  /// answers returns the same formulas.
  bool met_split_rule() const;
  /// Whether a rule fired that the plain options (no `contained`, `lift_next` and
  /// `join_eventualities` off, the split options as here) would not fire, or the oracle
  /// answered true: while none did, the rewriting with those options returns the same
  /// formulas (Note [split rules met] in ltl_simplify.cpp).
  bool met_plain_rule() const;
  /// True only if every model of `f` is a model of `g`, proved by the
  /// syntactic rules (Note [syntactic implication]); both in negation
  /// normal form.  False proves nothing.
  bool implies(const ltl::Formula& f, const ltl::Formula& g);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// LtlSimplifier(dict, opt).simplify(f).
ltl::Formula simplify_ltl(const ltl::Formula& f, const std::shared_ptr<PropDict>& dict,
                          const LtlSimplifyOptions& opt = {});

}  // namespace ltlc::automata
