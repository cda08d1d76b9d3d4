// `ltlc check --spec` on a chosen-edge task (docs/synthesis.md, "Chosen-edge synthesis"):
// the closed loop of specs/escort_chain.ltlc walks through its four phases in order and
// passes every check; a trace that stays in a phase after its observation (a run the
// language-exact automaton allows, but not the successor Δ recorded) is reported.
#include <gtest/gtest.h>

#include <sstream>

#include "pipeline/check.h"
#include "pipeline/closed_loop.h"
#include "pipeline/compile.h"
#include "pipeline/run_output.h"
#include "pipeline/source.h"

namespace ltlc::pipeline {
namespace {

TEST(ChosenEdgeCheck, EscortChainWalksThePhasesAndCheckFollowsTheRecordedSuccessor) {
  Diagnostics d;
  auto s = load_spec(std::string(LTLC_SOURCE_DIR) + "/specs/escort_chain.ltlc", d);
  ASSERT_TRUE(s) << render_text(d);
  Compiled c = compile(*s, {}, d);
  ASSERT_TRUE(c.task && c.realizable) << render_text(d);
  ASSERT_TRUE(c.synthesis->chosen_edge);
  EXPECT_EQ(c.synthesis->input.num_states(), 4u);
  const ClosedLoopRun run = simulate(*c.task, RunOptions{});
  const std::string csv = trace_csv(*c.task, run);
  // The state column, in order of first appearance: A, B, C, D, each once.
  std::istringstream in(csv);
  std::string line, states;
  std::getline(in, line);
  ASSERT_EQ(line.rfind("t,x_R1,y_R1,x_E1,y_E1,state,", 0), 0u) << line;
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  auto field = [](const std::string& row, std::size_t k) {
    std::size_t b = 0;
    for (std::size_t i = 0; i < k; ++i) b = row.find(',', b) + 1;
    return row.substr(b, row.find(',', b) - b);
  };
  const std::size_t state_col = 5;  // t, x_R1, y_R1, x_E1, y_E1, state
  for (const std::string& r : rows) {
    const std::string st = field(r, state_col);
    if (states.empty() || states.back() != st[0]) states += st;
  }
  EXPECT_EQ(states, "ABCD");

  CheckOptions o;
  o.traces = {{"escort_chain.csv", csv}};
  const CheckReport ok = check(o, &*s, &*c.task);
  EXPECT_EQ(ok.exit_status, 0) << ok.text;
  EXPECT_NE(ok.text.find("delta_conformance     satisfied"), std::string::npos) << ok.text;

  // Stay in A one sample after Δ moved to B.
  std::string tampered = csv.substr(0, csv.find('\n') + 1);
  bool changed = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::string r = rows[i];
    if (!changed && i > 0 && field(rows[i - 1], state_col) == "A" && field(r, state_col) == "B") {
      std::size_t b = 0;
      for (std::size_t k = 0; k < state_col; ++k) b = r.find(',', b) + 1;
      r[b] = 'A';
      changed = true;
    }
    tampered += r + "\n";
  }
  ASSERT_TRUE(changed);
  o.traces = {{"tampered.csv", tampered}};
  const CheckReport bad = check(o, &*s, &*c.task);
  EXPECT_NE(bad.exit_status, 0);
  EXPECT_NE(bad.text.find("recorded state 'A', expected 'B'"), std::string::npos) << bad.text;
}

}  // namespace
}  // namespace ltlc::pipeline
