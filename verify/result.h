#pragma once
/// \file
/// Verdicts and their evidence, shared by every property of `ltlc check`.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "frontend/diagnostic.h"

namespace ltlc::verify {

/// The verdict of one property on one trace (docs/check.md, "Verdicts").
/// The four values of RV-LTL (Bauer, Leucker & Schallhart, "Comparing LTL
/// semantics for runtime verification", J. Logic Comput. 2010) plus the
/// undecided LTL3 value and tool errors.
enum class Verdict : std::uint8_t {
  Satisfied,     ///< no continuation of the trace can fail (or the exact ω-verdict of a lasso)
  Violated,      ///< a bad prefix was read; sticky
  Inconclusive,  ///< no violation yet, some continuation could fail, and no presumption is made
  Error,         ///< the property could not be checked (bad trace, translation failure)
  PresumablySatisfied,  ///< undecided, but the finite trace satisfies it (every eventuality
                        ///< discharged)
  PresumablyViolated,   ///< undecided, and the finite trace does not satisfy it (an eventuality
                        ///< pending)
};
const char* to_string(Verdict v);

/// A predicate whose value differs from the nearest allowed guard.
struct Difference {
  std::string predicate;
  bool expected = false;
  bool got = false;
  /// "controller", "observation", "global" when the property knows the
  /// predicates' roles (`ltlc check --spec`), else empty.
  std::string role;
};

/// Where and why a property failed.
struct Witness {
  std::uint64_t step = 0;  ///< 0-based sample index of the violating sample
  double time = 0;         ///< its time (the time column, or the step)
  std::uint64_t line = 0;  ///< its line in the trace file (0 if not line-based)
  /// Automaton states before the step (temporal properties), readable.
  std::vector<std::string> states;
  /// The valuation read: (predicate, value) in the monitor's order.
  std::vector<std::pair<std::string, bool>> valuation;
  /// The guards that were possible from `states` (into live states).
  std::vector<std::string> allowed;
  /// The allowed guard closest to the valuation (Hamming distance) and the
  /// predicates that would have to change to satisfy it.
  std::string nearest;
  std::vector<Difference> differences;
  /// With roles known: "controllers" when some allowed guard holds with the
  /// observations as read (the controller vector broke it; `differences`
  /// then lists controllers only), "global" when it needs the global
  /// predicate on, "observations" when no controller vector could have met
  /// any allowed guard under the observations read (the environment's move
  /// broke it).  Empty without roles.
  std::string blame;
  /// Further facts, one per line ("r1 and r2 0.083 apart, need 0.1").
  std::vector<std::string> details;
};

struct PropertyResult {
  std::string property;  ///< "ltl", "automaton", "no_collision", "workspace", ...
  Verdict verdict = Verdict::Inconclusive;
  std::string summary;  ///< one line: "violated at step 412 (t=4.12)"
  std::optional<Witness> witness;
  /// Inconclusive: what is still owed ("state 1 (G pf2)", "residual: G g & G pf2").
  std::vector<std::string> pending;
  /// Robustness-style margin (positive = satisfied with room), if the property has one.
  std::optional<double> margin;
  std::string margin_meaning;  ///< "min clearance - (r_i + r_j)"
  /// Step at which the verdict became final (satisfied/violated), if it did early.
  std::optional<std::uint64_t> decided_at;
};

/// Everything `ltlc check` learns about one trace.
struct TraceResult {
  std::string trace;        ///< file name as given
  std::string format;       ///< csv, jsonl, word
  std::string semantics;    ///< ltl3, ltlf, lasso
  std::uint64_t steps = 0;  ///< samples read
  bool complete = true;     ///< false if reading stopped early (--stop-on-violation or an error)
  std::vector<PropertyResult> properties;
  Diagnostics diagnostics;  ///< trace errors (then the properties are Error)
};

}  // namespace ltlc::verify
