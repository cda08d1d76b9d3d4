// `ltlc check` end to end: exit codes, reports, JUnit file (runs the binary).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

struct CliRun {
  int status = -1;
  std::string out;
};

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
    dir_ = std::filesystem::path(::testing::TempDir()) / "verify_cli";
    std::filesystem::create_directories(dir_);
    write("ok.csv", "t,a,b\n0,1,0\n1,1,1\n");
    write("bad.csv", "t,a,b\n0,1,0\n1,0,1\n");
    write("broken.csv", "t,a,b\n0,1,0\n1,7,1\n");
    write("w.word", "a;cycle{a & b}");
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  std::string p(const std::string& name) { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(CheckCli, ExitCodes) {
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'G a'").status, 0);
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'G a' --strict").status, 3);
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'a U b'  --strict").status, 0);
  CliRun bad = run_check(p("bad.csv") + " -f 'G a'");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("violated at step 1 (t=1): expected a=1, got a=0"), std::string::npos) << bad.out;
  CliRun broken = run_check(p("broken.csv") + " -f 'G a'");
  EXPECT_EQ(broken.status, 2);
  EXPECT_NE(broken.out.find("broken.csv:3:3: error: column 'a' must be 0, 1, true or false"),
            std::string::npos)
      << broken.out;
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'G (a'").status, 2);
  EXPECT_EQ(run_check(p("ok.csv") + " -f 'G c'").status, 2);  // no column c
  EXPECT_EQ(run_check(p("ok.csv")).status, 2);                  // nothing to check
  EXPECT_EQ(run_check(p("w.word") + " -f 'F G b'").status, 0);   // exact lasso verdict
  EXPECT_EQ(run_check(p("w.word") + " -f 'G F !b'").status, 1);
  EXPECT_EQ(run_check(p("ok.csv") + " " + p("bad.csv") + " -f 'G a'").status, 1);
}

TEST_F(CheckCli, JunitAndJson) {
  CliRun r = run_check(p("ok.csv") + " " + p("bad.csv") + " -f 'G a' --json --junit " + p("report.xml"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("\"verdict\": \"violated\""), std::string::npos) << r.out;
  std::ifstream in(dir_ / "report.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  EXPECT_NE(xml.find("<testsuites name=\"ltlc check\" tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"1\""),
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
