// The `ltlc simulate` and `ltlc run` commands as a user runs them (the real
// binary, real files): exit codes, the artifact set, determinism across
// output folders, and no output on bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>
#include "tests/support/command.h"
#include "tests/support/files.h"

namespace {

namespace fs = std::filesystem;

using Result = ltlc::test::CommandResult;

Result ltlc(const std::string& args) {
  return ltlc::test::run_command(LTLC_BINARY, args, "ltlc-run-test");
}

std::string slurp(const fs::path& p) { return ltlc::test::read_file(p); }

fs::path fresh_dir(const std::string& name) { return ltlc::test::fresh_dir("ltlc-run-test", name); }

const std::string kPaper = std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004.ltlc";

TEST(RunCommand, PaperExampleEndToEndIsDeterministic) {
  fs::path a = fresh_dir("a"), b = fresh_dir("b");
  Result ra = ltlc("run -q " + kPaper + " -o " + a.string());
  ASSERT_EQ(ra.status, 0) << ra.out;
  Result rb = ltlc("run -q " + kPaper + " -o " + b.string());
  ASSERT_EQ(rb.status, 0) << rb.out;
  for (const char* f :
       {"automaton.hoa", "nonblocking.hoa", "automaton.dot", "delta.json", "delta.md", "trace.csv",
        "summary.json", "figure.svg", "animation.html", "junit.xml"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    if (std::string(f) != "junit.xml") {  // JUnit carries the trace path and timings
      EXPECT_EQ(slurp(a / f), slurp(b / f)) << f << " differs between output folders";
    }
  }
  std::string junit = slurp(a / "junit.xml");
  EXPECT_NE(junit.find("<testsuites"), std::string::npos);
  EXPECT_NE(junit.find("delta_conformance"), std::string::npos);
  EXPECT_EQ(junit.find("<failure"), std::string::npos) << junit;
  EXPECT_TRUE(std::regex_search(ra.out, std::regex("delta_conformance +satisfied"))) << ra.out;
  EXPECT_TRUE(std::regex_search(ra.out, std::regex("observer_conformance +satisfied"))) << ra.out;
}

TEST(RunCommand, SpecThatMustBeRefinedExitsOne) {
  fs::path d = fresh_dir("refine");
  Result r =
      ltlc("run -q " + std::string(LTLC_SOURCE_DIR) + "/specs/refine_needed.ltlc -o " + d.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_FALSE(fs::exists(d / "trace.csv"));  // no simulation of an unrealizable task
}

TEST(SimulateCommand, BadOverrideIsAnErrorAndWritesNothing) {
  fs::path d = fresh_dir("badset");
  Result r = ltlc("simulate -q " + kPaper + " -o " + d.string() + " --set k1=-3");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("bad-override"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d));
  r = ltlc("simulate -q " + kPaper + " -o " + d.string() + " --set nosuch=1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown parameter 'nosuch'"), std::string::npos) << r.out;
}

TEST(SimulateCommand, OverridesChangeTheRun) {
  fs::path a = fresh_dir("k1a"), b = fresh_dir("k1b");
  ASSERT_EQ(ltlc("simulate -q " + kPaper + " -o " + a.string()).status, 0);
  // docs/navigation.md §9: scaling (k1, k_lin, eps1) by c runs the same path about c times faster.
  Result r =
      ltlc("simulate -q " + kPaper + " -o " + b.string() +
           " --set k1=4 --set gain.pf1=12 --set gain.pst4=12 --set gain.pf2=12 --set eps1=0.02");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(slurp(a / "trace.csv"), slurp(b / "trace.csv"));
  auto converge_time = [](const std::string& json) {
    auto at = json.find("\"time_to_converge\": ");
    return std::stod(json.substr(at + 20));
  };
  double ta = converge_time(slurp(a / "summary.json")),
         tb = converge_time(slurp(b / "summary.json"));
  EXPECT_LT(tb, 0.75 * ta) << ta << " vs " << tb;
}

// observer_conformance: the observation columns of a trace against the
// spec's observers at the recorded positions.  The oracle is hand-derived
// here: pd14 holds iff x_R1 - x_R4 >= 0.3 (specs/loizou2004.ltlc).
TEST(CheckCommand, ObserverConformance) {
  fs::path d = fresh_dir("observers");
  ASSERT_EQ(ltlc("simulate -q " + kPaper + " -o " + d.string()).status, 0);
  Result ok = ltlc("check --spec " + kPaper + " -- " + (d / "trace.csv").string());
  EXPECT_TRUE(std::regex_search(ok.out, std::regex("observer_conformance +satisfied"))) << ok.out;
  // Rewrite rows: pd14 flipped at one row far from the threshold, and the
  // coordinates of another row moved so that pd14 should hold.
  std::istringstream in(slurp(d / "trace.csv"));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(rows[0].begin(), rows[0].end(), name) -
                                    rows[0].begin());
  };
  const std::size_t pd14 = col("pd14"), x1 = col("x_R1"), x4 = col("x_R4");
  auto write = [&](const fs::path& p) {
    std::ofstream out(p);
    for (const auto& r : rows) {
      for (std::size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << r[i];
      out << "\n";
    }
  };
  ASSERT_EQ(rows[11][pd14], "0");  // t = 0.1: x1 - x4 is about -0.2
  rows[11][pd14] = "1";
  write(d / "flipped.csv");
  Result flipped = ltlc("check --spec " + kPaper + " -- " + (d / "flipped.csv").string());
  EXPECT_EQ(flipped.status, 1);
  EXPECT_TRUE(std::regex_search(flipped.out,
                                std::regex("observer_conformance +violated +violated at step 10")))
      << flipped.out;
  EXPECT_NE(flipped.out.find("expected pd14=0, got pd14=1"), std::string::npos) << flipped.out;
  // Exactly at the threshold the rounded trace cannot decide: not a violation.
  rows[11][pd14] = "0";
  rows[11][x1] = "0.5";
  rows[11][x4] = "0.2";
  write(d / "edge.csv");
  Result edge = ltlc("check --spec " + kPaper + " --no-physical -- " + (d / "edge.csv").string());
  EXPECT_TRUE(std::regex_search(edge.out, std::regex("observer_conformance +satisfied")))
      << edge.out;
  EXPECT_NE(edge.out.find("1 sample values not decidable"), std::string::npos) << edge.out;
  // Beyond the margin it can.
  rows[11][x1] = "0.6";
  write(d / "moved.csv");
  Result moved = ltlc("check --spec " + kPaper + " --no-physical -- " + (d / "moved.csv").string());
  EXPECT_NE(moved.out.find("expected pd14=1, got pd14=0"), std::string::npos) << moved.out;
  // Observers that read virtual timers use the trace's timer_<controller>
  // columns (specs/timer3.ltlc: held = timer(line) >= 2 & ...).
  const std::string timer3 = std::string(LTLC_SOURCE_DIR) + "/specs/timer3.ltlc";
  fs::path t3 = fresh_dir("observers-timer");
  ASSERT_EQ(ltlc("simulate -q " + timer3 + " -o " + t3.string()).status, 0);
  Result timed = ltlc("check --spec " + timer3 + " -- " + (t3 / "trace.csv").string());
  EXPECT_TRUE(std::regex_search(timed.out, std::regex("observer_conformance +satisfied")))
      << timed.out;
  // Only the sample where the timer reaches its threshold is undecided.
  EXPECT_TRUE(std::regex_search(timed.out, std::regex("; [0-3] sample values not decidable")))
      << timed.out;
  // --no-observers drops the property.
  Result off =
      ltlc("check --spec " + kPaper + " --no-observers -- " + (d / "flipped.csv").string());
  EXPECT_EQ(off.out.find("observer_conformance"), std::string::npos) << off.out;
}

TEST(SimulateCommand, MissingSpecIsAnError) {
  fs::path d = fresh_dir("missing");
  Result r = ltlc("simulate -q /nonexistent.ltlc -o " + d.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("io-error"), std::string::npos) << r.out;
}

}  // namespace
