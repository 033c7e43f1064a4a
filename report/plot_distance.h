// The relative-distance plot of one tracked robot under one method (lower parts of the paper's Figs. 7,
// 9 and 10): distance to each neighbour in N_i, the signed distance to the nearest wall, and dashed
// lines at the collision distances 2r and r.
#pragma once

#include <vector>

#include "report/plot_spec.h"
#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall::report {

// `share` are the same robot's series under the other methods; the y axis covers them too, so plots
// placed side by side compare at a glance.
PlotSpec distance_plot(const Scenario& scenario, const std::string& name, const TrackedSeries& tracked,
                       const std::vector<const TrackedSeries*>& share = {});

}  // namespace polywall::report
