#include "cli/common.h"

#include "cli/interrupt.h"

#include <fcntl.h>
#include <sys/auxv.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>  // renameat2
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

namespace ltlc::cli {

namespace {

// Writes `content` to a new hidden temporary next to `path`, registered with
// `guard` so that a caught signal removes it.  Returns an error message or
// empty; on error nothing is left behind.
//
// No fsync: the temporary-and-rename protects against a stopped process and
// concurrent readers (an output is always the old or the new file), which is
// what the outputs need; they are derived files that a rerun regenerates.
// Syncing to the disk is durability against an operating-system crash, and
// it cost `compile` one journal commit per file (5 to 8 ms each on ext4, 30
// of its 35 ms); compilers and linkers do not sync their outputs either
// (docs/reliability.md, "Failure behaviour").
std::string write_temporary(const std::filesystem::path& path, std::string_view content,
                            TempFileGuard& guard, std::string& tmp) {
  std::filesystem::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp.XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  int fd;
  {
    SignalBlock block;  // the temporary exists only while registered
    fd = ::mkstemp(buf.data());
    if (fd >= 0) guard.set(buf.data());
  }
  if (fd < 0) return "cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
  tmp.assign(buf.data());
  std::size_t off = 0;
  while (off < content.size()) {
    ssize_t n = ::write(fd, content.data() + off, content.size() - off);
    if (n < 0) {
      if (errno == EINTR) continue;
      std::string err = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      guard.release();
      return "cannot write '" + path.string() + "': " + err;
    }
    off += static_cast<std::size_t>(n);
  }
  ::fchmod(fd, 0644);
  if (::close(fd) != 0) {
    std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    guard.release();
    return "cannot write '" + path.string() + "': " + err;
  }
  // Fault injection for the interruption tests (tests/cli/interrupt_test.cpp):
  // hold the complete temporary before publishing it.
  if (const char* pause = std::getenv("LTLC_FAULT_PAUSE_BEFORE_RENAME_MS"))
    ::usleep(static_cast<useconds_t>(std::strtoul(pause, nullptr, 10) * 1000));
  return {};
}

// Moves the complete temporary `tmp` onto `target`.  A regular file already
// there is swapped with the temporary (renameat2 RENAME_EXCHANGE) and the
// old version, now under the temporary's name, removed: a plain rename onto
// an existing file makes ext4 write the new file's data out first (its
// auto_da_alloc heuristic), 3 to 4 ms per file, while the exchange is as
// atomic (the target is the old or the new file at every instant) and takes
// microseconds.  File systems without the exchange get the plain rename.
// Returns 0 or an errno value.
int publish(const std::string& tmp, const std::filesystem::path& target) {
  struct stat st;
  if (::lstat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode)) {
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      ::unlink(tmp.c_str());
      return 0;
    }
  }
  return ::rename(tmp.c_str(), target.c_str()) == 0 ? 0 : errno;
}

}  // namespace

std::string write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  TempFileGuard guard;
  std::string tmp;
  if (std::string err = write_temporary(path, content, guard, tmp); !err.empty()) return err;
  if (int e = publish(tmp, path); e != 0) {
    std::string err = std::strerror(e);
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
  std::vector<std::string> temps;
  std::vector<std::unique_ptr<TempFileGuard>> guards;  // removed if interrupted
  auto cleanup = [&] {
    for (const auto& t : temps) ::unlink(t.c_str());
  };
  for (const auto& [name, content] : files) {
    guards.push_back(std::make_unique<TempFileGuard>());
    std::string tmp;
    if (std::string err = write_temporary(dir / name, content, *guards.back(), tmp); !err.empty()) {
      cleanup();
      return err;
    }
    temps.push_back(std::move(tmp));
  }
  // No signal between the renames: the set is published all-or-none.
  SignalBlock block;
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::filesystem::path target = dir / files[i].first;
    if (int e = publish(temps[i], target); e != 0) {
      std::string err = std::strerror(e);
      for (std::size_t j = i; j < temps.size(); ++j) ::unlink(temps[j].c_str());
      return "cannot write " + target.string() + ": " + err;
    }
  }
  return {};
}

namespace {

char** g_argv = nullptr;

}  // namespace

void set_command_line(int, char** argv) { g_argv = argv; }

// A dynamically linked program is started by its interpreter, whose load address
// the kernel passes as AT_BASE; a static one has none.
bool can_load_shared_libraries() { return ::getauxval(AT_BASE) != 0; }

std::string exec_shared_executable() {
#ifndef LTLC_SHARED_EXECUTABLE_RELPATH
  return "this ltlc cannot load shared libraries, and was built without ltlc-shared";
#else
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "cannot find the ltlc executable (/proc/self/exe): " + ec.message();
  std::string tried;
  // Next to the executable in the build tree, in <libdir>/ltlc once installed.
  for (const std::filesystem::path& p :
       {exe.parent_path() / "ltlc-shared", exe.parent_path() / LTLC_SHARED_EXECUTABLE_RELPATH}) {
    if (!std::filesystem::exists(p, ec)) {
      tried += (tried.empty() ? "" : ", ") + p.lexically_normal().string();
      continue;
    }
    std::fflush(nullptr);
    ::execv(p.c_str(), g_argv);
    return "cannot run " + p.string() + ": " + std::strerror(errno);
  }
  return "this command needs ltlc-shared, which was not found (looked for " + tried + ")";
#endif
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
