// polywall's sweep engine, for the command line and the Python module alike: plan a sweep file's runs,
// simulate the missing ones (in parallel, resumable, optionally one shard of them), and write the
// tables. DIR layout: plan.json, runs/<2 hex>/<id>/metrics.json, results.csv, timings.csv (sweep/results.h).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "sweep/plan.h"
#include "sweep/sweep_file.h"

namespace polywall::sweep {

// One shard of a plan: the runs with index % count == index.
struct Shard {
  int index = 0;
  int count = 1;
};
// "K/N" with 0 <= K < N; ScenarioError otherwise.
Shard parse_shard(const std::string& text);

struct SweepOptions {
  std::string sweep_file;      // the sweep's JSON file
  std::string out_dir;         // "" for out/sweeps/<name>
  int jobs = 0;                // simulations at once; 0: one per core
  std::optional<Shard> shard;  // only this shard's runs, and no results.csv
  bool force = false;          // simulate again runs that are already done
  // Also keep each run's runs/<ab>/<id>/trajectory.npy, every `save_every`-th state (polywall run's layout).
  // A run done without it (or at another stride) is then not done, and is simulated again.
  bool keep_trajectories = false;
  int save_every = 1;
  long long max_runs = kDefaultMaxRuns;  // a sweep of more runs is refused before it is planned
};

// Where a sweep stands, as the progress callback hears it.
struct SweepProgress {
  int planned = 0;      // runs in the plan (all shards)
  int share = 0;        // distinct runs this process is responsible for (its shard, or all)
  int found_done = 0;   // already done when the sweep started
  int to_simulate = 0;  // share - found_done
  int simulated = 0;    // finished by this process so far (ok or diverged)
  int diverged = 0;     // of those, runs whose inputs ran away (a result, not a failure)
  int failed = 0;       // runs that could not be simulated (the sweep then fails, exit 1)
  int elsewhere = 0;    // runs another live process holds a claim on
};
enum class SweepEvent { planned, run_finished, finished };
using SweepProgressFn = std::function<void(SweepEvent, const SweepProgress&)>;

struct SweepSummary {
  std::string dir;          // the sweep's folder
  std::string results_csv;  // its path, or "" for a shard
  SweepProgress counts;
};

// The default folder of a sweep: out/sweeps/<name>.
std::string default_out_dir(const SweepDef& def);

// Plans the sweep, validates every run, writes plan.json, simulates the runs of this process's share
// that are not done (each claimed first), and, unless sharded, writes results.csv and timings.csv.
// Throws ScenarioError for bad input (exit 2), InputError for an unusable folder, and
// RuntimeError when runs fail (exit 1).
SweepSummary run_sweep(const SweepOptions& options, const SweepProgressFn& progress = {});

// Writes results.csv and timings.csv from runs/ once every run of the plan is there. Missing runs are
// a RuntimeError (exit 1) that says how many, which shards (when the shard count is known) and
// the first indices.
SweepSummary merge_sweep(const SweepOptions& options);

}  // namespace polywall::sweep
