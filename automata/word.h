#pragma once
/// \file
/// Acceptance of Spot-syntax words (frontend/word.h) by automata.
///
/// Semantics, as in Spot's `autfilt --accept-word`: the word
/// u_0;...;u_k;cycle{v_0;...;v_m} is read as the automaton with one state
/// per letter whose edges are labelled by the letters (Boolean formulas,
/// i.e. sets of valuations); the automaton accepts the word iff its product
/// with that word automaton has an accepting run, i.e. iff some concrete
/// word with letter i in the set of u_i / v_i is accepted.  A proposition
/// that the automaton does not know is existentially quantified in the
/// letter (it cannot influence the run).

#include <memory>

#include "automata/automaton.h"
#include "frontend/word.h"

namespace ltlc::automata {

/// The letter as a BDD over the propositions of `dict`; propositions not in
/// `dict` are existentially quantified away (so `c & !c` stays false).
/// \pre letter.is_boolean() (else InvalidArgument).
bdd letter_bdd(const ltl::Formula& letter, const PropDict& dict);

/// The word as an automaton over `dict`: states 0..|prefix|+|cycle|-1, the
/// edge from state i labelled by letter i, the last state looping back to
/// state |prefix|; 0 acceptance sets.  aps() are the dictionary's
/// propositions that the letters mention.
/// \pre w.cycle is non-empty and every letter is Boolean (else InvalidArgument).
Automaton word_automaton(const ltl::Word& w, const std::shared_ptr<PropDict>& dict);

/// True iff `aut` accepts some concretization of `w` (see the file comment).
/// Uses automata::product and automata::is_empty (emptiness.h).
bool accepts_word(const Automaton& aut, const ltl::Word& w);

}  // namespace ltlc::automata
