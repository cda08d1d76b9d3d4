#include "cli/interrupt.h"

#include <signal.h>
#include <sys/time.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <string>

#include "frontend/diagnostic.h"

namespace ltlc::cli {

namespace {

constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
constexpr std::size_t kMessageMax = 1024;

char g_paths[kSlots][kPathMax];
volatile sig_atomic_t g_used[kSlots];
char g_msg_int[kMessageMax], g_msg_term[kMessageMax], g_msg_timeout[kMessageMax];
bool g_installed = false;
bool g_json = false;

void copy_message(char (&dst)[kMessageMax], const std::string& text) {
  std::size_t n = std::min(text.size(), kMessageMax - 1);
  std::memcpy(dst, text.data(), n);
  dst[n] = '\0';
}

std::string render(const std::string& code, const std::string& message) {
  Diagnostics d;
  d.error(code, SourceRange{}, message);
  return g_json ? render_json(d) + "\n" : render_text(d, false);
}

void write_all(const char* s) {
  std::size_t len = std::strlen(s);
  while (len > 0) {
    ssize_t n = ::write(2, s, len);
    if (n <= 0) return;
    s += n;
    len -= static_cast<std::size_t>(n);
  }
}

extern "C" void on_signal(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i]) ::unlink(g_paths[i]);
  write_all(sig == SIGALRM ? g_msg_timeout : sig == SIGINT ? g_msg_int : g_msg_term);
  ::_exit(sig == SIGALRM ? 2 : 128 + sig);
}

void handled_set(sigset_t& set) {
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGALRM);
}

}  // namespace

void install_interrupt_handlers(bool json) {
  g_json = json;
  copy_message(g_msg_int, render("interrupted", "stopped by SIGINT; no output file is left "
                                                "half-written"));
  copy_message(g_msg_term, render("interrupted", "stopped by SIGTERM; no output file is left "
                                                 "half-written"));
  if (g_installed) return;
  g_installed = true;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  handled_set(sa.sa_mask);  // one handler at a time
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  ::sigaction(SIGALRM, &sa, nullptr);
}

void start_timeout(double seconds) {
  if (!(seconds > 0) || !std::isfinite(seconds)) return;
  char num[64];
  std::snprintf(num, sizeof num, "%g", seconds);
  copy_message(g_msg_timeout,
               render("timeout", std::string("stopped after the time limit of ") + num +
                                     " s (--timeout); no output file is left half-written"));
  install_interrupt_handlers(g_json);
  itimerval t{};
  double whole = std::floor(seconds);
  t.it_value.tv_sec = static_cast<time_t>(whole);
  t.it_value.tv_usec = static_cast<suseconds_t>((seconds - whole) * 1e6);
  if (t.it_value.tv_sec == 0 && t.it_value.tv_usec == 0) t.it_value.tv_usec = 1;
  ::setitimer(ITIMER_REAL, &t, nullptr);
}

void TempFileGuard::set(const std::string& path) {
  release();
  if (path.size() >= kPathMax) return;
  sigset_t set, old;
  handled_set(set);
  ::sigprocmask(SIG_BLOCK, &set, &old);
  for (int i = 0; i < kSlots; ++i) {
    if (g_used[i]) continue;
    std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
    g_used[i] = 1;
    slot_ = i;
    break;
  }
  ::sigprocmask(SIG_SETMASK, &old, nullptr);
}

void TempFileGuard::release() {
  if (slot_ >= 0) g_used[slot_] = 0;
  slot_ = -1;
}

SignalBlock::SignalBlock() {
  static_assert(sizeof(saved_) >= sizeof(sigset_t));
  sigset_t set;
  handled_set(set);
  ::sigprocmask(SIG_BLOCK, &set, reinterpret_cast<sigset_t*>(saved_));
}

SignalBlock::~SignalBlock() {
  ::sigprocmask(SIG_SETMASK, reinterpret_cast<sigset_t*>(saved_), nullptr);
}

}  // namespace ltlc::cli
