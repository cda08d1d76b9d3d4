// A generated controller whose vectors do not fit one 64-bit word: the 128-phase chain of
// bench/chain_spec.py (128 controllers, 127 observations), so the header's Bits is
// runtime::WideBits<2>.  Its Controller and observers are compared with ltlc's own Δ
// (synthesis::DeltaStepper over the 256-bit runtime::Bits) on random observation sequences
// and on the closed loop `ltlc simulate` runs, sample by sample; the compile matrix builds
// and runs its self test (tests/codegen/CMakeLists.txt).
#include LTLC_WIDE_HEADER

#include <gtest/gtest.h>

#include <random>

#include "tests/codegen/harness.h"

namespace {

namespace g = cg_chain128;
namespace cg = ltlc::codegen_test;
using ltlc::runtime::Bits;

static_assert(std::is_same<g::Bits, ltlc::runtime::WideBits<2>>::value, "two words");

g::Bits narrow(const Bits& b) {
  g::Bits r;
  for (unsigned k = 0; k < g::Bits::kWords; ++k) r.w[k] = b.w[k];
  return r;
}
Bits widen(const g::Bits& b) {
  Bits r;
  for (unsigned k = 0; k < g::Bits::kWords; ++k) r.w[k] = b.w[k];
  return r;
}

const cg::Loaded& loaded() {
  static const cg::Loaded l = cg::load(LTLC_WIDE_SPEC);
  return l;
}

TEST(CodegenWide, HasMoreThan64ObservationsAndControllers) {
  EXPECT_EQ(g::kNumControllers, 128u);
  EXPECT_EQ(g::kNumObservations, 127u);
  EXPECT_EQ(loaded().task.table.signature.controllers.size(), 128u);
  // The last controller's bit is in the second word.
  EXPECT_EQ(g::kCtl_c127.w[0], 0u);
  EXPECT_EQ(g::kCtl_c127.w[1], std::uint64_t{1} << 63);
  EXPECT_EQ(g::kAllControllers.w[1], ~std::uint64_t{0});
}

// Random observation sequences that walk the chain: at each sample one observation,
// chosen near the current phase more often than not, flips.
TEST(CodegenWide, ControllerEqualsLibraryLoopOnRandomSequences) {
  const cg::Loaded& l = loaded();
  const ltlc::synthesis::DeltaTable& t = l.task.table;
  const std::size_t nobs = t.signature.observations.size();
  std::mt19937 rng(17u);
  std::size_t steps = 0, deepest = 0;
  for (unsigned q = 0; q < 40; ++q) {
    g::Controller gen{};
    std::optional<ltlc::synthesis::StateId> cur;
    Bits vec = 0u, o = 0u;
    ltlc::synthesis::DeltaStepper ref(t, g::kLookahead, 0);
    for (unsigned k = 0; k < 400; ++k) {
      if (k > 0) {
        const std::size_t near = cur ? std::min<std::size_t>(*cur, nobs - 1) : 0;
        const std::size_t b = rng() % 3 != 0 ? std::min(nobs - 1, near + rng() % 2)
                                             : static_cast<std::size_t>(rng() % nobs);
        o ^= Bits{1u} << b;
      }
      if (k == 0) {
        cur = ltlc::synthesis::choose_initial(l.task.nb, t, o);
        ASSERT_TRUE(cur);
        const g::InitialState gi = g::choose_initial(narrow(o));
        ASSERT_TRUE(gi.found);
        ASSERT_EQ(static_cast<std::uint32_t>(gi.state), *cur);
      }
      const ltlc::synthesis::StepResult want = ref.step(*cur, o, vec);
      const g::StepResult got = gen.step(narrow(o));
      ASSERT_EQ(static_cast<unsigned>(got.status), static_cast<unsigned>(want.status))
          << "seq " << q << " k " << k;
      if (want.status != ltlc::synthesis::StepStatus::Ok) break;
      ASSERT_EQ(static_cast<std::uint32_t>(got.next), want.next) << "seq " << q << " k " << k;
      ASSERT_TRUE(widen(got.controllers) == want.controllers) << "seq " << q << " k " << k;
      ASSERT_TRUE(widen(got.free) == want.free) << "seq " << q << " k " << k;
      vec = want.controllers;
      cur = want.next;
      deepest = std::max<std::size_t>(deepest, *cur);
      ++steps;
    }
  }
  EXPECT_GT(steps, 1000u);
  EXPECT_GT(deepest, 64u);  // the sequences reach states whose vectors use the second word
}

// `ltlc simulate`'s closed loop through the generated observers and Controller.
TEST(CodegenWide, ReplaysLtlcSimulateTraceThroughEveryPhase) {
  const cg::Loaded& l = loaded();
  ltlc::pipeline::RunOptions opt;
  opt.lookahead = g::kLookahead;
  const ltlc::pipeline::ClosedLoopRun run = ltlc::pipeline::simulate(l.run_task, opt);
  ASSERT_TRUE(run.trace.ok()) << run.trace.message;
  g::Controller gen{};
  std::size_t k = 0;
  for (const ltlc::control::TraceSample& ts : run.trace.samples) {
    std::array<double, g::kDimension> x{};
    for (std::size_t i = 0; i < g::kDimension; ++i) x[i] = ts.x[static_cast<Eigen::Index>(i)];
    const g::Bits o = g::observe<double>(x);
    ASSERT_TRUE(widen(o) == ts.observations) << "sample " << k;
    const std::uint32_t before = static_cast<std::uint32_t>(gen.state());
    const g::StepResult r = gen.step(o);
    ASSERT_EQ(r.status, g::Status::Ok) << "sample " << k;
    if (k > 0) {
      ASSERT_EQ(static_cast<std::int32_t>(before), ts.state) << "sample " << k;
    }
    ASSERT_TRUE(widen(r.controllers) == ts.controllers) << "sample " << k;
    ++k;
  }
  // The run ends in the last phase: only c127 is on.
  EXPECT_TRUE(gen.controllers() == g::kCtl_c127);
}

}  // namespace
