#pragma once
// The parts of the hdmm._core module (module.cpp puts them together). Thin: conversions between
// Python and the library, no physics.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

namespace hdmm::python {

namespace py = pybind11;

void bindConfig(py::module_& m);  // hdmm.Config (config_binding.cpp)
void bindRuns(py::module_& m);    // hdmm.study, hdmm.kinematics (runs_binding.cpp)
void bindSelect(py::module_& m);  // hdmm.select, hdmm.SelectionProblem (select_binding.cpp)
void bindEmla(py::module_& m);    // hdmm.emla (emla_binding.cpp)

// A CancellationCheck for work with the GIL released, called on the calling thread: takes the
// GIL and raises what a pending signal raised (Ctrl-C: KeyboardInterrupt) to stop the work.
void checkPythonSignals();

// Text for Python: the library's messages are UTF-8 (escaped); anything else is replaced.
py::str pyText(const std::string& text);

// A read-only numpy view, without a copy, of `rows` doubles from `first`, `row_stride` bytes
// apart, or of rows x columns doubles when columns > 0 (a row's doubles contiguous): the
// fields of an array of structs. `owner` keeps the memory alive as long as the view lives.
py::array view(const std::shared_ptr<const void>& owner, const double* first, std::size_t rows,
               std::size_t row_stride, std::size_t columns = 0);

}  // namespace hdmm::python
