// Physical invariants and Delta conformance on a synthetic run of the
// paper's example (Sec. IV-V: four robots, eq. 8), and mutated copies of it
// that must fail at exactly the mutated step with the right witness.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "frontend/formula_parse.h"
#include "verify/check.h"
#include "verify/physical.h"

namespace ltlc::verify {
namespace {

TEST(Segment, MinimumDistanceMatchesDenseSampling) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    Point2 d0{u(rng), u(rng)}, d1{u(rng), u(rng)};
    auto [dist, s] = segment_min_distance(d0, d1);
    double best = 1e9;
    for (int k = 0; k <= 4000; ++k) {
      double t = k / 4000.0;
      best = std::min(best, std::hypot(d0.x + t * (d1.x - d0.x), d0.y + t * (d1.y - d0.y)));
    }
    // Dense sampling overestimates the minimum by at most one sample spacing.
    double len = std::hypot(d1.x - d0.x, d1.y - d0.y);
    ASSERT_LE(dist, best + 1e-12);
    ASSERT_GE(dist, best - len / 4000 - 1e-12);
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    ASSERT_LE(dist, std::hypot(d0.x, d0.y) + 1e-15);
    ASSERT_LE(dist, std::hypot(d1.x, d1.y) + 1e-15);
  }
  EXPECT_NEAR(segment_min_distance({-1, 0.1}, {1, 0.1}).first, 0.1, 1e-15);  // crossing pair
}

TEST(Columns, RobotsFromCoordinateColumns) {
  EXPECT_EQ(robots_in_columns({"t", "x_r1", "y_r1", "x_r2", "phi", "y_r3", "x_r3"}),
            (std::vector<std::string>{"r1", "r3"}));
}

// ---- a synthetic run of the paper's example ----

struct Row {
  double t;
  int g, pf1, pst4, pd14, pf2;
  std::string state;
  double x[4], y[4];
  double phi;
};

const double kStart[4][2] = {{-1.1, 0.1}, {-0.9, 0.1}, {-1.1, -0.1}, {-0.9, -0.1}};
const double kGoal[4][2] = {{0.9, 0.1}, {1.1, 0.1}, {0.9, -0.1}, {1.1, -0.1}};
constexpr int kSteps = 200;
constexpr int kSwitch = 120;  // pd14 fires here

std::vector<Row> paper_run() {
  std::vector<Row> rows;
  for (int k = 0; k < kSteps; ++k) {
    Row r;
    r.t = 0.05 * k;
    double s = 1 - std::pow(0.97, k);  // exponential approach to the goal
    for (int i = 0; i < 4; ++i) {
      r.x[i] = kStart[i][0] + s * (kGoal[i][0] - kStart[i][0]);
      r.y[i] = kStart[i][1] + s * (kGoal[i][1] - kStart[i][1]);
    }
    r.phi = std::pow(0.97, 2 * k);
    r.g = 1;
    if (k < kSwitch) {
      r.pf1 = r.pst4 = 1, r.pd14 = 0, r.pf2 = 0, r.state = "A";
    } else if (k == kSwitch) {
      r.pf1 = r.pst4 = 0, r.pd14 = 1, r.pf2 = 0, r.state = "A";  // Delta(A, pd14) = no controller
    } else {
      r.pf1 = r.pst4 = 0, r.pd14 = 1, r.pf2 = 1, r.state = k == kSwitch + 1 ? "B" : "C";
    }
    rows.push_back(r);
  }
  return rows;
}

std::string to_csv(const std::vector<Row>& rows) {
  std::string s =
      "t,x_r1,y_r1,x_r2,y_r2,x_r3,y_r3,x_r4,y_r4,state,g,pf1,pst4,pd14,pf2,phi,beta,u_norm\n";
  char buf[512];
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf,
                  "%.4f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%s,%d,%d,%d,%d,%d,%.12g,0,1\n", r.t,
                  r.x[0], r.y[0], r.x[1], r.y[1], r.x[2], r.y[2], r.x[3], r.y[3], r.state.c_str(),
                  r.g, r.pf1, r.pst4, r.pd14, r.pf2, r.phi);
    s += buf;
  }
  return s;
}

// The paper's Delta table (Sec. III) as a test double: A -(!pd14)-> A with
// {1,1,0}; A -(pd14)-> B with no controller; B, C -> C with {0,0,1}.
class PaperDelta final : public DeltaOracle {
 public:
  std::vector<std::string> observations() const override { return {"pd14"}; }
  std::vector<std::string> controllers() const override { return {"pf1", "pst4", "pf2"}; }
  std::string global() const override { return "g"; }
  std::optional<std::string> initial_state(std::span<const bool> obs) override {
    if (obs[0]) return std::nullopt;
    return "A";
  }
  std::optional<std::vector<bool>> delta(std::string_view s, std::span<const bool> obs,
                                         std::span<const bool>) override {
    if (s == "A")
      return obs[0] ? std::vector<bool>{false, false, false} : std::vector<bool>{true, true, false};
    return std::vector<bool>{false, false, true};
  }
  std::optional<std::string> next_state(std::string_view s, std::span<const bool> obs,
                                        std::span<const bool> c) override {
    if (s == "A") {
      if (obs[0]) return std::string("B");
      if (c[0] && c[1]) return std::string("A");
      return std::nullopt;
    }
    if (c[2]) return std::string("C");
    return std::nullopt;
  }
};

CheckConfig paper_config(PaperDelta* delta) {
  CheckConfig cfg;
  TemporalSpec t;
  t.name = "ltl";
  t.formula = ltl::parse_formula_or_throw("G g & ((pf1 & pst4) W (pd14 & X G pf2))");
  cfg.temporal.push_back(t);
  PhysicalConfig& ph = cfg.physical;
  for (int i = 0; i < 4; ++i) {
    ph.robots.push_back({"r" + std::to_string(i + 1), 0.05, Point2{kGoal[i][0], kGoal[i][1]}});
  }
  ph.collision = true;
  ph.workspace = DiskWorkspace{{0, 0}, 1.5};
  ph.phi_tolerance = 1e-9;
  ph.goal_epsilon = 0.01;
  cfg.delta = delta;
  return cfg;
}

TraceResult run_check(const std::vector<Row>& rows, CheckConfig cfg) {
  Diagnostics d;
  Checker checker(cfg, d);
  EXPECT_FALSE(d.has_errors());
  auto reader = open_trace_text("run.csv", to_csv(rows), TraceFormat::Csv, d);
  EXPECT_TRUE(reader);
  TraceResult r = checker.check(*reader);
  EXPECT_FALSE(r.diagnostics.has_errors());
  return r;
}

const PropertyResult& prop(const TraceResult& r, const std::string& name) {
  for (const PropertyResult& p : r.properties) {
    if (p.property == name) return p;
  }
  throw std::runtime_error("no property " + name);
}

TEST(PaperRun, TheUnmutatedRunPasses) {
  PaperDelta delta;
  TraceResult r = run_check(paper_run(), paper_config(&delta));
  ASSERT_EQ(r.properties.size(), 6u);
  EXPECT_EQ(r.steps, static_cast<std::uint64_t>(kSteps));
  // G g never becomes true on a finite trace (LTL3: inconclusive), but the
  // trace discharged every eventuality: RV-LTL's presumably satisfied.
  EXPECT_EQ(prop(r, "ltl").verdict, Verdict::PresumablySatisfied) << prop(r, "ltl").summary;
  EXPECT_TRUE(prop(r, "ltl").pending.empty());
  for (const char* p :
       {"no_collision", "workspace", "phi_nonincreasing", "convergence", "delta_conformance"}) {
    EXPECT_EQ(prop(r, p).verdict, Verdict::Satisfied) << p << ": " << prop(r, p).summary;
  }
  // Margins: the closest pair is r1/r2 (or r3/r4) at 0.2 apart, radii 0.05 each.
  EXPECT_NEAR(*prop(r, "no_collision").margin, 0.1, 1e-9);
  EXPECT_GT(*prop(r, "workspace").margin, 0.0);
  EXPECT_EQ(exit_status({r}, false), 0);
  EXPECT_EQ(exit_status({r}, true), 0);  // --strict passes a finished run
  // The three-valued LTL3 verdict of the same run, for comparison.
  CheckConfig ltl3 = paper_config(&delta);
  ltl3.semantics = Semantics::Ltl3;
  TraceResult r3 = run_check(paper_run(), ltl3);
  EXPECT_EQ(prop(r3, "ltl").verdict, Verdict::Inconclusive);
  EXPECT_NE(prop(r3, "ltl").pending.back().find("residual obligation: G"), std::string::npos)
      << prop(r3, "ltl").pending.back();
  EXPECT_EQ(exit_status({r3}, true), 3);
}

TEST(PaperRun, FlippedControllerBitFailsAtThatStep) {
  for (int step : {kSwitch + 1, kSwitch + 7, kSteps - 1}) {
    std::vector<Row> rows = paper_run();
    rows[static_cast<std::size_t>(step)].pf2 = 0;
    PaperDelta delta;
    TraceResult r = run_check(rows, paper_config(&delta));
    const PropertyResult& ltl = prop(r, "ltl");
    ASSERT_EQ(ltl.verdict, Verdict::Violated);
    ASSERT_TRUE(ltl.witness);
    EXPECT_EQ(ltl.witness->step, static_cast<std::uint64_t>(step));
    EXPECT_DOUBLE_EQ(ltl.witness->time, rows[static_cast<std::size_t>(step)].t);
    EXPECT_EQ(ltl.witness->line, static_cast<std::uint64_t>(step) + 2);
    ASSERT_EQ(ltl.witness->differences.size(), 1u);
    EXPECT_EQ(ltl.witness->differences[0].predicate, "pf2");
    EXPECT_TRUE(ltl.witness->differences[0].expected);
    EXPECT_FALSE(ltl.witness->differences[0].got);
    EXPECT_FALSE(ltl.witness->allowed.empty());
    const PropertyResult& dc = prop(r, "delta_conformance");
    ASSERT_EQ(dc.verdict, Verdict::Violated);
    EXPECT_EQ(dc.witness->step, static_cast<std::uint64_t>(step));
    ASSERT_EQ(dc.witness->differences.size(), 1u);
    EXPECT_EQ(dc.witness->differences[0].predicate, "pf2");
    EXPECT_EQ(prop(r, "no_collision").verdict, Verdict::Satisfied);
    EXPECT_EQ(exit_status({r}, false), 1);
  }
}

TEST(PaperRun, FlippedFormationBitInStateA) {
  std::vector<Row> rows = paper_run();
  rows[40].pst4 = 0;  // robot 4 not stalled: neither (pf1 & pst4) nor pd14 holds
  PaperDelta delta;
  TraceResult r = run_check(rows, paper_config(&delta));
  const PropertyResult& ltl = prop(r, "ltl");
  ASSERT_EQ(ltl.verdict, Verdict::Violated);
  EXPECT_EQ(ltl.witness->step, 40u);
  // Two allowed guards are one flip away: restore pst4 (stay in A), or fire
  // pd14 (A -> B needs no controller).  Either is a nearest guard.
  ASSERT_EQ(ltl.witness->differences.size(), 1u);
  std::string p = ltl.witness->differences[0].predicate;
  EXPECT_TRUE(p == "pst4" || p == "pd14") << p;
  EXPECT_EQ(prop(r, "delta_conformance").witness->step, 40u);
}

TEST(PaperRun, WithRolesTheWitnessBlamesTheControllers) {
  // The same flip as above, with the spec's roles: restoring pst4 (a
  // controller) is an allowed guard under the observations read, so the
  // witness blames the controllers and names pst4, not the observation pd14.
  std::vector<Row> rows = paper_run();
  rows[40].pst4 = 0;
  PaperDelta delta;
  CheckConfig cfg = paper_config(&delta);
  cfg.temporal[0].controllers = {"pf1", "pst4", "pf2"};
  cfg.temporal[0].observations = {"pd14"};
  cfg.temporal[0].globals = {"g"};
  TraceResult r = run_check(rows, cfg);
  const PropertyResult& ltl = prop(r, "ltl");
  ASSERT_EQ(ltl.verdict, Verdict::Violated);
  EXPECT_EQ(ltl.witness->blame, "controllers");
  ASSERT_EQ(ltl.witness->differences.size(), 1u);
  EXPECT_EQ(ltl.witness->differences[0].predicate, "pst4");
  EXPECT_EQ(ltl.witness->differences[0].role, "controller");
  EXPECT_NE(ltl.summary.find("the controllers broke the guard: expected pst4=1"), std::string::npos)
      << ltl.summary;
  // The global predicate off: no controller vector helps, switching g on does.
  rows = paper_run();
  rows[150].g = 0;
  TraceResult rg = run_check(rows, cfg);
  const PropertyResult& g = prop(rg, "ltl");
  EXPECT_EQ(g.witness->blame, "global");
  EXPECT_EQ(g.witness->differences.at(0).predicate, "g");
  EXPECT_EQ(g.witness->differences.at(0).role, "global");
}

TEST(Roles, AnObservationNoControllerCanAnswerIsTheEnvironmentsMove) {
  // G(o -> X !o2) & G c: after o, o2 breaks the guard whatever the
  // controllers do; a c = 0 alone is the controllers' fault.
  CheckConfig cfg;
  TemporalSpec t;
  t.name = "ltl";
  t.formula = ltl::parse_formula_or_throw("G(o -> X !o2) & G c");
  t.controllers = {"c"};
  t.observations = {"o", "o2"};
  cfg.temporal.push_back(t);
  auto check = [&](const std::string& csv) {
    Diagnostics d;
    Checker checker(cfg, d);
    auto reader = open_trace_text("r.csv", csv, TraceFormat::Csv, d);
    return checker.check(*reader).properties.at(0);
  };
  PropertyResult env = check("o,o2,c\n1,0,1\n0,1,1\n");
  ASSERT_EQ(env.verdict, Verdict::Violated);
  EXPECT_EQ(env.witness->blame, "observations");
  ASSERT_EQ(env.witness->differences.size(), 1u);
  EXPECT_EQ(env.witness->differences[0].predicate, "o2");
  EXPECT_EQ(env.witness->differences[0].role, "observation");
  PropertyResult ctl = check("o,o2,c\n1,0,1\n0,0,0\n");
  ASSERT_EQ(ctl.verdict, Verdict::Violated);
  EXPECT_EQ(ctl.witness->blame, "controllers");
  EXPECT_EQ(ctl.witness->differences.at(0).predicate, "c");
}

TEST(PaperRun, SkippedObservationFailsWhereTheControllersSwitch) {
  std::vector<Row> rows = paper_run();
  rows[kSwitch].pd14 = 0;  // the observer missed pd14; the controllers still switched
  PaperDelta delta;
  TraceResult r = run_check(rows, paper_config(&delta));
  EXPECT_EQ(prop(r, "ltl").verdict, Verdict::Violated);
  EXPECT_EQ(prop(r, "ltl").witness->step, static_cast<std::uint64_t>(kSwitch));
  EXPECT_EQ(prop(r, "delta_conformance").witness->step, static_cast<std::uint64_t>(kSwitch));
}

TEST(PaperRun, GlobalControllerOffFails) {
  std::vector<Row> rows = paper_run();
  rows[150].g = 0;
  PaperDelta delta;
  TraceResult r = run_check(rows, paper_config(&delta));
  EXPECT_EQ(prop(r, "ltl").witness->step, 150u);
  EXPECT_EQ(prop(r, "ltl").witness->differences.at(0).predicate, "g");
  EXPECT_EQ(prop(r, "delta_conformance").witness->step, 150u);
}

TEST(PaperRun, WrongRecordedStateFailsDeltaConformance) {
  std::vector<Row> rows = paper_run();
  rows[kSwitch + 3].state = "B";  // should be C
  PaperDelta delta;
  TraceResult r = run_check(rows, paper_config(&delta));
  EXPECT_EQ(prop(r, "ltl").verdict, Verdict::PresumablySatisfied);
  const PropertyResult& dc = prop(r, "delta_conformance");
  ASSERT_EQ(dc.verdict, Verdict::Violated);
  EXPECT_EQ(dc.witness->step, static_cast<std::uint64_t>(kSwitch + 3));
  EXPECT_NE(dc.summary.find("recorded state 'B', expected 'C'"), std::string::npos) << dc.summary;
}

TEST(PaperRun, TeleportedRobotCollidesAtThatStep) {
  std::vector<Row> rows = paper_run();
  const int k = 77;
  rows[k].x[1] = rows[k].x[0] + 0.06;  // r2 lands 0.06 from r1 (radii sum 0.1)
  rows[k].y[1] = rows[k].y[0];
  PaperDelta delta;
  TraceResult r = run_check(rows, paper_config(&delta));
  const PropertyResult& c = prop(r, "no_collision");
  ASSERT_EQ(c.verdict, Verdict::Violated);
  EXPECT_EQ(c.witness->step, static_cast<std::uint64_t>(k));
  EXPECT_NE(c.summary.find("robots r1 and r2"), std::string::npos) << c.summary;
  EXPECT_LT(*c.margin, -0.04 + 1e-9);
  EXPECT_EQ(prop(r, "ltl").verdict, Verdict::PresumablySatisfied);
}

TEST(PaperRun, CollisionBetweenSamplesIsFoundOnTheSegment) {
  // Two robots swap places between samples 10 and 11: both samples are far
  // apart, but the straight segments cross.
  std::vector<Row> rows = paper_run();
  for (std::size_t k = 11; k < rows.size(); ++k) {
    std::swap(rows[k].x[0], rows[k].x[1]);
    std::swap(rows[k].y[0], rows[k].y[1]);
  }
  CheckConfig cfg = paper_config(nullptr);
  cfg.physical.goal_epsilon.reset();
  TraceResult r = run_check(rows, cfg);
  const PropertyResult& c = prop(r, "no_collision");
  ASSERT_EQ(c.verdict, Verdict::Violated);
  EXPECT_EQ(c.witness->step, 11u);
  EXPECT_NE(c.witness->details.at(1).find("between step 10 and step 11"), std::string::npos);
  cfg.physical.swept = false;
  EXPECT_EQ(prop(run_check(rows, cfg), "no_collision").verdict, Verdict::Satisfied);
}

TEST(PaperRun, ObstacleCrossedBetweenSamplesIsFoundOnTheSegment) {
  // Robot r1 jumps from p10 to p10 + (1, 0.4) between samples 10 and 11; an obstacle of
  // radius 0.05 sits at the middle of that segment, 0.2 off every other robot's lane.
  std::vector<Row> rows = paper_run();
  const double x10 = rows[10].x[0], y10 = rows[10].y[0];
  rows[11].x[0] = x10 + 1.0;
  rows[11].y[0] = y10 + 0.4;
  CheckConfig cfg = paper_config(nullptr);
  cfg.physical.goal_epsilon.reset();
  cfg.physical.obstacles = {{"box", {x10 + 0.5, y10 + 0.2}, 0.05}};
  const PropertyResult c = prop(run_check(rows, cfg), "no_obstacle_collision");
  ASSERT_EQ(c.verdict, Verdict::Violated);
  EXPECT_EQ(c.witness->step, 11u);
  EXPECT_NE(c.witness->details.at(1).find("between step 10 and step 11"), std::string::npos);
  // The segment passes through the centre: the margin is −(r1 + ρ) = −0.1 (hand-derived).
  ASSERT_TRUE(c.margin.has_value());
  EXPECT_NEAR(*c.margin, -0.1, 1e-9);
  // Without the jump every robot stays 0.2 − 0.05 − 0.05 = 0.1 clear of it, at best.
  rows = paper_run();
  const PropertyResult ok = prop(run_check(rows, cfg), "no_obstacle_collision");
  EXPECT_EQ(ok.verdict, Verdict::Satisfied);
  ASSERT_TRUE(ok.margin.has_value());
  EXPECT_NEAR(*ok.margin, 0.1, 1e-9);
}

TEST(PaperRun, RectangleWorkspaceExit) {
  std::vector<Row> rows = paper_run();
  CheckConfig cfg = paper_config(nullptr);
  cfg.physical.goal_epsilon.reset();
  cfg.physical.workspace.reset();
  cfg.physical.rectangle = RectWorkspace{{-1.2, -0.5}, {1.2, 0.5}};
  EXPECT_EQ(prop(run_check(rows, cfg), "workspace").verdict, Verdict::Satisfied);
  rows[40].y[2] = -0.46;  // r3's disk (radius 0.05) crosses y0 = -0.5
  const PropertyResult w = prop(run_check(rows, cfg), "workspace");
  ASSERT_EQ(w.verdict, Verdict::Violated);
  EXPECT_EQ(w.witness->step, 40u);
  EXPECT_NEAR(*w.margin, -0.01, 1e-9);
}

TEST(PaperRun, PhiIncreaseWorkspaceExitAndConvergence) {
  std::vector<Row> rows = paper_run();
  rows[90].phi = rows[89].phi * 1.001;
  rows[60].x[3] = 1.49;  // r4's disk crosses the workspace boundary at radius 1.5
  PaperDelta delta;
  CheckConfig cfg = paper_config(&delta);
  TraceResult r = run_check(rows, cfg);
  EXPECT_EQ(prop(r, "phi_nonincreasing").witness->step, 90u);
  EXPECT_EQ(prop(r, "workspace").witness->step, 60u);
  EXPECT_NE(prop(r, "workspace").summary.find("robot r4"), std::string::npos);
  // The run ends 0.97^199 * 2 ≈ 0.0046 from the goals: converged within 0.01.
  EXPECT_EQ(prop(r, "convergence").verdict, Verdict::Satisfied);
  // With a deadline before convergence it is violated at the first sample after it.
  cfg.physical.deadline = 5.0;
  TraceResult late = run_check(paper_run(), cfg);
  const PropertyResult& conv = prop(late, "convergence");
  ASSERT_EQ(conv.verdict, Verdict::Violated);
  EXPECT_EQ(conv.witness->step, 101u);  // t = 5.05 > 5
  // Without a deadline and a trace that stops early: the eventuality is
  // pending at the end (presumably violated; --strict fails on it).
  cfg.physical.deadline.reset();
  std::vector<Row> early = paper_run();
  early.resize(50);
  TraceResult e = run_check(early, cfg);
  EXPECT_EQ(prop(e, "convergence").verdict, Verdict::PresumablyViolated);
  EXPECT_FALSE(prop(e, "convergence").pending.empty());
  EXPECT_EQ(exit_status({e}, true), 3);
}

TEST(PaperRun, StopOnViolationReadsOnlyThePrefix) {
  std::vector<Row> rows = paper_run();
  rows[30].pf1 = 0;
  PaperDelta delta;
  CheckConfig cfg = paper_config(&delta);
  cfg.stop_on_violation = true;
  TraceResult r = run_check(rows, cfg);
  EXPECT_EQ(r.steps, 31u);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(prop(r, "ltl").witness->step, 30u);
}

TEST(PaperRun, MissingCoordinateColumnIsAnError) {
  CheckConfig cfg = paper_config(nullptr);
  cfg.physical.robots.push_back({"r5", 0.05, Point2{0, 0}});
  Diagnostics d;
  Checker checker(cfg, d);
  auto reader = open_trace_text("run.csv", to_csv(paper_run()), TraceFormat::Csv, d);
  TraceResult r = checker.check(*reader);
  EXPECT_TRUE(r.diagnostics.has_errors());
  EXPECT_EQ(r.diagnostics.items().front().code, "missing-column");
  for (const PropertyResult& p : r.properties) EXPECT_EQ(p.verdict, Verdict::Error);
  EXPECT_EQ(exit_status({r}, false), 2);
}

}  // namespace
}  // namespace ltlc::verify
