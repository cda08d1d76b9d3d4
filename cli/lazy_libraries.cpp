// NLopt and METIS for the `ltlc` executable, loaded on first use.
//
// Start-up time: Debian ships both only as shared libraries, and as DT_NEEDED
// entries the dynamic loader maps and relocates them in every process, though
// only `sweep --falsify` calls NLopt and only a METIS ordering in CHOLMOD (which
// SPQR's default COLAMD ordering never asks for) calls METIS.  NLopt is linked
// with -z now, so its 225 PLT slots are bound at load time: the two libraries
// were 0.21 M of the 1.55 M instructions of `ltlc translate -f p` and about 20 of
// its 200 page faults (docs/benchmarks.md, "Start-up").  The executable links
// these forwarders instead (cli/CMakeLists.txt, LTLC_LAZY_LIBRARIES): each opens
// its library with dlopen at its first call and calls the library's function
// with the same arguments, so every result is the library's.  The library and
// test targets still link NLopt and METIS directly.
//
// A function the executable starts to use without a forwarder here is an
// undefined reference at link time, not a silent return of the DT_NEEDED entry.
#include <dlfcn.h>
#include <nlopt.h>

#include <cstdio>
#include <cstdlib>

namespace {

// The library's handle, opened once (thread-safe: a function-local static).
// A library that cannot be loaded ends the process with the loader's message
// and exit status 2 (an error), as a missing DT_NEEDED library would have at
// start-up; it cannot be reported as an exception, since METIS is called from
// CHOLMOD's C code.
void* library(const char* soname) {
  void* handle = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    std::fprintf(stderr, "ltlc: error: cannot load %s: %s\n", soname, ::dlerror());
    std::_Exit(2);
  }
  return handle;
}

void* nlopt_library() {
  static void* const handle = library(LTLC_NLOPT_SONAME);
  return handle;
}

void* metis_library() {
  static void* const handle = library(LTLC_METIS_SONAME);
  return handle;
}

template <typename F>
F resolve(void* handle, const char* name) {
  void* symbol = ::dlsym(handle, name);
  if (symbol == nullptr) {
    std::fprintf(stderr, "ltlc: error: %s\n", ::dlerror());
    std::_Exit(2);
  }
  return reinterpret_cast<F>(symbol);
}

}  // namespace

// The function `name` of the library, resolved at its first call.
#define LTLC_LAZY(lib, name) \
  static const auto fn = resolve<decltype(&name)>(lib##_library(), #name)

extern "C" {

// METIS 5's API (metis.h, which Debian's runtime package does not install):
// every argument is a pointer to the library's idx_t, so the forwarders do not
// depend on its width.
int METIS_NodeND(void* nvtxs, void* xadj, void* adjncy, void* vwgt, void* options, void* perm,
                 void* iperm);
int METIS_ComputeVertexSeparator(void* nvtxs, void* xadj, void* adjncy, void* vwgt,
                                 void* options, void* sepsize, void* part);

int METIS_NodeND(void* nvtxs, void* xadj, void* adjncy, void* vwgt, void* options, void* perm,
                 void* iperm) {
  LTLC_LAZY(metis, METIS_NodeND);
  return fn(nvtxs, xadj, adjncy, vwgt, options, perm, iperm);
}

int METIS_ComputeVertexSeparator(void* nvtxs, void* xadj, void* adjncy, void* vwgt,
                                 void* options, void* sepsize, void* part) {
  LTLC_LAZY(metis, METIS_ComputeVertexSeparator);
  return fn(nvtxs, xadj, adjncy, vwgt, options, sepsize, part);
}

// NLopt's C API (nlopt.h), as far as nlopt.hpp's wrappers in pipeline/falsify.cpp use it.
nlopt_opt nlopt_create(nlopt_algorithm algorithm, unsigned n) {
  LTLC_LAZY(nlopt, nlopt_create);
  return fn(algorithm, n);
}

void nlopt_destroy(nlopt_opt opt) {
  LTLC_LAZY(nlopt, nlopt_destroy);
  fn(opt);
}

unsigned nlopt_get_dimension(const nlopt_opt opt) {
  LTLC_LAZY(nlopt, nlopt_get_dimension);
  return fn(opt);
}

const char* nlopt_get_errmsg(nlopt_opt opt) {
  LTLC_LAZY(nlopt, nlopt_get_errmsg);
  return fn(opt);
}

nlopt_result nlopt_optimize(nlopt_opt opt, double* x, double* opt_f) {
  LTLC_LAZY(nlopt, nlopt_optimize);
  return fn(opt, x, opt_f);
}

nlopt_result nlopt_set_force_stop(nlopt_opt opt, int val) {
  LTLC_LAZY(nlopt, nlopt_set_force_stop);
  return fn(opt, val);
}

nlopt_result nlopt_set_initial_step(nlopt_opt opt, const double* dx) {
  LTLC_LAZY(nlopt, nlopt_set_initial_step);
  return fn(opt, dx);
}

nlopt_result nlopt_set_lower_bounds(nlopt_opt opt, const double* lb) {
  LTLC_LAZY(nlopt, nlopt_set_lower_bounds);
  return fn(opt, lb);
}

nlopt_result nlopt_set_upper_bounds(nlopt_opt opt, const double* ub) {
  LTLC_LAZY(nlopt, nlopt_set_upper_bounds);
  return fn(opt, ub);
}

nlopt_result nlopt_set_maxeval(nlopt_opt opt, int maxeval) {
  LTLC_LAZY(nlopt, nlopt_set_maxeval);
  return fn(opt, maxeval);
}

nlopt_result nlopt_set_min_objective(nlopt_opt opt, nlopt_func f, void* f_data) {
  LTLC_LAZY(nlopt, nlopt_set_min_objective);
  return fn(opt, f, f_data);
}

void nlopt_set_munge(nlopt_opt opt, nlopt_munge munge_on_destroy, nlopt_munge munge_on_copy) {
  LTLC_LAZY(nlopt, nlopt_set_munge);
  fn(opt, munge_on_destroy, munge_on_copy);
}

nlopt_result nlopt_set_population(nlopt_opt opt, unsigned pop) {
  LTLC_LAZY(nlopt, nlopt_set_population);
  return fn(opt, pop);
}

nlopt_result nlopt_set_xtol_rel(nlopt_opt opt, double tol) {
  LTLC_LAZY(nlopt, nlopt_set_xtol_rel);
  return fn(opt, tol);
}

void nlopt_srand(unsigned long seed) {
  LTLC_LAZY(nlopt, nlopt_srand);
  fn(seed);
}

}  // extern "C"
