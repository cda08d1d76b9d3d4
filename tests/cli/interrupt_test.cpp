// Failure behaviour of the real binary (docs/reliability.md): the time limit,
// SIGINT, and runs killed midway.  After any stop, every output file is
// either the old version or a complete new one, and a caught signal leaves
// no temporary files behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>
#include "tests/support/files.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() /
               ("ltlc-interrupt-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) { return ltlc::test::read_file(p); }

struct Child {
  pid_t pid = -1;
  fs::path log;
};

// Starts ltlc with `args`, stdout and stderr into `log`.
Child spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> full{LTLC_BINARY};
  full.insert(full.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : full) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  Child c;
  c.log = log;
  if (posix_spawn(&c.pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) c.pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return c;
}

// Whether process `pid` catches signal `sig` (Linux: the SigCgt mask of /proc/PID/status).
// A signal sent before ltlc installs its handlers would kill it with the default action,
// which a loaded machine makes likely within a fixed delay.
bool catches(pid_t pid, int sig) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return (mask >> (sig - 1)) & 1u;
    }
  }
  return false;
}

// Waits (up to 60 s) until `pid` catches `sig`.
bool wait_until_catching(pid_t pid, int sig) {
  for (int k = 0; k < 6000; ++k) {
    if (catches(pid, sig)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Exit status, or 128 + signal for a killed child (as shells report it).
int wait_for(const Child& c) {
  int st = 0;
  if (::waitpid(c.pid, &st, 0) < 0) return -1;
  if (WIFEXITED(st)) return WEXITSTATUS(st);
  if (WIFSIGNALED(st)) return 128 + WTERMSIG(st);
  return -1;
}

std::vector<std::string> hidden_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().front() == '.') out.push_back(e.path().filename().string());
  return out;
}

// A formula whose tableau takes many seconds (kr-n with n = 6).
// A formula whose automaton is inherently large, so no faster translation can finish it
// within the test's limit: F p1 & ... & F p14 has 2^14 states and 3^14 edges (the
// budgets are lifted by the caller), more than ten seconds of work.
std::string slow_formula() {
  std::string f;
  for (int i = 1; i <= 14; ++i) f += (i > 1 ? " & F p" : "F p") + std::to_string(i);
  return f;
}

TEST(Timeout, StopsWithDiagnosticExitTwoAndNoOutput) {
  fs::path d = fresh_dir("timeout");
  for (bool after_subcommand : {false, true}) {
    std::vector<std::string> args{"translate",    "-f",        slow_formula(),
                                  "--max-states", "100000000", "--max-edges",
                                  "1000000000",   "-o",        (d / "x.hoa").string()};
    if (after_subcommand) {
      args.insert(args.begin() + 1, {"--timeout", "0.5"});
    } else {
      args.insert(args.begin(), {"--timeout", "0.5"});
    }
    auto t0 = std::chrono::steady_clock::now();
    Child c = spawn(args, d.parent_path() / (d.filename().string() + ".log"));
    ASSERT_GT(c.pid, 0);
    int rc = wait_for(c);
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::string log = slurp(c.log);
    EXPECT_EQ(rc, 2) << log;
    EXPECT_NE(log.find("[timeout]"), std::string::npos) << log;
    EXPECT_LT(s, 30.0);  // stopped, not finished
    EXPECT_TRUE(fs::is_empty(d)) << "files left in " << d;
  }
  // A generous limit changes nothing.
  Child ok =
      spawn({"--timeout", "60", "translate", "-f", "G(a -> F b)", "-o", (d / "y.hoa").string()},
            d.parent_path() / (d.filename().string() + "-ok.log"));
  EXPECT_EQ(wait_for(ok), 0) << slurp(ok.log);
  EXPECT_NE(slurp(d / "y.hoa").find("--END--"), std::string::npos);
}

TEST(Interrupt, SigintStopsCleanly) {
  fs::path d = fresh_dir("sigint");
  Child c = spawn({"translate", "-f", slow_formula(), "--max-states", "100000000", "--max-edges",
                   "1000000000", "-o", (d / "x.hoa").string()},
                  d.parent_path() / (d.filename().string() + ".log"));
  ASSERT_GT(c.pid, 0);
  ASSERT_TRUE(wait_until_catching(c.pid, SIGINT));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // into the translation
  ::kill(c.pid, SIGINT);
  int rc = wait_for(c);
  std::string log = slurp(c.log);
  EXPECT_EQ(rc, 130) << log;
  EXPECT_NE(log.find("[interrupted]"), std::string::npos) << log;
  EXPECT_TRUE(fs::is_empty(d));
}

// Deterministic version: the fault-injection hook holds the complete
// temporary file before its rename; the signal arrives exactly then.
TEST(Interrupt, SignalWhileAnOutputIsPendingKeepsTheOldFile) {
  for (int sig : {SIGINT, SIGTERM, SIGKILL}) {
    fs::path d = fresh_dir("pending-" + std::to_string(sig));
    std::ofstream(d / "x.hoa") << "OLD\n";
    ::setenv("LTLC_FAULT_PAUSE_BEFORE_RENAME_MS", "20000", 1);
    Child c = spawn({"translate", "-f", "G(a -> F b)", "-o", (d / "x.hoa").string()},
                    d.string() + ".log");
    ::unsetenv("LTLC_FAULT_PAUSE_BEFORE_RENAME_MS");
    ASSERT_GT(c.pid, 0);
    bool pending = false;
    for (int i = 0; i < 2000 && !pending; ++i) {
      pending = !hidden_files(d).empty();
      if (!pending) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(pending) << "the temporary output never appeared";
    ::kill(c.pid, sig);
    int rc = wait_for(c);
    EXPECT_EQ(rc, 128 + sig) << slurp(c.log);
    EXPECT_EQ(slurp(d / "x.hoa"), "OLD\n");
    if (sig == SIGKILL) {
      EXPECT_EQ(hidden_files(d).size(), 1u);  // uncatchable: the temporary stays, hidden
    } else {
      EXPECT_EQ(hidden_files(d), std::vector<std::string>{}) << "temporaries left behind";
    }
  }
}

// `ltlc run` writes ten files in three stages.  Stopped at many points of
// its run, by a caught (SIGINT, SIGTERM) or uncatchable (SIGKILL) signal,
// each file is the old version or the complete new one.
TEST(Interrupt, RunKilledMidwayLeavesOldOrNewFilesOnly) {
  const std::string spec = std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004.ltlc";
  const std::vector<std::string> files{
      "automaton.hoa", "nonblocking.hoa", "automaton.dot", "delta.json",     "delta.md",
      "trace.csv",     "summary.json",    "figure.svg",    "animation.html", "junit.xml"};
  const std::string spec_before = slurp(spec);
  fs::path ref = fresh_dir("ref");
  // The shortest of two complete runs: the stop points below fall inside it
  // even when the machine is busy.
  double full = 1e9;
  for (int i = 0; i < 2; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    Child r = spawn({"run", "-q", spec, "-o", ref.string()}, ref.string() + ".log");
    ASSERT_EQ(wait_for(r), 0) << slurp(r.log);
    full = std::min(full,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  int stopped_midway = 0;
  for (int sig : {SIGINT, SIGTERM, SIGKILL}) {
    for (int step = 1; step <= 6; ++step) {
      fs::path d = fresh_dir("kill-" + std::to_string(sig) + "-" + std::to_string(step));
      for (const auto& f : files) std::ofstream(d / f) << "OLD\n";
      Child c = spawn({"run", "-q", spec, "-o", d.string()}, d.string() + ".log");
      ASSERT_GT(c.pid, 0);
      std::this_thread::sleep_for(std::chrono::duration<double>(full * step / 9.0));
      ::kill(c.pid, sig);
      int rc = wait_for(c);
      SCOPED_TRACE("signal " + std::to_string(sig) + " at " + std::to_string(step) + "/9, exit " +
                   std::to_string(rc) + ": " + slurp(c.log));
      int old_files = 0;
      for (const auto& f : files) {
        std::string got = slurp(d / f);
        if (got == "OLD\n") {
          ++old_files;
          continue;
        }
        if (f == "junit.xml") {  // carries paths and timings: check it is complete
          EXPECT_NE(got.find("</testsuites>"), std::string::npos) << f << " is half-written";
        } else {
          EXPECT_EQ(got, slurp(ref / f)) << f << " is neither the old nor the new version";
        }
      }
      if (rc != 0) {
        EXPECT_EQ(rc, 128 + sig);
        ++stopped_midway;
      }
      if (sig != SIGKILL) {
        EXPECT_EQ(hidden_files(d), std::vector<std::string>{}) << "temporaries left behind";
      }
      (void)old_files;
    }
  }
  // The test is only meaningful if most runs were really stopped.
  EXPECT_GE(stopped_midway, 9);
  // Inputs are only read.
  EXPECT_EQ(slurp(spec), spec_before);
}

// Publishing an output (cli/common.cpp): an existing regular file is
// replaced (exchanged with the temporary, whose old content is removed), a
// new one created, a symbolic link replaced by the file (as rename does, the
// link's target untouched), and a directory in the output's place is an
// error that leaves the directory as it was.  No temporaries remain.
TEST(Publish, ReplacesFilesAndLinksNeverADirectory) {
  fs::path d = fresh_dir("publish");
  auto translate = [&](const std::string& f, const fs::path& out) {
    Child c = spawn({"translate", "-f", f, "-o", out.string()}, d.string() + ".log");
    return wait_for(c);
  };
  ASSERT_EQ(translate("G a", d / "x.hoa"), 0) << slurp(d.string() + ".log");
  std::string first = slurp(d / "x.hoa");
  EXPECT_NE(first.find("\"G a\""), std::string::npos) << first;
  ASSERT_EQ(translate("F b", d / "x.hoa"), 0) << slurp(d.string() + ".log");
  std::string second = slurp(d / "x.hoa");
  EXPECT_NE(second.find("\"F b\""), std::string::npos) << second;
  EXPECT_EQ(second.find("\"G a\""), std::string::npos) << second;

  std::ofstream(d / "target.txt") << "KEEP\n";
  fs::create_symlink(d / "target.txt", d / "link.hoa");
  ASSERT_EQ(translate("G a", d / "link.hoa"), 0) << slurp(d.string() + ".log");
  EXPECT_FALSE(fs::is_symlink(d / "link.hoa"));
  EXPECT_EQ(slurp(d / "link.hoa"), first);
  EXPECT_EQ(slurp(d / "target.txt"), "KEEP\n");

  fs::create_directories(d / "dir.hoa");
  std::ofstream(d / "dir.hoa" / "inside") << "IN\n";
  EXPECT_EQ(translate("G a", d / "dir.hoa"), 2) << slurp(d.string() + ".log");
  EXPECT_TRUE(fs::is_directory(d / "dir.hoa"));
  EXPECT_EQ(slurp(d / "dir.hoa" / "inside"), "IN\n");
  EXPECT_EQ(hidden_files(d), std::vector<std::string>{}) << "temporaries left behind";
}

}  // namespace
