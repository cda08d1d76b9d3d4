#pragma once
/// Ctrl-C for the long calls that hold the symbolic lock (translate, compile, check).
///
/// Those calls cannot take the GIL to ask Python whether a signal arrived (a thread that
/// holds the lock never takes the GIL: python/src/common.h), so while one runs in the main
/// thread, a SIGINT handler of our own sets an atomic flag that the library polls
/// (frontend/cancel.h) and then calls Python's handler, which records the signal as
/// usual.  When the call has been cancelled, raise_interrupt() (with the GIL) lets Python
/// raise the KeyboardInterrupt.  `_thread.interrupt_main()` sends no signal: it is seen
/// once the call returns, as for any C function.

#include <atomic>
#include <chrono>
#include <csignal>

#include "frontend/cancel.h"

namespace ltlc::python {

class SigintWatch {
 public:
  SigintWatch();  ///< with the GIL; watches only in the main thread
  ~SigintWatch();
  SigintWatch(const SigintWatch&) = delete;
  SigintWatch& operator=(const SigintWatch&) = delete;

  const std::atomic<bool>& flag() const;
  /// Raises KeyboardInterrupt as a pybind11 error_already_set (with the GIL).
  [[noreturn]] static void raise_interrupt();

 private:
  bool active_ = false;
};

/// For the long calls that do not hold the symbolic lock and so may take the GIL
/// (simulate, sweep): Python's signal handler only records a signal, and
/// PyErr_CheckSignals (with the GIL) runs the Python-level handler, which raises
/// KeyboardInterrupt; this also sees `_thread.interrupt_main()`.  Asked at most every
/// 50 ms, so that the call does not fight other Python threads for the GIL.
class SignalPoll {
 public:
  /// Whether 50 ms have passed since the last time this said so.
  bool due();
  /// Without the GIL: true once a handler has raised (the Python error is then set, to be
  /// rethrown as py::error_already_set once the call has unwound).
  bool operator()();

 private:
  std::chrono::steady_clock::time_point next_ = std::chrono::steady_clock::now();
};

/// Runs `f` (which may release the GIL) with Ctrl-C watched and polled by the library.
template <class F>
auto interruptible(F&& f) -> decltype(f()) {
  SigintWatch watch;
  try {
    CancelScope scope(watch.flag());
    return f();
  } catch (const Cancelled&) {
    SigintWatch::raise_interrupt();
  }
}

}  // namespace ltlc::python
