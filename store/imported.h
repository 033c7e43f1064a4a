// The runs of a user's own method (docs/scenarios.md, "Your own method"): a contender whose `run` names a
// run folder (polywall.save_run's, or another `polywall run`'s), or whose `trajectory` names a .npy or
// .csv file of positions. Both are checked against the scenario; a trajectory's metrics, series and
// tracked distances are measured by sim/replay.h, as a run's own are.
#pragma once

#include <Eigen/Core>
#include <string>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall::store {

// Largest distance a trajectory's first frame may lie from the scenario's start ("check_start").
inline constexpr double kStartTolerance = 1e-6;

// The run of `contender` (not simulated()): the folder read through the store's readers, its robots and
// steps those of the scenario, its tracked robots the scenario's; or the trajectory read and replayed.
// InputError naming the file and what is wrong (the row or index, what was expected).
RunResult read_own_run(const Scenario& scenario, const Contender& contender);

// The positions of steps 0, S, 2S, ... K of a trajectory file (S = the contender's save_every, which must
// divide the scenario's K), checked: N robots, every kept step up to K present, finite, the start within
// kStartTolerance unless check_start is false. .npy float64 (mapped, not copied) or float32 (frames, N, 2),
// frame f the positions after f*S steps, frames past K ignored; .csv columns step,id,x,y with 1-based ids
// in any order, steps multiples of S.
Trajectory read_trajectory_file(const Scenario& scenario, const Contender& contender);

}  // namespace polywall::store
