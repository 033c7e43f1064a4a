// The choice every simulating command makes the same way: which methods (the run store checks the fit).
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace polywall::app {

// "--method potential|polygon_wall|both" against what the scenario defines. InputError otherwise.
std::vector<Method> select_methods(const Scenario& scenario, const std::string& choice);

}  // namespace polywall::app
