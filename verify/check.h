#pragma once
/// \file
/// `ltlc check` as a library: temporal and physical properties of traces.
///
/// A Checker is built once from a CheckConfig (formulas are translated to
/// automata here, once) and then checks any number of traces, each with
/// one streaming pass in constant memory.  Verdict semantics: docs/check.md.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "frontend/diagnostic.h"
#include "frontend/formula.h"
#include "verify/physical.h"
#include "verify/result.h"
#include "verify/trace.h"

namespace ltlc::verify {

/// How a finite trace is judged (lasso words with a cycle always get the
/// exact ω-verdict).
enum class Semantics : std::uint8_t {
  /// Four-valued RV-LTL (Bauer, Leucker & Schallhart 2010): LTL3's verdict
  /// when it is final; otherwise presumably satisfied or presumably violated
  /// by the finite-trace (FLTL) verdict of the prefix read.  The default.
  Rv,
  Ltl3,  ///< three-valued: violated / satisfied (good prefix) / inconclusive (Bauer et al. 2011)
  Ltlf,  ///< the trace is the whole behaviour; X is the strong next (De Giacomo & Vardi 2013)
};
const char* to_string(Semantics s);

/// One temporal property: a formula, or an automaton given by the user.
struct TemporalSpec {
  std::string name;                     ///< "ltl", "automaton", ...
  std::optional<ltl::Formula> formula;  ///< translated by the Checker (φ and ¬φ)
  std::shared_ptr<const automata::Automaton> automaton;  ///< used when no formula
  std::string source;                                    ///< the formula text / file, for reports
  /// Roles of the propositions (`ltlc check --spec`): a violation's witness
  /// then says whether the controllers or the observations broke the guard.
  std::vector<std::string> controllers;
  std::vector<std::string> observations;
  std::vector<std::string> globals;
};

struct CheckConfig {
  Semantics semantics = Semantics::Rv;
  std::vector<TemporalSpec> temporal;
  PhysicalConfig physical;
  DeltaOracle* delta = nullptr;  ///< not owned; null: no delta_conformance property
  /// Not owned; null: no observer_conformance property.
  const ObserverOracle* observers = nullptr;
  /// Stop reading a trace at its first violation (the remaining properties
  /// are reported on the prefix read; the result is marked incomplete).
  bool stop_on_violation = false;
  /// Upper bound on automaton states for the translation.
  std::size_t max_states = 100000;
  /// The propositions the formulas are translated over; null: each Checker makes its own.
  /// Sharing one (created early, see pipeline/check.cpp) matters for speed: BDD variables
  /// are allocated process-wide in order, and a dictionary created after the translator's
  /// scratch variables exist gets variables below them, an order in which the subset
  /// construction of a large automaton is several times slower.
  std::shared_ptr<automata::PropDict> dict;
};

class Checker {
 public:
  /// Translates the formulas.  Problems (a translation that exceeds
  /// max_states, an automaton over more than kMaxLetterAps propositions) are appended
  /// to `diags`; the property is then reported as Error on every trace.
  Checker(CheckConfig config, Diagnostics& diags);
  ~Checker();
  Checker(const Checker&) = delete;
  Checker& operator=(const Checker&) = delete;

  const CheckConfig& config() const { return config_; }
  /// Checks one opened trace.
  TraceResult check(TraceReader& reader);
  /// Opens `path` ("-" = stdin) and checks it; open errors give a
  /// TraceResult whose properties are all Error.
  TraceResult check_file(const std::string& path, TraceFormat format,
                         const ReaderOptions& opt = {});

  /// Names of the properties reported for a trace of the given format, in order.
  std::vector<std::string> property_names(TraceFormat format) const;

  struct Prepared;  ///< a translated temporal property (implementation detail)

 private:
  CheckConfig config_;
  std::vector<std::unique_ptr<Prepared>> temporal_;
};

/// Exit status for a set of results (docs/check.md): 2 if any trace or
/// property has an error, else 1 if any property is violated, else 3 if
/// `strict` and any property is presumably violated or inconclusive, else 0.
int exit_status(const std::vector<TraceResult>& results, bool strict);

}  // namespace ltlc::verify
