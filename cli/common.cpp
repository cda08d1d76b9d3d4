#include "cli/common.h"

#include "cli/interrupt.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

namespace ltlc::cli {

std::string write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp.XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  TempFileGuard guard;
  int fd;
  {
    SignalBlock block;  // the temporary exists only while registered
    fd = ::mkstemp(buf.data());
    if (fd >= 0) guard.set(buf.data());
  }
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
  // Fault injection for the interruption tests (tests/cli/interrupt_test.cpp):
  // hold the complete temporary before publishing it.
  if (const char* pause = std::getenv("LTLC_FAULT_PAUSE_BEFORE_RENAME_MS"))
    ::usleep(static_cast<useconds_t>(std::strtoul(pause, nullptr, 10) * 1000));
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    return "cannot rename into '" + path.string() + "': " + err;
  }
  return {};
}

std::string write_files(const std::filesystem::path& dir,
                        const std::vector<std::pair<std::string, std::string>>& files) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create '" + dir.string() + "': " + ec.message();
  for (const auto& [name, content] : files) {
    std::string err = write_file_atomic(dir / name, content);
    if (!err.empty()) return err;
  }
  return {};
}

std::string write_file_set(const std::filesystem::path& dir,
                           const std::vector<std::pair<std::string, std::string>>& files) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create " + dir.string() + ": " + ec.message();
  std::vector<std::filesystem::path> temps;
  std::vector<std::unique_ptr<TempFileGuard>> guards;  // removed if interrupted
  auto cleanup = [&] {
    for (const auto& t : temps) std::filesystem::remove(t, ec);
  };
  for (const auto& [name, content] : files) {
    std::filesystem::path tmp = dir / (".ltlc-compile." + name + ".tmp");
    guards.push_back(std::make_unique<TempFileGuard>(tmp.string()));
    std::string err = write_file_atomic(tmp, content);
    if (!err.empty()) {
      cleanup();
      return err;
    }
    temps.push_back(tmp);
  }
  // No signal between the renames: the set is published all-or-none.
  SignalBlock block;
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::filesystem::rename(temps[i], dir / files[i].first, ec);
    if (ec) {
      cleanup();
      return "cannot write " + (dir / files[i].first).string() + ": " + ec.message();
    }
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
