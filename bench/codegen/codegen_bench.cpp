// Benchmarks of generated controllers (docs/benchmarks.md, "Codegen"):
// step() per call against synthesis::step + apply_lookahead, table bytes,
// and the generated φ + ∇φ against control::NavigationFunction::evaluate.
#include <benchmark/benchmark.h>

#include <map>
#include <random>

#include "chain6_controller.h"
#include "loizou2004_controller.h"
#include "pipeline/closed_loop.h"
#include "pipeline/source.h"
#include "pipeline/task.h"
#include "synthesis/codegen_pipeline.h"
#include "team6_controller.h"

namespace {

using namespace ltlc;

struct Loaded {
  spec::Spec spec;
  synthesis::CompiledTask task;
  pipeline::Task run_task;
};

const Loaded& load(const std::string& name) {
  static std::map<std::string, Loaded> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Diagnostics d;
  std::string path = name == "loizou2004" ? std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004.ltlc"
                                          : std::string(LTLC_SOURCE_DIR) + "/bench/codegen/" + name + ".ltlc";
  spec::Spec s = *pipeline::load_spec(path, d);
  synthesis::PipelineResult r = synthesis::compile_task(s, {}, d);
  pipeline::Task t = pipeline::make_task(s, *r.task);
  return cache.emplace(name, Loaded{std::move(s), std::move(*r.task), std::move(t)}).first->second;
}

std::vector<std::uint32_t> observations(std::size_t nobs, std::size_t n) {
  std::mt19937 rng(3);
  std::vector<std::uint32_t> o(n);
  std::uint32_t cur = 0;
  for (auto& v : o) {
    for (std::size_t b = 0; b < nobs; ++b)
      if (rng() % 8 == 0) cur ^= 1u << b;
    v = cur;
  }
  return o;
}

template <class C>
void generated_step(benchmark::State& state, std::size_t nobs, std::size_t table_bytes) {
  const auto obs = observations(nobs, 4096);
  C c{};
  std::size_t i = 0;
  for (auto _ : state) {
    if ((i & 4095) == 0) c.reset();
    auto r = c.step(obs[i++ & 4095]);
    benchmark::DoNotOptimize(r);
  }
  state.counters["table_bytes"] = static_cast<double>(table_bytes);
}

void library_step(benchmark::State& state, const std::string& name) {
  const Loaded& l = load(name);
  const synthesis::DeltaTable& t = l.task.table;
  const auto obs = observations(t.signature.observations.size(), 4096);
  synthesis::StateId s = 0;
  synthesis::ControllerBits v = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    if ((i & 4095) == 0) {
      s = *synthesis::choose_initial(l.task.nb, t, obs[0]);
      v = 0;
    }
    const std::uint32_t o = obs[i++ & 4095];
    synthesis::StepResult r = synthesis::step(t, s, o, v);
    v = synthesis::apply_lookahead(t, r, o);
    s = r.next;
    benchmark::DoNotOptimize(v);
  }
}

template <std::size_t N, class F>
void generated_nav(benchmark::State& state, const std::string& name, F nav) {
  const Loaded& l = load(name);
  std::array<double, N> x{};
  const auto a = l.spec.start_state(), b = l.spec.goal_state();
  for (std::size_t i = 0; i < N; ++i) x[i] = 0.5 * (a[i] + b[i]);
  for (auto _ : state) {
    auto r = nav(x);
    benchmark::DoNotOptimize(r);
  }
}

void library_nav(benchmark::State& state, const std::string& name) {
  const Loaded& l = load(name);
  pipeline::ControlModel m = pipeline::build_control_model(l.run_task);
  const auto a = l.spec.start_state(), b = l.spec.goal_state();
  Eigen::VectorXd x(static_cast<Eigen::Index>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i) x[static_cast<Eigen::Index>(i)] = 0.5 * (a[i] + b[i]);
  for (auto _ : state) {
    control::NavEval e = m.nf.evaluate(x);
    benchmark::DoNotOptimize(e);
  }
}

void BM_GeneratedStep_Paper(benchmark::State& s) {
  generated_step<loizou2004::Controller>(s, loizou2004::kNumObservations, loizou2004::kTableBytes);
}
void BM_LibraryStep_Paper(benchmark::State& s) { library_step(s, "loizou2004"); }
void BM_GeneratedStep_Chain6(benchmark::State& s) {
  generated_step<chain6::Controller>(s, chain6::kNumObservations, chain6::kTableBytes);
}
void BM_LibraryStep_Chain6(benchmark::State& s) { library_step(s, "chain6"); }
void BM_GeneratedNav_Paper(benchmark::State& s) {
  generated_nav<loizou2004::kDimension>(s, "loizou2004", [](const auto& x) {
    return loizou2004::navigation(x, 1.0);
  });
}
void BM_LibraryNav_Paper(benchmark::State& s) { library_nav(s, "loizou2004"); }
team6::NavScratch<double> team6_scratch{};  // 512 KiB: off the stack

void BM_GeneratedNav_Team6(benchmark::State& s) {
  generated_nav<team6::kDimension>(s, "team6", [](const auto& x) {
    return team6::navigation(x, 1.0, team6_scratch);
  });
}
void BM_LibraryNav_Team6(benchmark::State& s) { library_nav(s, "team6"); }

BENCHMARK(BM_GeneratedStep_Paper);
BENCHMARK(BM_LibraryStep_Paper);
BENCHMARK(BM_GeneratedStep_Chain6);
BENCHMARK(BM_LibraryStep_Chain6);
BENCHMARK(BM_GeneratedNav_Paper);
BENCHMARK(BM_LibraryNav_Paper);
BENCHMARK(BM_GeneratedNav_Team6);
BENCHMARK(BM_LibraryNav_Team6);

}  // namespace

BENCHMARK_MAIN();
