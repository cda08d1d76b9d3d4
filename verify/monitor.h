#pragma once
/// \file
/// The three-valued (LTL3) monitor: a lazily determinized pair of automata.
///
/// Bauer, Leucker & Schallhart, "Runtime verification for LTL and TLTL",
/// ACM TOSEM 20(4), 2011, Sec. 3: a finite prefix u is
///   ⊥ (violated)  iff no infinite extension of u satisfies φ,
///   ⊤ (satisfied) iff every infinite extension of u satisfies φ,
///   ? otherwise.
/// With A_φ and A_¬φ trimmed to the states whose language is non-empty, u is
/// ⊥ iff A_φ has no run on u (inside the trimmed states), and ⊤ iff A_¬φ has
/// none.  The monitor tracks the set of states of each automaton reachable
/// on the prefix (subset construction on the fly, Note [lazy subsets] in
/// monitor.cpp), so one step is a table look-up once the pair of subsets
/// and the letter have been seen.
///
/// Without A_¬φ (a user-supplied HOA automaton) ⊤ is still detected when
/// A_φ has no acceptance sets (a safety automaton): then the language from a
/// subset is universal iff the subset construction never empties, which is
/// explored on demand for up to 16 propositions.  Otherwise only ⊥ and ? are
/// reported (top_detectable() is false).

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "automata/automaton.h"
#include "verify/ltlf.h"

namespace ltlc::verify {

enum class Ltl3 : std::uint8_t { Unknown, Top, Bottom };
const char* to_string(Ltl3 v);

/// States of `aut` from which some infinite word is accepted (the edges with
/// a false guard are ignored).  SCC-based: a state is live iff it reaches an
/// SCC whose internal edges cover every acceptance set (Couvreur 1999).
std::vector<bool> live_states(const automata::Automaton& aut);

/// Minimum Hamming distance from `letter` to a satisfying assignment of
/// `guard`, with one such assignment: the propositions (indices into `aps`)
/// whose value must flip.  Propositions the guard does not constrain keep
/// their value.  nullopt for a false guard.
struct NearestAssignment {
  std::size_t distance = 0;
  std::vector<std::size_t> flips;  ///< indices into the monitor's aps, increasing
};

class Ltl3Monitor {
 public:
  using MacroId = std::uint32_t;

  /// `pos` accepts the models of φ, `neg` (may be null) those of ¬φ; they
  /// must share a PropDict.  `aps` fixes the letter bits: every proposition
  /// of both automata must be listed (else InvalidArgument).
  Ltl3Monitor(const automata::Automaton& pos, const automata::Automaton* neg,
              std::vector<std::string> aps);

  const std::vector<std::string>& aps() const { return aps_; }
  MacroId initial() const { return 0; }
  /// The macro-state after reading `a` in `m`.
  MacroId step(MacroId m, Letter a);
  Ltl3 verdict(MacroId m) const { return macros_[m].verdict; }
  bool top_detectable() const { return neg_ != nullptr || safety_top_; }
  /// States of A_φ (original numbering) the prefix can be in.
  const std::vector<automata::StateId>& pos_states(MacroId m) const { return macros_[m].pos; }
  const std::vector<automata::StateId>& neg_states(MacroId m) const { return macros_[m].neg; }
  std::size_t num_macro_states() const { return macros_.size(); }
  const automata::Automaton& positive() const { return *pos_; }

  /// The finite-trace reading of acceptance for an automaton given without a
  /// formula (RV-LTL's presumptive verdict, docs/check.md): some run on the
  /// prefix, in `m` before its last letter `a`, takes an edge into a live
  /// state that carries every acceptance set (any edge when there are none).
  bool accepting_step(MacroId m, Letter a) const;

  /// One allowed way to continue from a state: an edge of A_φ into a live state.
  struct Allowed {
    automata::StateId state;
    automata::EdgeId edge;
    std::string guard;  ///< readable guard (automata::guard_to_string)
  };
  /// The edges that were possible in `m` (into live states), in state then edge order.
  std::vector<Allowed> allowed(MacroId m) const;
  /// Nearest allowed guard to `a` among allowed(m): the edge and the flips.
  /// Only the letter bits in `flippable` may change (the others keep their
  /// value); nullopt if no allowed guard can be met that way.
  std::optional<std::pair<Allowed, NearestAssignment>> nearest(MacroId m, Letter a,
                                                               Letter flippable = ~Letter{0}) const;
  /// Readable name of a state of A_φ: "3" or "3 (G pf2)" when the
  /// translation named it.
  std::string state_label(automata::StateId s) const;

 private:
  struct Macro {
    std::vector<automata::StateId> pos, neg;
    Ltl3 verdict = Ltl3::Unknown;
    std::vector<MacroId> dense;  ///< transition table by letter (small alphabets)
  };
  struct PairHash {
    std::size_t operator()(const std::pair<std::uint64_t, Letter>& k) const noexcept {
      return k.first * 0x9e3779b97f4a7c15ULL ^ letter_hash(k.second);
    }
  };

  bool eval(const bdd& guard, Letter a) const;
  std::vector<automata::StateId> successors(const automata::Automaton& aut,
                                            const std::vector<bool>& live,
                                            const std::vector<automata::StateId>& from,
                                            Letter a) const;
  MacroId intern(std::vector<automata::StateId> pos, std::vector<automata::StateId> neg);
  bool universal(const std::vector<automata::StateId>& from);
  std::optional<NearestAssignment> nearest_assignment(const bdd& guard, Letter a,
                                                      Letter flippable) const;

  const automata::Automaton* pos_;
  const automata::Automaton* neg_;
  std::vector<std::string> aps_;
  std::vector<bool> pos_live_, neg_live_;
  std::vector<int> bit_of_var_;  ///< BDD variable → letter bit, -1 if none
  bool safety_top_ = false;
  bool dense_ = false;
  std::vector<Macro> macros_;
  std::unordered_map<std::string, MacroId> index_;
  std::unordered_map<std::pair<std::uint64_t, Letter>, MacroId, PairHash> sparse_;
  std::unordered_map<std::string, bool> universal_;
  MacroId last_from_ = static_cast<MacroId>(-1);
  Letter last_letter_ = 0;
  MacroId last_to_ = 0;
};

}  // namespace ltlc::verify
