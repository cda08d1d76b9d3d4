#pragma once
/// Cooperative cancellation of long library calls (translation, determinisation,
/// simulation reductions, synthesis, trace checking).
///
/// A caller that can be interrupted (the Python module on Ctrl-C) installs a
/// flag for the duration of a call with CancelScope; the library polls it with
/// check_cancel() at points where stopping leaves nothing half-built (every
/// result is a value that exists only once its construction succeeded) and
/// unwinds with Cancelled.  Without a scope, check_cancel() is one
/// thread-local load.  The flag is an atomic so that a signal handler may set
/// it.

#include <atomic>

namespace ltlc {

/// Thrown by check_cancel() once the installed flag is set.  Deliberately not
/// a std::exception: handlers that turn std::exception into a diagnostic (a
/// sweep's failed sample, a simulation error) must let an interrupt through,
/// as Python's KeyboardInterrupt is not an Exception.
struct Cancelled {};

/// Installs `flag` as this thread's cancellation flag until the scope ends
/// (scopes nest; the previous flag is restored).
class CancelScope {
 public:
  explicit CancelScope(const std::atomic<bool>& flag);
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  const std::atomic<bool>* previous_;
};

namespace detail {
extern thread_local const std::atomic<bool>* cancel_flag;
}

/// Throws Cancelled if this thread's flag is set.
inline void check_cancel() {
  const std::atomic<bool>* f = detail::cancel_flag;
  if (f && f->load(std::memory_order_relaxed)) throw Cancelled();
}

}  // namespace ltlc
