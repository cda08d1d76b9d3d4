#pragma once
/// \file
/// HOA v1, the Hanoi Omega-Automata format (Babiak et al., CAV 2015;
/// https://adl.github.io/hoaf/): writer and reader.
///
/// The writer prints one automaton with explicit transition labels over AP
/// numbers, in a canonical form: the same automaton always gives the same
/// bytes, and `to_hoa(parse_hoa(to_hoa(a)))` is byte-identical to
/// `to_hoa(a)` (the tests check this).  The reader accepts the whole format
/// for non-alternating automata whose acceptance condition is equivalent to
/// generalized Büchi (docs/automata.md, "HOA support"), including the output
/// of Spot's `ltl2tgba -H`.

#include <memory>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "frontend/diagnostic.h"

namespace ltlc::automata {

struct HoaOptions {
  /// If non-empty, a `tool: "<tool>"` header (no version: output stays
  /// stable across releases).
  std::string tool;
  /// Use state-based acceptance (`State: 0 {0}`, property `state-acc`) when
  /// aut.prefer_state_acc is set and aut.is_state_based().  When false,
  /// marks are always printed on edges.
  bool allow_state_acc = true;
};

/// The automaton in HOA v1, ending with "--END--\n".
///
/// Headers, in order: `HOA: v1`, `name:` (if aut.name is non-empty),
/// `States:`, one `Start:` per initial state, `AP:` (names quoted),
/// `controllable-AP:` (the APs whose PropDict role is ApRole::Controller;
/// omitted when there are none), `acc-name:` (`all`, `Buchi` or
/// `generalized-Buchi n`), `Acceptance:`, `properties:`.  Labels are
/// irredundant sums of products (Minato–Morreale ISOP) computed in AP order,
/// so they do not depend on BDD variable numbering; edges are printed in
/// their stored order.
///
/// Throws InvalidArgument if a guard uses a proposition outside aut.aps().
std::string to_hoa(const Automaton& aut, const HoaOptions& opt = {});

/// A HOA label expression (`0&!1 | 2`, `t`, `f`) for `guard` over the AP
/// positions of `aut` (the same ISOP form as in to_hoa()).
std::string hoa_label(const Automaton& aut, const bdd& guard);

/// Reads every automaton of a HOA stream (several automata may follow each
/// other; `--ABORT--` discards the automaton being read, with a
/// `hoa-aborted` warning).  Atomic propositions are interned in `dict` (so
/// automata read with the same dictionary share BDD variables);
/// `controllable-AP` propositions get ApRole::Controller when they have no
/// role yet.  Problems are appended to `diags` with their source ranges;
/// an automaton with errors is skipped and reading resumes after its
/// `--END--`.
///
/// Diagnostic codes: hoa-syntax, hoa-bad-version, hoa-duplicate-header,
/// hoa-unknown-header, hoa-missing-acceptance, hoa-bad-ap, hoa-bad-alias,
/// hoa-bad-state, hoa-duplicate-state, hoa-bad-acc-set, hoa-mixed-labels,
/// hoa-implicit-labels, unsupported-alternation, unsupported-acceptance,
/// hoa-aborted (warning), hoa-acc-name-mismatch (warning),
/// hoa-property-mismatch (warning).
std::vector<Automaton> parse_hoa(const std::shared_ptr<const SourceFile>& file,
                                 const std::shared_ptr<PropDict>& dict, Diagnostics& diags);

/// Convenience for tests and trusted input: reads exactly one automaton and
/// throws InvalidArgument with the rendered diagnostics on any error.
Automaton parse_hoa_or_throw(const std::string& text, const std::shared_ptr<PropDict>& dict);

}  // namespace ltlc::automata
