// A sweep as Slurm job arrays: DIR/sweep.sbatch runs one shard per array task, in as many arrays as the
// cluster's MaxArraySize asks for, and a merge job once every array has ended; `submit_slurm` hands it
// to sbatch. The merge job depends on each array with afterany, not afterok: after a failed shard, an
// afterok job would stay pending forever (DependencyNeverSatisfied), where this one runs `--merge`, which
// writes results.csv only when every run is there and otherwise fails naming the shards that lack runs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep.h"

namespace polywall::sweep {

// Slurm's own default MaxArraySize (slurm.conf): arrays of at most 1001 tasks, indices 0..1000.
constexpr int kSlurmDefaultMaxArraySize = 1001;

struct SlurmOptions {
  int shards = 1;             // N: shards 0..N-1, one per array task
  int max_array_size = 0;     // the most tasks in one array; 0: ask `scontrol show config`
  std::string partition;      // "" for the cluster's default
  std::string time;           // a Slurm time limit per task (e.g. "30", "2:00:00", "1-12"); "" for default
  int cpus = 1;               // CPUs per task; each task runs --jobs $SLURM_CPUS_PER_TASK
  std::string polywall_exe;   // the binary the script calls; "" for this process's own
  int keep_trajectories = 0;  // S > 0: every shard runs with --keep-trajectories --save-every S
};

// Single-quotes `text` for the shell; every file-derived string in the script goes through it.
std::string shell_quote(const std::string& text);

// The script's text. Values on #SBATCH lines (the sweep's name, partition, time, CPUs) are checked
// here, since a #SBATCH line cannot be quoted: ScenarioError names the bad one.
std::string slurm_script(const SweepDef& def, const std::string& dir, const std::string& script_path,
                         const SlurmOptions& slurm);

// The cluster's MaxArraySize from `scontrol show config`, or Slurm's default when scontrol is missing
// or fails; `note` then says which and why.
int cluster_max_array_size(std::string& note);

struct SlurmScript {
  std::string path;                // DIR/sweep.sbatch
  int shards = 0;                  // the shards it runs (--slurm N, at most the plan's runs)
  int arrays = 0;                  // the job arrays it submits
  int max_array_size = 0;          // the most tasks in each
  std::vector<std::string> notes;  // what was assumed or changed, for the user
};

// Plans and validates the sweep (writing plan.json), then writes DIR/sweep.sbatch (executable) and
// DIR/slurm/ for the task logs. More shards than runs are reduced to the runs (with a note). The shards
// keep trajectories when `options` does.
SlurmScript write_slurm_script(const SweepOptions& options, const SlurmOptions& slurm);

struct SubmittedJobs {
  std::vector<std::string> array_jobs;  // Slurm job ids, one per array
  std::string merge_job;
  std::string output;  // what the script printed
};
// Runs the script's submit step (sbatch twice, honouring SLURM_CONF and the other Slurm variables).
// ScenarioError when sbatch is not on PATH; RuntimeError when sbatch fails.
SubmittedJobs submit_slurm(const std::string& script_path);

}  // namespace polywall::sweep
