#include "pipeline/source.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "frontend/spec_json.h"

namespace ltlc::pipeline {

std::shared_ptr<const SourceFile> read_source(const std::string& path, Diagnostics& diags) {
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    return std::make_shared<const SourceFile>("<stdin>", ss.str());
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    diags.error("io-error", {}, "cannot read '" + path + "': is a directory");
    return nullptr;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diags.error("io-error", {}, "cannot read '" + path + "': " + std::strerror(errno));
    return nullptr;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return std::make_shared<const SourceFile>(path, ss.str());
}

std::optional<spec::Spec> load_spec(const std::string& path, Diagnostics& diags) {
  auto file = read_source(path, diags);
  if (!file) return std::nullopt;
  return spec::read_spec(file, diags);
}

std::optional<spec::Spec> load_spec_text(const std::string& name, std::string text,
                                         Diagnostics& diags) {
  return spec::read_spec(std::make_shared<const SourceFile>(name, std::move(text)), diags);
}

std::vector<FormulaSource> collect_formula_sources(const std::vector<std::string>& formulas,
                                                   const std::vector<std::string>& files,
                                                   Diagnostics& diags) {
  std::vector<FormulaSource> items;
  for (std::size_t i = 0; i < formulas.size(); ++i) {
    auto file = std::make_shared<const SourceFile>(
        formulas.size() == 1 ? "<formula>" : "<formula " + std::to_string(i + 1) + ">",
        formulas[i]);
    items.push_back({file, 0, file->text().size(), 0});
  }
  for (const std::string& path : files) {
    auto file = read_source(path, diags);
    if (!file) continue;
    for (std::uint32_t l = 1; l <= file->line_count(); ++l) {
      std::string_view line = file->line_text(l);
      std::size_t first = line.find_first_not_of(" \t");
      if (first == std::string_view::npos || line[first] == '#') continue;
      std::size_t begin = static_cast<std::size_t>(line.data() - file->text().data());
      items.push_back({file, begin, begin + line.size(), l});
    }
  }
  return items;
}

}  // namespace ltlc::pipeline
