#pragma once
/// \file
/// Degeneralization of a TGBA into a state-based Büchi automaton.

#include "automata/automaton.h"

namespace ltlc::automata {

/// The classical counter construction (Gastin & Oddoux, CAV 2001, Sec. 3;
/// Giannakopoulou & Lerda, FORTE 2002): states (q, l) with level l in
/// 0..n, where n = aut.num_acc_sets(); from level l (n counts as 0) an edge
/// with marks M advances the level past every consecutive set of M, and
/// reaching n enters the accepting copy.  The result has one acceptance set,
/// is state-based (every edge leaving an accepting state is marked, no other
/// edge is) with prefer_state_acc set, keeps determinism, and has the same
/// language.  n = 0 gives a copy in which every state is accepting.  States
/// that cannot reach an accepting cycle are removed; states are named
/// "<name> [l]" when `aut` has state names.  Edges between SCCs count as
/// carrying every set (Note [degeneralization levels]), and the result is
/// reduced by direct simulation.
Automaton degeneralize(const Automaton& aut);

}  // namespace ltlc::automata
