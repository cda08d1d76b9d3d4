// Compile-matrix program (tests/codegen/CMakeLists.txt): the generated self
// test plus an instantiation of every continuous template for float and
// double, built with -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
// -fno-exceptions -fno-rtti under g++/clang++ at C++17/C++20.
//   LTLC_CG_SELFTEST  the generated <stem>_selftest.cpp (includes the header)
//   LTLC_CG_NS        the generated namespace
#define main ltlc_generated_selftest_main
#include LTLC_CG_SELFTEST
#undef main

namespace {

namespace gen = LTLC_CG_NS;

template <class T>
int exercise() {
  std::array<T, gen::kDimension> x{};
  for (std::size_t i = 0; i < gen::kDimension; ++i) x[i] = static_cast<T>(gen::kStart[i]);
  gen::NavScratch<T> scratch{};
  const double gamma_ref = gen::reference_gamma<T>(x);
  const gen::NavResult<T> nav = gen::navigation<T>(x, gamma_ref, scratch);
  const gen::NavResult<T> goal = gen::navigation<T>(x, gamma_ref);
  std::array<T, gen::kNumTimers> timers{};
  gen::Controller c;
  const gen::StepResult r = c.step(gen::observe<T>(x, timers));
  gen::advance_timers<T>(timers, r.controllers, static_cast<T>(gen::kSamplePeriod));
  std::array<T, gen::kDimension> u2 = gen::secondary<T>(r.controllers, x);
  gen::Fader<T> f;
  f.set_active(r.controllers, T(0), u2);
  f.set_active(0u, T(0.1), u2);
  u2 = f.apply(T(0.2), u2);
  gen::BlendWeights<T> w{};
  const std::array<T, gen::kDimension> u = gen::global_control<T>(nav.grad, u2, &w);
  const std::array<T, gen::kDimension> uf = gen::global_control<T>(x, nav.phi, nav.grad, u2, &w);
  (void)uf;
  const std::array<T, gen::kNumTimers> rates = gen::timer_rates<T>(r.controllers);
  (void)rates;
  (void)goal;
  const bool ok = nav.feasible && std::isfinite(u[0]) && r.status == gen::Status::Ok &&
                  nav.phi > T(0) && nav.phi < T(1);
  if (!ok) std::printf("exercise<%s> failed\n", sizeof(T) == 4 ? "float" : "double");
  return ok ? 0 : 1;
}

}  // namespace

int main() {
  const int rc = ltlc_generated_selftest_main();
  return rc + exercise<float>() + exercise<double>();
}
