#pragma once
/// \file
/// The table of the spec's tunable parameters: the properties of the
/// `global`, `controller` and `simulation` blocks that have defaults
/// (docs/spec-language.md).  One row names a parameter, the block it belongs
/// to, the values it accepts, what it means and where it lives in the Spec;
/// the spec parser, the semantic checker, the JSON writer and reader and the
/// `--set` overrides all read this table, so adding a parameter is one row
/// here plus its field (with its default) in frontend/spec.h.
///
/// The default of a parameter is the initializer of its field in
/// frontend/spec.h; default_number() reads it from a default-constructed
/// block, so there is one place that states it.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"

namespace ltlc::spec {

/// The block a parameter is written in.
enum class ParamBlock : std::uint8_t {
  Global,      ///< `global NAME`: GlobalController
  Controller,  ///< `controller NAME`: ControllerLaw (one value per controller)
  Simulation,  ///< `simulation`: SimulationSettings
};
const char* to_string(ParamBlock b);

/// The values a parameter accepts.
enum class ParamDomain : std::uint8_t {
  Positive,     ///< a finite number > 0
  AtLeastOne,   ///< a finite number >= 1
  Finite,       ///< any finite number
  NonNegative,  ///< a finite number >= 0 (0: the feature is off)
  /// A finite number > 0 where written; left out, the feature is off (the
  /// member keeps 0).  Writing 0 is an error rather than a second spelling
  /// of "off", so a typo such as `min_dwell 0` for `0.3` is not silent.
  PositiveOrOff,
  Integer,      ///< an integer in [0, 2^53] (a seed)
  Navigation,   ///< a navigation-function kind (NavigationKind)
};

/// One row of the table.
struct ParamInfo {
  std::string_view name;  ///< in the spec language and in the JSON form
  /// The name `--set` documents and uses in its messages ("ds", "k1", "T_s");
  /// `--set` accepts `name` too.
  std::string_view set_name;
  ParamBlock block = ParamBlock::Global;
  ParamDomain domain = ParamDomain::Positive;
  /// A noun phrase for messages ("navigation-function exponent").
  std::string_view meaning;
  /// One sentence for documentation.
  std::string_view doc;
  /// Where the value lives: exactly the member matching `block` and
  /// `domain` is set.
  double GlobalController::*global = nullptr;
  NavigationKind GlobalController::*kind = nullptr;
  double ControllerLaw::*controller = nullptr;
  double SimulationSettings::*simulation = nullptr;

  bool is_number() const { return domain != ParamDomain::Navigation; }
};

/// Every parameter, grouped by block (Global, Controller, Simulation) and in
/// the order the docs, the JSON form and the messages list them.
std::span<const ParamInfo> spec_parameters();
/// The parameters of one block, in table order.
std::vector<const ParamInfo*> parameters_of(ParamBlock b);
/// The parameter of block `b` named `name` (the spec-language name), or null.
const ParamInfo* find_parameter(ParamBlock b, std::string_view name);

/// The spellings of an enumerated domain ("normalized", "printed",
/// "pairwise"), empty for numbers.
std::vector<std::string> parameter_choices(const ParamInfo& p);

/// The value of numeric parameter `p` in a block (InvalidArgument if `p`
/// is not a number of that block).
double& number_of(const ParamInfo& p, GlobalController& g);
double& number_of(const ParamInfo& p, ControllerLaw& c);
double& number_of(const ParamInfo& p, SimulationSettings& s);
double number_of(const ParamInfo& p, const GlobalController& g);
double number_of(const ParamInfo& p, const ControllerLaw& c);
double number_of(const ParamInfo& p, const SimulationSettings& s);

/// The default of `p` as a number (numeric parameters) and as text (every
/// parameter: "4", "0.001", "normalized").
double default_number(const ParamInfo& p);
std::string default_text(const ParamInfo& p);

/// How a number falls outside a parameter's domain.
enum class DomainProblem : std::uint8_t {
  None,         ///< the value is accepted
  NotFinite,    ///< NaN or infinite
  NotPositive,  ///< <= 0 (Positive and AtLeastOne)
  BelowOne,     ///< in (0, 1) (AtLeastOne)
  Negative,     ///< < 0 (NonNegative, Integer)
  NotInteger,   ///< not an integer in [0, 2^53] (Integer)
};
DomainProblem domain_problem(const ParamInfo& p, double v);

/// Parameters that are each in their domain but do not fit together (or with
/// the robots).  The checker reports them located in the spec; the
/// overrides report them as `bad-override`.
struct ParameterConflict {
  enum class Kind : std::uint8_t {
    HorizonBelowSamplingPeriod,    ///< the horizon is shorter than one sampling period
    SaturationWithinContact,       ///< `normalized`: saturation_distance ≤ r_i + r_j
    JitterNotBelowSamplingPeriod,  ///< sampling_jitter ≥ sampling_period
  };
  Kind kind = Kind::HorizonBelowSamplingPeriod;
  std::size_t robot_i = 0;  ///< SaturationWithinContact: the first such pair (i < j)
  std::size_t robot_j = 0;
  double sum_of_radii = 0;  ///< r_i + r_j
};
/// The conflicts among `spec`'s parameters, each kind at most once (the first
/// pair of robots), considering only values that are in their domains.
std::vector<ParameterConflict> parameter_conflicts(const Spec& spec);

/// Applies one `--set` override "NAME=VALUE" to `spec` (docs/cli.md,
/// `ltlc simulate`).  NAME is a global or simulation parameter (its
/// `set_name` or its name) or `<controller parameter>.<controller>`
/// ("gain.pf1").  A malformed item, an unknown name, a value outside the
/// parameter's domain or an unknown controller is the error `bad-override`
/// (without a location: the item is not in a file) and leaves `spec`
/// unchanged.  Returns true if the override was applied.
bool apply_override(Spec& spec, std::string_view item, Diagnostics& diags);
/// Applies each item in order, then checks the result for parameter
/// conflicts (a horizon below the new sampling period, a saturation distance
/// within two robots' radii), which are `bad-override` too.  True if every
/// item was applied and no conflict arose; otherwise `spec` may hold some of
/// the overrides and should be discarded.
bool apply_overrides(Spec& spec, std::span<const std::string> items, Diagnostics& diags);

}  // namespace ltlc::spec
