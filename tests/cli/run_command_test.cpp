// The `ltlc simulate` and `ltlc run` commands as a user runs them (the real
// binary, real files): exit codes, the artifact set, determinism across
// output folders, and no output on bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string out;
};

Result ltlc(const std::string& args) {
  static int calls = 0;
  fs::path log = fs::temp_directory_path() /
                 ("ltlc-run-test-" + std::to_string(::getpid()) + "-" + std::to_string(calls++) + ".log");
  std::string cmd = std::string(LTLC_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("ltlc-run-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  return d;
}

const std::string kPaper = std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004.ltlc";

TEST(RunCommand, PaperExampleEndToEndIsDeterministic) {
  fs::path a = fresh_dir("a"), b = fresh_dir("b");
  Result ra = ltlc("run -q " + kPaper + " -o " + a.string());
  ASSERT_EQ(ra.status, 0) << ra.out;
  Result rb = ltlc("run -q " + kPaper + " -o " + b.string());
  ASSERT_EQ(rb.status, 0) << rb.out;
  for (const char* f : {"automaton.hoa", "nonblocking.hoa", "automaton.dot", "delta.json",
                        "delta.md", "trace.csv", "summary.json", "figure.svg", "animation.html",
                        "junit.xml"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    if (std::string(f) != "junit.xml") {  // JUnit carries the trace path and timings
      EXPECT_EQ(slurp(a / f), slurp(b / f)) << f << " differs between output folders";
    }
  }
  std::string junit = slurp(a / "junit.xml");
  EXPECT_NE(junit.find("<testsuites"), std::string::npos);
  EXPECT_NE(junit.find("delta_conformance"), std::string::npos);
  EXPECT_EQ(junit.find("<failure"), std::string::npos) << junit;
  EXPECT_NE(ra.out.find("delta_conformance  satisfied"), std::string::npos) << ra.out;
}

TEST(RunCommand, SpecThatMustBeRefinedExitsOne) {
  fs::path d = fresh_dir("refine");
  Result r = ltlc("run -q " + std::string(LTLC_SOURCE_DIR) + "/specs/refine_needed.ltlc -o " + d.string());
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
  // mrnf.md §9: scaling (k1, k_lin, eps1) by c runs the same path about c times faster.
  Result r = ltlc("simulate -q " + kPaper + " -o " + b.string() +
                  " --set k1=4 --set gain.pf1=12 --set gain.pst4=12 --set gain.pf2=12 --set eps1=0.02");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(slurp(a / "trace.csv"), slurp(b / "trace.csv"));
  auto converge_time = [](const std::string& json) {
    auto at = json.find("\"time_to_converge\": ");
    return std::stod(json.substr(at + 20));
  };
  double ta = converge_time(slurp(a / "summary.json")), tb = converge_time(slurp(b / "summary.json"));
  EXPECT_LT(tb, 0.75 * ta) << ta << " vs " << tb;
}

TEST(SimulateCommand, MissingSpecIsAnError) {
  fs::path d = fresh_dir("missing");
  Result r = ltlc("simulate -q /nonexistent.ltlc -o " + d.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("io-error"), std::string::npos) << r.out;
}

}  // namespace
