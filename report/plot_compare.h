// Comparison plots: every method's swarm-wide series on one axis, one colour per method.
#pragma once

#include <vector>

#include "report/plot_spec.h"
#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall::report {

// The closest robot pair at each step, with the contact distance 2r.
PlotSpec min_pair_plot(const Scenario& scenario, const std::vector<const RunResult*>& runs);
// The closest robot to any wall at each step (signed), with the contact distance r.
PlotSpec min_wall_plot(const Scenario& scenario, const std::vector<const RunResult*>& runs);
// The RMS deviation from the lattice over formation edges at each step.
PlotSpec formation_plot(const Scenario& scenario, const std::vector<const RunResult*>& runs);

}  // namespace polywall::report
