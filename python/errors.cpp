#include <pybind11/pybind11.h>

#include "python/bindings.h"
#include "scenario/error.h"

namespace py = pybind11;

namespace polywall::python {

void add_errors(py::module_& m) {
  // polywall's two kinds of error (sim/error.h) become these as they leave any binding, message unchanged:
  // what the command line would exit 2 with is a ScenarioError, what it would exit 1 with a SimulationError.
  py::register_exception<InputError>(m, "ScenarioError", PyExc_ValueError).doc() =
      "Bad input: a scenario or sweep file that does not parse or validate, an unknown value path or "
      "method, an unwritable output folder. The message is the command line's: 'FILE: JSON.PATH: what "
      "was expected'.";
  py::register_exception<RuntimeError>(m, "SimulationError", PyExc_RuntimeError).doc() =
      "The work itself failed: a run whose inputs ran away (gains too large for a stable step), runs of "
      "a sweep that failed, a disk that filled up.";
}

}  // namespace polywall::python
