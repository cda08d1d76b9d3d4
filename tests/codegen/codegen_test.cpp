// Unit tests of the emitter: goldens of the paper's header, determinism,
// SHA-256 vectors, the writer's number formatting, the self-test cases, and
// the command line (exit codes, no partial output).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "frontend/diagnostic_codes.h"
#include "synthesis/codegen.h"
#include "synthesis/codegen_sha256.h"
#include "synthesis/codegen_writer.h"
#include "tests/codegen/harness.h"

namespace {

using namespace ltlc;
namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kPaper = std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004.ltlc";

synthesis::CodegenOptions golden_options(const std::string& spec_path) {
  synthesis::CodegenOptions o;
  o.ltlc_version = "GOLDEN";  // goldens do not change with the version number
  o.spec_file_name = fs::path(spec_path).filename().string();
  o.spec_sha256 = synthesis::sha256_hex(read(spec_path));
  return o;
}

void compare_golden(const std::string& name, const std::string& got) {
  const fs::path p = fs::path(LTLC_GOLDEN_DIR) / name;
  if (const char* u = std::getenv("LTLC_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << got;
    GTEST_SKIP() << "rewrote " << p;
  }
  ASSERT_TRUE(fs::exists(p)) << p << " missing; run with LTLC_UPDATE_GOLDEN=1";
  EXPECT_EQ(read(p), got) << "golden " << name << " differs; LTLC_UPDATE_GOLDEN=1 rewrites it";
}

TEST(CodegenGolden, PaperHeader) {
  const codegen_test::Loaded l = codegen_test::load(kPaper);
  compare_golden("loizou2004_controller.h",
                 synthesis::generate_controller_header(l.spec, l.task, golden_options(kPaper)));
}

TEST(CodegenGolden, PaperSelftest) {
  const codegen_test::Loaded l = codegen_test::load(kPaper);
  compare_golden("loizou2004_selftest.cpp",
                 synthesis::generate_selftest(l.spec, l.task, golden_options(kPaper),
                                              "loizou2004_controller.h"));
}

TEST(CodegenGolden, PaperTableIsThePapersDelta) {
  // Independent of the emitter: the paper's Δ table (Sec. III) read back from
  // the self-test cases: Δ(A, ¬pd14) = {1,1,0}; Δ(A, pd14) = ∅ then {0,0,1}.
  const codegen_test::Loaded l = codegen_test::load(kPaper);
  const auto cases = synthesis::selftest_cases(l.task, true);
  const auto init = synthesis::choose_initial(l.task.nb, l.task.table, 0);
  ASSERT_TRUE(init);
  bool saw_a_not = false, saw_a_pd = false;
  for (const synthesis::StepCase& c : cases) {
    if (c.state != *init || c.current != 0) continue;
    if (c.observations == 0) {
      EXPECT_EQ(c.applied, 0b011u);
      saw_a_not = true;
    } else {
      EXPECT_EQ(c.expected.controllers, 0u);  // ∅: no controller required
      EXPECT_EQ(c.applied, 0b100u);            // lookahead (errata E6)
      saw_a_pd = true;
    }
  }
  EXPECT_TRUE(saw_a_not && saw_a_pd);
}

TEST(CodegenDeterminism, SameBytesAcrossRunsAndFolders) {
  const fs::path base = fs::temp_directory_path() / ("ltlc_codegen_det_" + std::to_string(::getpid()));
  fs::remove_all(base);
  const std::string ltlc = LTLC_BINARY;
  for (const char* d : {"a", "b/c"}) {
    const std::string cmd = ltlc + " codegen " + kPaper + " -o " + (base / d).string() +
                            " --selftest > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  for (const char* f : {"loizou2004_controller.h", "loizou2004_selftest.cpp"}) {
    const std::string a = read(base / "a" / f), b = read(base / "b/c" / f);
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b) << f;
    EXPECT_EQ(a.find(base.string()), std::string::npos) << "output path leaked into " << f;
  }
  // The provenance names the spec's hash.
  EXPECT_NE(read(base / "a/loizou2004_controller.h").find(synthesis::sha256_hex(read(kPaper))),
            std::string::npos);
  fs::remove_all(base);
}

TEST(CodegenCli, UnrealizableSpecExitsOneWithoutOutput) {
  const fs::path dir = fs::temp_directory_path() / ("ltlc_codegen_unreal_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string cmd = std::string(LTLC_BINARY) + " codegen " + LTLC_SOURCE_DIR +
                          "/specs/refine_needed.ltlc -o " + dir.string() + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  EXPECT_FALSE(fs::exists(dir / "refine_needed_controller.h"));
  fs::remove_all(dir);
}

TEST(CodegenCli, BadUsageExitsTwo) {
  for (const std::string& args : std::vector<std::string>{" codegen " + kPaper + " -o /tmp/x --scalar long",
                                 " codegen " + kPaper + " -o /tmp/x --namespace 9bad",
                                 " codegen /nonexistent.ltlc -o /tmp/x"}) {
    const int rc = std::system((std::string(LTLC_BINARY) + args + " > /dev/null 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 2) << args;
  }
}

TEST(CodegenSha256, KnownVectors) {
  // FIPS 180-4 examples, plus the one- and two-block padding boundaries.
  EXPECT_EQ(synthesis::sha256_hex(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(synthesis::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(synthesis::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(synthesis::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(CodegenWriter, NumbersRoundTrip) {
  using synthesis::codegen::number;
  EXPECT_EQ(number(1), "1.0");
  EXPECT_EQ(number(0.05), "0.05");
  EXPECT_EQ(number(-2), "-2.0");
  EXPECT_EQ(number(0), "0.0");
  EXPECT_EQ(number(1e-9), "1e-09");
  std::mt19937_64 rng(1);
  for (int i = 0; i < 1000; ++i) {
    double v;
    std::uint64_t bits = rng();
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isnormal(v)) continue;  // std::stod rejects subnormals
    EXPECT_EQ(std::stod(number(v)), v);
  }
  EXPECT_THROW(number(std::nan("")), InvalidArgument);
}

TEST(CodegenWriter, StringsAndComments) {
  using namespace synthesis::codegen;
  EXPECT_EQ(string_literal("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(comment_text("x\ny\\"), "x y ");
  EXPECT_EQ(bits_literal(5, 4), "0b0101u");
  EXPECT_EQ(index_type(255), "std::uint8_t");
  EXPECT_EQ(index_type(256), "std::uint16_t");
  EXPECT_EQ(index_type(70000), "std::uint32_t");
}

TEST(CodegenModel, IdentifiersAndChecks) {
  EXPECT_EQ(synthesis::cpp_identifier("cell-transport"), "cell_transport");
  EXPECT_EQ(synthesis::cpp_identifier("4robots"), "ltlc_4robots");
  const codegen_test::Loaded l = codegen_test::load(kPaper);
  synthesis::CodegenOptions o;
  o.name_space = "a::b";
  EXPECT_FALSE(synthesis::check_codegen(l.spec, l.task, o).has_errors());
  o.name_space = "a::";
  EXPECT_TRUE(synthesis::check_codegen(l.spec, l.task, o).has_errors());
  o.name_space = "";
  o.scalar = "int";
  EXPECT_TRUE(synthesis::check_codegen(l.spec, l.task, o).has_errors());
  EXPECT_THROW(synthesis::generate_controller_header(l.spec, l.task, o), InvalidArgument);
}

// Two checks only a spec and a task built in code can fail: the command line
// stops earlier (a spec needs a robot; an unrealizable task exits 1).
TEST(CodegenModel, CodeBuiltSpecWithoutRobotsOrTable) {
  const codegen_test::Loaded l = codegen_test::load(kPaper);
  spec::Spec no_robots = l.spec;
  no_robots.robots.clear();
  synthesis::CompiledTask no_table = l.task;
  no_table.table = synthesis::DeltaTable{};
  auto codes = [](const Diagnostics& d) {
    std::vector<std::string> out;
    for (const Diagnostic& x : d) out.push_back(x.code);
    return out;
  };
  EXPECT_EQ(codes(synthesis::check_codegen(no_robots, l.task, {})),
            std::vector<std::string>{std::string(diag::codegen_no_robots.name())});
  EXPECT_EQ(codes(synthesis::check_codegen(l.spec, no_table, {})),
            std::vector<std::string>{std::string(diag::codegen_empty_table.name())});
}

TEST(CodegenModel, SelftestCasesCoverEveryStateObservationAndVector) {
  const codegen_test::Loaded l = codegen_test::load(kPaper);
  const auto cases = synthesis::selftest_cases(l.task, true);
  // 3 states × 2 observation valuations × 8 vectors, plus one InvalidState case.
  EXPECT_EQ(cases.size(), l.task.table.num_states() * 2 * 8 + 1);
  EXPECT_EQ(cases.back().expected.status, synthesis::StepStatus::InvalidState);
}

}  // namespace
