#pragma once
/// \file
/// How `ltlc` stops when told to: SIGINT, SIGTERM and the `--timeout` alarm
/// (docs/reliability.md, "Failure behaviour").
///
/// Every output file is written to a temporary file and renamed (see
/// write_file_atomic), so a stopped run can leave only the old or the new
/// version of a file, never half of one.  The temporaries in flight are
/// registered here; the signal handler removes them, prints one diagnostic
/// and exits: 2 for the time limit (`timeout`), 128 + signal number for
/// SIGINT (130) and SIGTERM (143), as shells do.  The handler only uses
/// async-signal-safe calls (unlink, write, _exit) on preallocated buffers.
/// SIGKILL cannot be caught: it may leave a hidden `.NAME.tmp.XXXXXX` file
/// next to an output, but still never a half-written output.

#include <string>

namespace ltlc::cli {

/// Installs the handlers for SIGINT and SIGTERM (once per process); the
/// messages are JSON diagnostics if `json`, else text.
void install_interrupt_handlers(bool json);

/// Arms the time limit: after `seconds` (> 0) of wall-clock time the process
/// stops with error `timeout` and exit status 2.  Installs the handlers.
void start_timeout(double seconds);

/// Registers a temporary file that the handler removes if the process is
/// stopped before release().  At most 64 at a time (further ones are not
/// registered: they are only left behind, never half-written outputs).
class TempFileGuard {
 public:
  TempFileGuard() = default;
  explicit TempFileGuard(const std::string& path) { set(path); }
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;
  ~TempFileGuard() { release(); }
  void set(const std::string& path);
  /// The file has been renamed or removed: forget it.
  void release();

 private:
  int slot_ = -1;
};

/// Defers SIGINT, SIGTERM and SIGALRM while in scope (e.g. around the renames
/// that publish a set of files, so that the set is all-or-none).
class SignalBlock {
 public:
  SignalBlock();
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;
  ~SignalBlock();

 private:
  unsigned long long saved_[16];  // storage for the previous sigset_t
};

}  // namespace ltlc::cli
