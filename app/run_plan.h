// The choice every simulating command makes the same way: which methods (the run store checks the fit).
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace polywall::app {

// "--method potential|polygon_wall|both" against what the scenario defines. InputError otherwise.
std::vector<Method> select_methods(const Scenario& scenario, const std::string& choice);

// The contenders a simulating command runs: `--contenders a,b,c` (those, in that order; empty: all of
// them, in the scenario's order), of those the ones running `--method` unless it is "both". InputError
// naming the option when a name is unknown or nothing is left.
std::vector<Contender> select_contenders(const Scenario& scenario, const std::string& method_choice,
                                         const std::string& names);

}  // namespace polywall::app
