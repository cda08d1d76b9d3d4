#pragma once
/// \file
/// Language-preserving rewritings of formulas in negation normal form that
/// make the tableau smaller (docs/automata.md, "Formula rewriting").  They
/// are a subset of Spot's "basic reductions" (Duret-Lutz, "Manipulating LTL
/// formulas using Spot 1.0", ATVA 2013, Sec. 5.1) and of the rules of
/// Somenzi & Bloem, "Efficient Büchi automata from LTL formulae", CAV 2000:
///
///   F a | F b        = F(a | b)          G a & G b        = G(a & b)
///   X a | X b        = X(a | b)          X a & X b        = X(a & b)
///   G F a | G F b    = G F(a | b)        F G a & F G b    = F G(a & b)
///   (a U b)|(a U c)  = a U (b | c)       (a U c)&(b U c)  = (a & b) U c
///   (a W b)|(a W c)  = a W (b | c)       (a W c)&(b W c)  = (a & b) W c
///   (a R c)|(b R c)  = (a | b) R c       (a R b)&(a R c)  = a R (b & c)
///   (a M c)|(b M c)  = (a | b) M c
///
/// Fewer subformulas means fewer obligations per tableau state; e.g.
/// FGp1 | ... | FGpn has n+1 states instead of 2n+1.

#include "frontend/formula.h"

namespace ltlc::ltl {

/// Applies the rules above bottom-up until none applies.  The argument must
/// be in negation normal form (throws std::invalid_argument otherwise); the
/// result is in negation normal form and has the same models.
Formula reduce_basics(const Formula& nnf);

}  // namespace ltlc::ltl
