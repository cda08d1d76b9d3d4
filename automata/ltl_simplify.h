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
