// Explanations of runs that end without convergence (docs/control.md, "Explanations"):
// each case is constructed as a spec whose failure is known in advance, and the numbers
// are checked against a second computation from the trace itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "frontend/spec_parse.h"
#include "pipeline/closed_loop.h"
#include "pipeline/compile.h"
#include "pipeline/explain.h"
#include "pipeline/run_output.h"

namespace ltlc::pipeline {
namespace {

struct Case {
  Task task;
  ClosedLoopRun run;
  std::vector<Explanation> why;
};

Case run_spec(const std::string& text) {
  Diagnostics d;
  auto sp = spec::parse_spec(std::make_shared<SourceFile>("t.ltlc", text), d);
  if (!sp) throw std::runtime_error(render_text(d));
  Compiled compiled = compile(*sp, {}, d);
  if (!compiled.task) throw std::runtime_error(render_text(d));
  Case c{std::move(*compiled.task), {}, {}};
  c.run = simulate(c.task);
  c.why = explain_run(c.task, c.run);
  return c;
}

const Explanation* find(const Case& c, const std::string& kind) {
  for (const Explanation& e : c.why)
    if (e.kind == kind) return &e;
  return nullptr;
}

std::string kinds(const Case& c) {
  std::string s;
  for (const Explanation& e : c.why) s += e.kind + ": " + e.message + "\n";
  return s;
}

const char* kTwo =
    "workspace disk center (0, 0) radius 1.5\n"
    "robot R1 radius 0.05 start (-1, 0.1) goal (1, 0.1)\n"
    "robot R2 radius 0.05 start (-1, -0.1) goal (1, -0.1)\n"
    "global g\n";

TEST(Explain, ConvergedRunHasNone) {
  Case c = run_spec(std::string("task ok\n") + kTwo + "simulation\n  horizon 30\nformula G g\n");
  ASSERT_GE(c.run.trace.converged_at, 0);
  EXPECT_TRUE(c.why.empty()) << kinds(c);
  EXPECT_EQ(summary_json(c.task, c.run).find("explanations"), std::string::npos);
}

TEST(Explain, ObservationNeverFired) {
  // 'hold' keeps R1 near its start until x(R1) >= 0.9, which it therefore never reaches:
  // the automaton waits for the observation for ever.
  Case c = run_spec(std::string("task wait\n") + kTwo +
                    "controller hold\n  moves R1\n  gain 6\n  x(R1) = -1\n  y(R1) = 0.1\n"
                    "observation far: x(R1) >= 0.9\nsimulation\n  horizon 8\n"
                    "formula G g & (hold W far)\n");
  ASSERT_LT(c.run.trace.converged_at, 0) << "the run converged; the task must wait";
  const Explanation* e = find(c, "waiting-for-observation");
  ASSERT_NE(e, nullptr) << kinds(c);
  EXPECT_EQ(e->observation, "far");
  EXPECT_EQ(e->state,
            c.task.delta.state_names[static_cast<std::size_t>(c.run.trace.samples.back().state)]);
  // Second opinion: the margin of x − 0.9 ≥ 0 is max over the trace of x(R1) − 0.9.
  double best = -1e300, at = 0;
  for (const control::TraceSample& s : c.run.trace.samples) {
    if (s.x[0] - 0.9 > best) {
      best = s.x[0] - 0.9;
      at = s.t;
    }
  }
  EXPECT_NEAR(e->closest, best, 1e-12);
  EXPECT_DOUBLE_EQ(e->at, at);
  EXPECT_LT(e->closest, 0);
  EXPECT_NE(e->message.find("x(R1) >= 0.9"), std::string::npos) << e->message;
  const nlohmann::json j = nlohmann::json::parse(summary_json(c.task, c.run));
  ASSERT_TRUE(j.contains("explanations"));
  EXPECT_EQ(j["explanations"][0]["kind"], "waiting-for-observation");
  EXPECT_EQ(j["explanations"][0]["observation"], "far");
  EXPECT_NE(summary_text(c.task, c.run).find("not converged: the automaton waited in state"),
            std::string::npos);
}

TEST(Explain, HeadOnSwapRestsAtASaddle) {
  // On the x axis the flow keeps y = 0 exactly (the gradient's y components vanish by
  // symmetry), so the two robots meet and stop at a saddle of φ (the pure gradient flow:
  // the far-field gain is off).
  Case c = run_spec(
      "task saddle\nworkspace disk center (0, 0) radius 1.5\n"
      "robot R1 radius 0.1 start (-1, 0) goal (1, 0)\n"
      "robot R2 radius 0.1 start (1, 0) goal (-1, 0)\n"
      "global g\n  saturation_distance 0.3\n  far_field_rate 0\nsimulation\n  horizon 15\n"
      "formula G g\n");
  ASSERT_LT(c.run.trace.converged_at, 0);
  for (const control::TraceSample& s : c.run.trace.samples) ASSERT_EQ(s.x[1], 0.0);
  const Explanation* st = find(c, "stalled");
  ASSERT_NE(st, nullptr) << kinds(c);
  EXPECT_EQ(st->robots, (std::vector<std::string>{"R1", "R2"}));
  const Explanation* e = find(c, "local-minimum");
  ASSERT_NE(e, nullptr) << kinds(c);
  EXPECT_LT(e->phi, 0.99);
  // Second opinion: the recorded ‖u‖ at the end is tiny, and φ as recorded agrees.
  EXPECT_LT(c.run.trace.samples.back().u_norm, 1e-3);
  EXPECT_NEAR(e->phi, c.run.trace.samples.back().phi, 1e-3);
  EXPECT_EQ(find(c, "flat-far-field"), nullptr);
}

TEST(Explain, LawFightingTheGlobalController) {
  // 'hold' keeps R1 at its start for ever while the global controller pulls it to its goal.
  Case c = run_spec(std::string("task conflict\n") + kTwo +
                    "controller hold\n  moves R1\n  gain 6\n  x(R1) = -1\n  y(R1) = 0.1\n"
                    "simulation\n  horizon 10\nformula G g & G hold\n");
  ASSERT_LT(c.run.trace.converged_at, 0);
  const Explanation* e = find(c, "formation-conflict");
  ASSERT_NE(e, nullptr) << kinds(c);
  EXPECT_EQ(e->controllers, (std::vector<std::string>{"hold"}));
  EXPECT_GE(e->beta, 0.1);
  // Second opinion from the recorded trace: R1 never got near its goal.
  EXPECT_LT(c.run.trace.samples.back().x[0], 0.0);
  EXPECT_EQ(find(c, "local-minimum"), nullptr);
}

TEST(Explain, SideStepOrthogonalToTheGradient) {
  // The head-on swap with a side step along y only: on the x axis ∇φ has no y component,
  // so u2·∇φ = 0 and β = 0 (docs/errata.md E11); the robots still meet at the saddle.
  Case c = run_spec(
      "task aside\nworkspace disk center (0, 0) radius 1.5\n"
      "robot R1 radius 0.1 start (-1, 0) goal (1, 0)\n"
      "robot R2 radius 0.1 start (1, 0) goal (-1, 0)\n"
      "global g\n  saturation_distance 0.3\n"
      "controller aside\n  moves R2\n  gain 4\n  y(R2) = -0.3\n"
      "simulation\n  horizon 15\nformula G g & G aside\n");
  ASSERT_LT(c.run.trace.converged_at, 0);
  const Explanation* e = find(c, "beta-suppressed");
  ASSERT_NE(e, nullptr) << kinds(c);
  EXPECT_EQ(e->factor, "c2");
  EXPECT_LT(e->beta, 0.1);
  // Second opinion: β as the closed loop recorded it.
  double recorded = 0;
  for (const control::TraceSample& s : c.run.trace.samples) recorded = std::max(recorded, s.beta);
  EXPECT_LT(recorded, 0.1);
}

TEST(Explain, FlatFarField) {
  // Two small robots in a workspace of radius 40, centres 0.2 apart (> d_s): every
  // proximity term is saturated and k1‖∇φ‖ ≈ 0.03 against a distance of 40 (the
  // far-field gain, which would move them, is off).
  Case c = run_spec(
      "task far\nworkspace disk center (0, 0) radius 40\n"
      "robot R1 radius 0.05 start (-20, 0.1) goal (20, 0.1)\n"
      "robot R2 radius 0.05 start (-20, -0.1) goal (20, -0.1)\n"
      "global g\n  far_field_rate 0\nsimulation\n  horizon 10\nformula G g\n");
  ASSERT_LT(c.run.trace.converged_at, 0);
  const Explanation* e = find(c, "flat-far-field");
  ASSERT_NE(e, nullptr) << kinds(c);
  EXPECT_EQ(find(c, "local-minimum"), nullptr);
  // Second opinion: the recorded speed ‖u‖ times the horizon is far below the distance.
  EXPECT_LT(c.run.trace.samples.back().u_norm * 10, 40.0);
}

TEST(Explain, ShortHorizon) {
  Case c = run_spec(std::string("task short\n") + kTwo + "simulation\n  horizon 2\nformula G g\n");
  ASSERT_LT(c.run.trace.converged_at, 0);
  const Explanation* e = find(c, "horizon");
  ASSERT_NE(e, nullptr) << kinds(c);
  EXPECT_EQ(e->robots.size(), 2u);
  EXPECT_EQ(find(c, "stalled"), nullptr);
}

}  // namespace
}  // namespace ltlc::pipeline
