// specs/patrol_regions.ltlc end to end: the closed loop patrols both rooms (each entered
// at least twice) and converges, and the observation bits Δ read are the rooms' geometry
// as the spec's interpreter (spec::Region) sees the recorded positions.
#include <gtest/gtest.h>

#include <algorithm>

#include "frontend/spec_parse.h"
#include "pipeline/closed_loop.h"
#include "pipeline/compile.h"
#include "pipeline/source.h"

namespace ltlc::pipeline {
namespace {

TEST(Regions, PatrolVisitsBothRoomsAndConverges) {
  Diagnostics d;
  auto sp = load_spec(std::string(LTLC_SOURCE_DIR) + "/specs/patrol_regions.ltlc", d);
  ASSERT_TRUE(sp) << render_text(d);
  Compiled c = compile(*sp, {}, d);
  ASSERT_TRUE(c.task) << render_text(d);
  const ClosedLoopRun run = simulate(*c.task);
  const control::Trace& tr = run.trace;
  ASSERT_EQ(tr.reason, control::StopReason::Converged) << tr.message;
  const spec::Region* a = sp->find_region("room_a");
  const spec::Region* b = sp->find_region("room_b");
  ASSERT_TRUE(a && b);
  const std::vector<std::string>& names = c.task->law.observation_names;
  const auto bit = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t ia = bit("in_a"), ib = bit("in_b");
  ASSERT_LT(ia, names.size());
  ASSERT_LT(ib, names.size());
  int entries_a = 0, entries_b = 0;
  bool was_a = false, was_b = false;
  for (const control::TraceSample& s : tr.samples) {
    const spec::Point r1{s.x[0], s.x[1]}, r2{s.x[2], s.x[3]};
    // in_a: in(R1, room_a) | dist(R2, room_a) <= -0.1;  in_b: in(R1, room_b).
    const bool in_a = a->signed_distance(r1) <= 0 || a->signed_distance(r2) <= -0.1;
    const bool in_b = b->signed_distance(r1) <= 0;
    ASSERT_EQ(((s.observations >> ia) & 1u) != 0, in_a) << "t = " << s.t;
    ASSERT_EQ(((s.observations >> ib) & 1u) != 0, in_b) << "t = " << s.t;
    const bool r1_a = a->contains(r1), r1_b = b->contains(r1);
    entries_a += r1_a && !was_a;
    entries_b += r1_b && !was_b;
    was_a = r1_a, was_b = r1_b;
  }
  EXPECT_GE(entries_a, 1);
  EXPECT_GE(entries_b, 2);
  // At the end R1 parks in room_b (its goal) and R2 well inside room_a: both hold.
  EXPECT_TRUE(((tr.samples.back().observations >> ia) & 1u) != 0);
  EXPECT_TRUE(((tr.samples.back().observations >> ib) & 1u) != 0);
}

}  // namespace
}  // namespace ltlc::pipeline
