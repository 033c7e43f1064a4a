#include <pybind11/pybind11.h>

#include "python/bindings.h"
#include "sim/run.h"
#include "sim/scenario.h"

namespace py = pybind11;

namespace polywall::python {

void add_errors(py::module_& m) {
  // The C++ exceptions become these as they leave any binding, message unchanged.
  py::register_exception<ScenarioError>(m, "ScenarioError", PyExc_ValueError).doc() =
      "Bad input: a scenario that does not parse or validate, an unknown value path or method. The "
      "message is the command line's: 'FILE: JSON.PATH: what was expected'.";
  py::register_exception<SimulationError>(m, "SimulationError", PyExc_RuntimeError).doc() =
      "A run that cannot go on, e.g. one whose inputs ran away (gains too large for a stable step).";
}

}  // namespace polywall::python
