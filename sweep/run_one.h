// One run of a sweep: simulate the planned scenario and make its metrics.json record.
#pragma once

#include <nlohmann/json.hpp>

#include "sweep/plan.h"

namespace polywall::sweep {

// Simulates `run` (single-threaded, so its bits never depend on how many run at once) and returns its
// metrics.json: the metrics of `polywall run` plus "status" ("ok", or "diverged" with
// "diverged_step" and no metrics) and "seconds". With a `trajectory_npy` path, the run keeps every
// `save_every`-th state and writes them there (atomically, polywall run's trajectory.npy) before
// returning, unless it diverged; without one it keeps only its first and last states.
nlohmann::json simulate_run(const PlannedRun& run, const std::string& trajectory_npy = "",
                            int save_every = 1);

}  // namespace polywall::sweep
