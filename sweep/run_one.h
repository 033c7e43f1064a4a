// One run of a sweep: simulate the planned scenario and make its metrics.json record.
#pragma once

#include <nlohmann/json.hpp>

#include "sweep/plan.h"

namespace polywall::sweep {

// Simulates `run` (single-threaded, so its bits never depend on how many run at once) and returns its
// metrics.json: the metrics of `polywall run` plus "status" ("ok", or "diverged" with
// "diverged_step" and no metrics) and "seconds". With `keep_trajectory` the run also writes
// trajectory.npy into `run_folder`.
nlohmann::json simulate_run(const PlannedRun& run, bool keep_trajectory, const std::string& run_folder);

}  // namespace polywall::sweep
