#include "frontend/number_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>

namespace ltlc {

namespace {

std::string special(double v) {
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

}  // namespace

std::string format_number(double v) {
  if (!std::isfinite(v)) return special(v);
  if (v == 0) return "0";  // also -0
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string format_significant(double v, int digits) {
  if (!std::isfinite(v)) return special(v);
  if (v == 0) return "0";  // also -0
  if (digits < 1) digits = 1;
  if (digits > 17) digits = 17;
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  return std::string(buf, res.ptr);
}

std::string format_compared(double v, double against, int min_digits) {
  auto order = [](double a, double b) { return (a > b) - (a < b); };
  const int want = order(v, against);
  for (int digits = std::max(1, min_digits); digits < 17; ++digits) {
    std::string s = format_significant(v, digits);
    if (order(std::strtod(s.c_str(), nullptr), against) == want) return s;
  }
  return format_significant(v, 17);
}

double decimal_multiple(std::int64_t k, double step) {
  const double plain = static_cast<double>(k) * step;
  if (!std::isfinite(step) || step == 0) return plain;
  // step = mantissa · 10^-decimals, read off its shortest text.
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, std::fabs(step), std::chars_format::fixed);
  if (res.ec != std::errc()) return plain;
  std::string_view text(buf, static_cast<std::size_t>(res.ptr - buf));
  std::int64_t mantissa = 0;
  int decimals = 0;
  bool after_point = false;
  for (char c : text) {
    if (c == '.') {
      after_point = true;
      continue;
    }
    // 2^53: integers up to here are exact doubles.
    if (mantissa > (std::int64_t{1} << 53) / 10) return plain;
    mantissa = mantissa * 10 + (c - '0');
    if (after_point) ++decimals;
  }
  if (decimals > 22) return plain;  // 10^22 is the largest exact power of ten
  const std::int64_t limit = std::int64_t{1} << 53;
  const std::int64_t ak = k < 0 ? -k : k;
  if (mantissa != 0 && ak > limit / mantissa) return plain;
  double pow10 = 1;
  for (int i = 0; i < decimals; ++i) pow10 *= 10;
  // Both operands are exact, so the quotient is correctly rounded.
  double q = static_cast<double>(ak * mantissa) / pow10;
  if ((k < 0) != (step < 0)) q = -q;
  return q;
}

}  // namespace ltlc
