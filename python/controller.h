// A Python controller as a method of its own (docs/python.md, "Your own controller"): a NominalInput
// (sim/nominal_input.h) that hands the state of each step to a Python callable and takes its return as
// the nominal input; the scenario's safety filter and guidance apply over it as over any method.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall::python {

void add_controller(pybind11::module_& m);  // the ControllerState class

// One run of `controller` on `scenario` for `steps` steps, keeping every `save_every`-th frame; the GIL is
// held throughout (the controller is Python). `neighbour_range`: state.neighbours lists the pairs within it.
// A bad return, or an exception in the controller, stops the run: SimulationError naming the step, the
// controller's own exception as its cause.
RunResult simulate_controller(const Scenario& scenario, const pybind11::object& controller,
                              const std::string& name, int steps, int save_every, double neighbour_range,
                              const pybind11::object& progress);

}  // namespace polywall::python
