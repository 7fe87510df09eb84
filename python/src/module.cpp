// hdmm._core: the C++ library's configs and runs for the Python package `hdmm`
// (python/hdmm/__init__.py re-exports it).
#include <exception>

#include "bindings.hpp"
#include "hdmm/io/config_error.hpp"
#include "hdmm/support/version.hpp"

namespace hdmm::python {

py::str pyText(const std::string& text) {
  PyObject* s = PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace");
  if (!s) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(s);
}

void checkPythonSignals() {
  const py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

py::array view(const std::shared_ptr<const void>& owner, const double* first, std::size_t rows,
               std::size_t row_stride, std::size_t columns) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(rows)};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(row_stride)};
  if (columns > 0) {
    shape.push_back(static_cast<py::ssize_t>(columns));
    strides.push_back(static_cast<py::ssize_t>(sizeof(double)));
  }
  py::array out;
  if (rows == 0) {
    out = py::array(py::dtype::of<double>(), shape, strides);
  } else {
    const py::capsule base(new std::shared_ptr<const void>(owner),
                           [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
    out = py::array(py::dtype::of<double>(), shape, strides, first, base);
  }
  out.attr("setflags")(py::arg("write") = false);
  return out;
}

namespace {

// hdmm.ConfigError, created once and kept for the life of the process (a module-level type).
PyObject* config_error_type = nullptr;

constexpr const char* kConfigErrorDoc =
    "Bad input in a config, with the CLI's one-line message (str(error) and .message) and its "
    "parts where the message has them (else None): .file, .line and .column (1-based), .key "
    "(the key path), .value (as the message shows it) and .expected.";

void defineConfigError(py::module_& m) {
  py::dict defaults;
  for (const char* attr : {"message", "file", "line", "column", "key", "value", "expected"})
    defaults[attr] = py::none();
  config_error_type = PyErr_NewExceptionWithDoc("hdmm.ConfigError", kConfigErrorDoc,
                                                PyExc_ValueError, defaults.ptr());
  if (!config_error_type) throw py::error_already_set();
  m.add_object("ConfigError", py::handle(config_error_type));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      const ConfigErrorParts& parts = e.parts();
      const py::str message = pyText(e.what());
      py::object error = py::reinterpret_borrow<py::object>(config_error_type)(message);
      const auto text = [](const std::string& s) -> py::object {
        return s.empty() ? py::object(py::none()) : py::object(pyText(s));
      };
      const auto number = [](int n) -> py::object {
        return n > 0 ? py::object(py::int_(n)) : py::object(py::none());
      };
      error.attr("message") = message;
      error.attr("file") = text(parts.file);
      error.attr("line") = number(parts.line);
      error.attr("column") = number(parts.column);
      error.attr("key") = text(parts.key);
      error.attr("value") = text(parts.value);
      error.attr("expected") = text(parts.expected);
      PyErr_SetObject(config_error_type, error.ptr());
    }
  });
}

}  // namespace
}  // namespace hdmm::python

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "The C++ core of hdmm: configs validated by the CLI's loader, studies, motions and "
      "selections.";
  m.attr("__version__") = hdmm::version();
  m.def("git_commit", &hdmm::gitCommit, "The git commit hdmm was built from (or 'unknown').");
  hdmm::python::defineConfigError(m);
  hdmm::python::bindConfig(m);
  hdmm::python::bindRuns(m);
  hdmm::python::bindSelect(m);
  hdmm::python::bindEmla(m);
}
