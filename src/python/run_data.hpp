// One finished run as the Python module holds it: the result, result.json, and the final
// particles in id order (the order of final.csv), which the NumPy arrays view without a copy.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include "pile/protocol.hpp"

namespace repose::python {

namespace py = pybind11;

struct RunData {
  PileResult pile;
  nlohmann::json result;  // result.json
  std::vector<std::string> warnings;
  std::string folder;  // "" when nothing was written
  // The final particles by id (base included): flat arrays the NumPy views share.
  std::vector<double> position, velocity, spin, radius;
  std::vector<std::int32_t> material;
  std::vector<std::uint8_t> frozen;
};

// Takes the run's result and orders its particles by id.
std::shared_ptr<RunData> run_data(PileResult&& pile, nlohmann::json&& result,
                                  std::vector<std::string>&& warnings, std::string folder);

// The Python object for it (a repose.RunResult).
py::object run_result(std::shared_ptr<RunData> data);

}  // namespace repose::python
