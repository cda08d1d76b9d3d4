#include "synthesis/signature.h"

#include "frontend/diagnostic.h"

namespace ltlc::synthesis {

using automata::ApRole;

Signature signature_of(const automata::Automaton& aut, ApRole unspecified_as) {
  if (unspecified_as != ApRole::Observation && unspecified_as != ApRole::Controller)
    throw InvalidArgument(
        "signature_of: unspecified propositions must become observations or controllers");
  const automata::PropDict& dict = aut.props();
  Signature sig;
  for (std::size_t ap : aut.aps()) {
    ApRole r = dict.role(ap);
    if (r == ApRole::Unspecified) {
      sig.unspecified.push_back(ap);
      r = unspecified_as;
    }
    switch (r) {
      case ApRole::Observation:
        sig.observations.push_back(ap);
        sig.observation_names.push_back(dict.name(ap));
        break;
      case ApRole::Controller:
        sig.controllers.push_back(ap);
        sig.controller_names.push_back(dict.name(ap));
        break;
      case ApRole::Global:
        sig.globals.push_back(ap);
        break;
      case ApRole::Unspecified:
        break;
    }
  }
  if (sig.observations.size() > kMaxObservations)
    throw InvalidArgument("synthesis supports at most " + std::to_string(kMaxObservations) +
                          " observation propositions, this task has " +
                          std::to_string(sig.observations.size()));
  if (sig.controllers.size() > kMaxControllers)
    throw InvalidArgument("synthesis supports at most " + std::to_string(kMaxControllers) +
                          " controller propositions, this task has " +
                          std::to_string(sig.controllers.size()));
  sig.observation_vars = dict.varset(sig.observations);
  sig.controller_vars = dict.varset(sig.controllers);
  sig.global_cube = bddtrue;
  for (std::size_t g : sig.globals) sig.global_cube &= dict.literal(g);
  return sig;
}

bdd observation_cube(const Signature& sig, const automata::PropDict& dict, ObservationBits o) {
  bdd c = bddtrue;
  for (std::size_t i = 0; i < sig.observations.size(); ++i)
    c &= (o >> i & 1u) ? dict.literal(sig.observations[i]) : !dict.literal(sig.observations[i]);
  return c;
}

bdd controller_cube(const Signature& sig, const automata::PropDict& dict, ControllerBits v) {
  bdd c = bddtrue;
  for (std::size_t i = 0; i < sig.controllers.size(); ++i)
    c &= (v >> i & 1u) ? dict.literal(sig.controllers[i]) : !dict.literal(sig.controllers[i]);
  return c;
}

std::string observation_to_string(const Signature& sig, ObservationBits o, ObservationBits mask) {
  return observation_to_string(sig.observation_names, o, mask);
}

std::string observation_to_string(const std::vector<std::string>& names, ObservationBits o,
                                  ObservationBits mask) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!(mask >> i & 1u)) continue;
    if (!out.empty()) out += " & ";
    if (!(o >> i & 1u)) out += "!";
    out += names[i];
  }
  return out.empty() ? "true" : out;
}

std::string controllers_to_string(const Signature& sig, ControllerBits c) {
  std::string out = "{";
  for (std::size_t i = 0; i < sig.controllers.size(); ++i) {
    if (i) out += ",";
    out += (c >> i & 1u) ? "1" : "0";
  }
  return out + "}";
}

}  // namespace ltlc::synthesis
