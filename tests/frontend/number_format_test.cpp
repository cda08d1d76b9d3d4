// Unit tests of frontend/number_format.h against printf/strtod as oracles.
#include "frontend/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace ltlc {
namespace {

std::string printf_g(double v, int digits) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

TEST(NumberFormat, ShortestRoundTrip) {
  EXPECT_EQ(format_number(0.15), "0.15");
  EXPECT_EQ(format_number(48.91), "48.91");
  EXPECT_EQ(format_number(1e-6), "1e-06");
  EXPECT_EQ(format_number(4), "4");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(0.1 + 0.05), "0.15000000000000002");  // the noise is real
  EXPECT_EQ(format_number(std::nan("")), "nan");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
}

// Oracle: the text reads back exactly, and no printf %.Pg with fewer
// significant digits does (except for integers printed in full).
TEST(NumberFormat, ShortestRoundTripOnRandomDoubles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(-10, 10);
  std::uniform_int_distribution<int> expo(-30, 30);
  for (int i = 0; i < 5000; ++i) {
    double v = mant(rng) * std::pow(10.0, expo(rng));
    if (i % 5 == 0) v = std::round(v * 1000) / 1000;  // short decimals too
    std::string s = format_number(v);
    ASSERT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
    // Leading zeros of "0.00x" are not significant.
    std::string m = s.substr(0, s.find('e'));
    std::size_t first = m.find_first_of("123456789");
    std::size_t sig = 0;
    // std::to_chars prefers the fewest characters: a large integer prints in
    // full ("677510666845842688") when that is shorter than its scientific form.
    if (s.find_first_of(".e") == std::string::npos) continue;
    for (std::size_t j = first == std::string::npos ? m.size() : first; j < m.size(); ++j) {
      sig += m[j] >= '0' && m[j] <= '9';
    }
    for (int p = 1; p < static_cast<int>(sig); ++p) {
      ASSERT_NE(std::strtod(printf_g(v, p).c_str(), nullptr), v)
          << s << " is not the shortest: " << printf_g(v, p);
    }
  }
}

TEST(NumberFormat, SignificantMatchesPrintfG) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mant(-10, 10);
  std::uniform_int_distribution<int> expo(-12, 12);
  for (int i = 0; i < 5000; ++i) {
    double v = mant(rng) * std::pow(10.0, expo(rng));
    for (int d : {1, 3, 6, 9, 15}) ASSERT_EQ(format_significant(v, d), printf_g(v, d)) << v;
  }
  EXPECT_EQ(format_significant(1.6 + 0.05, 15), "1.65");
  EXPECT_EQ(format_significant(0.12 - 0.1, 15), "0.02");
  EXPECT_EQ(format_significant(-0.0, 6), "0");
  EXPECT_EQ(format_significant(std::nan(""), 6), "nan");
}

TEST(NumberFormat, ComparedKeepsTheComparisonTrue) {
  EXPECT_EQ(format_compared(1.6 + 0.05, 1.5), "1.65");
  EXPECT_EQ(format_compared(std::hypot(1.1, 0.1) + 0.05, 0.5), "1.15454");
  EXPECT_EQ(format_compared(1.5000000001, 1.5), "1.5000000001");
  EXPECT_EQ(format_compared(1.4999999, 1.5), "1.4999999");
  EXPECT_EQ(format_compared(0.12 - 0.1, 0.05 + 0.05), "0.02");
  EXPECT_EQ(format_compared(0.1, 0.1), "0.1");
  // Oracle: the printed value compares as the value does, on random pairs
  // that differ in the last digits.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.1, 10);
  std::uniform_int_distribution<int> ulps(-40, 40);
  for (int i = 0; i < 5000; ++i) {
    double a = u(rng), v = a;
    for (int k = ulps(rng); k != 0; k += k > 0 ? -1 : 1) v = std::nextafter(v, k > 0 ? 1e9 : -1e9);
    std::string s = format_compared(v, a);
    double back = std::strtod(s.c_str(), nullptr);
    ASSERT_EQ((back > a) - (back < a), (v > a) - (v < a)) << s << " vs " << a;
  }
}

// Oracle: the decimal k·m·10^-d written out as text and read by strtod
// (which rounds correctly).
double decimal_oracle(long long k, long long mantissa, int decimals) {
  std::string digits = std::to_string(k * mantissa);
  bool neg = digits[0] == '-';
  if (neg) digits.erase(0, 1);
  while (static_cast<int>(digits.size()) <= decimals) digits.insert(0, "0");
  digits.insert(digits.size() - static_cast<std::size_t>(decimals), ".");
  return std::strtod(((neg ? "-" : "") + digits).c_str(), nullptr);
}

TEST(NumberFormat, DecimalMultiplesAreTheDecimals) {
  EXPECT_EQ(201 * 0.01, 2.0100000000000002);  // why decimal_multiple exists
  EXPECT_EQ(decimal_multiple(201, 0.01), 2.01);
  EXPECT_EQ(format_number(decimal_multiple(4891, 0.01)), "48.91");
  EXPECT_EQ(format_number(decimal_multiple(15, 0.01)), "0.15");
  const struct {
    double step;
    long long mantissa;
    int decimals;
  } steps[] = {{0.01, 1, 2},  {0.005, 5, 3}, {0.02, 2, 2}, {0.1, 1, 1},
               {0.25, 25, 2}, {0.001, 1, 3}, {1.5, 15, 1}, {0.0125, 125, 4}};
  for (const auto& s : steps) {
    for (long long k = -50; k <= 200000; k += (k < 1000 ? 1 : 37)) {
      double got = decimal_multiple(k, s.step);
      ASSERT_EQ(got, decimal_oracle(k, s.mantissa, s.decimals)) << k << " x " << s.step;
      // Never far from the plain product.
      ASSERT_LE(std::fabs(got - static_cast<double>(k) * s.step),
                4 * std::numeric_limits<double>::epsilon() * std::fabs(got) + 1e-300);
    }
  }
  // Products too long for exact integers, and steps without a short decimal
  // form, fall back to the product.
  const double third = 1.0 / 3.0;  // 0.3333333333333333: 3 x 3333333333333333 > 2^53
  EXPECT_EQ(decimal_multiple(3, third), 3 * third);
  EXPECT_EQ(decimal_multiple(1000000, third), 1000000 * third);
  EXPECT_EQ(decimal_multiple(7, 1e-30), 7 * 1e-30);
  EXPECT_EQ(decimal_multiple(0, 0.01), 0.0);
}

}  // namespace
}  // namespace ltlc
