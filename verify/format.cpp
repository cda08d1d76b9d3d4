#include "verify/format.h"

#include <charconv>
#include <cmath>

namespace ltlc::verify {

std::string fmt(double v) {
  if (v == 0) v = 0;  // drop the sign of -0
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  (void)ec;
  return std::string(buf, p);
}

std::string fmt_exact(double v) {
  if (v == 0) v = 0;
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  return std::string(buf, p);
}

}  // namespace ltlc::verify
