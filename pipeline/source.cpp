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

}  // namespace ltlc::pipeline
