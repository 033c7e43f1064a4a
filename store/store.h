// The run store: what a run leaves in its folder, finding it again, and the one policy for how much of a
// trajectory to keep. `polywall run` writes through it; render, report and sweep reuse runs through it,
// so a run made once is found the same way by every command.
//
// One folder per contender (sim/contenders.h), named after it: the method's name for a scenario without
// `contenders`.
//
//   DIR/<contender>/trajectory.npy float64 (floor(K/S)+1, N, 2), C order: positions after 0, S, 2S, ... steps
//   DIR/<contender>/tracked.csv    per step: each tracked robot's distance to its neighbours and to a wall
//   DIR/<contender>/series.csv     per step: the closest pair, the closest wall, the formation RMS error
//   DIR/<contender>/metrics.json   the metrics table (sim/metrics_table.h) with the run's scenario hash
//   DIR/<contender>/pressure.npy   MPS runs only: float64 (floor(K/S)+1, N), the pressure P_i of each frame
//   DIR/<contender>/correction.npy safety-filter runs only: the same shape, |u_i - u_nom_i| of each frame
//   DIR/<contender>/deadlock.npy liveness runs only: the same shape, 1 where a robot is deadlocked, else 0
//   DIR/summary.json             every contender's metrics.json, written last
//
// Every file is written atomically (store/output_file.h); `polywall run` streams trajectory.npy, tracked.csv
// and series.csv as the run goes (store/run_writer.h), and readers map the trajectory (store/npy.h). A run is
// matched to a scenario by its hash.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/run.h"
#include "store/run_files.h"

namespace polywall::store {

// Writes every file of every run (runs of one scenario with the same steps and save_every, their frames
// in memory), each atomically, and DIR/summary.json last, through RunWriter (store/run_writer.h), which
// `polywall run` uses to stream its frames instead. Throws InputError (DIR can't be written) or
// RuntimeError (a write failed midway).
// `keep_other_runs`: DIR/summary.json keeps the entries of runs already there (RunWriter::keep_other_runs).
void write_runs(const std::string& dir, const Scenario& scenario, const std::vector<RunResult>& runs,
                bool keep_other_runs = false);

// The run of `contender` that `polywall run` left in DIR for this very scenario (same hash), with its
// trajectory (mapped from trajectory.npy, not read in: store/npy.h), tracked and per-step series and
// metrics; nothing when there is none, or it was made from another scenario. A damaged or truncated file
// is an InputError that names it.
std::optional<RunResult> find_run(const std::string& dir, const Scenario& scenario,
                                  const Contender& contender);

// The one trajectory stride policy: the largest S dividing every step in `drawn` and `at_most`
// (0: no limit), at least 1. Drawing whole paths at full resolution is at_most = 1.
int save_every_for(const std::vector<int>& drawn, int at_most);

// The memory a command may plan to use: three quarters of what the machine has available, keeping a
// quarter for everything else on it. Sizes read from files are checked against it too.
double memory_budget_bytes();

// Refuses, before any work, a run whose memory (and, when `out_dir` is not empty, disk) needs exceed what
// the machine has, and says which --save-every or --steps would fit. `frames` says where the run keeps
// its frames (estimate_run_bytes). InputError.
// Each contender counts with its own control (contender_scenario): one that adds the MPS law, the filter or
// the navigation field needs more than the scenario's `control` alone would say.
void check_resources(const Scenario& scenario, const std::vector<Contender>& contenders, int steps,
                     int save_every, const std::string& out_dir, FrameStorage frames);

// The memory and disk the contenders' runs need together, each by its own control (estimate_run_bytes).
double contenders_run_bytes(const Scenario& scenario, const std::vector<Contender>& contenders, int steps,
                            int save_every, FrameStorage frames);
double contenders_disk_bytes(const Scenario& scenario, const std::vector<Contender>& contenders, int steps,
                             int save_every);

// Refuses, before any work, simulating the runs of `contenders` (each with its own control) of the whole
// scenario in this command with their frames in memory at `save_every`, as reuse_or_simulate does for the
// runs not in DIR; the message names the `polywall run ... --save-every` into DIR that would fit instead (its
// frames go to files, read back from there). InputError.
void check_fresh_runs(const Scenario& scenario, const std::vector<Contender>& contenders, int save_every,
                      const std::string& dir);

struct ObtainedRuns {
  std::vector<RunResult> runs;      // in the order of the contenders asked for
  std::vector<std::string> reused;  // the contenders found in DIR; the others were simulated or, a method of
                                    // the user's own, read from their files
};

// Each contender's run of the whole scenario at a stride dividing `save_every`: the one in DIR when there
// is one (find_run; its trajectory a view of every `save_every`-th step, so it draws as a fresh run
// would), else simulated in memory with the options `options_for` gives the contender (its steps,
// save_every and sink set here) on `threads`, after check_fresh_runs. Fresh runs are not written.
// A contender whose options hold no navigation field steers by the one stored for it in DIR, or one
// solved here.
ObtainedRuns reuse_or_simulate(const std::string& dir, const Scenario& scenario,
                               const std::vector<Contender>& contenders, int save_every,
                               const std::function<RunOptions(const Contender&)>& options_for,
                               int threads = 0);

// The contenders of `contenders` that reuse_or_simulate would simulate: those without a run in DIR it can
// use.
std::vector<Contender> runs_to_simulate(const std::string& dir, const Scenario& scenario,
                                        const std::vector<Contender>& contenders, int save_every);

}  // namespace polywall::store
