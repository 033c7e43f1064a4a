// A sweep as a Slurm job array: DIR/sweep.sbatch runs one shard per array task and a merge job after
// them all (--dependency=afterok), and `submit_slurm` hands it to sbatch.
#pragma once

#include <optional>
#include <string>

#include "sweep/sweep.h"

namespace polywall::sweep {

struct SlurmOptions {
  int shards = 1;             // N: the array's tasks, 0..N-1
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

// Plans and validates the sweep (writing plan.json), then writes DIR/sweep.sbatch (executable) and
// DIR/slurm/ for the task logs. The shards keep trajectories when `options` does. Returns the script's
// path.
std::string write_slurm_script(const SweepOptions& options, const SlurmOptions& slurm);

struct SubmittedJobs {
  std::string array_job, merge_job;  // Slurm job ids
  std::string output;                // what the script printed
};
// Runs the script's submit step (sbatch twice, honouring SLURM_CONF and the other Slurm variables).
// ScenarioError when sbatch is not on PATH; RuntimeError when sbatch fails.
SubmittedJobs submit_slurm(const std::string& script_path);

}  // namespace polywall::sweep
