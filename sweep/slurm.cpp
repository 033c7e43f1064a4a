#include "sweep/slurm.h"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>

#include "sim/names.h"
#include "store/output_file.h"

namespace polywall::sweep {

namespace {

namespace fs = std::filesystem;

void check_slurm_options(const SlurmOptions& s) {
  if (s.shards < 1 || s.shards > 1'000'000)
    throw ScenarioError(fmt::format("--slurm {}: expected 1..1000000 tasks", s.shards));
  if (s.cpus < 1 || s.cpus > 4096) throw ScenarioError(fmt::format("--cpus {}: expected 1..4096", s.cpus));
  static const std::regex partition(R"([A-Za-z0-9_.-]+(,[A-Za-z0-9_.-]+)*)");
  if (!s.partition.empty() && !std::regex_match(s.partition, partition))
    throw ScenarioError(
        fmt::format("--partition {}: expected a partition name (letters, digits, '_', '.', '-'; "
                    "several separated by commas)",
                    shell_quote(s.partition)));
  // Slurm's time formats: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S.
  static const std::regex time(R"(\d{1,7}(:\d{1,2}){0,2}|\d{1,4}-\d{1,2}(:\d{1,2}){0,2})");
  if (!s.time.empty() && !std::regex_match(s.time, time))
    throw ScenarioError(
        fmt::format("--time {}: expected a Slurm time limit: minutes, M:S, H:M:S, D-H, D-H:M or "
                    "D-H:M:S",
                    shell_quote(s.time)));
}

std::string own_executable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw RuntimeError("cannot find this polywall binary (/proc/self/exe) for the job script");
  return exe.string();
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fs::path(d) / program).c_str(), X_OK) == 0) return true;
  return false;
}

}  // namespace

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurm_script(const SweepDef& def, const std::string& dir, const std::string& script_path,
                         const SlurmOptions& s) {
  check_slurm_options(s);
  // The name was checked as plain at the boundary (sweep/sweep_file.h); check it again where it matters.
  if (std::string problem = path_name_problem(def.name); !problem.empty())
    throw ScenarioError(fmt::format("{}: name: {}", def.file, problem));
  const std::string exe = s.polywall_exe.empty() ? own_executable() : s.polywall_exe;
  std::string out =
      fmt::format(R"(#!/bin/bash
# polywall sweep "{name}" as a Slurm job array of {n} shard(s), written by polywall.
# Submit it with `bash sweep.sbatch` (or `polywall sweep SWEEP --slurm {n} --submit`): that submits the
# array, one task per shard, and a merge job that writes results.csv once every task has succeeded.
# Task logs go to slurm/ beside this script. The folder must be on a file system every node shares;
# runs are claimed there, so tasks never simulate the same run twice.
#SBATCH --job-name=polywall-{name}
#SBATCH --cpus-per-task={cpus}
)",
                  fmt::arg("name", def.name), fmt::arg("n", s.shards), fmt::arg("cpus", s.cpus));
  if (!s.time.empty()) out += fmt::format("#SBATCH --time={}\n", s.time);
  if (!s.partition.empty()) out += fmt::format("#SBATCH --partition={}\n", s.partition);
  out += fmt::format(
      R"(set -euo pipefail
polywall={exe}
sweep={sweep}
out={dir}
script={script}
shards={n}
case "${{1:-submit}}" in
  shard)
    exec "$polywall" sweep "$sweep" --out "$out" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
      --jobs "${{SLURM_CPUS_PER_TASK:-1}}"{keep} --quiet ;;
  merge)
    exec "$polywall" sweep "$sweep" --out "$out" --merge --quiet ;;
  submit)
    mkdir -p "$out/slurm"
    array=$(sbatch --parsable --array=0-$((shards - 1)) --output="$out/slurm/shard-%a.log" "$script" shard)
    array=${{array%%;*}}
    merge=$(sbatch --parsable --dependency=afterok:"$array" --cpus-per-task=1 --job-name=polywall-{name}-merge \
      --output="$out/slurm/merge.log" "$script" merge)
    merge=${{merge%%;*}}
    echo "array job $array"
    echo "merge job $merge" ;;
  *)
    echo "usage: bash $script [submit|shard|merge]" >&2
    exit 2 ;;
esac
)",
      fmt::arg("exe", shell_quote(exe)), fmt::arg("sweep", shell_quote(def.file)),
      fmt::arg("dir", shell_quote(dir)), fmt::arg("script", shell_quote(script_path)),
      fmt::arg("n", s.shards), fmt::arg("name", def.name),
      fmt::arg("keep", s.keep_trajectories > 0
                           ? fmt::format(" --keep-trajectories --save-every {}", s.keep_trajectories)
                           : ""));
  return out;
}

std::string write_slurm_script(const SweepOptions& opt, const SlurmOptions& slurm) {
  const SweepDef def = load_sweep(opt.sweep_file);
  const Plan plan = make_plan(def);
  if (slurm.shards > static_cast<int>(plan.runs.size()))
    throw ScenarioError(fmt::format("--slurm {}: the sweep has only {} runs; use at most that many shards",
                                    slurm.shards, plan.runs.size()));
  const std::string dir =
      fs::absolute(opt.out_dir.empty() ? default_out_dir(def) : opt.out_dir).lexically_normal().string();
  ensure_directory((fs::path(dir) / "slurm").string());
  ensure_directory((fs::path(dir) / "runs").string());
  write_file_atomic((fs::path(dir) / "plan.json").string(), plan_json(def, plan));
  write_file_atomic((fs::path(dir) / "shards.json").string(),
                    fmt::format("{{\"count\":{}}}\n", slurm.shards));
  const std::string script = (fs::path(dir) / "sweep.sbatch").string();
  SlurmOptions with = slurm;
  if (opt.keep_trajectories) with.keep_trajectories = opt.save_every;
  write_file_atomic(script, slurm_script(def, dir, script, with));
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  return script;
}

SubmittedJobs submit_slurm(const std::string& script) {
  if (!on_path("sbatch"))
    throw ScenarioError(
        fmt::format("--submit: sbatch is not on PATH, so Slurm is not installed here; the job "
                    "script is {}: copy the sweep to a cluster and run `bash {}` there",
                    script, shell_quote(script)));
  SubmittedJobs jobs;
  FILE* p = ::popen(fmt::format("/bin/bash {} submit 2>&1", shell_quote(script)).c_str(), "r");
  if (!p) throw RuntimeError("cannot start /bin/bash to submit the job script");
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) jobs.output.append(buf, n);
  const int status = ::pclose(p);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw RuntimeError(fmt::format("sbatch failed:\n{}", jobs.output));
  std::istringstream lines(jobs.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("array job ", 0) == 0) jobs.array_job = line.substr(10);
    if (line.rfind("merge job ", 0) == 0) jobs.merge_job = line.substr(10);
  }
  if (jobs.array_job.empty() || jobs.merge_job.empty())
    throw RuntimeError(fmt::format("sbatch printed no job ids:\n{}", jobs.output));
  return jobs;
}

}  // namespace polywall::sweep
