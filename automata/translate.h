#pragma once
/// \file
/// LTL → transition-based generalized Büchi automata (TGBA), simplified, and
/// deterministic and minimal where the language allows it.
///
/// Algorithm (docs/automata.md):
///  1. The formula is put in negation normal form; each state of the
///     automaton is a formula (a conjunction of obligations), so state
///     identity is pointer identity of hash-consed formulas.
///  2. Each state formula is expanded symbolically into a BDD over the
///     propositions, one "next" variable per X-obligation and one "promise"
///     variable per postponed eventuality (U, F, M), following Couvreur,
///     "On-the-fly verification of linear temporal logic", FM 1999, and the
///     BDD-based variant of Duret-Lutz & Poitrenaud, "SPOT: an extensible
///     model checking library using transition-based generalized Büchi
///     automata", MASCOTS 2004 (Spot's ltl2tgba_fm).  An irredundant
///     sum-of-products cover (Minato 1992) of that BDD gives the edges.
///     One acceptance set per eventuality: an edge belongs to the set of e
///     iff it does not postpone e.
///  3. Simplifications (simplify.h): pruning of states that cannot reach an
///     accepting cycle, useless-acceptance-set removal, quotient by the
///     coarsest bisimulation that respects acceptance marks, parallel edge
///     merging, canonical numbering.
///  4. Determinization (determinize.h): safety → minimal deterministic
///     automaton (subset construction + Moore minimisation), obligation →
///     minimal weak DBA (Dax, Eisinger & Klaedtke, ATVA 2007), checked for
///     equivalence against the translation of the negation.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "automata/automaton.h"
#include "frontend/diagnostic.h"
#include "frontend/formula.h"

namespace ltlc::automata {

enum class Determinism : std::uint8_t {
  /// Safety and obligation formulas (syntactic classes) get their minimal
  /// deterministic automaton; others get the simplified TGBA (docs/design.md decision 4).
  Auto,
  /// As Auto, and additionally: the WDBA construction is tried for every
  /// formula; if the result is not deterministic, the status is
  /// NoDeterministic (with the reason in the diagnostic).
  Deterministic,
  /// The simplified TGBA, never determinized (for comparisons and tests).
  Nondeterministic,
  /// The smaller of the two: the deterministic automaton of Auto when it
  /// has no more states than the simplified TGBA, else the TGBA (as Spot's
  /// `--small`).  The default of `ltlc translate`; synthesis uses Auto,
  /// because Δ needs determinism (docs/automata.md, "Determinization policy").
  Small,
};

struct TranslateOptions {
  Determinism determinism = Determinism::Auto;
  /// Degeneralize to a state-based Büchi automaton (1 acceptance set,
  /// prefer_state_acc set) at the end.
  bool buchi = false;
  /// Run the simplifications of step 3 (off only for testing).
  bool simplify = true;
  /// Rewrite the formula first (automata/ltl_simplify.h; off only for
  /// testing: the tests check the rewriting against the unrewritten
  /// translation).
  bool rewrite = true;
  /// Upper bound on the states of any intermediate automaton (tableau,
  /// powerset); exceeding it gives status TooManyStates.
  std::size_t max_states = 100000;
  /// Upper bound on the edges of any intermediate automaton and on the letter classes of
  /// one tableau state (Note [edge budget] in translate.cpp); exceeding it gives status
  /// TooManyStates.
  std::size_t max_edges = 100000;
  /// Upper bound on BuDDy's node table while translating (2^21 nodes: ~40 MiB, and as
  /// much again for the operation caches); exceeding it gives status TooManyStates.
  std::size_t max_bdd_nodes = std::size_t{1} << 21;
  /// Auto only, when set: the deterministic automaton is kept only while it has at most
  /// `factor` × (states of the simplified TGBA) + `slack` states (the subset construction
  /// stops at a few times that); beyond it the result is the TGBA, with
  /// TranslateResult::determinization_skipped.  Synthesis uses this: its game lets Δ
  /// choose the edge of a nondeterministic automaton (docs/synthesis.md, "Chosen-edge
  /// synthesis"), so a determinisation that multiplies the states buys nothing.
  struct DeterminizationBound {
    std::size_t factor = 2;
    std::size_t slack = 2;
  };
  std::optional<DeterminizationBound> bound_determinization = std::nullopt;
};

enum class TranslateStatus : std::uint8_t {
  Ok,
  TooManyStates,    ///< diagnostic code `too-many-states`
  NoDeterministic,  ///< diagnostic code `no-deterministic-automaton`
  TooManyAccSets,   ///< diagnostic code `too-many-acceptance-sets` (> kMaxAccSets = 64 eventualities)
};
const char* to_string(TranslateStatus s);

struct TranslateResult {
  TranslateStatus status = TranslateStatus::Ok;
  /// The automaton when status is Ok; for NoDeterministic, the
  /// (nondeterministic) simplified TGBA is still provided.
  std::optional<Automaton> automaton;
  /// Empty when Ok; otherwise one error diagnostic (no source range; the
  /// caller may attach one) with the code named above.
  Diagnostics diagnostics;
  /// True if the automaton is deterministic and minimal for its class
  /// (safety: minimal DBA; obligation: minimal WDBA).
  bool minimal_deterministic = false;
  /// The deterministic automaton was not built (or not kept) because it exceeded
  /// TranslateOptions::bound_determinization: `automaton` is the TGBA.
  bool determinization_skipped = false;
  /// Human-readable summary of how the automaton was obtained, e.g.
  /// "safety: minimal deterministic (subset construction + Moore)".
  std::string method;
  bool ok() const { return status == TranslateStatus::Ok; }
};

/// Translates `f` over the propositions of `dict` (its propositions are
/// interned with role Unspecified unless already registered).  Never throws
/// for any formula; problems are reported through the result.  The
/// automaton's aps() are the formula's propositions in order of occurrence,
/// `name` is the formula in Spot syntax, and, for the TGBA, state_names are
/// the state formulas.  Output is canonical: the same formula and options
/// give the same automaton (numbering, edge order) in every process.
TranslateResult translate(const ltl::Formula& f, const std::shared_ptr<PropDict>& dict,
                          const TranslateOptions& opt = {});

/// The unsimplified tableau TGBA of step 2 (for tests); nullopt if more
/// than `max_states` states or more than 32 eventualities.
std::optional<Automaton> translate_tableau(const ltl::Formula& f,
                                           const std::shared_ptr<PropDict>& dict,
                                           std::size_t max_states = 100000, bool rewrite = true);

namespace detail {
/// The translation's conservative syntactic implication x => y (with `eventual`, the rules
/// of Note [dominated moves] too), with or without Note [conjunct shortcut] (both in
/// translate.cpp); for the test that compares the two.
bool implies_for_testing(const ltl::Formula& x, const ltl::Formula& y, bool eventual,
                         bool conjunct_shortcut);
/// Whether the tableaux share one memo of irredundant covers (Note [shared covers] in
/// translate.cpp; on by default).  For tests comparing the translations with and without.
void set_shared_covers(bool on);
/// Whether the rewriting variants of one formula share their tableaux (Note [variant
/// tableaux] in translate.cpp; on by default).  Likewise for tests.
void set_shared_variant_tableaux(bool on);
/// Whether every tableau of translate() and translate_tableau() has one promise per goal
/// (Note [promises per goal] in translate.cpp; by default only one variant of the
/// formulas where two eventualities share a goal).  For the tests of those tableaux.
void set_goal_promises_everywhere(bool on);
/// Whether the split rewritings are skipped where the full rewriting shows that they
/// would return its formula (Note [split rules met] in translate.cpp; on by default).
/// Likewise.
void set_split_prediction(bool on);
}  // namespace detail

}  // namespace ltlc::automata
