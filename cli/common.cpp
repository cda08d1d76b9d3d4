#include "cli/common.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

namespace ltlc::cli {

std::shared_ptr<const SourceFile> read_source(const std::string& path, Diagnostics& diags) {
  std::string text;
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    text = ss.str();
    return std::make_shared<const SourceFile>("<stdin>", std::move(text));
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

std::string write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp.XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  int fd = ::mkstemp(buf.data());
  if (fd < 0) return "cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
  std::string tmp(buf.data());
  std::size_t off = 0;
  while (off < content.size()) {
    ssize_t n = ::write(fd, content.data() + off, content.size() - off);
    if (n < 0) {
      if (errno == EINTR) continue;
      std::string err = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      return "cannot write '" + path.string() + "': " + err;
    }
    off += static_cast<std::size_t>(n);
  }
  ::fchmod(fd, 0644);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    return "cannot write '" + path.string() + "': " + err;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    return "cannot rename into '" + path.string() + "': " + err;
  }
  return {};
}

void print_diagnostics(const Diagnostics& diags, bool json) {
  if (json) {
    std::cerr << render_json(diags) << "\n";
    return;
  }
  bool color = ::isatty(STDERR_FILENO) && std::getenv("NO_COLOR") == nullptr;
  std::cerr << render_text(diags, color);
}

}  // namespace ltlc::cli
