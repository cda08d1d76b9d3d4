#pragma once
/// \file
/// The game signature of an automaton: which propositions the environment
/// chooses (observations), which ltlc chooses (controllers) and which are
/// the global controller predicate (always true).  Paper Sec. II: P = O ⊎ C ⊎ {G}.

#include <bdd.h>

#include <cstdint>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "runtime/ltlc_runtime.h"

namespace ltlc::synthesis {

using automata::EdgeId;
using automata::StateId;

/// Bit i = the i-th observation of a Signature (at most runtime::kMaxBits).
using ObservationBits = runtime::Bits;
/// Bit i = the i-th controller of a Signature (at most runtime::kMaxBits).
using ControllerBits = runtime::Bits;
inline constexpr unsigned kMaxObservations = runtime::kMaxBits;
inline constexpr unsigned kMaxControllers = runtime::kMaxBits;

/// The propositions of an automaton split by role, each list in the
/// automaton's `aps()` order (which is also the bit order of
/// ObservationBits / ControllerBits).
struct Signature {
  std::vector<std::size_t>
      observations;  ///< dict indices; includes `unspecified` when those are observations
  std::vector<std::size_t> controllers;  ///< dict indices
  std::vector<std::size_t> globals;      ///< dict indices; always true
  std::vector<std::size_t> unspecified;  ///< dict indices of ApRole::Unspecified propositions

  std::vector<std::string> observation_names;
  std::vector<std::string> controller_names;

  bdd observation_vars = bddtrue;  ///< variable set (for bdd_forall)
  bdd controller_vars = bddtrue;   ///< variable set (for bdd_exist)
  bdd global_cube = bddtrue;       ///< conjunction of the global literals (for bdd_restrict)

  ControllerBits all_controllers() const {
    return runtime::low_bits<ControllerBits>(controllers.size());
  }
  ObservationBits all_observations() const {
    return runtime::low_bits<ObservationBits>(observations.size());
  }
};

/// Builds the signature of `aut`.  Propositions with ApRole::Unspecified are
/// treated as observations (the environment's) unless `unspecified_as` says
/// Controller; the conservative default makes a result never depend on a
/// proposition nobody declared controllable.  Throws InvalidArgument with more
/// than runtime::kMaxBits observations or controllers, or for `unspecified_as` =
/// Global/Unspecified.
Signature signature_of(const automata::Automaton& aut,
                       automata::ApRole unspecified_as = automata::ApRole::Observation);

/// The BDD cube fixing every observation to its value in `o`.
bdd observation_cube(const Signature& sig, const automata::PropDict& dict, ObservationBits o);
/// The BDD cube fixing every controller to its value in `c`.
bdd controller_cube(const Signature& sig, const automata::PropDict& dict, ControllerBits c);

/// "o1 & !o2" style rendering of an observation valuation ("true" when there
/// are no observations); `mask` limits the printed observations.
std::string observation_to_string(const Signature& sig, ObservationBits o,
                                  ObservationBits mask = ~ObservationBits{0u});
/// The same over the observation names alone (no BDDs needed).
std::string observation_to_string(const std::vector<std::string>& names, ObservationBits o,
                                  ObservationBits mask = ~ObservationBits{0u});
/// The paper's tuple notation: "{1,1,0}" in controller order.
std::string controllers_to_string(const Signature& sig, ControllerBits c);

}  // namespace ltlc::synthesis
