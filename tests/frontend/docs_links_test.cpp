// The relative links of the project's Markdown pages resolve inside the
// repository, to files that exist and to headings that exist.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "tests/frontend/markdown.h"

namespace ltlc {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> pages(const fs::path& root) {
  std::vector<fs::path> out{root / "README.md", root / "DEVELOPERS.md"};
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string rel = fs::relative(e.path(), root).string();
    if (rel.starts_with("build") || rel.starts_with(".")) continue;
    if (e.is_regular_file() && e.path().extension() == ".md" && e.path().parent_path() != root) {
      out.push_back(e.path());
    }
  }
  return out;
}

TEST(DocsLinks, RelativeLinksResolveInsideTheRepository) {
  const fs::path root = fs::weakly_canonical(LTLC_SOURCE_DIR);
  const std::regex link("\\]\\(([^)\\s]+)\\)");
  std::size_t checked = 0;
  for (const fs::path& page : pages(root)) {
    const std::string text = markdown::read_file(page);
    const std::string rel = fs::relative(page, root).string();
    for (std::sregex_iterator m(text.begin(), text.end(), link), end; m != end; ++m) {
      const std::string target = (*m)[1];
      if (target.find("://") != std::string::npos || target.starts_with("mailto:")) continue;
      ++checked;
      const std::string path = target.substr(0, target.find('#'));
      const std::string anchor =
          target.find('#') == std::string::npos ? "" : target.substr(target.find('#') + 1);
      const fs::path resolved =
          path.empty() ? page : fs::weakly_canonical(page.parent_path() / path);
      const std::string inside = fs::relative(resolved, root).string();
      EXPECT_FALSE(inside.starts_with("..")) << rel << " links outside the repository: " << target;
      ASSERT_TRUE(fs::exists(resolved)) << rel << " links to a missing file: " << target;
      if (!anchor.empty() && resolved.extension() == ".md") {
        EXPECT_TRUE(markdown::sections(markdown::read_file(resolved)).count(anchor))
            << rel << " links to a missing heading: " << target;
      }
    }
  }
  EXPECT_GT(checked, 30u);
}

}  // namespace
}  // namespace ltlc
