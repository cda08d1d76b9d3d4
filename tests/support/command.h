// Running a command-line program from a test: its exit status and everything it printed,
// and fresh scratch directories, for the test programs that drive the real `ltlc` binary.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/files.h"

namespace ltlc::test {

/// The exit status of a command (-1 when it did not exit normally) and its merged
/// stdout and stderr.
struct CommandResult {
  int status;
  std::string out;
};

/// Runs `program args` through the shell, capturing stdout and stderr in a log file
/// named after `tag`, the process id and a call counter (so concurrent test programs
/// and repeated calls never share one), which is removed afterwards.
inline CommandResult run_command(const std::string& program, const std::string& args,
                                 const std::string& tag) {
  static int calls = 0;
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() /
      (tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(calls++) + ".log");
  const std::string cmd = program + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  CommandResult r{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, read_file(log)};
  std::filesystem::remove(log);
  return r;
}

/// An empty path in the temporary directory, unique to `tag`, this process and `name`
/// (anything left there by an earlier run is removed; the directory is not created).
inline std::filesystem::path fresh_dir(const std::string& tag, const std::string& name) {
  std::filesystem::path d = std::filesystem::temp_directory_path() /
                            (tag + "-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace ltlc::test
