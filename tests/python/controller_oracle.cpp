// The reference for ltlc.Controller (test_controller.py): the generated C++ controller of
// a spec (`ltlc codegen`, namespace = spec stem) driven through a sequence read from
// standard input, one sampling instant per line, as a robot loop drives it
// (docs/codegen.md, "The generated API").
//
//   argv[1]      loizou2004 | timer3
//   first line   the run's start x0 (2m numbers): γ_ref = reference_gamma(x0)
//   each line    t  x (2m)  timers (T)  t'  x' (2m)
//   prints       obs next controllers free edge status  u(x, t) (2m)  u(x', t') (2m)
//                φ(x)  ∇φ(x) (2m)       (numbers as %.17g)
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "loizou2004_controller.h"
#include "timer3_controller.h"

namespace {

template <class G>
int drive() {
  using X = std::array<double, G::kDimension>;
  auto read = [](auto& a) {
    for (double& v : a)
      if (!(std::cin >> v)) return false;
    return true;
  };
  X x0{};
  if (!read(x0)) return 2;
  const double gamma_ref = G::reference_gamma(x0);
  typename G::Controller sup;
  typename G::template Fader<double> fader;
  typename G::Bits active = 0;
  auto u2_star = [&](const X& x, double t) { return fader.apply(t, G::secondary(active, x)); };
  auto velocity = [&](const X& x, double t) {
    const auto nav = G::navigation(x, gamma_ref);
    return G::global_control(x, nav.phi, nav.grad, u2_star(x, t));
  };
  auto print = [](const X& v) {
    for (double e : v) std::printf(" %.17g", e);
  };
  for (;;) {
    double t = 0, tp = 0;
    X x{}, xp{};
    std::array<double, G::kNumTimers> timers{};
    if (!(std::cin >> t)) break;
    if (!read(x) || !read(timers) || !(std::cin >> tp) || !read(xp)) return 2;
    const typename G::Bits obs = G::observe(x, timers);
    const X before = u2_star(x, t);
    const typename G::StepResult r = sup.step(obs);
    active = r.controllers;
    fader.set_active(active, t, before);
    std::printf("%u %u %u %u %u %u", static_cast<unsigned>(obs), static_cast<unsigned>(r.next),
                static_cast<unsigned>(r.controllers), static_cast<unsigned>(r.free),
                static_cast<unsigned>(r.edge), static_cast<unsigned>(r.status));
    print(velocity(x, t));
    print(velocity(xp, tp));
    const auto nav = G::navigation(x, gamma_ref);
    std::printf(" %.17g", nav.phi);
    print(nav.grad);
    std::printf("\n");
  }
  return 0;
}

// Adapters: the generated namespaces as types, so that one template drives both.
#define LTLC_ORACLE_ADAPTER(NS)                                                  \
  struct NS##_api {                                                              \
    static constexpr std::size_t kDimension = NS::kDimension;                    \
    static constexpr std::size_t kNumTimers = NS::kNumTimers;                    \
    using Bits = NS::Bits;                                                       \
    using Controller = NS::Controller;                                           \
    using StepResult = NS::StepResult;                                           \
    template <class T>                                                           \
    using Fader = NS::Fader<T>;                                                  \
    template <class A>                                                           \
    static double reference_gamma(const A& x) {                                  \
      return NS::reference_gamma(x);                                             \
    }                                                                            \
    template <class A>                                                           \
    static auto navigation(const A& x, double g) {                               \
      return NS::navigation(x, g);                                               \
    }                                                                            \
    template <class A>                                                           \
    static auto secondary(Bits b, const A& x) {                                  \
      return NS::secondary(b, x);                                                \
    }                                                                            \
    template <class A, class B>                                                  \
    static auto global_control(const A& x, double phi, const A& g, const B& u) { \
      return NS::global_control(x, phi, g, u);                                   \
    }                                                                            \
    template <class A, class B>                                                  \
    static Bits observe(const A& x, const B& timers) {                           \
      return NS::observe(x, timers);                                             \
    }                                                                            \
  };

LTLC_ORACLE_ADAPTER(loizou2004)
LTLC_ORACLE_ADAPTER(timer3)

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  if (std::strcmp(argv[1], "loizou2004") == 0) return drive<loizou2004_api>();
  if (std::strcmp(argv[1], "timer3") == 0) return drive<timer3_api>();
  return 2;
}
