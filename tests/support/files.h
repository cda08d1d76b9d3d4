// Small file helpers shared by the test programs.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ltlc::test {

/// The bytes of the file at `path` ("" when it cannot be read: the test's own assertions
/// on the content then fail with the path in their message).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace ltlc::test
