// Choices every simulating command makes the same way: which methods, and whether the run fits.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario.h"

namespace polywall::app {

// "--method potential|polygon_wall|both" against what the scenario defines. InputError otherwise.
std::vector<Method> select_methods(const Scenario& scenario, const std::string& choice);

// Refuses, before any work, a run whose memory (and, when `out_dir` is not empty, disk) needs exceed what
// the machine has, and says which --save-every would fit. InputError.
void check_resources(const Scenario& scenario, int steps, int save_every, size_t methods,
                     const std::string& out_dir);

}  // namespace polywall::app
