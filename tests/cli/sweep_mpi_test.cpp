// `mpirun -np 2 ltlc sweep --mpi` against the single-process run of the same campaign
// (docs/sweep.md, "MPI"): byte-identical files for several -j, after a --resume, and
// one report of bad input.  Without an MPI build: the diagnostic, and the MPI cases
// skipped.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string out;
};

// [[maybe_unused]]: under the sanitizers every test that uses them is compiled out.
[[maybe_unused]] Result sh(const std::string& cmd) {
  static int calls = 0;
  const fs::path log = fs::temp_directory_path() / ("ltlc-mpi-test-" + std::to_string(::getpid()) +
                                                    "-" + std::to_string(calls++) + ".log");
  const int rc = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

[[maybe_unused]] fs::path fresh_dir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("ltlc-mpi-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  return d;
}

const std::string kCampaign = std::string(" sweep ") + LTLC_SOURCE_DIR +
                              "/specs/loizou2004.ltlc --samples 10 --seed 4 --min-separation "
                              "0.2 --vary k1=1.5..3 --disturbance 0.01 --set horizon=3 -q";

#if defined(LTLC_TEST_MPI_BUILT) && defined(LTLC_TEST_MPIEXEC)
// As root in CI containers; no single-copy shared memory (CMA needs ptrace rights that
// containers often lack).
std::string mpirun(int ranks) {
  return std::string(LTLC_TEST_MPIEXEC) + " -np " + std::to_string(ranks) +
         " --allow-run-as-root --oversubscribe --mca btl_vader_single_copy_mechanism none " +
         LTLC_BINARY;
}

TEST(SweepMpi, TwoRanksWriteTheFilesOfOneProcessForAnyJobs) {
  const fs::path d = fresh_dir("identical");
  const Result one = sh(std::string(LTLC_BINARY) + kCampaign + " -j 2 -o " + (d / "one").string());
  ASSERT_EQ(one.status, 1) << one.out;  // the short horizon: failures
  for (int j : {1, 2}) {
    const fs::path m = d / ("mpi_j" + std::to_string(j));
    const Result r =
        sh(mpirun(2) + kCampaign + " --mpi -j " + std::to_string(j) + " -o " + m.string());
    EXPECT_NE(r.status, 0) << r.out;
    const Result diff = sh("diff -r " + (d / "one").string() + " " + m.string());
    EXPECT_EQ(diff.status, 0) << diff.out;
  }
  // A campaign killed after two samples, resumed under MPI.
  fs::create_directories(d / "resumed");
  ASSERT_EQ(
      sh("head -2 " + (d / "one/runs.jsonl").string() + " > " + (d / "resumed/runs.jsonl").string())
          .status,
      0);
  const Result r =
      sh(mpirun(2) + kCampaign + " --mpi --resume -j 1 -o " + (d / "resumed").string());
  EXPECT_NE(r.status, 0) << r.out;
  const Result diff = sh("diff -r " + (d / "one").string() + " " + (d / "resumed").string());
  EXPECT_EQ(diff.status, 0) << diff.out;
  fs::remove_all(d);
}

TEST(SweepMpi, BadInputIsReportedOnceAndEveryRankStops) {
  const fs::path d = fresh_dir("bad");
  const Result r = sh(mpirun(2) + " sweep " + LTLC_SOURCE_DIR +
                      "/specs/loizou2004.ltlc --mpi --samples 0 -o " + d.string());
  EXPECT_NE(r.status, 0);
  const std::string code = "[sweep-bad-option]";
  const std::size_t first = r.out.find(code);
  ASSERT_NE(first, std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(code, first + 1), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d));
}

TEST(SweepMpi, UnavailableWithoutAnMpiBuild) { GTEST_SKIP() << "this ltlc is built with MPI"; }
#elif defined(LTLC_TEST_MPI_BUILT)
TEST(SweepMpi, TwoRanksWriteTheFilesOfOneProcessForAnyJobs) {
  GTEST_SKIP() << "sanitizer build: the MPI runs are tested in the release build";
}
TEST(SweepMpi, UnavailableWithoutAnMpiBuild) { GTEST_SKIP() << "this ltlc is built with MPI"; }
#else
TEST(SweepMpi, TwoRanksWriteTheFilesOfOneProcessForAnyJobs) {
  GTEST_SKIP() << "ltlc built without MPI (-DLTLC_MPI=OFF)";
}

TEST(SweepMpi, UnavailableWithoutAnMpiBuild) {
  const fs::path d = fresh_dir("unavailable");
  const Result r = sh(std::string(LTLC_BINARY) + kCampaign + " --mpi -o " + d.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(std::string("[") + "sweep-mpi-unavailable" + "]"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(d));
}
#endif

}  // namespace
