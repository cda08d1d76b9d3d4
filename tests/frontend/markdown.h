#pragma once
// Reading the project's Markdown docs in tests: sections by their GitHub
// anchors, and the relative links of a page.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/files.h"

namespace ltlc::markdown {

using ltlc::test::read_file;

// GitHub's anchor of a heading: lower case, punctuation dropped, blanks to '-'.
inline std::string anchor_of(const std::string& heading) {
  std::string out;
  for (unsigned char c : heading) {
    if (std::isalnum(c) || c == '_' || c == '-' || c >= 0x80) {
      out += static_cast<char>(std::tolower(c));
    } else if (c == ' ') {
      out += '-';
    }
  }
  return out;
}

struct Section {
  int level = 0;
  std::string text;
};

// The sections of a Markdown file by anchor (text up to the next heading of
// the same or a higher level).
inline std::map<std::string, Section> sections(const std::string& markdown) {
  std::map<std::string, Section> out;
  std::vector<std::pair<std::string, int>> open;
  std::istringstream in(markdown);
  std::string line;
  bool fence = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) fence = !fence;
    int level = 0;
    if (!fence) {
      while (level < static_cast<int>(line.size()) && line[static_cast<std::size_t>(level)] == '#')
        ++level;
    }
    if (level > 0 && level < static_cast<int>(line.size()) &&
        line[static_cast<std::size_t>(level)] == ' ') {
      while (!open.empty() && open.back().second >= level) open.pop_back();
      std::string a = anchor_of(line.substr(static_cast<std::size_t>(level) + 1));
      out[a].level = level;
      open.emplace_back(a, level);
      continue;
    }
    for (auto& [a, l] : open) out[a].text += line + "\n";
  }
  return out;
}

}  // namespace ltlc::markdown
