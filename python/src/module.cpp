// The extension module ltlc._ltlc: the pipeline library as Python objects
// (docs/python.md).  The package python/ltlc/__init__.py re-exports it and adds the
// notebook displays and the NumPy column checks of `check`.
#include <string>
#include <vector>

#include "frontend/diagnostic.h"
#include "python/src/common.h"

namespace ltlc::python {

std::recursive_mutex& symbolic_mutex() {
  static std::recursive_mutex m;
  return m;
}

Exceptions& exceptions() {
  static Exceptions* e = new Exceptions();  // never destroyed: Python owns the types
  return *e;
}

namespace {

/// One located diagnostic as the Python side sees it (positions 1-based, 0 = none).
struct PyDiagnostic {
  std::string code, severity, file, message, text;
  std::uint64_t line = 0, column = 0, end_line = 0, end_column = 0;
  std::vector<std::string> notes;
};

PyDiagnostic to_python(const Diagnostic& d) {
  PyDiagnostic p;
  p.code = d.code;
  p.severity = to_string(d.severity);
  p.message = d.message;
  p.text = render_text(d);
  if (d.range.valid()) {
    const SourceFile& f = *d.range.file;
    p.file = f.name();
    const SourceFile::Position b = f.position(d.range.begin);
    const SourceFile::Position e = f.position(d.range.end);
    p.line = f.display_line(b.line);
    p.column = b.column;
    p.end_line = f.display_line(e.line);
    p.end_column = e.column;
  }
  for (const Note& n : d.notes) p.notes.push_back(n.message);
  return p;
}

}  // namespace

py::list diagnostic_list(const Diagnostics& diags) {
  py::list out;
  for (const Diagnostic& d : diags) out.append(py::cast(to_python(d)));
  return out;
}

void raise_diagnostics(const py::object& type, const Diagnostics& diags) {
  // Errors first: the message of the exception is the first error.
  Diagnostics ordered;
  for (const Diagnostic& d : diags)
    if (d.severity == Severity::Error) ordered.add(d);
  for (const Diagnostic& d : diags)
    if (d.severity != Severity::Error) ordered.add(d);
  const std::string text = render_text(ordered);
  py::object exc = type(py::str(text.empty() ? std::string("error") : text));
  exc.attr("diagnostics") = diagnostic_list(ordered);
  exc.attr("text") = py::str(text);
  PyErr_SetObject(type.ptr(), exc.ptr());
  throw py::error_already_set();
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(py::str(text));
}

void bind_diagnostics(py::module_& m) {
  py::class_<PyDiagnostic>(m, "Diagnostic",
                           "A located problem in the input: code (a kebab-case identifier of "
                           "docs/cli.md's catalog), severity, file, 1-based line and column "
                           "(0 when the problem has no location), message, notes, and text "
                           "(rendered as file:line:column: error: message [code] with the "
                           "source line and a caret).")
      .def_readonly("code", &PyDiagnostic::code)
      .def_readonly("severity", &PyDiagnostic::severity)
      .def_readonly("file", &PyDiagnostic::file)
      .def_readonly("line", &PyDiagnostic::line)
      .def_readonly("column", &PyDiagnostic::column)
      .def_readonly("end_line", &PyDiagnostic::end_line)
      .def_readonly("end_column", &PyDiagnostic::end_column)
      .def_readonly("message", &PyDiagnostic::message)
      .def_readonly("notes", &PyDiagnostic::notes)
      .def_readonly("text", &PyDiagnostic::text)
      .def("__str__", [](const PyDiagnostic& d) { return d.text; })
      .def("__repr__", [](const PyDiagnostic& d) {
        return "<ltlc.Diagnostic " + d.severity + " [" + d.code + "] " +
               (d.line
                    ? d.file + ":" + std::to_string(d.line) + ":" + std::to_string(d.column) + ": "
                    : std::string()) +
               d.message + ">";
      });

  Exceptions& e = exceptions();
  e.error = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "ltlc.Error",
      "A problem in the input. Attributes: diagnostics (list of ltlc.Diagnostic) and text "
      "(their rendering).",
      PyExc_Exception, nullptr));
  e.spec_error = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "ltlc.SpecError", "A spec that does not load or check.", e.error.ptr(), nullptr));
  e.formula_error = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "ltlc.FormulaError", "A formula, word or automaton that does not parse.", e.error.ptr(),
      nullptr));
  m.attr("Error") = e.error;
  m.attr("SpecError") = e.spec_error;
  m.attr("FormulaError") = e.formula_error;
}

}  // namespace ltlc::python

PYBIND11_MODULE(_ltlc, m) {
  namespace lp = ltlc::python;
  m.doc() =
      "ltlc: multi-robot LTL motion tasks compiled into correct-by-construction controllers "
      "(Loizou & Kyriakopoulos, CDC 2004), as Python objects.";
  m.attr("__version__") = LTLC_VERSION_STRING;
  // API misuse in the libraries is InvalidArgument: a ValueError for Python.
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ltlc::InvalidArgument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  lp::bind_diagnostics(m);
  lp::bind_formulas(m);
  lp::bind_spec(m);
  lp::bind_task(m);
  lp::bind_run(m);
  lp::bind_check(m);
  lp::bind_controller(m);
  lp::bind_sweep(m);
}
