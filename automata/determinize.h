#pragma once
/// \file
/// Determinization and minimisation for the classes where it is cheap and
/// exact: safety (subset construction + Moore) and obligation (minimal weak
/// deterministic Büchi automata, Dax, Eisinger & Klaedtke, "Mechanizing the
/// powerset construction for restricted classes of ω-automata", ATVA 2007;
/// Löding, "Efficient minimization of deterministic weak ω-automata", IPL
/// 2001).  All results are deterministic and trimmed: a missing letter means
/// rejection (no explicit sink).

#include <optional>
#include <vector>

#include "automata/automaton.h"

namespace ltlc::automata {

/// Subset construction, ignoring acceptance: states are the non-empty sets of
/// states of `aut` reachable from the set of initial states; 0 acceptance
/// sets.  `subsets` (if given) receives the set of each new state.  nullopt
/// if more than max_states subsets are reached.
std::optional<Automaton> powerset(const Automaton& aut, std::size_t max_states,
                                  std::vector<std::vector<StateId>>* subsets = nullptr);

/// Moore partition refinement of the deterministic `det`, read as a DFA
/// with the states in `final` accepting and missing letters leading to a
/// rejecting sink.  Returns the minimal DFA with the sink's class removed
/// (trimmed), its states numbered by first occurrence; `final_out` receives the finality
/// of each new state.  Acceptance sets and marks of `det` are ignored: the
/// result has 0 sets.  An empty language gives one state without edges.
Automaton minimize_dfa(const Automaton& det, const std::vector<bool>& final,
                       std::vector<bool>* final_out = nullptr);

/// For `aut` with 0 acceptance sets (every infinite run accepts, a safety
/// language): the minimal deterministic automaton (trimmed, 0 sets), or
/// nullopt if the subset construction exceeds max_states.  Throws
/// InvalidArgument if aut has acceptance sets.
std::optional<Automaton> determinize_safety(const Automaton& aut, std::size_t max_states);

/// The weak deterministic automaton of Dax et al.: subset construction, each
/// SCC labelled accepting iff one lasso word that loops in it is accepted by
/// `aut`, Löding's maximal colouring, DFA minimisation.  The result is
/// state-based with one acceptance set (edges leaving accepting states), or
/// 0 sets when no rejecting cycle remains.  It accepts L(aut) exactly when
/// L(aut) is recognisable by a weak deterministic Büchi automaton (an
/// obligation property), and is then the minimal such automaton; otherwise
/// it is some other language, so callers must check equivalence.  nullopt
/// if the subset construction exceeds max_states.
std::optional<Automaton> minimize_wdba(const Automaton& aut, std::size_t max_states);

/// The complement of a deterministic weak automaton (e.g. minimize_wdba's
/// result or any deterministic automaton with 0 sets): completed with a
/// sink, one acceptance set on the internal edges of non-accepting SCCs.
/// Throws InvalidArgument if `det` is not deterministic or not weak.
Automaton complement_deterministic_weak(const Automaton& det);

}  // namespace ltlc::automata
