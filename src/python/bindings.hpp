// The parts of the Python module `repose._core`, one function per file that adds its classes
// and functions to the module.
#pragma once

#include <pybind11/pybind11.h>

namespace repose::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_scenario(py::module_& m);
void bind_run(py::module_& m);
void bind_studies(py::module_& m);
void bind_measure(py::module_& m);

}  // namespace repose::python
