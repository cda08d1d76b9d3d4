// Robustness of the spec readers: random mutations and truncations of the
// shipped specs (and of their JSON forms) never crash, never hang, and either
// parse cleanly or give at least one error, every error with a valid location
// inside the input.  The seed is printed; LTLC_SEED=<n> replays one run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "frontend/spec_json.h"
#include "frontend/spec_parse.h"
#include "tests/support/files.h"

namespace ltlc::spec {
namespace {

using ltlc::test::read_file;

std::uint64_t base_seed() {
  if (const char* s = std::getenv("LTLC_SEED")) return std::strtoull(s, nullptr, 10);
  return 20041214;  // fixed by default: the test is deterministic
}

const char* const kTokens[] = {"(",
                               ")",
                               "[",
                               "]",
                               ",",
                               ";",
                               ":",
                               "=",
                               "#",
                               "\n",
                               "\n  ",
                               "  ",
                               "-",
                               "+",
                               "*",
                               "1e999",
                               "nan",
                               "inf",
                               "x(",
                               "y(R1)",
                               "dist(",
                               "timer(",
                               "robot ",
                               "controller c\n",
                               "  moves R1\n",
                               "  A [",
                               "observation ",
                               "global ",
                               "formula ",
                               "G ",
                               "X ",
                               "U",
                               "W",
                               "&",
                               "|",
                               "!",
                               ">=",
                               "<",
                               "0.5",
                               "-3",
                               "R1",
                               "R2",
                               "R4",
                               "pf1",
                               "\"",
                               "\xE2\x96\xA1",
                               "\xC3",
                               "\xFF",
                               "\t",
                               "\r\n",
                               "((((((((",
                               "))))",
                               "end",
                               "k",
                               "gain",
                               "0",
                               "1e-320"};

std::string mutate(std::string s, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  int rounds = 1 + static_cast<int>(pick(4));
  for (int r = 0; r < rounds; ++r) {
    std::size_t pos = pick(s.size() + 1);
    switch (pick(7)) {
      case 0:  // delete a range
        s.erase(std::min(pos, s.size()), 1 + pick(20));
        break;
      case 1:  // insert a token
        s.insert(std::min(pos, s.size()), kTokens[pick(std::size(kTokens))]);
        break;
      case 2:  // replace one byte by any byte
        if (!s.empty()) s[std::min(pos, s.size() - 1)] = static_cast<char>(pick(256));
        break;
      case 3:  // truncate
        s.resize(pos);
        break;
      case 4: {  // duplicate a line
        std::size_t b = s.rfind('\n', pos == 0 ? 0 : pos - 1);
        b = b == std::string::npos ? 0 : b + 1;
        std::size_t e = s.find('\n', pos);
        e = e == std::string::npos ? s.size() : e + 1;
        if (b <= e) s.insert(b, s.substr(b, e - b));
        break;
      }
      case 5: {  // move a chunk elsewhere
        std::size_t len = pick(80);
        std::string chunk = s.substr(std::min(pos, s.size()), len);
        s.erase(std::min(pos, s.size()), len);
        s.insert(pick(s.size() + 1), chunk);
        break;
      }
      default:  // delete or add indentation at a line start
        if (std::size_t nl = s.find('\n', pos); nl != std::string::npos) {
          if (nl + 1 < s.size() && s[nl + 1] == ' ')
            s.erase(nl + 1, 1 + pick(2));
          else
            s.insert(nl + 1, "  ");
        }
        break;
    }
  }
  return s;
}

// Every diagnostic has a valid range inside `file` (or, for a formula copied
// out of a JSON string, inside that copy).
void check_result(const std::optional<Spec>& s, const Diagnostics& d,
                  const std::shared_ptr<const SourceFile>& file, const std::string& what) {
  if (s) {
    ASSERT_FALSE(d.has_errors()) << what << "\n" << render_text(d);
    return;
  }
  ASSERT_TRUE(d.has_errors()) << what << ": rejected without an error";
  for (const Diagnostic& x : d) {
    ASSERT_TRUE(x.range.valid()) << what << "\n" << render_text(x);
    const SourceFile& f = *x.range.file;
    if (x.range.file != file) {
      ASSERT_EQ(f.name().rfind(file->name(), 0), 0u) << what << ": diagnostic in another file";
    }
    ASSERT_LE(x.range.begin, x.range.end) << what << "\n" << render_text(x);
    ASSERT_LE(x.range.end, f.text().size()) << what << "\n" << render_text(x);
    auto pos = f.position(x.range.begin);
    ASSERT_GE(pos.line, 1u);
    ASSERT_LE(pos.line, f.line_count());
    ASSERT_FALSE(x.code.empty());
  }
  (void)render_text(d);
}

const char* const kSpecs[] = {"loizou2004", "swap2", "cell_transport", "timer3", "refine_needed"};

TEST(SpecRobustness, MutatedSpecsNeverCrash) {
  const std::uint64_t seed = base_seed();
  std::cout << "[ seed     ] LTLC_SEED=" << seed << "\n";
  std::size_t accepted = 0, rejected = 0;
  for (std::size_t k = 0; k < std::size(kSpecs); ++k) {
    std::string text = read_file(std::string(LTLC_SOURCE_DIR) + "/specs/" + kSpecs[k] + ".ltlc");
    ASSERT_FALSE(text.empty());
    std::mt19937_64 rng(seed * 1000003 + k);
    for (int i = 0; i < 600; ++i) {
      std::string m = mutate(text, rng);
      auto file = std::make_shared<const SourceFile>("mutant.ltlc", m);
      Diagnostics d;
      std::optional<Spec> s;
      ASSERT_NO_THROW(s = parse_spec(file, d)) << kSpecs[k] << " #" << i << "\n" << m;
      check_result(s, d, file, std::string(kSpecs[k]) + " #" + std::to_string(i) + "\n" + m);
      if (HasFatalFailure()) return;
      (s ? accepted : rejected)++;
    }
  }
  // The mutations must exercise both outcomes.
  EXPECT_GT(accepted, 10u);
  EXPECT_GT(rejected, 1000u);
}

TEST(SpecRobustness, MutatedJsonNeverCrashes) {
  const std::uint64_t seed = base_seed();
  for (std::size_t k = 0; k < std::size(kSpecs); ++k) {
    std::string path = std::string(LTLC_SOURCE_DIR) + "/specs/" + kSpecs[k] + ".ltlc";
    Diagnostics d0;
    auto s0 = parse_spec(std::make_shared<const SourceFile>(path, read_file(path)), d0);
    ASSERT_TRUE(s0.has_value());
    std::string json = spec_to_json(*s0);
    std::mt19937_64 rng(seed * 7919 + k);
    for (int i = 0; i < 200; ++i) {
      std::string m = mutate(json, rng);
      auto file = std::make_shared<const SourceFile>("mutant.json", m);
      Diagnostics d;
      std::optional<Spec> s;
      ASSERT_NO_THROW(s = spec_from_json(file, d)) << kSpecs[k] << " #" << i << "\n" << m;
      check_result(s, d, file, std::string(kSpecs[k]) + " json #" + std::to_string(i) + "\n" + m);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(SpecRobustness, RandomBytesAndTruncations) {
  std::mt19937_64 rng(base_seed());
  for (int i = 0; i < 300; ++i) {
    std::string m(std::uniform_int_distribution<std::size_t>(0, 400)(rng), '\0');
    for (char& c : m) c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    auto file = std::make_shared<const SourceFile>("random.ltlc", m);
    Diagnostics d;
    std::optional<Spec> s;
    ASSERT_NO_THROW(s = parse_spec(file, d));
    check_result(s, d, file, "random #" + std::to_string(i));
    if (HasFatalFailure()) return;
  }
  // Every prefix of the paper's spec.
  std::string text = read_file(std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004.ltlc");
  for (std::size_t n = 0; n <= text.size(); n += 7) {
    auto file = std::make_shared<const SourceFile>("prefix.ltlc", text.substr(0, n));
    Diagnostics d;
    std::optional<Spec> s;
    ASSERT_NO_THROW(s = parse_spec(file, d));
    check_result(s, d, file, "prefix " + std::to_string(n));
    if (HasFatalFailure()) return;
  }
}

TEST(SpecRobustness, LargeInputsStayLinear) {
  // 1 MB identifier, a 20000-row matrix, 100000 comment lines, 20000 errors.
  std::string big = "task " + std::string(1 << 20, 'a') + "\n";
  big += "workspace center (0, 0) radius 1\nrobot R radius 0.1 start (0, 0) goal (0.5, 0)\n";
  big += "global g\ncontroller c\n  moves R\n  A [";
  for (int i = 0; i < 20000; ++i) big += " 1 0\n";
  big += " ]\n  B [ 0 0 ]\n";
  for (int i = 0; i < 100000; ++i) big += "# comment\n";
  for (int i = 0; i < 20000; ++i) big += "robto\n";
  big += "formula G g & c\n";
  auto file = std::make_shared<const SourceFile>("big.ltlc", big);
  Diagnostics d;
  auto s = parse_spec(file, d);
  EXPECT_FALSE(s.has_value());
  // 20000 unknown keywords, and A and B of the wrong size.
  EXPECT_EQ(d.error_count(), 20002u);
}

TEST(SpecRobustness, ManyNamesStayFast) {
  // 20000 observation predicates, 20000 undeclared propositions, 20000
  // references to unknown robots: every lookup must be sub-linear.
  std::string text =
      "task t\nworkspace center (0, 0) radius 1\n"
      "robot R radius 0.1 start (0, 0) goal (0.5, 0)\nglobal g\n";
  std::string formula = "formula G g";
  for (int i = 0; i < 20000; ++i) {
    text += "observation o" + std::to_string(i) + ": x(Q" + std::to_string(i) + ") > 0\n";
    formula += " & u" + std::to_string(i);
  }
  text += formula + "\n";
  auto file = std::make_shared<const SourceFile>("names.ltlc", text);
  Diagnostics d;
  EXPECT_FALSE(parse_spec(file, d).has_value());
  std::size_t robots = 0, preds = 0;
  for (const Diagnostic& x : d) {
    robots += x.code == "undeclared-robot";
    preds += x.code == "undeclared-predicate";
  }
  EXPECT_EQ(robots, 20000u);
  EXPECT_EQ(preds, 20000u);
}

}  // namespace
}  // namespace ltlc::spec
