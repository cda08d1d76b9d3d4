#pragma once
/// \file
/// A forward-mode dual number Dual<T> = v + d·ε (ε² = 0). The navigation functions are
/// templated on their scalar, so instantiating them with Dual<double> gives exact
/// directional derivatives (and Dual<Dual<double>> second derivatives) to check the
/// hand-written gradients against (docs/navigation.md §10.3).

#include <cmath>
#include <type_traits>

namespace ltlc::control {

/// The plain value of a scalar, for branches (comparisons look at values only).
inline double value_of(double x) { return x; }

template <class T>
struct Dual {
  T v{};  ///< value
  T d{};  ///< derivative along the seed direction

  Dual() = default;
  template <class U, class = std::enable_if_t<std::is_arithmetic_v<U>>>
  Dual(U c) : v(static_cast<double>(c)), d(0.0) {}  // NOLINT: implicit like a double
  Dual(T value, T derivative) : v(value), d(derivative) {}

  friend Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.d + b.d}; }
  friend Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.d - b.d}; }
  friend Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
  friend Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
  friend Dual operator/(const Dual& a, const Dual& b) {
    return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)};
  }
  Dual& operator+=(const Dual& b) { return *this = *this + b; }
  Dual& operator-=(const Dual& b) { return *this = *this - b; }
  Dual& operator*=(const Dual& b) { return *this = *this * b; }
  Dual& operator/=(const Dual& b) { return *this = *this / b; }

  friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
  friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }

  friend double value_of(const Dual& a) { return value_of(a.v); }
  friend Dual exp(const Dual& a) {
    using std::exp;
    T e = exp(a.v);
    return {e, e * a.d};
  }
  friend Dual log(const Dual& a) {
    using std::log;
    return {log(a.v), a.d / a.v};
  }
  friend Dual log1p(const Dual& a) {
    using std::log1p;
    return {log1p(a.v), a.d / (T(1.0) + a.v)};
  }
  friend Dual sqrt(const Dual& a) {
    using std::sqrt;
    T s = sqrt(a.v);
    return {s, a.d / (T(2.0) * s)};
  }
};

}  // namespace ltlc::control
