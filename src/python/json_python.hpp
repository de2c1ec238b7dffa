// JSON values (result.json, calibration.json, a scenario's tables) as Python objects and back:
// objects as dicts, arrays as lists, numbers as int or float (to the last bit), null as None.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace repose::python {

namespace py = pybind11;

py::object to_python(const nlohmann::json& j);

// Dicts, lists and tuples, str, bool, int, float and None; anything else raises
// repose.InputError naming `what`.
nlohmann::json to_json(const py::handle& o, const std::string& what);

}  // namespace repose::python
