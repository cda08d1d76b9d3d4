// Chosen-edge synthesis (docs/synthesis.md, "Chosen-edge synthesis"): Δ chooses the edge
// of a nondeterministic automaton.  Second opinions: the deterministic automaton's
// answer (same realizability), and the textbook LTL evaluator of frontend/lasso.h on
// every closed-loop lasso Δ produces (every play must satisfy the task).
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>

#include "frontend/formula_print.h"
#include "frontend/lasso.h"
#include "frontend/spec_parse.h"
#include "synthesis/codegen_pipeline.h"
#include "tests/automata/random_ltl.h"

namespace ltlc::synthesis {
namespace {

// One escorted robot R1 and its escort E1; observations and controllers as named.
std::string spec_text(const std::vector<std::string>& obs, const std::vector<std::string>& ctl,
                      const std::string& formula) {
  std::string s =
      "task t\nworkspace center (0, 0) radius 1.5\n"
      "robot R1 radius 0.05 start (-1.0, 0) goal (1.0, 0)\n"
      "robot E1 radius 0.05 start (-1.0, 0.25) goal (1.0, 0.25)\nglobal g\n";
  for (std::size_t i = 0; i < ctl.size(); ++i)
    s += "controller " + ctl[i] +
         "\n  moves E1\n  gain 8\n  x(E1) - x(R1) = 0\n  y(E1) - y(R1) = " +
         (i % 2 ? "0.3" : "0.2") + "\n";
  for (std::size_t i = 0; i < obs.size(); ++i)
    s += "observation " + obs[i] + ": x(R1) >= " + std::to_string(-0.5 + 0.3 * i) + "\n";
  return s + "formula G g & (" + formula + ")\n";
}

std::optional<spec::Spec> parse(const std::string& text) {
  Diagnostics d;
  return spec::parse_spec(std::make_shared<const SourceFile>("t.ltlc", text), d);
}

std::string chain(std::size_t n) {
  std::string f = "G c" + std::to_string(n - 1);
  for (std::size_t i = n - 1; i-- > 0;)
    f = "c" + std::to_string(i) + " W (o" + std::to_string(i) + " & X(" + f + "))";
  return f;
}

TEST(ChosenEdge, ChainIsLinearAndDeltaIsEager) {
  for (std::size_t n : {2u, 4u, 8u, 16u}) {
    std::vector<std::string> obs, ctl;
    for (std::size_t i = 0; i < n; ++i) ctl.push_back("c" + std::to_string(i));
    for (std::size_t i = 0; i + 1 < n; ++i) obs.push_back("o" + std::to_string(i));
    auto sp = parse(spec_text(obs, ctl, chain(n)));
    ASSERT_TRUE(sp);
    Diagnostics d;
    PipelineResult r = compile_task(*sp, {}, d);
    ASSERT_EQ(r.status, PipelineStatus::Ok) << n;
    const CompiledTask& t = *r.task;
    EXPECT_EQ(t.chosen_edge, n > 2) << "n = 2: the deterministic automaton has 3 states";
    EXPECT_EQ(t.input.num_states(), t.chosen_edge ? n : 3u);
    if (t.chosen_edge) {
      EXPECT_EQ(t.input.num_edges(), 2 * n - 1);
    }
    // The paper's eager automaton: in phase i, o_i moves on with no controller
    // required, otherwise c_i alone keeps the phase.
    const Signature& sig = t.nb.signature;
    if (!t.chosen_edge) continue;
    for (StateId s = 0; s + 1 < n; ++s) {
      ObservationBits oi = 0, none = 0;
      for (std::size_t k = 0; k < sig.observation_names.size(); ++k)
        if (sig.observation_names[k] == "o" + std::to_string(s)) oi = ObservationBits{1} << k;
      const StepResult stay = step(t.table, s, none, 0);
      const StepResult go = step(t.table, s, oi, 0);
      EXPECT_EQ(stay.next, s);
      EXPECT_EQ(go.next, s + 1);
      EXPECT_EQ(go.controllers, 0u);
      ASSERT_EQ(runtime::popcount(stay.controllers), 1u);
      EXPECT_EQ(sig.controller_names[runtime::lowest_bit(stay.controllers)],
                "c" + std::to_string(s));
    }
  }
}

// A lost chosen-edge game is decided on the deterministic automaton, within its budget.
TEST(ChosenEdge, LostGamesFallBackOrSayWhy) {
  std::string u = "G c5";
  for (int i = 4; i >= 0; --i)
    u = "c" + std::to_string(i) + " U (o" + std::to_string(i) + " & X(" + u + "))";
  std::vector<std::string> ctl, obs;
  for (int i = 0; i < 6; ++i) ctl.push_back("c" + std::to_string(i));
  for (int i = 0; i < 5; ++i) obs.push_back("o" + std::to_string(i));
  auto sp = parse(spec_text(obs, ctl, u));
  ASSERT_TRUE(sp);
  // The U chain without assumptions is lost (the environment never gives o_i); its weak
  // deterministic automaton is over the budget, which the deterministic translation
  // reports as "no deterministic automaton" (status NoDeterministic), so this is the
  // warning, not deterministic-budget-exceeded (which only the subset construction of a
  // safety task raises).
  PipelineOptions small;
  small.max_deterministic_states = 8;
  Diagnostics d;
  PipelineResult r = compile_task(*sp, small, d);
  EXPECT_EQ(r.status, PipelineStatus::Unrealizable);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].code, "chosen-edge-incomplete");
  // F G o0: the nondeterministic automaton loses, and there is no deterministic one.
  auto fg = parse(spec_text({"o0"}, {"c0"}, "F G o0"));
  ASSERT_TRUE(fg);
  Diagnostics d3;
  PipelineResult p = compile_task(*fg, {}, d3);
  EXPECT_EQ(p.status, PipelineStatus::Unrealizable);
  ASSERT_EQ(d3.size(), 1u);
  EXPECT_EQ(d3.items()[0].code, "chosen-edge-incomplete");
}

// The closed loop of Δ under the observation lasso u·v^ω: stepped until a configuration
// (state, applied vector, position in v) repeats at a cycle position, which closes the
// lasso of the letters (observations, controllers, g).
std::optional<ltl::Lasso> closed_loop(const CompiledTask& t, const std::vector<ObservationBits>& u,
                                      const std::vector<ObservationBits>& v) {
  const Signature& sig = t.nb.signature;
  ltl::Lasso w;
  w.aps = {"g"};
  for (const std::string& o : sig.observation_names) w.aps.push_back(o);
  for (const std::string& c : sig.controller_names) w.aps.push_back(c);
  auto letter = [&](ObservationBits o, ControllerBits c) {
    ltl::Valuation val(w.aps.size());
    val[0] = true;
    for (std::size_t k = 0; k < sig.observation_names.size(); ++k) val[1 + k] = o.test(k);
    for (std::size_t k = 0; k < sig.controller_names.size(); ++k)
      val[1 + sig.observation_names.size() + k] = c.test(k);
    return val;
  };
  const ObservationBits o0 = u.empty() ? v.front() : u.front();
  std::optional<StateId> s = choose_initial(t.nb, t.table, o0);
  if (!s) return std::nullopt;
  ControllerBits vec = 0;
  std::vector<ltl::Valuation> letters;
  std::map<std::tuple<StateId, ControllerBits, std::size_t>, std::size_t> seen;
  for (std::size_t k = 0;; ++k) {
    std::size_t pos = k < u.size() ? k : u.size() + (k - u.size()) % v.size();
    if (k >= u.size()) {
      auto [it, fresh] = seen.emplace(std::make_tuple(*s, vec, pos), k);
      if (!fresh) {
        w.prefix.assign(letters.begin(), letters.begin() + static_cast<long>(it->second));
        w.cycle.assign(letters.begin() + static_cast<long>(it->second), letters.end());
        return w;
      }
    }
    const ObservationBits o = pos < u.size() ? u[pos] : v[pos - u.size()];
    const StepResult r = step(t.table, *s, o, vec);
    if (r.status != StepStatus::Ok) return std::nullopt;
    letters.push_back(letter(o, r.controllers));
    vec = r.controllers;
    s = r.next;
  }
}

TEST(ChosenEdge, RandomTasksAgreeWithDeterministicAndEveryPlayIsAModel) {
  std::mt19937_64 rng(automata::testing::base_seed(17));
  const std::vector<std::string> obs = {"p0", "p1"}, ctl = {"p2", "p3"};
  int nondeterministic = 0, realizable = 0, lassos = 0;
  for (int iter = 0; iter < 300; ++iter) {
    const ltl::Formula f = automata::testing::random_formula(rng, 7, 4);
    auto sp = parse(spec_text(obs, ctl, ltl::to_string(f)));
    ASSERT_TRUE(sp) << ltl::to_string(f);
    Diagnostics d1, d2;
    PipelineResult chosen = compile_task(*sp, {}, d1);
    PipelineOptions deterministic;
    deterministic.chosen_edge = false;
    PipelineResult det = compile_task(*sp, deterministic, d2);
    if (d1.has_errors() || d2.has_errors()) continue;
    ASSERT_EQ(chosen.status, det.status) << ltl::to_string(sp->task);
    if (!chosen.task || !chosen.task->chosen_edge) continue;
    ++nondeterministic;
    if (chosen.status != PipelineStatus::Ok) continue;
    ++realizable;
    std::uniform_int_distribution<int> len(0, 3), bits(0, 3);
    for (int k = 0; k < 20; ++k) {
      std::vector<ObservationBits> u(len(rng)), v(1 + len(rng) % 3);
      for (auto& o : u) o = static_cast<ObservationBits>(bits(rng));
      for (auto& o : v) o = static_cast<ObservationBits>(bits(rng));
      const auto w = closed_loop(*chosen.task, u, v);
      if (!w) continue;
      ++lassos;
      ASSERT_TRUE(ltl::holds(sp->task, *w))
          << ltl::to_string(sp->task) << " on " << ltl::to_string(*w);
    }
  }
  // The sample must exercise the chosen-edge path.
  EXPECT_GT(nondeterministic, 10);
  EXPECT_GT(realizable, 5);
  EXPECT_GT(lassos, 100);
}

}  // namespace
}  // namespace ltlc::synthesis
