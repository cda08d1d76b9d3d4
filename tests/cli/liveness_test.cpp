// Liveness tasks end to end (the real binary, real files): the default compile
// guarantees the task, the simulated run actually serves / visits, `ltlc check`
// of the run is "presumably satisfied" and `ltlc run --strict` exits 0; the
// assumption specs need their assumptions; `ltlc run` gives the same artifacts
// as the three separate commands in each mode; the default policy does not
// chatter on a patrol.  The oracles are the trace's own columns (a response is
// a serve=1 row after a req=1 row, a visit a row with the region's column 1)
// and the compile results of the same specs with the assumptions removed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/command.h"
#include "tests/support/files.h"

namespace {

namespace fs = std::filesystem;

using Result = ltlc::test::CommandResult;

Result ltlc(const std::string& args) {
  return ltlc::test::run_command(LTLC_BINARY, args, "ltlc-liveness-test");
}

std::string slurp(const fs::path& p) { return ltlc::test::read_file(p); }

fs::path fresh_dir(const std::string& name) {
  return ltlc::test::fresh_dir("ltlc-liveness-test", name);
}

std::string spec(const std::string& stem) {
  return std::string(LTLC_SOURCE_DIR) + "/specs/" + stem + ".ltlc";
}

// The trace as a header and rows of fields.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv read_csv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    return f;
  };
  if (std::getline(in, line)) c.header = split(line);
  while (std::getline(in, line))
    if (!line.empty()) c.rows.push_back(split(line));
  return c;
}

// Rising edges of a 0/1 column.
int rises(const Csv& c, const std::string& name) {
  const std::size_t k = c.col(name);
  int n = 0;
  std::string prev = "0";
  for (const auto& r : c.rows) {
    if (r[k] == "1" && prev == "0") ++n;
    prev = r[k];
  }
  return n;
}

double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([-0-9.e+]+)"))) return -1;
  return std::stod(m[1]);
}

// The LTL verdict line of a check report ("ltl  presumably satisfied ...").
bool ltl_presumably_satisfied(const std::string& out) {
  return std::regex_search(out, std::regex("\\bltl +(presumably[- ]satisfied|satisfied)"));
}

class LivenessRun : public ::testing::TestWithParam<const char*> {};

TEST_P(LivenessRun, StrictRunPassesAndTheTraceMeetsTheTask) {
  const std::string stem = GetParam();
  fs::path d = fresh_dir("run-" + stem);
  Result r = ltlc("run -q --strict " + spec(stem) + " -o " + d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(ltl_presumably_satisfied(r.out)) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("delta_conformance +satisfied"))) << r.out;
  // The check stage alone gives the same verdict on the written trace.
  Result c = ltlc("check --strict --spec " + spec(stem) + " " + (d / "trace.csv").string());
  EXPECT_EQ(c.status, 0) << c.out;
  EXPECT_TRUE(ltl_presumably_satisfied(c.out)) << c.out;
  const Csv t = read_csv(d / "trace.csv");
  ASSERT_FALSE(t.rows.empty());
  if (stem == "response") {
    // Every request is followed by a serve.
    const std::size_t req = t.col("req"), serve = t.col("serve");
    bool pending = false;
    int requests = 0;
    for (const auto& row : t.rows) {
      if (row[req] == "1" && !pending) pending = true, ++requests;
      if (row[serve] == "1") pending = false;
    }
    EXPECT_GT(requests, 0);
    EXPECT_FALSE(pending) << "a request is never served";
    EXPECT_GT(rises(t, "serve"), 0);
  } else if (stem == "patrol2") {
    EXPECT_GE(rises(t, "left"), 1);
    EXPECT_GE(rises(t, "right"), 1);
    EXPECT_EQ(t.rows.back()[t.col("left")], "1");
    EXPECT_EQ(t.rows.back()[t.col("right")], "1");
  } else if (stem == "patrol3") {
    for (const char* a : {"at_a", "at_b", "at_c"}) EXPECT_EQ(t.rows.back()[t.col(a)], "1") << a;
  } else if (stem == "sequence") {
    // at_a, then at_b, then at_c, in that order.
    std::size_t i = 0;
    const char* order[] = {"at_a", "at_b", "at_c"};
    for (const auto& row : t.rows)
      if (i < 3 && row[t.col(order[i])] == "1") ++i;
    EXPECT_EQ(i, 3u) << "the sequence a, b, c is not visited in order";
  } else if (stem == "door") {
    const std::size_t d1 = t.col("d1"), d2 = t.col("d2");
    for (const auto& row : t.rows) EXPECT_FALSE(row[d1] == "1" && row[d2] == "1");
    EXPECT_EQ(t.rows.back()[t.col("p1")], "1");
    EXPECT_EQ(t.rows.back()[t.col("p2")], "1");
  }
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(Specs, LivenessRun,
                         ::testing::Values("loizou2004", "response", "patrol2", "patrol3",
                                           "sequence", "door"));

// The specs with assumptions are realizable with them and must be refined
// without them (the same spec with its `assume` lines removed).
TEST(Assumptions, ShippedSpecsNeedThem) {
  for (const char* stem : {"door", "patrol2", "patrol3", "sequence"}) {
    fs::path d = fresh_dir(std::string("assume-") + stem);
    fs::create_directories(d);
    std::ifstream in(spec(stem));
    std::ofstream out(d / "without.ltlc");
    std::string line;
    int dropped = 0;
    while (std::getline(in, line)) {
      if (line.rfind("assume", 0) == 0) {
        ++dropped;
        continue;
      }
      out << line << "\n";
    }
    out.close();
    ASSERT_GT(dropped, 0) << stem;
    Result with = ltlc("compile " + spec(stem) + " -o " + (d / "with").string());
    EXPECT_EQ(with.status, 0) << stem << "\n" << with.out;
    Result without =
        ltlc("compile " + (d / "without.ltlc").string() + " -o " + (d / "without").string());
    EXPECT_EQ(without.status, 1) << stem << "\n" << without.out;
    EXPECT_NE(without.out.find("must be refined"), std::string::npos) << without.out;
    EXPECT_NE(without.out.find("the environment plays"), std::string::npos) << without.out;
    fs::remove_all(d);
  }
}

// Paper mode on a liveness task says that Δ can run without acceptance.
TEST(PaperMode, WarnsOnANonAcceptingCycle) {
  fs::path d = fresh_dir("paper-response");
  Result r = ltlc("compile --mode paper " + spec("response") + " -o " + d.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("delta-non-accepting-cycle"), std::string::npos) << r.out;
  Result g = ltlc("compile " + spec("response") + " -o " + d.string());
  EXPECT_EQ(g.out.find("delta-non-accepting-cycle"), std::string::npos) << g.out;
  fs::remove_all(d);
}

// `ltlc run` passes the mode, the policy and the lookahead to every stage: its
// artifacts equal those of compile, simulate and check run separately.
TEST(RunCommand, SameArtifactsAsTheSeparateStagesInEachMode) {
  struct Case {
    const char* stem;
    const char* options;
  };
  for (const Case& k : {Case{"loizou2004", "--mode paper"}, Case{"loizou2004", "--mode game"},
                        Case{"response", "--mode game"}, Case{"response", "--mode paper"},
                        Case{"patrol2", "--mode game --policy fewest-first --no-lookahead"}}) {
    SCOPED_TRACE(std::string(k.stem) + " " + k.options);
    fs::path a = fresh_dir("stages-run"), b = fresh_dir("stages-sep");
    Result r = ltlc("run -q " + spec(k.stem) + " " + k.options + " -o " + a.string());
    ASSERT_EQ(r.status, 0) << r.out;
    std::string compile_options = k.options;
    compile_options = std::regex_replace(compile_options, std::regex(" ?--no-lookahead"), "");
    ASSERT_EQ(ltlc("compile " + spec(k.stem) + " " + compile_options + " -o " + b.string()).status,
              0);
    ASSERT_EQ(ltlc("simulate -q " + spec(k.stem) + " " + k.options + " -o " + b.string()).status,
              0);
    Result c = ltlc("check --spec " + spec(k.stem) + " " + k.options + " " +
                    (b / "trace.csv").string() + " --junit " + (b / "junit.xml").string());
    EXPECT_EQ(c.status, 0) << c.out;
    for (const char* f : {"automaton.hoa", "nonblocking.hoa", "delta.json", "delta.md", "trace.csv",
                          "summary.json"})
      EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
    // A check with the other mode's Δ would report delta_conformance; the
    // run's own check must not.
    EXPECT_EQ(slurp(a / "junit.xml").find("<failure"), std::string::npos);
    EXPECT_EQ(slurp(b / "junit.xml").find("<failure"), std::string::npos);
    fs::remove_all(a);
    fs::remove_all(b);
  }
}

// No chattering: on the two-region patrol the default Δ switches about once
// per region visit, not at every sample; the fewest-first policy of a
// strategy that chooses afresh every sample is the comparison.
TEST(NoChattering, PatrolSwitchesPerVisitNotPerSample) {
  fs::path a = fresh_dir("patrol-auto"), b = fresh_dir("patrol-dwell");
  ASSERT_EQ(ltlc("simulate -q " + spec("patrol2") + " -o " + a.string()).status, 0);
  const std::string sa = slurp(a / "summary.json");
  const double rate = json_number(sa, "switches_per_second");
  ASSERT_GE(rate, 0) << sa;
  const Csv t = read_csv(a / "trace.csv");
  const int visits = rises(t, "left") + rises(t, "right");
  const double duration = std::stod(t.rows.back()[t.col("t")]);
  const double switches = rate * duration;
  EXPECT_LE(switches, 2.0 * visits + 2) << "switches " << switches << ", visits " << visits;
  EXPECT_LT(switches, 0.01 * static_cast<double>(t.rows.size()));
  // A minimum dwell never adds switches.
  ASSERT_EQ(ltlc("simulate -q " + spec("patrol2") + " --set min_dwell=1 -o " + b.string()).status,
            0);
  EXPECT_LE(json_number(slurp(b / "summary.json"), "switches_per_second"), rate + 1e-12);
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
