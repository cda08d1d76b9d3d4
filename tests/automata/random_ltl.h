#pragma once
// Random LTL formulas and lasso words for the automata property tests.
// Seeds are fixed; LTLC_SEED=<n> in the environment replays another run.
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "frontend/formula.h"
#include "frontend/lasso.h"

namespace ltlc::automata::testing {

inline std::uint64_t base_seed(std::uint64_t fallback) {
  if (const char* s = std::getenv("LTLC_SEED")) return std::strtoull(s, nullptr, 10);
  return fallback;
}

/// A random formula with about `size` nodes over p0..p{num_aps-1}, using
/// every operator of docs/design.md (built through the factories).
inline ltl::Formula random_formula(std::mt19937_64& rng, int size, int num_aps) {
  using ltl::Formula;
  using ltl::Op;
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  if (size <= 1) {
    int r = pick(100);
    if (r < 3) return Formula::tt();
    if (r < 6) return Formula::ff();
    return Formula::ap("p" + std::to_string(pick(num_aps)));
  }
  static const Op kUnary[] = {Op::Not, Op::Next, Op::Eventually, Op::Always};
  static const Op kBinary[] = {Op::And,     Op::Or,        Op::Xor,     Op::Implies,
                               Op::Equiv,   Op::Until,     Op::WeakUntil, Op::Release,
                               Op::StrongRelease};
  if (size == 2 || pick(100) < 35) return Formula::unop(kUnary[pick(4)], random_formula(rng, size - 1, num_aps));
  Op op = kBinary[pick(9)];
  int left = 1 + pick(size - 2);
  Formula a = random_formula(rng, left, num_aps);
  Formula b = random_formula(rng, size - 1 - left, num_aps);
  if (op == Op::And || op == Op::Or) return Formula::multop(op, {a, b});
  return Formula::binop(op, a, b);
}

/// A random lasso over p0..p{num_aps-1} with |u| <= max_prefix, 1 <= |v| <= max_cycle.
inline ltl::Lasso random_lasso(std::mt19937_64& rng, int num_aps, int max_prefix = 4,
                               int max_cycle = 4) {
  ltl::Lasso w;
  for (int i = 0; i < num_aps; ++i) w.aps.push_back("p" + std::to_string(i));
  auto letter = [&] {
    ltl::Valuation v(num_aps);
    for (int i = 0; i < num_aps; ++i) v[i] = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
    return v;
  };
  int u = std::uniform_int_distribution<int>(0, max_prefix)(rng);
  int c = std::uniform_int_distribution<int>(1, max_cycle)(rng);
  for (int i = 0; i < u; ++i) w.prefix.push_back(letter());
  for (int i = 0; i < c; ++i) w.cycle.push_back(letter());
  return w;
}

}  // namespace ltlc::automata::testing
