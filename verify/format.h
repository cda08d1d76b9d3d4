#pragma once
/// \file
/// Number formatting for reports: deterministic, locale-independent.

#include <string>

namespace ltlc::verify {

/// `v` with 6 significant digits in the shortest of fixed/scientific form
/// ("0.05", "1.5e-07"); "-0" is printed as "0".
std::string fmt(double v);

/// `v` with up to 17 significant digits, round-tripping (for JSON-like uses).
std::string fmt_exact(double v);

}  // namespace ltlc::verify
