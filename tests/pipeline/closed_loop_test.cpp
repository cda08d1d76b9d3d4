// End to end on the paper's example (Loizou & Kyriakopoulos 2004, Sec. IV-V,
// Fig. 4): spec -> automaton -> Δ -> hybrid closed loop -> trace, figure and
// animation. Expected behaviour from the paper's text and docs/control.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "pipeline/closed_loop.h"
#include "pipeline/compile.h"
#include "pipeline/figure.h"
#include "pipeline/run_output.h"
#include "pipeline/source.h"
#include "png.h"

namespace ltlc::pipeline {
namespace {

struct PaperRun {
  spec::Spec spec;
  Task task;
  ClosedLoopRun run;
};

const PaperRun& paper_run() {
  static PaperRun* r = [] {
    Diagnostics d;
    auto sp = load_spec(std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004.ltlc", d);
    if (!sp) throw std::runtime_error(render_text(d));
    Compiled compiled = compile(*sp, {}, d);
    if (!compiled.task) throw std::runtime_error(render_text(d));
    auto* out = new PaperRun{*sp, std::move(*compiled.task), {}};
    out->run = simulate(out->task);
    return out;
  }();
  return *r;
}

std::size_t bit_of(const std::vector<std::string>& names, const std::string& n) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return i;
  ADD_FAILURE() << "no " << n;
  return 0;
}

double formation_residual(const spec::Spec& spec, const std::string& controller,
                          const Eigen::VectorXd& x, std::size_t rows) {
  spec::LinearLaw law = spec::controller_matrix(spec, controller);
  double sum = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    double v = law.b[r];
    for (std::size_t c = 0; c < law.dimension; ++c) v += law.a[r * law.dimension + c] * x[static_cast<Eigen::Index>(c)];
    sum += v * v;
  }
  return std::sqrt(sum);
}

TEST(PaperExample, AllRobotsConvergeWithoutCollision) {
  const PaperRun& p = paper_run();
  const auto& tr = p.run.trace;
  ASSERT_TRUE(p.run.supervisor_error.empty()) << p.run.supervisor_error;
  ASSERT_EQ(tr.reason, control::StopReason::Converged) << tr.message;
  EXPECT_GT(tr.converged_at, 10.0);
  EXPECT_LT(tr.converged_at, 30.0);
  const Eigen::VectorXd& xf = tr.samples.back().x;
  for (std::size_t i = 0; i < p.spec.robots.size(); ++i) {
    double e = std::hypot(xf[2 * i] - p.spec.robots[i].goal.x, xf[2 * i + 1] - p.spec.robots[i].goal.y);
    EXPECT_LE(e, p.spec.sim.goal_tolerance) << p.spec.robots[i].name;
  }
  // Independent clearance computation over every sample.
  double min_clear = 1e9;
  for (const auto& s : tr.samples)
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j)
        min_clear = std::min(min_clear, std::hypot(s.x[2 * i] - s.x[2 * j], s.x[2 * i + 1] - s.x[2 * j + 1]) -
                                            p.spec.robots[i].radius - p.spec.robots[j].radius);
  EXPECT_GT(min_clear, 0.02);  // docs/navigation.md §11: 0.0421 with fixed-step RK4
  EXPECT_NEAR(min_clear, tr.min_pair_clearance, 1e-12);
}

// Note [stiff intervals] in control/simulate.cpp: from this start (sample 4 of
// `ltlc sweep specs/loizou2004.ltlc --seed 1 --min-separation 0.2`) the trajectory slides
// for about 5 s inside the ramp of c2-, where Dormand-Prince is held at its stability
// limit.  The Rosenbrock intervals must give the trajectory of Dormand-Prince alone, both
// compared with Dormand-Prince alone at a 10^4 times tighter tolerance, and for far fewer
// right-hand sides.
TEST(StiffIntervals, AgreeWithTheExplicitIntegratorForFewerEvaluations) {
  Task task = paper_run().task;
  const double start[8] = {-0.6523069527402814, -0.8627246323276219, -0.8344728500624171,
                           0.5648579412711208,  0.7120869113722708,  -0.2542359805657032,
                           -1.300194159696146,  -0.35573733922150985};
  for (std::size_t i = 0; i < 4; ++i) {
    task.robots[i].start_x = start[2 * i];
    task.robots[i].start_y = start[2 * i + 1];
  }
  const ClosedLoopRun switching = simulate(task);
  task.simulation.stiff_switching = false;
  const ClosedLoopRun explicit_only = simulate(task);
  task.simulation.rel_tol *= 1e-4;
  task.simulation.abs_tol *= 1e-4;
  const ClosedLoopRun tight = simulate(task);
  const auto& a = switching.trace;
  const auto& b = explicit_only.trace;
  const auto& r = tight.trace;
  ASSERT_EQ(a.reason, control::StopReason::Converged) << a.message;
  ASSERT_EQ(b.reason, control::StopReason::Converged) << b.message;
  ASSERT_EQ(r.reason, control::StopReason::Converged) << r.message;
  EXPECT_EQ(a.converged_at, r.converged_at);
  EXPECT_EQ(b.converged_at, r.converged_at);
  ASSERT_EQ(a.samples.size(), r.samples.size());
  ASSERT_EQ(b.samples.size(), r.samples.size());
  double err_a = 0, err_b = 0;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    err_a = std::max(err_a, (a.samples[k].x - r.samples[k].x).lpNorm<Eigen::Infinity>());
    err_b = std::max(err_b, (b.samples[k].x - r.samples[k].x).lpNorm<Eigen::Infinity>());
  }
  // At rtol 1e-6 Dormand-Prince alone is 7e-3 off the tight run at worst (where the
  // trajectory crosses the blend's kinks, which error control resolves only to the
  // tolerance); the Rosenbrock intervals must add nothing of that order.
  EXPECT_LT(err_b, 0.02);
  EXPECT_LT(err_a, 1.5 * err_b + 1e-6);
  EXPECT_LT(3 * a.rhs_evaluations, b.rhs_evaluations)
      << a.rhs_evaluations << " vs " << b.rhs_evaluations;
}

TEST(PaperExample, PhiNeverIncreases) {
  const auto& tr = paper_run().run.trace;
  for (std::size_t k = 1; k < tr.samples.size(); ++k)
    ASSERT_LE(tr.samples[k].phi, tr.samples[k - 1].phi + 1e-9) << "at t = " << tr.samples[k].t;
  EXPECT_NEAR(tr.samples.front().phi, 0.984, 0.002);  // docs/navigation.md §8.9
}

TEST(PaperExample, StatesAndControllersFollowFig4) {
  const PaperRun& p = paper_run();
  const auto& tr = p.run.trace;
  const auto& obs = p.task.delta.observation_names;
  const auto& ctl = p.task.delta.controller_names;
  ASSERT_EQ(obs.size(), 1u);
  ASSERT_EQ(ctl.size(), 3u);
  const auto pd14 = bit_of(obs, "pd14");
  const std::uint32_t pf1 = 1u << bit_of(ctl, "pf1"), pst4 = 1u << bit_of(ctl, "pst4"),
                      pf2 = 1u << bit_of(ctl, "pf2");
  ASSERT_TRUE(p.run.initial.has_value());
  const std::int32_t initial = static_cast<std::int32_t>(*p.run.initial);
  // Find the first sample where pd14 holds.
  std::size_t fire = tr.samples.size();
  for (std::size_t k = 0; k < tr.samples.size(); ++k)
    if ((tr.samples[k].observations >> pd14) & 1u) { fire = k; break; }
  ASSERT_LT(fire, tr.samples.size()) << "pd14 never fired";
  EXPECT_GT(tr.samples[fire].t, 3.5);  // "after robot 1 goes a certain distance ahead of robot 4"
  EXPECT_LT(tr.samples[fire].t, 7.0);  // docs/navigation.md §11: 5.01 s
  for (std::size_t k = 0; k < fire; ++k) {
    ASSERT_EQ(tr.samples[k].state, initial) << k;
    ASSERT_EQ(tr.samples[k].controllers, pf1 | pst4) << k;  // Δ(A, ¬pd14) = {1,1,0}
  }
  // At the firing sample the label A->B leaves the controllers free (the
  // paper's ∅); lookahead (errata E6) applies Δ(B,.) = {0,0,1} at once.
  EXPECT_EQ(tr.samples[fire].state, initial);
  EXPECT_EQ(tr.samples[fire].controllers, pf2);
  for (std::size_t k = fire + 1; k < tr.samples.size(); ++k) {
    ASSERT_NE(tr.samples[k].state, initial) << "returned to the initial state at " << k;
    ASSERT_EQ(tr.samples[k].controllers, pf2) << k;  // {0,0,1} for every observation
  }
  // The automaton leaves A exactly once (A -> B, possibly B -> C when not merged).
  ASSERT_FALSE(p.run.transitions.empty());
  EXPECT_EQ(p.run.transitions.front().sample, fire);
}

TEST(PaperExample, Robot4IsHeldAndTheFormationsForm) {
  const PaperRun& p = paper_run();
  const auto& tr = p.run.trace;
  const std::int32_t initial = static_cast<std::int32_t>(*p.run.initial);
  double best_triangle = 1e9, best_diamond = 1e9, max_r4 = 0;
  for (const auto& s : tr.samples) {
    if (s.state == initial && s.t > 1.0) {
      max_r4 = std::max(max_r4, std::hypot(s.x[6], s.x[7]));
      best_triangle = std::min(best_triangle, formation_residual(p.spec, "pf1", s.x, 6));
    }
    if (s.state != initial) best_diamond = std::min(best_diamond, formation_residual(p.spec, "pf2", s.x, 8));
  }
  EXPECT_LT(max_r4, 0.2);           // docs/navigation.md §11: within 0.12 of the origin
  EXPECT_LT(best_triangle, 0.05);   // docs/navigation.md §11: minimum 0.013
  EXPECT_LT(best_diamond, 0.06);    // docs/navigation.md §11: minimum 0.020
}

TEST(PaperExample, TraceCsvIsDeterministicAndFollowsTheSchema) {
  const PaperRun& p = paper_run();
  std::string csv = trace_csv(p.task, p.run);
  ClosedLoopRun again = simulate(p.task);
  EXPECT_EQ(csv, trace_csv(p.task, again));
  std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header, "t,x_R1,y_R1,x_R2,y_R2,x_R3,y_R3,x_R4,y_R4,state,g,pf1,pst4,pf2,pd14,phi,beta,u_norm");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), p.run.trace.samples.size() + 1);
  std::string summary = summary_json(p.task, p.run);
  EXPECT_NE(summary.find("\"converged\": true"), std::string::npos);
  EXPECT_NE(summary.find("\"phi_monotone\": true"), std::string::npos);
}

Scene paper_scene(const spec::Spec& sp) {
  Scene scene;
  scene.title = sp.name;
  scene.workspace_radius = sp.workspace.radius;
  for (const auto& r : sp.robots) scene.robots.push_back({r.name, r.radius, r.goal.x, r.goal.y});
  return scene;
}

std::vector<Frame> paper_frames(const PaperRun& p) {
  std::vector<Frame> frames;
  for (const auto& s : p.run.trace.samples) {
    Frame f;
    f.t = s.t;
    f.xy.assign(s.x.data(), s.x.data() + 8);
    f.state = p.task.delta.state_names[static_cast<std::size_t>(s.state)];
    f.active = std::to_string(static_cast<std::uint64_t>(s.controllers));
    frames.push_back(f);
  }
  return frames;
}

std::size_t count(const std::string& s, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = s.find(needle); at != std::string::npos; at = s.find(needle, at + 1)) ++n;
  return n;
}

TEST(Figure, SvgHasTwelvePanelsWithRobotsTargetsAndTitles) {
  const PaperRun& p = paper_run();
  std::vector<Frame> frames = paper_frames(p);
  std::string svg = render_figure_svg(paper_scene(p.spec), frames);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(count(svg, "<g class=\"panel\""), 12u);
  EXPECT_EQ(count(svg, "<circle class=\"robot\""), 48u);
  EXPECT_EQ(count(svg, "<circle class=\"target\""), 48u);
  EXPECT_EQ(count(svg, "<polyline class=\"trail\""), 48u);
  for (const char* label : {">R1<", ">R2<", ">R3<", ">R4<", ">T1<", ">T4<"})
    EXPECT_EQ(count(svg, label), 12u) << label;
  // Titles carry the time and the state; the first and last frames are shown
  // and so is the state change.
  std::regex title("<text class=\"panel-title\"[^>]*>\\(([a-l])\\) t = ([0-9.]+) s, state ([^,<]+)");
  std::set<std::string> states;
  std::size_t titles = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), title); it != std::sregex_iterator(); ++it) {
    ++titles;
    states.insert((*it)[3]);
  }
  EXPECT_EQ(titles, 12u);
  EXPECT_GE(states.size(), 2u);
  std::vector<std::size_t> picks = figure_panel_frames(frames, 12);
  EXPECT_EQ(picks.front(), 0u);
  EXPECT_EQ(picks.back(), frames.size() - 1);
  // Deterministic.
  EXPECT_EQ(svg, render_figure_svg(paper_scene(p.spec), frames));
}

TEST(Figure, AnimationRendersInHeadlessChromium) {
  const char* candidates[] = {"/usr/bin/chromium", "/usr/bin/chromium-browser"};
  std::string chromium;
  for (const char* c : candidates)
    if (std::filesystem::exists(c)) chromium = c;
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/test.sh installs it)";
  const PaperRun& p = paper_run();
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "ltlc-anim-test";
  std::filesystem::create_directories(dir);
  std::filesystem::path html = dir / "animation.html", png = dir / "shot.png", dom = dir / "dom.html";
  std::ofstream(html) << render_animation_html(paper_scene(p.spec), paper_frames(p));
  std::filesystem::remove(png);
  std::string flags = " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                      "--disable-background-networking --disable-component-update --disable-sync "
                      "--user-data-dir=" + (dir / "profile").string() + " ";
  std::string shot = chromium + flags + "--window-size=1000,700 --screenshot=" + png.string() +
                     " file://" + html.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(shot.c_str()), 0) << shot;
  auto img = testing::read_png(png.string());
  ASSERT_TRUE(img.has_value()) << "no readable screenshot at " << png;
  std::set<std::uint32_t> colors;
  std::size_t non_white = 0;
  for (std::uint32_t px : img->pixels) {
    colors.insert(px);
    if (px != 0xFFFFFF) ++non_white;
  }
  EXPECT_GT(colors.size(), 20u);                          // robots, targets, text, controls
  EXPECT_GT(non_white, img->pixels.size() / 20);          // far from blank
  // The script ran: the DOM after scripts has positioned robots and a status line.
  std::string dump = chromium + flags + "--dump-dom file://" + html.string() + " > " + dom.string() + " 2>/dev/null";
  ASSERT_EQ(std::system(dump.c_str()), 0);
  std::ifstream in(dom);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("state "), std::string::npos);
  EXPECT_NE(text.find("t = "), std::string::npos);
}

}  // namespace
}  // namespace ltlc::pipeline
