// Teams that move (docs/navigation.md §5.8, §5.9): the default navigation form by team
// size, the far-field gain and the 16-robot swap with default parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "control/blend.h"
#include "frontend/spec_params.h"
#include "frontend/spec_parse.h"
#include "pipeline/closed_loop.h"
#include "pipeline/compile.h"
#include "pipeline/explain.h"
#include "pipeline/source.h"

namespace ltlc::pipeline {
namespace {

std::string line_of(std::size_t m, const std::string& global) {
  std::string s = "task line\nworkspace disk center (0, 0) radius " + std::to_string(m + 1) + "\n";
  for (std::size_t i = 0; i < m; ++i) {
    const double y = -0.5 * static_cast<double>(m - 1) / 2.0 + 0.5 * static_cast<double>(i);
    s += "robot R" + std::to_string(i + 1) + " radius 0.1 start (-1, " + std::to_string(y) +
         ") goal (1, " + std::to_string(y) + ")\n";
  }
  return s + "global g\n  saturation_distance 0.3\n" + global + "formula G g\n";
}

spec::Spec parse(const std::string& text) {
  Diagnostics d;
  auto sp = spec::parse_spec(std::make_shared<SourceFile>("t.ltlc", text), d);
  if (!sp || d.has_errors()) throw std::runtime_error(render_text(d));
  return *sp;
}

TEST(Teams, DefaultNavigationFormByTeamSize) {
  for (std::size_t m = 1; m <= 7; ++m) {
    const spec::Spec s = parse(line_of(m, ""));
    EXPECT_FALSE(s.global.kind_given);
    EXPECT_EQ(s.global.kind,
              m <= 4 ? spec::NavigationKind::Normalized : spec::NavigationKind::Pairwise)
        << m;
  }
  // Written, or overridden, the form is kept whatever the team size.
  const spec::Spec w = parse(line_of(6, "  navigation normalized\n"));
  EXPECT_TRUE(w.global.kind_given);
  EXPECT_EQ(w.global.kind, spec::NavigationKind::Normalized);
  spec::Spec o = parse(line_of(2, ""));
  Diagnostics d;
  ASSERT_TRUE(spec::apply_override(o, "navigation=pairwise", d));
  EXPECT_TRUE(o.global.kind_given);
  EXPECT_EQ(o.global.kind, spec::NavigationKind::Pairwise);
}

TEST(Teams, FarFieldGainIsOneWhereItDoesNotActAndBoundsTheSpeed) {
  const double k1 = 2, rate = 0.2, on = 0.99;
  // σ = 1 exactly (so the paper's run is unchanged) with a secondary law active and
  // φ ≤ φ_on, without a rate, at the goal, or where the gradient term is already faster.
  EXPECT_EQ(runtime::far_field_gain(0.984, 1e-9, 4.0, false, k1, rate, on), 1.0);
  EXPECT_EQ(runtime::far_field_gain(0.99, 1e-9, 4.0, false, k1, rate, on), 1.0);
  EXPECT_EQ(runtime::far_field_gain(0.9999, 1e-9, 4.0, true, k1, 0.0, on), 1.0);
  EXPECT_EQ(runtime::far_field_gain(0.5, 1e-9, 0.0, true, k1, rate, on), 1.0);
  EXPECT_EQ(runtime::far_field_gain(0.5, 1.0, 4.0, true, k1, rate, on), 1.0);
  for (const bool alone : {false, true}) {
    for (const double phi : {0.3, 0.991, 0.995, 0.999999, 1.0}) {
      for (const double g : {0.0, 1e-12, 1e-7, 1e-3, 0.1, 0.39, 0.41, 10.0}) {
        const double d = 4.0;
        const double s = runtime::far_field_gain(phi, g, d, alone, k1, rate, on);
        SCOPED_TRACE(std::to_string(alone) + " " + std::to_string(phi) + " " + std::to_string(g));
        EXPECT_GE(s, 1.0);
        EXPECT_TRUE(std::isfinite(s));
        EXPECT_LE(k1 * s * g, std::max(k1 * g, rate * d) * (1 + 1e-12));
        // Hand-derived: fully engaged, the speed is rate·d·g/(g + 1e-9·rate·d/k1).
        if ((alone || phi == 1.0) && k1 * g < rate * d) {
          EXPECT_NEAR(k1 * s * g, rate * d * k1 * g / (k1 * g + 1e-9 * rate * d), 1e-9);
        }
        if (!alone && phi <= on) {
          EXPECT_EQ(s, 1.0);
        }
      }
    }
  }
  // The control law: u = −k1σ∇φ + βu2 with β of k1 alone.
  control::BlendParams bp;
  bp.far_field_rate = rate;
  Eigen::VectorXd grad(4), u2 = Eigen::VectorXd::Zero(4);
  grad << 1e-8, -2e-8, 0, 3e-8;
  double sigma = 0;
  control::BlendWeights w1, w2;
  const Eigen::VectorXd u = control::global_control(0.5, 4.0, grad, u2, bp, &w1, &sigma);
  const Eigen::VectorXd u0 = control::global_control(grad, u2, bp, &w2);
  EXPECT_GT(sigma, 1e6);
  EXPECT_EQ(w1.beta, w2.beta);
  EXPECT_NEAR((u - sigma * u0).norm(), 0.0, 1e-12 * u.norm());
  u2(0) = 1e-3;  // a law is active: below φ_on the gain does not act
  EXPECT_EQ(control::global_control(0.98, 4.0, grad, u2, bp),
            control::global_control(grad, u2, bp));
}

struct TeamRun {
  Task task;
  ClosedLoopRun run;
};

TeamRun run_file(const std::string& path) {
  Diagnostics d;
  auto sp = load_spec(path, d);
  if (!sp) throw std::runtime_error(render_text(d));
  Compiled c = compile(*sp, {}, d);
  if (!c.task) throw std::runtime_error(render_text(d));
  TeamRun r{std::move(*c.task), {}};
  r.run = simulate(r.task);
  return r;
}

/// The team of bench/teams.sh: a block of ⌈√m⌉ columns, spacing 0.5, radius 0.1,
/// translated by max(2, twice its width), in a disk workspace whose radius is the block's
/// farthest corner from the centre plus 1; `formula G g`, every parameter a default but
/// d_s = 0.3 (which must exceed r_i + r_j = 0.2).  The same arithmetic as the script.
std::string generated_team(std::size_t m) {
  const auto cols = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(m))));
  const std::size_t rows = (m + cols - 1) / cols;
  const double width = 0.5 * static_cast<double>(cols - 1);
  const double height = 0.5 * static_cast<double>(rows - 1);
  const double shift = std::max(2.0, 2 * width);
  const double radius = std::hypot(shift / 2 + width / 2, height / 2) + 1.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "task team%zu\nworkspace disk center (0, 0) radius %.3f\n", m,
                radius);
  std::string s = buf;
  for (std::size_t i = 0; i < m; ++i) {
    const double x = -shift / 2 - width / 2 + 0.5 * static_cast<double>(i % cols);
    const double y = -height / 2 + 0.5 * static_cast<double>(i / cols);
    std::snprintf(buf, sizeof buf, "robot R%zu radius 0.1 start (%.3f, %.3f) goal (%.3f, %.3f)\n",
                  i + 1, x, y, x + shift, y);
    s += buf;
  }
  return s + "global g\n  saturation_distance 0.3\nformula G g\n";
}

TEST(Teams, GeneratedTeamsConvergeWithinTheDefaultHorizon) {
  // docs/navigation.md, "The flat far field": at the default rate the block's travel
  // (2 for m = 8, 3 for m = 16) takes about ln(travel/goal_tolerance)/rate, well inside the
  // default 30 s horizon; at the former rate of 0.2 s⁻¹ the 16-robot block needed 30.7 s.
  for (const std::size_t m : {8u, 16u}) {
    SCOPED_TRACE(m);
    const spec::Spec sp = parse(generated_team(m));
    Diagnostics d;
    Compiled c = compile(sp, {}, d);
    ASSERT_TRUE(c.task) << render_text(d);
    ASSERT_EQ(c.task->navigation.kind, control::NavKind::Pairwise);
    const ClosedLoopRun run = simulate(*c.task);
    const control::Trace& tr = run.trace;
    ASSERT_EQ(tr.reason, control::StopReason::Converged) << tr.message;
    EXPECT_LE(tr.converged_at, 30.0);
    EXPECT_TRUE(explain_run(*c.task, run).empty());
    // Second opinion on safety and on convergence, from the recorded samples: no pair
    // closer than contact, every robot inside the wall, and every robot within the goal
    // tolerance of its goal at the last sample.
    double pair = std::numeric_limits<double>::infinity(), wall = pair;
    for (const control::TraceSample& smp : tr.samples) {
      for (std::size_t i = 0; i < m; ++i) {
        const Eigen::Vector2d xi = smp.x.segment<2>(static_cast<Eigen::Index>(2 * i));
        wall = std::min(wall, c.task->workspace.radius - 0.1 - xi.norm());
        for (std::size_t j = i + 1; j < m; ++j)
          pair = std::min(pair,
                          (xi - smp.x.segment<2>(static_cast<Eigen::Index>(2 * j))).norm() - 0.2);
      }
    }
    EXPECT_GT(pair, 0.0);
    EXPECT_GT(wall, 0.0);
    const Eigen::VectorXd& last = tr.samples.back().x;
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector2d gi(sp.robots[i].goal.x, sp.robots[i].goal.y);
      EXPECT_LE((last.segment<2>(static_cast<Eigen::Index>(2 * i)) - gi).norm(), 0.01 + 1e-12) << i;
    }
  }
}

TEST(Teams, SixteenRobotSwapConvergesWithDefaults) {
  const TeamRun r = run_file(std::string(LTLC_SOURCE_DIR) + "/specs/swap16.ltlc");
  const control::Trace& tr = r.run.trace;
  ASSERT_EQ(r.task.navigation.kind, control::NavKind::Pairwise);
  ASSERT_GT(tr.samples.front().phi, 0.99) << "the swap starts in the flat far field";
  ASSERT_EQ(tr.reason, control::StopReason::Converged) << tr.message;
  EXPECT_TRUE(explain_run(r.task, r.run).empty());
  // Second opinion on safety: every pair and the wall from the recorded samples, and φ
  // never increasing between samples (the far-field gain keeps the Lyapunov decrease).
  const std::size_t m = r.task.robots.size();
  double pair = std::numeric_limits<double>::infinity(), wall = pair, rise = 0;
  for (std::size_t k = 0; k < tr.samples.size(); ++k) {
    const Eigen::VectorXd& x = tr.samples[k].x;
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector2d xi = x.segment<2>(static_cast<Eigen::Index>(2 * i));
      wall = std::min(wall, r.task.workspace.radius - r.task.robots[i].radius - xi.norm());
      for (std::size_t j = i + 1; j < m; ++j) {
        pair = std::min(pair, (xi - x.segment<2>(static_cast<Eigen::Index>(2 * j))).norm() -
                                  r.task.robots[i].radius - r.task.robots[j].radius);
      }
    }
    if (k > 0) rise = std::max(rise, tr.samples[k].phi - tr.samples[k - 1].phi);
  }
  EXPECT_GT(pair, 0.0);
  EXPECT_GT(wall, 0.0);
  EXPECT_NEAR(pair, tr.min_pair_clearance, 1e-12);
  EXPECT_LE(rise, 1e-9);
  // Without the gain the same swap does not move (docs/navigation.md §5.9).
  Task off = r.task;
  off.blend.far_field_rate = 0;
  RunOptions ro;
  ro.horizon = 10.0;
  const ClosedLoopRun still = simulate(off, ro);
  EXPECT_LT(still.trace.converged_at, 0);
  bool flat = false;
  for (const Explanation& e : explain_run(off, still)) flat = flat || e.kind == "flat-far-field";
  EXPECT_TRUE(flat);
}

}  // namespace
}  // namespace ltlc::pipeline
