// The pipeline library as its next users call it: a compiled Task shared by threads that
// simulate it from other starts (no BDD or formula is touched), a start that sets γ_ref,
// Δ copied out of synthesis faithfully, the compile stage's outcomes and reports, and
// checking a trace held in memory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

#include "pipeline/check.h"
#include "pipeline/closed_loop.h"
#include "pipeline/compile.h"
#include "pipeline/run_output.h"
#include "pipeline/source.h"
#include "synthesis/delta_table.h"

namespace ltlc::pipeline {
namespace {

std::string spec_path(const std::string& stem) {
  return std::string(LTLC_SOURCE_DIR) + "/specs/" + stem + ".ltlc";
}

spec::Spec load(const std::string& stem) {
  Diagnostics d;
  auto s = load_spec(spec_path(stem), d);
  if (!s) throw std::runtime_error(render_text(d));
  return *s;
}

// The paper's start moved by (dx, dy) for every robot: still free, still reaching the goals.
std::vector<double> shifted_start(const Task& t, double dx, double dy) {
  std::vector<double> x = t.start_state();
  for (std::size_t i = 0; i < x.size(); i += 2) {
    x[i] += dx;
    x[i + 1] += dy;
  }
  return x;
}

TEST(PipelineTask, ThreadsSimulatingOneSharedTaskGetTheSequentialResults) {
  const spec::Spec s = load("loizou2004");
  Diagnostics d;
  Compiled c = compile(s, {}, d);
  ASSERT_TRUE(c.task) << render_text(d);
  const Task& task = *c.task;
  const std::vector<std::pair<double, double>> shifts{{0, 0}, {0.1, 0}, {0, 0.1}, {-0.05, 0.05}};
  auto run_one = [&](std::size_t i) {
    RunOptions o;
    o.horizon = 4.0;
    o.start = shifted_start(task, shifts[i].first, shifts[i].second);
    return trace_csv(task, simulate(task, o));
  };
  std::vector<std::string> sequential;
  for (std::size_t i = 0; i < shifts.size(); ++i) sequential.push_back(run_one(i));
  std::vector<std::string> parallel(2 * shifts.size());
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < parallel.size(); ++k)
    threads.emplace_back([&, k] { parallel[k] = run_one(k % shifts.size()); });
  for (std::thread& t : threads) t.join();
  for (std::size_t k = 0; k < parallel.size(); ++k) {
    EXPECT_EQ(parallel[k], sequential[k % shifts.size()]) << "thread " << k;
  }
  // Other starts give other runs.
  EXPECT_NE(sequential[0], sequential[1]);
}

TEST(PipelineTask, TheStartOfARunSetsItsGammaRef) {
  const spec::Spec s = load("loizou2004");
  Diagnostics d;
  Compiled c = compile(s, {}, d);
  ASSERT_TRUE(c.task);
  const std::vector<double> x0 = shifted_start(*c.task, 0.1, -0.05);
  RunOptions o;
  o.start = x0;
  const ControlModel m = build_control_model(*c.task, o);
  double gamma = 0;  // Σ‖x_i − g_i‖², by hand
  for (const spec::Robot& r : s.robots) {
    const std::size_t i = 2 * static_cast<std::size_t>(&r - s.robots.data());
    gamma +=
        (x0[i] - r.goal.x) * (x0[i] - r.goal.x) + (x0[i + 1] - r.goal.y) * (x0[i + 1] - r.goal.y);
  }
  EXPECT_NEAR(m.nf.params().gamma_ref, gamma, 1e-12);
  EXPECT_EQ(m.x0.size(), 8);
  // γ̂(x0) = 1 at the run's own start, whatever the start.
  EXPECT_NEAR(m.nf.log_terms(m.x0).ln_gamma_hat, 0.0, 1e-12);
  o.start = std::vector<double>(3, 0.0);
  EXPECT_THROW(build_control_model(*c.task, o), InvalidArgument);
}

TEST(PipelineTask, DeltaDataStepsLikeSynthesis) {
  for (const char* stem : {"loizou2004", "cell_transport", "swap2", "timer3"}) {
    for (synthesis::Policy policy : {synthesis::Policy::FewestFirst, synthesis::Policy::Sticky}) {
      const spec::Spec s = load(stem);
      Diagnostics d;
      CompileOptions opt;
      opt.policy = policy;
      Compiled c = compile(s, opt, d);
      ASSERT_TRUE(c.task) << stem;
      const synthesis::DeltaTable& table = c.synthesis->table;
      const DeltaData::Tables view = c.task->delta.tables();
      const std::size_t nobs = table.signature.observations.size();
      const std::size_t nctl = table.signature.controllers.size();
      for (synthesis::StateId st = 0; st <= table.num_states(); ++st) {
        for (std::uint32_t o = 0; o < (1u << nobs); ++o) {
          for (std::uint32_t v = 0; v < (1u << nctl); ++v) {
            const synthesis::StepResult want = synthesis::step(table, st, o, v);
            const runtime::StepResult got = runtime::step(view, st, o, v);
            ASSERT_EQ(static_cast<int>(got.status), static_cast<int>(want.status)) << stem;
            ASSERT_EQ(got.next, want.next);
            ASSERT_EQ(got.controllers, want.controllers);
            ASSERT_EQ(got.free, want.free);
            ASSERT_EQ(got.edge, want.edge);
          }
        }
      }
      for (std::uint32_t o = 0; o < (1u << nobs); ++o) {
        const auto want = synthesis::choose_initial(c.synthesis->nb, table, o);
        const runtime::InitialChoice got = runtime::choose_initial(view, o);
        ASSERT_EQ(got.found, want.has_value());
        if (want) {
          ASSERT_EQ(got.state, *want);
        }
      }
    }
  }
}

TEST(PipelineCompile, OutcomesAndReport) {
  Diagnostics d;
  const spec::Spec refine = load("refine_needed");
  Compiled r = compile(refine, {}, d);
  EXPECT_EQ(r.status, synthesis::PipelineStatus::Unrealizable);
  EXPECT_FALSE(r.realizable);
  EXPECT_FALSE(r.task);
  EXPECT_NE(r.explanation.find("must be refined"), std::string::npos) << r.explanation;
  const CompileReport rep = compile_report(refine, r);
  ASSERT_EQ(rep.files.size(), 5u);
  EXPECT_EQ(rep.files[3].first, "delta.json");
  EXPECT_NE(rep.json.find("\"status\": \"must-refine\""), std::string::npos);
  const spec::Spec paper = load("loizou2004");
  Compiled p = compile(paper, {}, d);
  EXPECT_TRUE(p.realizable);
  EXPECT_EQ(p.initial_observations, 0u);  // pd14 is false at the start
  EXPECT_NE(compile_report(paper, p).text.find("initial state A under !pd14"), std::string::npos);
  EXPECT_FALSE(d.has_errors()) << render_text(d);
}

TEST(PipelineCheck, ATraceInMemoryIsCheckedLikeItsFile) {
  const spec::Spec s = load("timer3");
  Diagnostics d;
  Compiled c = compile(s, {}, d);
  ASSERT_TRUE(c.task);
  RunOptions ro;
  ro.horizon = 5;
  const std::string csv = trace_csv(*c.task, simulate(*c.task, ro));
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("ltlc-pipeline-check-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file) << csv;
  CheckOptions o;
  o.traces = {{file.string(), std::nullopt}};
  const CheckReport from_file = check(o, &s, nullptr);
  o.traces = {{file.string(), csv}};
  const CheckReport from_memory = check(o, &s, &*c.task);
  std::filesystem::remove(file);
  ASSERT_FALSE(from_file.diagnostics.has_errors()) << render_text(from_file.diagnostics);
  EXPECT_EQ(from_memory.text, from_file.text);
  EXPECT_EQ(from_memory.exit_status, 0);
  EXPECT_NE(from_memory.text.find("delta_conformance     satisfied"), std::string::npos)
      << from_memory.text;
  EXPECT_NE(from_memory.text.find("observer_conformance  satisfied"), std::string::npos)
      << from_memory.text;
}

}  // namespace
}  // namespace ltlc::pipeline
