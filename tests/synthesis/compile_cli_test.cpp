// `ltlc compile` end to end: the paper's spec, unrealizable variants, exit
// codes, byte-identical artifacts across runs and output folders, no partial
// output on failure.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include "tests/support/files.h"

namespace {

namespace fs = std::filesystem;

const char* const kFiles[] = {"automaton.hoa", "nonblocking.hoa", "automaton.dot", "delta.json",
                              "delta.md"};

std::string slurp(const fs::path& p) { return ltlc::test::read_file(p); }

class CompileCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(LTLC_BINARY)) GTEST_SKIP() << "ltlc not built";
    dir_ =
        fs::temp_directory_path() /
        ("ltlc_compile_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  int run(const std::string& args) {
    std::string cmd = std::string(LTLC_BINARY) + " compile " + args + " > " +
                      (dir_ / "stdout.txt").string() + " 2> " + (dir_ / "stderr.txt").string();
    int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
  // The paper's spec with another formula.
  fs::path variant(const std::string& formula) {
    std::string text = slurp(fs::path(LTLC_SOURCE_DIR) / "specs/loizou2004.ltlc");
    text = std::regex_replace(text, std::regex("\nformula [^\n]*"), "\nformula " + formula);
    fs::path p = dir_ / "variant.ltlc";
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

TEST_F(CompileCli, PaperSpecIsRealizableAndDeterministic) {
  std::string spec = (fs::path(LTLC_SOURCE_DIR) / "specs/loizou2004.ltlc").string();
  ASSERT_EQ(run(spec + " -o " + (dir_ / "a").string()), 0) << slurp(dir_ / "stderr.txt");
  ASSERT_EQ(run(spec + " -o " + (dir_ / "b/c").string()), 0);
  for (const char* f : kFiles) {
    ASSERT_TRUE(fs::exists(dir_ / "a" / f)) << f;
    EXPECT_EQ(slurp(dir_ / "a" / f), slurp(dir_ / "b/c" / f)) << f;
  }
  std::string md = slurp(dir_ / "a/delta.md");
  // The initial state row of the paper's table: {1,1,0} under ¬pd14, ∅ under pd14.
  EXPECT_TRUE(std::regex_search(md, std::regex(R"(\| \S+ \| \{1,1,0\} → \S+ \| ∅ → \S+ \|)")))
      << md;
  std::string json = slurp(dir_ / "a/delta.json");
  EXPECT_NE(json.find("\"schema\": \"ltlc-delta/2\""), std::string::npos);
  EXPECT_EQ(json.find(dir_.string()), std::string::npos) << "no output path in artifacts";
  EXPECT_NE(slurp(dir_ / "stdout.txt").find("Δ = {1,1,0}"), std::string::npos);
}

TEST_F(CompileCli, ContradictionMustBeRefined) {
  fs::path spec = variant("G (pd14 -> pf2) & G (pd14 -> !pf2)");
  EXPECT_EQ(run(spec.string() + " -o " + (dir_ / "o").string()), 1);
  std::string out = slurp(dir_ / "stdout.txt");
  EXPECT_NE(out.find("must be refined"), std::string::npos) << out;
  EXPECT_NE(out.find("the environment plays pd14; no controller vector enables any edge"),
            std::string::npos)
      << out;
  EXPECT_NE(slurp(dir_ / "o/delta.json").find("\"status\": \"must-refine\""), std::string::npos);
  EXPECT_EQ(run(spec.string() + " --mode paper -o " + (dir_ / "p").string()), 1);
  out = slurp(dir_ / "stdout.txt");
  EXPECT_NE(out.find("blocked under pd14"), std::string::npos) << out;
}

// G F (pd14 & pf1): the default (game) mode refuses (the environment keeps
// pd14 off); paper mode keeps the state and says that Δ can loop without
// acceptance.
TEST_F(CompileCli, LivenessTaskGameRefusesPaperWarns) {
  fs::path spec = variant("G F (pd14 & pf1)");
  EXPECT_EQ(run(spec.string() + " -o " + (dir_ / "g").string()), 1);
  EXPECT_NE(slurp(dir_ / "stdout.txt").find("then forever"), std::string::npos);
  EXPECT_EQ(run(spec.string() + " --mode paper -o " + (dir_ / "p").string()), 0);
  std::string err = slurp(dir_ / "stderr.txt");
  EXPECT_NE(err.find("[delta-non-accepting-cycle]"), std::string::npos) << err;
  EXPECT_NE(err.find("A -(!pd14)-> A"), std::string::npos) << err;
  EXPECT_NE(slurp(dir_ / "p/delta.json").find("delta-non-accepting-cycle"), std::string::npos);
}

TEST_F(CompileCli, BadInputLeavesNoFiles) {
  std::ofstream(dir_ / "bad.ltlc") << "task t\nformula G (\n";
  EXPECT_EQ(run((dir_ / "bad.ltlc").string() + " -o " + (dir_ / "out").string()), 2);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // An output "directory" that is a file: nothing is written.
  std::ofstream(dir_ / "file") << "x";
  std::string spec = (fs::path(LTLC_SOURCE_DIR) / "specs/loizou2004.ltlc").string();
  EXPECT_EQ(run(spec + " -o " + (dir_ / "file").string()), 2);
  EXPECT_EQ(slurp(dir_ / "file"), "x");
}

}  // namespace
