// The files of one method's run, one function each way; store/store.h puts them together.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall::store {

// DIR/<contender>: the folder of one contender's run.
std::string contender_dir(const std::string& dir, const std::string& contender);

// The contender `run` is the run of: the scenario's contender of its name, or, for a run without one
// (simulate() alone), the scenario's control under the method's name; a run named after no contender of the
// scenario (a Python controller's), the scenario's control under the run's name.
Contender run_contender(const Scenario& scenario, const RunResult& run);

// metrics.json's object for one run: the run's header (scenario, hash, method, robots, steps,
// save_every, seconds) and every entry of the metrics table at its key (a missing value is null; a group
// none of whose metrics applies is null as a whole).
nlohmann::json metrics_to_json(const Scenario& scenario, const RunResult& run);

// The run metrics.json at `path` describes (method, steps, save_every, seconds, metrics), or nothing when
// it was made from another scenario (another hash; `any_scenario` reads it whatever its hash). InputError
// when it is not a polywall metrics.json.
std::optional<RunResult> read_run_header(const std::string& path, const Scenario& scenario, Method method,
                                         bool any_scenario = false);
// The trajectory of `run`'s steps and save_every for the scenario's N, mapped from trajectory.npy (a
// NumPy .npy 1.0 float64 C-order (frames, N, 2) array: store/npy.h). InputError when its shape or size is
// not that.
void read_trajectory_npy(const std::string& path, const Scenario& scenario, RunResult& run);
// run.tracked and run.series from their CSV files (written by store/step_csv.h), which must hold
// run.steps + 1 rows. InputError otherwise.
void read_tracked_csv(const std::string& path, RunResult& run);
void read_series_csv(const std::string& path, RunResult& run);

// pressure.npy: the MPS pressure of each kept frame, float64, C order, shape (frames, N); frame f is
// trajectory.npy's frame f. Only a run with control.collision.law = mps has one.
void write_pressure_npy(const std::string& path, const RunResult& run);
// run.pressure for run.frames() frames and the scenario's N. InputError when its shape or size is not that.
void read_pressure_npy(const std::string& path, const Scenario& scenario, RunResult& run);
// correction.npy: the safety filter's |u - u_nom| of each kept frame, the same shape and layout; only a run
// with control.safety on has one.
void write_correction_npy(const std::string& path, const RunResult& run);
void read_correction_npy(const std::string& path, const Scenario& scenario, RunResult& run);
// deadlock.npy: the liveness stage's 1 (in an escape) or 0 of each kept frame, the same shape and layout;
// only a run with control.liveness on.
void write_deadlock_npy(const std::string& path, const RunResult& run);
void read_deadlock_npy(const std::string& path, const Scenario& scenario, RunResult& run);

}  // namespace polywall::store
