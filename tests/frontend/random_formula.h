#pragma once
// Random LTL formulas for property tests (all operators of docs/design.md decision 1).
#include <random>
#include <string>
#include <vector>

#include "frontend/formula.h"

namespace ltlc::testing {

/// Builds a random formula of about `size` nodes over `num_aps` atoms p0..p{n-1}
/// through the public factories (so the identities apply).
inline ltl::Formula random_formula(std::mt19937_64& rng, int size, int num_aps) {
  using ltl::Formula;
  using ltl::Op;
  std::uniform_int_distribution<int> coin(0, 99);
  if (size <= 1) {
    int r = coin(rng);
    if (r < 4) return Formula::tt();
    if (r < 8) return Formula::ff();
    return Formula::ap("p" + std::to_string(std::uniform_int_distribution<int>(0, num_aps - 1)(rng)));
  }
  static const Op kUnary[] = {Op::Not, Op::Next, Op::Eventually, Op::Always};
  static const Op kBinary[] = {Op::And,     Op::Or,      Op::Xor,     Op::Implies,
                               Op::Equiv,   Op::Until,   Op::WeakUntil, Op::Release,
                               Op::StrongRelease};
  if (size == 2 || coin(rng) < 35) {
    Op op = kUnary[std::uniform_int_distribution<int>(0, 3)(rng)];
    return Formula::unop(op, random_formula(rng, size - 1, num_aps));
  }
  Op op = kBinary[std::uniform_int_distribution<int>(0, 8)(rng)];
  int left = std::uniform_int_distribution<int>(1, size - 2)(rng);
  Formula a = random_formula(rng, left, num_aps);
  Formula b = random_formula(rng, size - 1 - left, num_aps);
  if (op == Op::And || op == Op::Or) return Formula::multop(op, {a, b});
  return Formula::binop(op, a, b);
}

/// A lasso word u·v^ω over valuations of p0..p{n-1}: letters[i][k] is p_k at i;
/// positions loop_start..size-1 repeat forever.
struct Lasso {
  std::vector<std::vector<bool>> letters;
  std::size_t loop_start = 0;
  std::size_t successor(std::size_t i) const { return i + 1 < letters.size() ? i + 1 : loop_start; }
};

inline Lasso random_lasso(std::mt19937_64& rng, int num_aps, int max_prefix = 3, int max_cycle = 3) {
  Lasso w;
  int u = std::uniform_int_distribution<int>(0, max_prefix)(rng);
  int v = std::uniform_int_distribution<int>(1, max_cycle)(rng);
  for (int i = 0; i < u + v; ++i) {
    std::vector<bool> letter(num_aps);
    for (int k = 0; k < num_aps; ++k) letter[k] = rng() & 1;
    w.letters.push_back(letter);
  }
  w.loop_start = static_cast<std::size_t>(u);
  return w;
}

/// Naive lasso semantics, straight from the definitions: a path from any
/// position visits at most |letters| distinct positions before repeating,
/// so looking |letters| steps ahead decides U/R/F/G/W/M.
inline bool holds(const ltl::Formula& f, const Lasso& w, std::size_t i) {
  using ltl::Op;
  const std::size_t n = w.letters.size();
  auto path = [&](std::size_t start) {
    std::vector<std::size_t> p{start};
    for (std::size_t k = 1; k < n + 1; ++k) p.push_back(w.successor(p.back()));
    return p;
  };
  switch (f.op()) {
    case Op::True: return true;
    case Op::False: return false;
    case Op::Ap: return w.letters[i][std::stoul(f.ap_name().substr(1))];
    case Op::Not: return !holds(f[0], w, i);
    case Op::Next: return holds(f[0], w, w.successor(i));
    case Op::And:
      for (const auto& c : f.children())
        if (!holds(c, w, i)) return false;
      return true;
    case Op::Or:
      for (const auto& c : f.children())
        if (holds(c, w, i)) return true;
      return false;
    case Op::Xor: return holds(f[0], w, i) != holds(f[1], w, i);
    case Op::Implies: return !holds(f[0], w, i) || holds(f[1], w, i);
    case Op::Equiv: return holds(f[0], w, i) == holds(f[1], w, i);
    case Op::Eventually:
      for (std::size_t j : path(i))
        if (holds(f[0], w, j)) return true;
      return false;
    case Op::Always:
      for (std::size_t j : path(i))
        if (!holds(f[0], w, j)) return false;
      return true;
    case Op::Until:
    case Op::WeakUntil:
      for (std::size_t j : path(i)) {
        if (holds(f[1], w, j)) return true;
        if (!holds(f[0], w, j)) return false;
      }
      return f.op() == Op::WeakUntil;  // a held along the whole cycle
    case Op::Release:
    case Op::StrongRelease:
      for (std::size_t j : path(i)) {
        if (!holds(f[1], w, j)) return false;
        if (holds(f[0], w, j)) return true;
      }
      return f.op() == Op::Release;  // b held forever
  }
  return false;
}

}  // namespace ltlc::testing
