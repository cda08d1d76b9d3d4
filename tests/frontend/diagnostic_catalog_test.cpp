// The diagnostics catalog (frontend/diagnostic_codes.h) against the rest of
// the repository: every code is documented at its anchor in docs/, every code
// is shown by a golden test (or, for the few the command line cannot reach,
// by a unit test), the goldens show no code the catalog does not know, and
// the sources make diagnostics only from catalog entries.
#include "frontend/diagnostic_codes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/frontend/markdown.h"

namespace ltlc {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = LTLC_SOURCE_DIR;
using markdown::read_file;
using markdown::Section;
using markdown::sections;

std::string identifier_of(std::string_view name) {
  std::string id(name);
  for (char& c : id) {
    if (c == '-') c = '_';
  }
  return id;
}

TEST(DiagnosticCatalog, IsWellFormed) {
  const std::regex kebab("[a-z][a-z0-9]*(-[a-z0-9]+)*");
  const std::regex doc("docs/[a-z0-9-]+\\.md#[a-z0-9-]+");
  std::set<std::string_view> names;
  ASSERT_GE(diagnostic_catalog().size(), 100u);
  for (const DiagnosticCode* c : diagnostic_catalog()) {
    SCOPED_TRACE(std::string(c->name()));
    EXPECT_TRUE(names.insert(c->name()).second) << "listed twice";
    EXPECT_TRUE(std::regex_match(std::string(c->name()), kebab));
    EXPECT_TRUE(std::regex_match(std::string(c->doc()), doc)) << c->doc();
    EXPECT_FALSE(c->summary().empty());
    EXPECT_EQ(c->summary().find('\n'), std::string_view::npos);
    EXPECT_NE(c->severity(), Severity::Note);
    EXPECT_EQ(find_diagnostic_code(c->name()), c);
  }
  EXPECT_EQ(find_diagnostic_code("no-such-code"), nullptr);
  EXPECT_EQ(&diag::unexpected_token, find_diagnostic_code("unexpected-token"));
  Diagnostics d;
  EXPECT_EQ(d.report(diag::unused_predicate, {}, "m").severity, Severity::Warning);
  EXPECT_EQ(d.report(diag::usage, {}, "m").code, "usage");
  EXPECT_EQ(make_diagnostic(diag::io_error, {}, "m").severity, Severity::Error);
}

TEST(DiagnosticCatalog, EveryCodeIsDocumentedAtItsAnchor) {
  std::map<std::string, std::map<std::string, Section>> docs;
  for (const DiagnosticCode* c : diagnostic_catalog()) {
    SCOPED_TRACE(std::string(c->name()));
    const std::string doc(c->doc());
    const std::string file = doc.substr(0, doc.find('#')), anchor = doc.substr(doc.find('#') + 1);
    if (!docs.count(file)) {
      ASSERT_TRUE(fs::exists(kRoot / file)) << file;
      docs[file] = sections(read_file(kRoot / file));
    }
    auto it = docs[file].find(anchor);
    ASSERT_NE(it, docs[file].end()) << "no heading with anchor #" << anchor << " in " << file;
    EXPECT_NE(it->second.text.find("`" + std::string(c->name()) + "`"), std::string::npos)
        << file << "#" << anchor << " does not name `" << c->name() << "`";
  }
}

// Every code the documentation lists in the first column of its diagnostic
// tables is a catalog entry (no stale rows).
TEST(DiagnosticCatalog, DocumentedCodesAreInTheCatalog) {
  const std::pair<const char*, const char*> tables[] = {{"docs/cli.md", "diagnostic-codes"},
                                                        {"docs/check.md", "diagnostics"}};
  const std::regex code("`([a-z][a-z0-9]*(-[a-z0-9]+)*)`");
  std::size_t seen = 0;
  for (const auto& [file, anchor] : tables) {
    auto s = sections(read_file(kRoot / file));
    ASSERT_TRUE(s.count(anchor)) << file << "#" << anchor;
    std::istringstream in(s[anchor].text);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("| `", 0) != 0) continue;
      std::string first = line.substr(1, line.find('|', 1) - 1);
      for (std::sregex_iterator m(first.begin(), first.end(), code), end; m != end; ++m) {
        ++seen;
        EXPECT_NE(find_diagnostic_code((*m)[1].str()), nullptr)
            << file << " documents `" << (*m)[1] << "`, which is not in the catalog";
      }
    }
  }
  EXPECT_GE(seen, diagnostic_catalog().size());
}

struct Occurrence {
  std::string code;
  std::string severity;
  std::string file;
};

// The diagnostics that the golden tests' expected outputs show: text
// ("...: error: message [code]") and JSON ("code": ..., "severity": ...).
std::vector<Occurrence> golden_occurrences() {
  std::vector<Occurrence> out;
  const std::regex text("(?:^\\s*|: )(error|warning): .*\\[([a-z][a-z0-9]*(?:-[a-z0-9]+)*)\\]$");
  const std::regex json("\"code\": \"([a-z][a-z0-9-]*)\",\\s*\"severity\": \"(error|warning)\"");
  for (const auto& e : fs::recursive_directory_iterator(kRoot / "tests/golden")) {
    if (!e.is_regular_file() || e.path().extension() != ".expected") continue;
    const std::string body = read_file(e.path());
    const std::string rel = fs::relative(e.path(), kRoot).string();
    std::istringstream in(body);
    std::string line;
    std::smatch m;
    while (std::getline(in, line)) {
      if (std::regex_search(line, m, text)) out.push_back({m[2], m[1], rel});
    }
    for (std::sregex_iterator it(body.begin(), body.end(), json), end; it != end; ++it) {
      out.push_back({(*it)[1], (*it)[2], rel});
    }
  }
  return out;
}

TEST(DiagnosticCatalog, EveryCodeIsShownByAGoldenTest) {
  std::map<std::string, std::vector<Occurrence>> by_code;
  for (Occurrence& o : golden_occurrences()) {
    const DiagnosticCode* c = find_diagnostic_code(o.code);
    EXPECT_NE(c, nullptr) << o.file << " shows code [" << o.code << "], not in the catalog";
    if (c) {
      EXPECT_EQ(o.severity, to_string(c->severity()))
          << o.file << " shows [" << o.code << "] as " << o.severity << "; the catalog says "
          << to_string(c->severity());
    }
    by_code[o.code].push_back(std::move(o));
  }
  std::size_t missing = 0;
  for (const DiagnosticCode* c : diagnostic_catalog()) {
    const std::string name(c->name());
    const bool shown = by_code.count(name) > 0;
    switch (c->coverage()) {
      case DiagnosticCoverage::Golden:
        EXPECT_TRUE(shown) << "no golden test under tests/golden shows [" << name << "]";
        missing += !shown;
        break;
      case DiagnosticCoverage::UnitTest:
      case DiagnosticCoverage::Unreachable:
        EXPECT_FALSE(shown) << "[" << name << "] is shown by " << by_code[name][0].file
                            << ": mark it Golden in the catalog";
        break;
    }
  }
  EXPECT_EQ(missing, 0u);
}

// Codes that only the library API can produce are produced by a unit test:
// a test names the catalog entry (diag::...) or the code.
TEST(DiagnosticCatalog, LibraryOnlyCodesAreProducedByUnitTests) {
  std::string tests;
  for (const auto& e : fs::recursive_directory_iterator(kRoot / "tests")) {
    if (e.is_regular_file() && e.path().extension() == ".cpp" &&
        e.path().filename() != "diagnostic_catalog_test.cpp") {
      tests += read_file(e.path());
    }
  }
  for (const DiagnosticCode* c : diagnostic_catalog()) {
    if (c->coverage() != DiagnosticCoverage::UnitTest) continue;
    const std::string name(c->name());
    EXPECT_TRUE(tests.find("\"" + name + "\"") != std::string::npos ||
                tests.find("diag::" + identifier_of(name)) != std::string::npos)
        << "no unit test under tests/ mentions [" << name << "]";
  }
}

// The project's sources, outside tests/ and build trees.
std::vector<fs::path> project_sources() {
  std::vector<fs::path> out;
  for (const auto& top : fs::directory_iterator(kRoot)) {
    const std::string name = top.path().filename().string();
    if (!top.is_directory() || name.starts_with(".") || name == "build" || name == "tests") {
      continue;
    }
    for (const auto& e : fs::recursive_directory_iterator(top.path())) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".cpp" || ext == ".h" || ext == ".hpp" || ext == ".in")) {
        out.push_back(e.path());
      }
    }
  }
  return out;
}

// A string literal that looks like a code, in a place where diagnostics are
// made, must be a catalog entry; and codes are compared by entry, not by
// spelling.  (Diagnostics::error/warning take catalog entries, which only the
// catalog can make; this scan catches what the types cannot: literals turned
// into strings before they reach a Diagnostic.)
TEST(DiagnosticCatalog, SourcesUseOnlyCatalogCodes) {
  // A call to a function that makes or filters diagnostics whose first string
  // literal argument looks like a code (arguments before it hold no literal).
  const std::regex made(
      "\\b(?:error|warning|report|fail|bad|err|excerpt_error|make_diagnostic|suppress|render)"
      "\\s*\\(\\s*(?:[^\";{}]*?,\\s*)?\"([a-z][a-z0-9]*(?:-[a-z0-9]+)*)\"");
  const std::regex assigned("\\.code\\s*(?:=|==|!=)\\s*\"([a-z][a-z0-9-]*)\"");
  std::size_t files = 0;
  for (const fs::path& p : project_sources()) {
    ++files;
    const std::string body = read_file(p);
    const std::string rel = fs::relative(p, kRoot).string();
    for (std::sregex_iterator it(body.begin(), body.end(), made), end; it != end; ++it) {
      EXPECT_NE(find_diagnostic_code((*it)[1].str()), nullptr)
          << rel << " makes a diagnostic with code \"" << (*it)[1]
          << "\", which is not in frontend/diagnostic_codes_table.h";
    }
    for (std::sregex_iterator it(body.begin(), body.end(), assigned), end; it != end; ++it) {
      EXPECT_NE(find_diagnostic_code((*it)[1].str()), nullptr)
          << rel << " uses code \"" << (*it)[1] << "\", which is not in the catalog";
    }
  }
  EXPECT_GT(files, 50u);
}

}  // namespace
}  // namespace ltlc
