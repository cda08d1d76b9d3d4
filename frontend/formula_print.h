#pragma once
/// \file
/// Printing formulas in Spot's syntax; the output re-parses to the same formula.

#include <string>

#include "frontend/formula.h"

namespace ltlc::ltl {

enum class Syntax : std::uint8_t {
  Spot,     ///< `G g & ((pf1 & pst4) W (pd14 & X G pf2))`
  Unicode,  ///< `□ g ∧ ((pf1 ∧ pst4) W (pd14 ∧ ○ □ pf2))`
  Spin,     ///< `[] g && ((pf1 && pst4) ...)`: W/M/xor rewritten (spin has no W)
  Lbt,      ///< LBT prefix syntax (`& G p0 U p1 p2`), for `lbt` and LTL2BA-era tools
};

std::string to_string(const Formula& f, Syntax syntax = Syntax::Spot);

/// True if `name` can be printed without quotes (and re-parses as the same AP).
bool is_plain_ap_name(const std::string& name);

}  // namespace ltlc::ltl
