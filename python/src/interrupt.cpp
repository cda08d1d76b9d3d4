#include "python/src/interrupt.h"

#include <pybind11/pybind11.h>

#include <mutex>

namespace py = pybind11;

namespace ltlc::python {
namespace {

std::atomic<bool> g_interrupted{false};
struct sigaction g_previous;
std::mutex g_mutex;
int g_depth = 0;  // nested watches in the main thread share one installed handler

void on_sigint(int sig, siginfo_t* info, void* context) {
  if (!(g_previous.sa_flags & SA_SIGINFO) && g_previous.sa_handler == SIG_IGN) return;
  // Python's handler first, the flag after it: the signal may be delivered to any
  // thread, and the main thread, once it sees the flag, unwinds and asks Python for
  // the recorded signal (raise_interrupt).  Set the other way round, it could ask
  // before the signal was recorded, raise a KeyboardInterrupt of its own, and Python
  // would then raise a second one for the same signal a little later.
  if (g_previous.sa_flags & SA_SIGINFO) {
    if (g_previous.sa_sigaction) g_previous.sa_sigaction(sig, info, context);
  } else if (g_previous.sa_handler != SIG_DFL && g_previous.sa_handler != SIG_IGN) {
    g_previous.sa_handler(sig);
  }
  g_interrupted.store(true);
}

bool in_main_thread() {
  py::object threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

}  // namespace

SigintWatch::SigintWatch() {
  if (!in_main_thread()) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_depth++ == 0) {
    g_interrupted.store(false);
    struct sigaction sa {};
    sa.sa_sigaction = on_sigint;
    sa.sa_flags = SA_SIGINFO;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &g_previous);
  }
  active_ = true;
}

SigintWatch::~SigintWatch() {
  if (!active_) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  if (--g_depth == 0) sigaction(SIGINT, &g_previous, nullptr);
}

const std::atomic<bool>& SigintWatch::flag() const {
  // Outside the main thread nothing sets it, and the library never stops.
  static const std::atomic<bool> never{false};
  return active_ ? g_interrupted : never;
}

bool SignalPoll::due() {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return false;
  next_ = now + std::chrono::milliseconds(50);
  return true;
}

bool SignalPoll::operator()() {
  if (!due()) return false;
  py::gil_scoped_acquire gil;
  return PyErr_CheckSignals() != 0;
}

void SigintWatch::raise_interrupt() {
  // Python's handler has recorded the signal: let it raise KeyboardInterrupt (or
  // whatever Python-level handler the program installed for SIGINT).
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

}  // namespace ltlc::python
