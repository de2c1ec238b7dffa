// The compiled part of the Python module: `repose._core`, which `repose/__init__.py` re-exports.
// Errors become Python exceptions with the command line's messages: repose.InputError (a
// ValueError) for bad input, repose.SimulationError (a RuntimeError) for a run that went wrong,
// repose.Stopped (a RuntimeError) for a call stopped by its progress callback.
#include "dem/errors.hpp"
#include "dem/state_stream.hpp"
#include "python/bindings.hpp"

namespace repose::python {

void bind_errors(py::module_& m) {
  static py::exception<InputError> input(m, "InputError", PyExc_ValueError);
  static py::exception<SimulationError> simulation(m, "SimulationError", PyExc_RuntimeError);
  static py::exception<Interrupted> stopped(m, "Stopped", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input(e.what());
    } catch (const SimulationError& e) {
      simulation(e.what());
    } catch (const Interrupted& e) {
      stopped(e.what());
    } catch (const StateError& e) {
      input(e.what());
    }
  });
}

}  // namespace repose::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "repose: angle-of-repose DEM simulation and friction calibration (compiled part)";
  using namespace repose::python;
  bind_errors(m);
  bind_scenario(m);
  bind_run(m);
  bind_studies(m);
  bind_measure(m);
}
