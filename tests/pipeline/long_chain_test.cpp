// Phase chains longer than 32 and than 64 phases (docs/benchmarks.md, "Phase chains"): 40
// controllers and 39 observations, more than the 32 bits Δ's vectors once had, and 96 and 128
// phases, more than one 64-bit word (runtime::WideBits).  The closed loop must
// walk through every phase in order, which is read from the trace's own controller and
// observation columns (not from Δ's state names), and `ltlc check --spec` must pass it.
#include <gtest/gtest.h>

#include <sstream>

#include "pipeline/check.h"
#include "pipeline/closed_loop.h"
#include "pipeline/compile.h"
#include "pipeline/run_output.h"
#include "pipeline/source.h"

namespace ltlc::pipeline {
namespace {

// The spec bench/chain_spec.py N writes (one escorted robot R1, its escort E1).
std::string chain_spec(int n) {
  std::ostringstream s;
  s << "task chain" << n << "\n"
    << "workspace center (0, 0) radius 1.5\n"
    << "robot R1 radius 0.05 start (-1.0, 0) goal (1.0, 0)\n"
    << "robot E1 radius 0.05 start (-1.0, 0.25) goal (1.0, 0.25)\n"
    << "global g\n";
  for (int i = 0; i < n; ++i)
    s << "controller c" << i << "\n  moves E1\n  gain 8\n  x(E1) - x(R1) = 0\n"
      << "  y(E1) - y(R1) = " << (i % 2 == 0 ? "0.2" : "0.3") << "\n";
  for (int i = 0; i + 1 < n; ++i)
    s << "observation o" << i << ": x(R1) >= " << -0.8 + 1.6 * (i + 1) / n << "\n";
  s << "simulation\n  sampling_period 0.01\n  horizon 30\n  goal_tolerance 0.01\n";
  std::string f = "G c" + std::to_string(n - 1);
  for (int i = n - 2; i >= 0; --i)
    f = "c" + std::to_string(i) + " W (o" + std::to_string(i) + " & X(" + f + "))";
  s << "formula G g & (" + f + ")\n";
  return s.str();
}

std::vector<std::string> split(const std::string& row) {
  std::vector<std::string> out;
  std::istringstream in(row);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

void walk_chain(const int n) {
  Diagnostics d;
  const std::string name = "chain" + std::to_string(n);
  auto s = load_spec_text(name + ".ltlc", chain_spec(n), d);
  ASSERT_TRUE(s) << render_text(d);
  Compiled c = compile(*s, {}, d);
  ASSERT_TRUE(c.task && c.realizable) << render_text(d);
  // O(n): one state per phase.
  EXPECT_EQ(c.synthesis->input.num_states(), static_cast<std::size_t>(n));
  const ClosedLoopRun run = simulate(*c.task, RunOptions{});
  const std::string csv = trace_csv(*c.task, run);

  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = split(line);
  auto column = [&](const std::string& col) {
    for (std::size_t k = 0; k < head.size(); ++k)
      if (head[k] == col) return k;
    ADD_FAILURE() << "no column " << col;
    return std::size_t{0};
  };
  std::vector<std::size_t> ctl(n), obs(n - 1);
  for (int i = 0; i < n; ++i) ctl[i] = column("c" + std::to_string(i));
  for (int i = 0; i + 1 < n; ++i) obs[i] = column("o" + std::to_string(i));
  // The phase of a sample is its one active c_i; it may only stay or advance by one, and
  // only once o_i has been observed (at that sample or before: Δ reads the sample's
  // observations and picks its vector).
  int phase = 0, rows = 0;
  bool seen_obs = false;
  while (std::getline(in, line)) {
    const std::vector<std::string> row = split(line);
    ASSERT_EQ(row.size(), head.size());
    int active = -1, count = 0;
    for (int i = 0; i < n; ++i)
      if (row[ctl[i]] == "1") active = i, ++count;
    ASSERT_EQ(count, 1) << "sample " << rows;
    if (phase + 1 < n && row[obs[phase]] == "1") seen_obs = true;
    if (active != phase) {
      ASSERT_EQ(active, phase + 1) << "sample " << rows << ": phase " << phase << " -> " << active;
      EXPECT_TRUE(seen_obs) << "left phase " << phase << " before o" << phase;
      phase = active;
      seen_obs = false;
    }
    ++rows;
  }
  EXPECT_EQ(phase, n - 1);
  EXPECT_GT(rows, 100);

  CheckOptions o;
  o.traces = {{name + ".csv", csv}};
  const CheckReport rep = check(o, &*s, &*c.task);
  EXPECT_EQ(rep.exit_status, 0) << rep.text;
  EXPECT_NE(rep.text.find("delta_conformance     satisfied"), std::string::npos) << rep.text;
  EXPECT_NE(rep.text.find("0 presumably violated, 0 violated, 0 inconclusive, 0 errors"),
            std::string::npos)
      << rep.text;
}

TEST(LongChain, FortyPhasesAreVisitedInOrderAndTheTracePassesCheck) { walk_chain(40); }

TEST(LongChain, NinetySixPhasesAreVisitedInOrderAndTheTracePassesCheck) { walk_chain(96); }

TEST(LongChain, HundredTwentyEightPhasesAreVisitedInOrderAndTheTracePassesCheck) {
  walk_chain(128);
}

// One controller more than Δ's vectors hold: `synthesis-limit`, located at the formula, from
// the count of its propositions before any translation (the message says so; the task's
// automaton would have been built first otherwise, and its message names no formula).
TEST(LongChain, MoreControllersThanTheVectorWidthFailBeforeTranslation) {
  const int n = static_cast<int>(runtime::kMaxBits) + 1;
  std::string text = chain_spec(2);
  const std::size_t at = text.find("simulation\n");
  std::string extra, any;
  for (int i = 2; i < n; ++i)
    extra += "controller c" + std::to_string(i) + "\n  moves E1\n  gain 8\n  x(E1) - x(R1) = 0\n" +
             "  y(E1) - y(R1) = 0.2\n";
  for (int i = 0; i < n; ++i) any += (i ? " | c" : "c") + std::to_string(i);
  text.insert(at, extra);
  text = text.substr(0, text.find("formula ")) + "formula G g & G(" + any + ")\n";
  Diagnostics d;
  auto s = load_spec_text("wide.ltlc", text, d);
  ASSERT_TRUE(s) << render_text(d);
  Compiled c = compile(*s, {}, d);
  EXPECT_FALSE(c.task);
  const std::string out = render_text(d);
  EXPECT_NE(out.find("[synthesis-limit]"), std::string::npos) << out;
  EXPECT_NE(out.find("this task has " + std::to_string(n)), std::string::npos) << out;
  EXPECT_NE(out.find("the width of Δ's vectors"), std::string::npos) << out;
  ASSERT_EQ(d.error_count(), 1u) << out;
  for (const Diagnostic& e : d.items()) {
    if (e.code != "synthesis-limit") continue;
    EXPECT_TRUE(e.range.valid());
    EXPECT_EQ(e.range.begin, s->formula_range.begin) << out;
  }
}

}  // namespace
}  // namespace ltlc::pipeline
