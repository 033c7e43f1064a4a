// `polywall sweep`: the command line over the sweep engine (sweep/sweep.h, sweep/slurm.h).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/commands.h"
#include "app/progress.h"
#include "report/report.h"
#include "report/sweep_data.h"
#include "store/output_folder.h"
#include "sweep/slurm.h"
#include "sweep/sweep.h"

namespace polywall::app {

namespace {

constexpr const char* kHelp = R"(usage: polywall sweep SWEEP.json [options]

Runs every scenario variant a sweep file plans: for each study, the cartesian product of its axes (the
first axis varies slowest), each resolved scenario validated before any run starts. A study runs a
method, or one contender of its base ("contender": NAME), or several (an axis "contender": [NAME, ...]),
each run the contender alone. Writes under DIR:
  plan.json            the ordered runs: index, study, method, axis values, run id
  runs/<ab>/<id>/      <ab>: the id's first two hex digits, so no folder holds more than a few thousand;
                       metrics.json (the metrics of `polywall run`, status ok or diverged, seconds) and
                       scenario.json (the resolved scenario: `polywall run` reproduces the run from it);
                       no trajectory, unless --keep-trajectories
  results.csv          one row per run in plan order: index,study,method,run_id,status, one column per
                       axis path (and `contender`, when a study names one), then every metric; it
                       depends on nothing but the inputs
  timings.csv          the seconds each run took
Runs already done (their metrics.json exists) are not simulated again, so an interrupted sweep resumes.

options:
  --out DIR          output folder (default out/sweeps/<name>)
  --max-runs M       refuse a sweep of more than M runs, counted before anything is planned
                     (default 10000000)
  --jobs J           simulations at once (default: one per core); results do not depend on it
  --force            simulate again runs that are already done
  --keep-trajectories
                     also write runs/<ab>/<id>/trajectory.npy, as `polywall run` does: float64, shape
                     (floor(steps/S)+1, N, 2), the positions after 0, S, 2S, ... steps (none for a
                     diverged run); runs done without it are simulated again. Mind the disk: 1600
                     robots x 3000 steps is 77 MB per run at S = 1
  --save-every S     the trajectories' stride S (with --keep-trajectories; default 1); metrics use
                     every step whatever S is
  --shard K/N        only the runs with index % N == K, and no results.csv; shards may share DIR over a
                     shared file system (runs are claimed, never simulated twice at once)
  --merge            write results.csv from runs/ once every run is there (exit 1 naming what is missing)
  --slurm N          write DIR/sweep.sbatch: N shards as Slurm job arrays of at most MaxArraySize tasks
                     (asked of `scontrol show config`; Slurm's default 1001 without it) and a merge job
                     after them; `bash DIR/sweep.sbatch` submits them; N above the runs is reduced to
                     them; the shards keep trajectories when --keep-trajectories is given here
  --max-array-size M the cluster's MaxArraySize, instead of asking scontrol (with --slurm)
  --partition P      the Slurm partition (with --slurm)
  --time T           the Slurm time limit per task, e.g. 30, 2:00:00, 1-12 (with --slurm)
  --cpus C           CPUs per Slurm task, each running --jobs C (with --slurm; default 1)
  --submit           with --slurm: submit the script with sbatch and print the job ids
  --report           then write the report's robustness section to DIR/report/index.html (as
                     polywall report --sweep DIR does)
  --quiet            print nothing but errors: no progress bar, no summary lines, no paths
  --help             this text

exit codes: 0 ok (diverged runs included: they are results), 1 runtime failure (runs that failed, runs
missing at --merge, sbatch failing), 2 bad input or usage (also --submit without Slurm)
)";

std::string counts_note(const sweep::SweepProgress& c) {
  return fmt::format("{}/{} runs, {} failed, {} diverged", c.simulated + c.failed, c.to_simulate, c.failed,
                     c.diverged);
}

int slurm(const cli::Args& args, const sweep::SweepOptions& opt) {
  sweep::SlurmOptions s;
  s.shards = static_cast<int>(*args.integer("slurm", 1, 1'000'000));
  s.max_array_size = static_cast<int>(args.integer("max-array-size", 1, 4'000'001).value_or(0));
  s.partition = args.value_or("partition", "");
  s.time = args.value_or("time", "");
  s.cpus = static_cast<int>(args.integer("cpus", 1, 4096).value_or(1));
  const sweep::SlurmScript script = sweep::write_slurm_script(opt, s);
  const bool quiet = args.flag("quiet");
  if (!quiet) {
    for (const std::string& note : script.notes) fmt::print(stderr, "polywall sweep: note: {}\n", note);
    fmt::print("wrote {}: {} shards in {} job array(s) of at most {} tasks, then a merge job\n", script.path,
               script.shards, script.arrays, script.max_array_size);
  }
  if (!args.flag("submit")) {
    if (!quiet) fmt::print("submit it with: bash {}\n", sweep::shell_quote(script.path));
    return kExitOk;
  }
  const sweep::SubmittedJobs jobs = sweep::submit_slurm(script.path);
  if (!quiet)
    fmt::print("submitted array job(s) {} ({} tasks) and merge job {}\n", fmt::join(jobs.array_jobs, " "),
               script.shards, jobs.merge_job);
  return kExitOk;
}

// The report's robustness section for this sweep alone, in DIR/report/ (report/report.h).
int report(const std::string& dir, bool quiet) {
  report::ReportOptions opt;
  opt.out_dir = (std::filesystem::path(dir) / "report").string();
  const report::ReportSummary s = report::build_sweep_report(dir, opt);
  for (const std::string& w : s.warnings) fmt::print(stderr, "polywall sweep: warning: {}\n", w);
  if (!quiet) fmt::print("{}\n", s.index_path);
  return kExitOk;
}

}  // namespace

int sweep_command(int argc, char** argv) {
  const auto parsed =
      cli::Args::parse(argc, argv,
                       {"out", "jobs", "shard", "slurm", "partition", "time", "cpus", "save-every",
                        "max-runs", "max-array-size"},
                       {"force", "merge", "submit", "report", "quiet", "keep-trajectories"}, kHelp);
  if (!parsed) return kExitOk;
  const cli::Args& args = *parsed;
  if (args.positionals().size() != 1) throw InputError("expected one SWEEP.json file (see --help)");
  sweep::SweepOptions opt;
  opt.sweep_file = args.positionals()[0];
  opt.out_dir = args.value_or("out", "");
  opt.jobs = static_cast<int>(args.integer("jobs", 0, 4096).value_or(0));
  opt.force = args.flag("force");
  opt.max_runs = args.integer("max-runs", 1, sweep::kMaxRunsCeiling).value_or(sweep::kDefaultMaxRuns);
  opt.keep_trajectories = args.flag("keep-trajectories");
  opt.save_every = static_cast<int>(args.integer("save-every", 1, 1'000'000'000).value_or(1));
  if (args.value("save-every") && !opt.keep_trajectories)
    throw InputError("--save-every applies to --keep-trajectories; add it");
  if (opt.keep_trajectories && args.flag("merge"))
    throw InputError("--keep-trajectories applies to the runs, not to --merge: give it to the shards");
  if (auto shard = args.value("shard")) opt.shard = sweep::parse_shard(*shard);
  const bool quiet = args.flag("quiet");
  const int modes =
      args.flag("merge") + static_cast<int>(args.value("slurm").has_value()) + opt.shard.has_value();
  if (modes > 1) throw InputError("--merge, --slurm and --shard are separate steps; give one of them");
  for (const char* o : {"partition", "time", "cpus", "max-array-size"})
    if (args.value(o) && !args.value("slurm")) throw InputError(fmt::format("--{} goes with --slurm N", o));
  if (args.flag("submit") && !args.value("slurm")) throw InputError("--submit goes with --slurm N");
  if (args.flag("report") && (opt.shard || args.value("slurm")))
    throw InputError("--report needs the whole sweep: use it without --shard and --slurm, or with --merge");
  // Locked like any output folder, except that shards share it: each of them claims single runs. Its
  // runs/ is the sweep's to account for, run by run (sweep/results.h), not walked whole by every shard.
  store::claim_output_folder(
      opt.out_dir.empty() ? sweep::default_out_dir(sweep::load_sweep(opt.sweep_file, opt.max_runs))
                          : opt.out_dir,
      opt.shard ? store::Sharing::shared : store::Sharing::exclusive, store::RunFiles::written, {"runs"});
  if (args.value("slurm")) return slurm(args, opt);

  sweep::SweepSummary summary;
  const auto t0 = std::chrono::steady_clock::now();
  if (args.flag("merge")) {
    summary = sweep::merge_sweep(opt);
  } else {
    Progress progress("sweep", !quiet && Progress::stderr_is_terminal());
    summary = sweep::run_sweep(opt, [&](sweep::SweepEvent event, const sweep::SweepProgress& c) {
      if (event == sweep::SweepEvent::planned && !quiet)
        fmt::print(
            "{} runs planned{}: {} to simulate, {} found done\n", c.planned,
            opt.shard ? fmt::format(", {} in shard {}/{}", c.share, opt.shard->index, opt.shard->count) : "",
            c.to_simulate, c.found_done);
      progress.note(counts_note(c));
      progress.update("runs", c.simulated + c.failed, c.to_simulate);
    });
    progress.finish();
    if (!quiet) {
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fmt::print("simulated {} runs ({} diverged) in {:.1f} s{}\n", summary.counts.simulated,
                 summary.counts.diverged, secs,
                 summary.counts.elsewhere
                     ? fmt::format("; {} held by other processes", summary.counts.elsewhere)
                     : "");
    }
  }
  if (!quiet) {
    if (!summary.results_csv.empty())
      fmt::print("{}\n", summary.results_csv);
    else
      fmt::print("shard done; `polywall sweep {} --merge` writes results.csv once all are\n", opt.sweep_file);
  }
  return args.flag("report") ? report(summary.dir, quiet) : kExitOk;
}

}  // namespace polywall::app
