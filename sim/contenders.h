// Running a scenario's contenders (docs/scenarios.md, "Contenders"): each one as the scenario it amounts
// to (contender_scenario), side by side, as simulate_methods runs methods.
#pragma once

#include <functional>
#include <vector>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall {

// Each contender of `contenders` (a scenario's, in its order) simulated with the options `options_for`
// gives it (its sink, its progress, its navigation field), one thread each when `threads` > 1 (0: one per
// core), the threads beyond one per contender shared out and splitting each one's steps. Results come in
// the order of `contenders`, each with RunResult::contender set, identical whatever the thread count and
// to the run of contender_scenario with the contender's method alone. Throws SimulationError (the first
// contender's failure, named) after every thread has stopped.
std::vector<RunResult> simulate_contenders(const Scenario& scenario, const std::vector<Contender>& contenders,
                                           const std::function<RunOptions(const Contender&)>& options_for,
                                           int threads = 0);

}  // namespace polywall
