// The metrics of a run polywall did not simulate (an imported trajectory: store/imported.h), measured
// from its positions alone by the recorder every run uses (sim/metrics.h), with the same passes a run's
// step makes: so a run's own trajectory read back gives its metrics, series and tracked distances to the
// bit (docs/scenarios.md, "Your own method").
#pragma once

#include <string>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall {

// `trajectory` holds every step 0..K (K = its frames - 1) of the scenario's swarm. The run's
// metrics need no inputs: the pressure and the filter's correction are missing (has_pressure and
// has_safety false), its tunable parameters 0. RunResult::method is polygon_wall as a label only.
RunResult replay_trajectory(const Scenario& scenario, Trajectory trajectory, const std::string& name);

}  // namespace polywall
