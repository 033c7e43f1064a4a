// The Python view of one method's run (sim/run.h's RunResult): numpy arrays over its own memory.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall::python {

struct PyResult {
  RunResult run;
  pybind11::object metrics;                  // dict with metrics.json's keys, made once
  std::shared_ptr<const Scenario> scenario;  // what it ran, for save_run
};

void add_result(pybind11::module_& m);  // the Result class
pybind11::object make_result(const Scenario& scenario, RunResult run);

}  // namespace polywall::python
