#pragma once
/// \file
/// What every part of the Python module shares: the lock around BuDDy and the formula
/// table, objects that are destroyed under it, diagnostics as Python objects and the
/// exceptions that carry them.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "frontend/diagnostic.h"
#include "runtime/ltlc_runtime.h"

// Δ vectors (runtime::WideBits, 64·W bits) are Python ints both ways, as the 64-bit
// vectors were: bit i is predicate i.  A negative int or one of more than 64·W bits does
// not convert (a cast_error, which the callers turn into a ValueError).
namespace pybind11::detail {
template <unsigned W>
struct type_caster<ltlc::runtime::WideBits<W>> {
  PYBIND11_TYPE_CASTER(ltlc::runtime::WideBits<W>, const_name("int"));

  bool load(handle src, bool) {
    if (!src || !PyLong_Check(src.ptr()) || PyBool_Check(src.ptr())) return false;
    object v = reinterpret_borrow<object>(src);
    if (v < int_(0)) return false;
    const object shift = int_(64);
    ltlc::runtime::WideBits<W> r;
    for (unsigned k = 0; k < W; ++k) {
      r.w[k] = PyLong_AsUnsignedLongLongMask(v.ptr());
      if (PyErr_Occurred()) throw error_already_set();
      v = reinterpret_steal<object>(PyNumber_Rshift(v.ptr(), shift.ptr()));
      if (!v) throw error_already_set();
    }
    if (v.cast<bool>()) return false;  // more bits than the vector has
    value = r;
    return true;
  }

  static handle cast(const ltlc::runtime::WideBits<W>& b, return_value_policy, handle) {
    const object shift = int_(64);
    object r = int_(0);
    for (unsigned k = W; k-- > 0;) {
      r = reinterpret_steal<object>(PyNumber_Lshift(r.ptr(), shift.ptr()));
      if (!r) throw error_already_set();
      const object word = reinterpret_steal<object>(PyLong_FromUnsignedLongLong(b.w[k]));
      r = reinterpret_steal<object>(PyNumber_Or(r.ptr(), word.ptr()));
      if (!r) throw error_already_set();
    }
    return r.release();
  }
};
}  // namespace pybind11::detail

namespace ltlc::python {

namespace py = pybind11;

/// BuDDy's package and the formula table are process-wide and not thread-safe
/// (docs/architecture.md, "Threads"): every call that touches a formula, an automaton or
/// a spec, and every destruction of one, holds this lock.  Calls that run long release the
/// GIL while they hold it, so other Python threads go on; code that holds the lock never
/// takes the GIL (which would deadlock against a thread that holds the GIL and waits for
/// the lock).  Recursive: destroying a wrapper inside a locked call is allowed.
std::recursive_mutex& symbolic_mutex();

/// Deletes under the lock (the Python garbage collector may drop a formula at any time).
struct SymbolicDeleter {
  template <class T>
  void operator()(T* p) const noexcept {
    std::lock_guard<std::recursive_mutex> lock(symbolic_mutex());
    delete p;
  }
};

template <class T, class... Args>
std::shared_ptr<T> make_symbolic(Args&&... args) {
  return std::shared_ptr<T>(new T(std::forward<Args>(args)...), SymbolicDeleter{});
}

/// Runs `f` without the GIL and with the lock: for translations and compilations.  `f`
/// must not touch Python objects.
template <class F>
auto locked_without_gil(F&& f) -> decltype(f()) {
  py::gil_scoped_release release;
  std::lock_guard<std::recursive_mutex> lock(symbolic_mutex());
  return f();
}

/// Runs `f` with the lock, keeping the GIL: for short calls.
template <class F>
auto locked(F&& f) -> decltype(f()) {
  std::lock_guard<std::recursive_mutex> lock(symbolic_mutex());
  return f();
}

/// The exception types of the module (created in module.cpp): ltlc.Error and its
/// subclasses SpecError and FormulaError; each instance has `diagnostics` (a list of
/// ltlc.Diagnostic) and `text` (their rendering, file:line:column first).
struct Exceptions {
  py::object error, spec_error, formula_error;
};
Exceptions& exceptions();

/// Raises `type` with the diagnostics (the errors first in the message).
[[noreturn]] void raise_diagnostics(const py::object& type, const Diagnostics& diags);

/// A Python list of ltlc.Diagnostic.
py::list diagnostic_list(const Diagnostics& diags);

void bind_diagnostics(py::module_& m);
void bind_formulas(py::module_& m);
void bind_spec(py::module_& m);
void bind_task(py::module_& m);
void bind_run(py::module_& m);
void bind_check(py::module_& m);
void bind_controller(py::module_& m);
void bind_sweep(py::module_& m);

/// Parses a JSON text into Python objects (json.loads).
py::object json_loads(const std::string& text);

}  // namespace ltlc::python
