// Unit tests of the law runtime (runtime/ltlc_runtime.h) against independent oracles:
// bit packing by brute force, the observers' Kleene logic by a recursive evaluator of the
// same expression trees, the supervisor by the paper's Δ table written out by hand.  The
// navigation functions, blending and fading are tested through control/ (tests/control),
// which instantiates them, against finite differences, dual numbers and hand values.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "runtime/ltlc_runtime.h"

namespace {

namespace rt = ltlc::runtime;

TEST(RuntimeBits, PackAndUnpackAgreeWithBruteForce) {
  std::mt19937 rng(3);
  for (int k = 0; k < 2000; ++k) {
    const rt::Bits o = rng(), mask = rng() & rng();
    rt::Bits want = 0;
    unsigned out = 0;
    for (unsigned b = 0; b < 32; ++b) {
      if (((mask >> b) & 1u) == 0u) continue;
      if ((o >> b) & 1u) want |= 1u << out;
      ++out;
    }
    ASSERT_EQ(rt::pack_bits(o, mask), want);
    ASSERT_EQ(rt::popcount(mask), out);
    ASSERT_EQ(rt::unpack_bits(static_cast<std::uint64_t>(want), mask), o & mask);
    if (mask != 0u) {
      unsigned low = 0;
      while (((mask >> low) & 1u) == 0u) ++low;
      ASSERT_EQ(rt::lowest_bit(mask), low);
    }
  }
}

// WideBits<2> against the compiler's 128-bit integers (the same operations modulo 2^128).
TEST(RuntimeBits, WideBitsAgreeWith128BitIntegers) {
  using W = rt::WideBits<2>;
  __extension__ typedef unsigned __int128 U;
  std::mt19937_64 rng(11);
  auto wide = [](U v) {
    return W::from_words(static_cast<std::uint64_t>(v), static_cast<std::uint64_t>(v >> 64));
  };
  auto same = [](const W& w, U v) {
    return w.w[0] == static_cast<std::uint64_t>(v) && w.w[1] == static_cast<std::uint64_t>(v >> 64);
  };
  for (int k = 0; k < 20000; ++k) {
    // Sparse, dense and edge values (carries and borrows across the word boundary).
    auto draw = [&]() -> U {
      switch (rng() % 4) {
        case 0:
          return (static_cast<U>(rng()) << 64) | rng();
        case 1:
          return static_cast<U>(rng() & rng()) << (rng() % 100);
        case 2:
          return ~static_cast<U>(0) - (rng() % 3);
        default:
          return static_cast<U>(~std::uint64_t{0}) + (rng() % 3);
      }
    };
    const U a = draw(), b = draw();
    const unsigned n = static_cast<unsigned>(rng() % 140);
    const W x = wide(a), y = wide(b);
    ASSERT_TRUE(same(x & y, a & b));
    ASSERT_TRUE(same(x | y, a | b));
    ASSERT_TRUE(same(x ^ y, a ^ b));
    ASSERT_TRUE(same(~x, ~a));
    ASSERT_TRUE(same(x + y, a + b));
    ASSERT_TRUE(same(x - y, a - b));
    ASSERT_TRUE(same(x << n, n < 128 ? a << n : 0));
    ASSERT_TRUE(same(x >> n, n < 128 ? a >> n : 0));
    ASSERT_EQ(x == y, a == b);
    ASSERT_EQ(x < y, a < b);
    ASSERT_EQ(static_cast<bool>(x), a != 0);
    ASSERT_EQ(x.test(n), n < 128 && ((a >> n) & 1u) != 0);
    unsigned ones = 0;
    for (unsigned i = 0; i < 128; ++i) ones += static_cast<unsigned>((a >> i) & 1u);
    ASSERT_EQ(rt::popcount(x), ones);
    if (a != 0) {
      unsigned low = 0;
      while (((a >> low) & 1u) == 0) ++low;
      ASSERT_EQ(rt::lowest_bit(x), low);
    }
    // pack/unpack through both words against a bit-by-bit loop (the first 64 selected bits).
    U want = 0;
    unsigned out = 0;
    for (unsigned i = 0; i < 128 && out < 64; ++i) {
      if (((b >> i) & 1u) == 0) continue;
      if ((a >> i) & 1u) want |= static_cast<U>(1) << out;
      ++out;
    }
    ASSERT_EQ(rt::pack_bits(x, y), static_cast<std::uint64_t>(want));
  }
}

// A random observer expression tree, flattened to postfix, against a recursive evaluator.
struct Tree {
  rt::ObserverOp op = rt::ObserverOp::Constraint;
  std::uint32_t leaf = 0;
  std::vector<Tree> kids;
};

Tree random_tree(std::mt19937& rng, int depth, std::uint32_t leaves) {
  Tree t;
  const unsigned pick = depth == 0 ? 0 : rng() % 4;
  if (pick == 0) {
    t.leaf = rng() % leaves;
    return t;
  }
  t.op = pick == 1 ? rt::ObserverOp::Not : (pick == 2 ? rt::ObserverOp::And : rt::ObserverOp::Or);
  const unsigned n = t.op == rt::ObserverOp::Not ? 1 : 2 + rng() % 3;
  for (unsigned i = 0; i < n; ++i) t.kids.push_back(random_tree(rng, depth - 1, leaves));
  return t;
}

void flatten(const Tree& t, std::vector<rt::ObserverNode>& out) {
  for (const Tree& k : t.kids) flatten(k, out);
  out.push_back(
      {t.op, t.op == rt::ObserverOp::Constraint
                 ? t.leaf
                 : static_cast<std::uint32_t>(t.op == rt::ObserverOp::Not ? 1 : t.kids.size())});
}

// Kleene's strong logic, written as the textbook min/max over False < Unknown < True.
int rank(rt::Truth v) { return v == rt::Truth::False ? 0 : (v == rt::Truth::Unknown ? 1 : 2); }
rt::Truth of_rank(int r) {
  return r == 0 ? rt::Truth::False : (r == 1 ? rt::Truth::Unknown : rt::Truth::True);
}

rt::Truth reference(const Tree& t, const std::vector<rt::Truth>& leaves) {
  switch (t.op) {
    case rt::ObserverOp::Constraint:
      return leaves[t.leaf];
    case rt::ObserverOp::Not:
      return of_rank(2 - rank(reference(t.kids[0], leaves)));
    case rt::ObserverOp::And:
    case rt::ObserverOp::Or: {
      int r = t.op == rt::ObserverOp::And ? 2 : 0;
      for (const Tree& k : t.kids) {
        const int v = rank(reference(k, leaves));
        r = t.op == rt::ObserverOp::And ? std::min(r, v) : std::max(r, v);
      }
      return of_rank(r);
    }
  }
  return rt::Truth::Unknown;
}

std::size_t stack_need(const std::vector<rt::ObserverNode>& nodes) {
  std::size_t top = 0, most = 0;
  for (const rt::ObserverNode& n : nodes) {
    if (n.op == rt::ObserverOp::Constraint)
      most = std::max(most, ++top);
    else if (n.op != rt::ObserverOp::Not)
      top -= n.arg - 1;
  }
  return most;
}

TEST(RuntimeObservers, KleeneEvaluationEqualsARecursiveEvaluator) {
  std::mt19937 rng(11);
  for (int k = 0; k < 3000; ++k) {
    const Tree t = random_tree(rng, 1 + static_cast<int>(rng() % 4), 5);
    std::vector<rt::ObserverNode> nodes;
    flatten(t, nodes);
    std::vector<rt::Truth> leaves(5);
    for (auto& v : leaves) v = of_rank(static_cast<int>(rng() % 3));
    std::vector<rt::Truth> stack(stack_need(nodes));
    const rt::Truth got = rt::evaluate_observer(
        nodes.data(), nodes.size(), [&](std::size_t i) { return leaves[i]; }, stack.data(),
        stack.size());
    ASSERT_EQ(got, reference(t, leaves)) << "case " << k;
    // A stack too small is "unknown", never a write past its end.
    if (!stack.empty()) {
      const rt::Truth short_stack = rt::evaluate_observer(
          nodes.data(), nodes.size(), [&](std::size_t i) { return leaves[i]; }, stack.data(),
          stack.size() - 1);
      ASSERT_EQ(short_stack, rt::Truth::Unknown);
    }
  }
}

TEST(RuntimeObservers, VariablesAndComparisons) {
  const double x[4] = {0.0, 0.0, 3.0, 4.0};
  const double timers[1] = {2.5};
  const rt::ObserverTerm dist{1.0, rt::VariableKind::RobotDistance, 0, 2, 0, 0};
  const rt::ObserverTerm point{1.0, rt::VariableKind::PointDistance, 2, 0, 0.0, 1.0};
  const rt::ObserverTerm coord{1.0, rt::VariableKind::Coordinate, 3, 0, 0, 0};
  const rt::ObserverTerm timer{1.0, rt::VariableKind::Timer, 0, 0, 0, 0};
  EXPECT_EQ(rt::variable_value(dist, x, timers, nullptr, nullptr), 5.0);
  EXPECT_EQ(rt::variable_value(point, x, timers, nullptr, nullptr), std::hypot(3.0, 3.0));
  EXPECT_EQ(rt::variable_value(coord, x, timers, nullptr, nullptr), 4.0);
  EXPECT_EQ(rt::variable_value(timer, x, timers, nullptr, nullptr), 2.5);
  // 2·dist − timer − 7.5 = 0: every comparison at the threshold.
  const rt::ObserverTerm terms[2] = {{2.0, rt::VariableKind::RobotDistance, 0, 2, 0, 0},
                                     {-1.0, rt::VariableKind::Timer, 0, 0, 0, 0}};
  const rt::ObserverConstraint c{-7.5, 0, 2, rt::Comparison::GreaterEqual};
  EXPECT_EQ(rt::constraint_value(c, terms, x, timers, nullptr, nullptr), 0.0);
  EXPECT_TRUE(rt::compare(0.0, rt::Comparison::GreaterEqual));
  EXPECT_TRUE(rt::compare(0.0, rt::Comparison::LessEqual));
  EXPECT_FALSE(rt::compare(0.0, rt::Comparison::Less));
  EXPECT_FALSE(rt::compare(0.0, rt::Comparison::Greater));
}

// The paper's Δ (Sec. III, Fig. 3) written out by hand: state A reads pd14; under ¬pd14 it
// applies {1,1,0} and stays, under pd14 it takes the ∅ label to B; B applies {0,0,1}.
struct Row {
  rt::Bits reads;
  std::uint32_t first_cell;
};
struct Cell {
  std::uint32_t first_choice, num_choices, first_cube, num_cubes;
};
struct Choice {
  rt::Bits controllers, free;
  std::uint32_t next, edge;
};
struct Cube {
  rt::Bits mask, value;
  std::uint32_t next, edge;
};
const Row kRows[2] = {{0b1u, 0u}, {0u, 2u}};
const Cell kCells[3] = {{0, 1, 0, 0}, {1, 1, 0, 0}, {2, 1, 0, 0}};
const Choice kChoices[3] = {{0b011u, 0b100u, 0, 1}, {0b000u, 0b111u, 1, 0}, {0b100u, 0b011u, 1, 2}};
const Cube kCubes[1] = {{0, 0, 0, 0}};
const std::uint32_t kInitial[1] = {0};
const rt::DeltaTables<Row, Cell, Choice, Cube, std::uint32_t, rt::Bits> kPaper{
    kRows, 2, kCells, kChoices, kCubes, kInitial, 1, 0b111u, false};

TEST(RuntimeDelta, SupervisorFollowsThePapersTable) {
  rt::SupervisorState s;
  rt::StepResult r = rt::supervise(kPaper, s, 0u, true);
  EXPECT_EQ(r.status, rt::StepStatus::Ok);
  EXPECT_EQ(r.controllers, 0b011u);
  EXPECT_EQ(s.state, 0u);
  // pd14: the ∅ label to B leaves every controller free; the lookahead (docs/errata.md E6)
  // applies Δ(B, pd14) = {0,0,1} at once; without it nothing is on.
  rt::SupervisorState t = s;
  r = rt::supervise(kPaper, s, 1u, true);
  EXPECT_EQ(r.next, 1u);
  EXPECT_EQ(r.controllers, 0b100u);
  r = rt::supervise(kPaper, t, 1u, false);
  EXPECT_EQ(r.controllers, 0b000u);
  EXPECT_EQ(rt::step(kPaper, 2u, 0u, 0u).status, rt::StepStatus::InvalidState);
  // No initial state: the paper's S_{0,f} is empty when the first cell has no choice.
  const Cell empty[3] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {2, 1, 0, 0}};
  const rt::DeltaTables<Row, Cell, Choice, Cube, std::uint32_t, rt::Bits> blocked{
      kRows, 2, empty, kChoices, kCubes, kInitial, 1, 0b111u, false};
  rt::SupervisorState u;
  EXPECT_EQ(rt::supervise(blocked, u, 0u, true).status, rt::StepStatus::NoActivatableLabel);
  EXPECT_FALSE(u.started);
}

TEST(RuntimeScalars, RampsAndFiniteness) {
  EXPECT_EQ(rt::switch_ramp(0.25, 0.0, 0.5), 0.5);  // s_k(x, a) = clamp((x − a)/k, 0, 1)
  EXPECT_EQ(rt::switch_ramp(-1.0, 0.0, 0.5), 0.0);
  EXPECT_EQ(rt::switch_ramp(2.0, 0.0, 0.5), 1.0);
  EXPECT_TRUE(rt::is_finite(1e308));
  EXPECT_FALSE(rt::is_finite(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(rt::is_finite(std::nan("")));
  EXPECT_EQ(rt::log_add_exp(-std::numeric_limits<double>::infinity(), 1.5), 1.5);
  EXPECT_NEAR(rt::softplus(800.0), 800.0, 1e-12);
  EXPECT_NEAR(rt::softplus(0.0), std::log(2.0), 1e-15);
  EXPECT_EQ(rt::saturate(2.0), 1.0);
  EXPECT_EQ(rt::saturate_slope(2.0), 0.0);
  EXPECT_NEAR(rt::saturate(0.5), 1 - 0.125, 1e-15);
}

}  // namespace
