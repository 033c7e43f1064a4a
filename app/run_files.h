// What `polywall run` leaves in its folder, and reading it back: DIR/<method>/{trajectory.npy,
// metrics.json, tracked.csv} and DIR/summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/run.h"
#include "sim/scenario.h"

namespace polywall::app {

// NumPy .npy 1.0, float64, C order, shape (frames, N, 2).
void write_trajectory_npy(const std::string& path, const RunResult& run);
// One row per step: step, then d<id>_<neighbour> for each neighbour and d<id>_wall per tracked robot.
void write_tracked_csv(const std::string& path, const RunResult& run);
// Writes every file of every run, each atomically, and DIR/summary.json last.
void write_run_outputs(const std::string& dir, const Scenario& scenario, const std::vector<RunResult>& runs);

// The trajectory a previous `polywall run` left in DIR for this very scenario (same hash), or nothing
// when there is none or it was made from another scenario. A damaged file is an InputError.
std::optional<RunResult> load_run_trajectory(const std::string& dir, const Scenario& scenario, Method method);

}  // namespace polywall::app
