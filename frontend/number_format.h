#pragma once
/// \file
/// How numbers are shown to people: in diagnostics, summaries, reports and
/// help texts.  Deterministic and locale-independent (std::to_chars).
///
/// * format_number(): the shortest text that reads back to the same double,
///   for values as the user wrote them or as the program computed them
///   exactly ("0.15", "1e-06", "48.91").
/// * format_significant(): rounded to a number of significant digits, for
///   quantities derived by floating-point arithmetic, whose last bits are
///   noise (1.6 + 0.05 is 1.6500000000000001 in binary arithmetic; rounded
///   it shows as 1.65); format_compared() picks the digits so that a printed
///   comparison stays true.
/// * decimal_multiple(): k·step computed so that sample times print as the
///   decimals they are (201 × 0.01 is 2.01, where the product of the doubles
///   is 2.0100000000000002).
///
/// Machine-readable artifacts (JSON values, generated C++ constants, trace
/// columns) keep their own exact or fixed formats.

#include <cstdint>
#include <string>

namespace ltlc {

/// The shortest decimal text that reads back to exactly `v`; "nan", "inf",
/// "-inf"; -0 prints as "0".
std::string format_number(double v);

/// `v` rounded to `digits` (1..17) significant digits in the shorter of
/// fixed and scientific form, trailing zeros removed (printf's %g): "0.05",
/// "1.5e-07"; "nan", "inf", "-inf"; -0 prints as "0".
std::string format_significant(double v, int digits);

/// A derived value `v` that a message compares with `against` ("... = 1.65 >
/// 1.5"): the fewest significant digits, at least `min_digits`, whose text
/// reads back to a number that compares with `against` as `v` does (so
/// 1.5000000001 > 1.5 does not print as "1.5 > 1.5").
std::string format_compared(double v, double against, int min_digits = 6);

/// k·step, where step is taken as the decimal its shortest text shows
/// (0.01 = 1/100): the result is the double nearest to that exact decimal
/// product when it is representable without rounding the integers involved,
/// and the plain product k·step otherwise.
double decimal_multiple(std::int64_t k, double step);

}  // namespace ltlc
