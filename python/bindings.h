// The Python module's pieces (python/*.cpp), each adding its names to the module. A thin layer: every
// computation is sim/'s; these files only convert arguments, results and errors.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "scenario/scenario.h"

namespace polywall::python {

// A validated scenario together with the JSON text it was parsed from, so with_values can edit and
// re-validate it exactly as a sweep does.
struct PyScenario {
  Scenario scenario;
  std::string text;
};

void add_errors(pybind11::module_& m);    // python/errors.cpp: ScenarioError, SimulationError
void add_scenario(pybind11::module_& m);  // python/scenario_binding.cpp
void add_simulate(pybind11::module_& m);  // python/simulate_binding.cpp
void add_sweep(pybind11::module_& m);     // python/sweep_binding.cpp

}  // namespace polywall::python
