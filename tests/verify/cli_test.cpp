// `ltlc check` end to end: exit codes, reports, JUnit file (runs the binary).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

struct CliRun {
  int status = -1;
  std::string out;
};

// A directory of this process's own: ctest runs the tests of a fixture as parallel
// processes, and a shared directory let one test's SetUp rewrite the files another was
// reading.  Within one process the tests run one after another.
std::filesystem::path test_dir(const std::string& prefix) {
  return std::filesystem::path(::testing::TempDir()) / (prefix + "-" + std::to_string(::getpid()));
}

CliRun run_check(const std::string& args) {
  CliRun r;
  std::string cmd = std::string(LTLC_BINARY) + " check " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

class CheckCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(LTLC_BINARY)) GTEST_SKIP() << "ltlc not built";
    dir_ = test_dir("verify_cli");
    std::filesystem::create_directories(dir_);
    write("ok.csv", "t,a,b\n0,1,0\n1,1,1\n");
    write("bad.csv", "t,a,b\n0,1,0\n1,0,1\n");
    write("broken.csv", "t,a,b\n0,1,0\n1,7,1\n");
    write("w.word", "a;cycle{a & b}");
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::string p(const std::string& name) { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(CheckCli, ExitCodes) {
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'G a'").status, 0);
  // G a on a finite trace: presumably satisfied (RV-LTL), a pass even with
  // --strict; LTL3 leaves it inconclusive, which --strict fails.
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'G a' --strict").status, 0);
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'G a' --strict --semantics ltl3").status, 3);
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'a U b'  --strict").status, 0);
  // G F !b: !b is pending at the end (b holds last): presumably violated.
  CliRun pending = run_check(p("ok.csv") + " -f 'G F !b' --strict");
  EXPECT_EQ(pending.status, 3);
  EXPECT_NE(pending.out.find("presumably-violated"), std::string::npos) << pending.out;
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'G F !b'").status, 0);
  CliRun bad = run_check(p("bad.csv") + " -f 'G a'");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("violated at step 1 (t=1): expected a=1, got a=0"), std::string::npos)
      << bad.out;
  CliRun broken = run_check(p("broken.csv") + " -f 'G a'");
  EXPECT_EQ(broken.status, 2);
  EXPECT_NE(broken.out.find("broken.csv:3:3: error: column 'a' must be 0, 1, true or false"),
            std::string::npos)
      << broken.out;
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'G (a'").status, 2);
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'G c'").status, 2);    // no column c
  EXPECT_EQ(run_check(p("ok.csv")).status, 2);                  // nothing to check
  EXPECT_EQ(run_check(p("w.word") + " -f 'F G b'").status, 0);  // exact lasso verdict
  EXPECT_EQ(run_check(p("w.word") + " -f 'G F !b'").status, 1);
  EXPECT_EQ(run_check(p("ok.csv") + " " + p("bad.csv") + " -f 'G a'").status, 1);
}

TEST_F(CheckCli, JunitAndJson) {
  CliRun r = run_check(p("ok.csv") + " " + p("bad.csv") +
                       " -f 'G a' --semantics ltl3 --json --junit " + p("report.xml"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("\"verdict\": \"violated\""), std::string::npos) << r.out;
  std::ifstream in(dir_ / "report.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  EXPECT_NE(
      xml.find(
          "<testsuites name=\"ltlc check\" tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"1\""),
      std::string::npos)
      << xml;
  EXPECT_NE(xml.find("type=\"ltlc.violation\""), std::string::npos);
}

TEST_F(CheckCli, PhysicalOptionsFromColumns) {
  write("pos.csv", "t,x_a,y_a,x_b,y_b\n0,0,0,1,0\n1,0,0,0.05,0\n");
  CliRun r = run_check(p("pos.csv") + " -f 1 --radius 0.1");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("robots a and b collide at step 1"), std::string::npos) << r.out;
  EXPECT_EQ(run_check(p("pos.csv") + " -f 1 --radius 0.01").status, 0);
  EXPECT_EQ(run_check(p("pos.csv") + " -f 1 --goal c=0,0 --goal-eps 0.1").status, 2);  // no robot c
  EXPECT_EQ(run_check(p("pos.csv") + " -f 1 --goal a=0,0 --goal b=0,0 --goal-eps 0.1").status, 0);
}

}  // namespace

namespace {

// The closed loop of the paper's example: `ltlc simulate` output passes
// `ltlc check --spec`; copies mutated at a known step fail exactly there.
class SimulatedRun : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(LTLC_BINARY)) GTEST_SKIP() << "ltlc not built";
    dir_ = test_dir("verify_sim");
    spec_ = std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004.ltlc";
    static bool simulated = false;  // one simulation for the whole suite
    if (!simulated) {
      std::string cmd = std::string(LTLC_BINARY) + " simulate " + spec_ + " -o " + dir_.string() +
                        " >/dev/null 2>&1";
      ASSERT_EQ(std::system(cmd.c_str()), 0);
      simulated = true;
    }
    std::ifstream in(dir_ / "trace.csv");
    std::string line;
    while (std::getline(in, line)) lines_.push_back(line);
    ASSERT_GT(lines_.size(), 100u);
  }
  // Rewrites column `col` of data row `step` (0-based) and writes the copy.
  std::string mutate(std::size_t step, const std::string& col, const std::string& value) {
    std::vector<std::string> head = split(lines_[0]);
    std::size_t c = std::find(head.begin(), head.end(), col) - head.begin();
    std::vector<std::string> out = lines_;
    std::vector<std::string> row = split(out[step + 1]);
    row.at(c) = value;
    std::string joined;
    for (std::size_t i = 0; i < row.size(); ++i) joined += (i ? "," : "") + row[i];
    out[step + 1] = joined;
    std::string path = (dir_ / ("mut_" + col + "_" + std::to_string(step) + ".csv")).string();
    std::ofstream o(path);
    for (const auto& l : out) o << l << "\n";
    return path;
  }
  static std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> r;
    std::stringstream ss(s);
    std::string f;
    while (std::getline(ss, f, ',')) r.push_back(f);
    return r;
  }
  std::string field(std::size_t step, const std::string& col) {
    std::vector<std::string> head = split(lines_[0]);
    std::size_t c = std::find(head.begin(), head.end(), col) - head.begin();
    return split(lines_[step + 1]).at(c);
  }
  std::filesystem::path dir_;
  std::string spec_;
  std::vector<std::string> lines_;
};

TEST_F(SimulatedRun, PassesCheck) {
  CliRun r = run_check((dir_ / "trace.csv").string() + " --spec " + spec_ + " --json");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.find("\"verdict\": \"violated\""), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find("\"property\": \"delta_conformance\",\n          \"verdict\": \"satisfied\""),
      std::string::npos)
      << r.out;
}

TEST_F(SimulatedRun, MutationsFailAtTheMutatedStep) {
  const std::size_t k = 50;  // in the initial state, pf1 and pst4 on
  ASSERT_EQ(field(k, "pf1"), "1");
  CliRun flip = run_check(mutate(k, "pf1", "0") + " --spec " + spec_);
  EXPECT_EQ(flip.status, 1);
  EXPECT_NE(flip.out.find("violated at step 50"), std::string::npos) << flip.out;
  EXPECT_NE(flip.out.find("expected pf1=1, got pf1=0"), std::string::npos) << flip.out;
  // Teleport R2 onto R1.
  std::string path = mutate(k, "x_R2", field(k, "x_R1"));
  std::string copy = (dir_ / "teleport.csv").string();
  std::filesystem::rename(path, copy);
  lines_.clear();
  {
    std::ifstream in(copy);
    std::string line;
    while (std::getline(in, line)) lines_.push_back(line);
  }
  CliRun tp = run_check(mutate(k, "y_R2", field(k, "y_R1")) + " --spec " + spec_);
  EXPECT_EQ(tp.status, 1);
  EXPECT_NE(tp.out.find("robots R1 and R2 collide at step 50"), std::string::npos) << tp.out;
}

}  // namespace
