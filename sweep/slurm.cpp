#include "sweep/slurm.h"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>

#include "scenario/names.h"
#include "store/output_file.h"
#include "sweep/results.h"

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
  if (s.max_array_size < 1)
    throw ScenarioError(fmt::format("MaxArraySize {}: job arrays need at least 1 task", s.max_array_size));
  // The name was checked as plain at the boundary (sweep/sweep_file.h); check it again where it matters.
  if (std::string problem = path_name_problem(def.name); !problem.empty())
    throw ScenarioError(fmt::format("{}: name: {}", def.file, problem));
  const std::string exe = s.polywall_exe.empty() ? own_executable() : s.polywall_exe;
  const int arrays = (s.shards + s.max_array_size - 1) / s.max_array_size;
  std::string out = fmt::format(
      R"(#!/bin/bash
# polywall sweep "{name}" as Slurm job arrays: {n} shard(s) in {arrays} array(s) of at most {max} tasks
# (the cluster's MaxArraySize), written by polywall. Submit it with `bash sweep.sbatch` (or `polywall
# sweep SWEEP --slurm {n} --submit`): that submits the arrays, one task per shard, and a merge job that
# runs once every array has ended: it writes results.csv when every run is there, and otherwise fails
# naming the shards whose runs are missing. Shard K logs to slurm/shard-K.log beside this script (Slurm's
# own lines to slurm/tasks/). The folder must be on a file system every node shares; runs are claimed
# there, so tasks never simulate the same run twice.
#SBATCH --job-name=polywall-{name}
#SBATCH --cpus-per-task={cpus}
)",
      fmt::arg("name", def.name), fmt::arg("n", s.shards), fmt::arg("arrays", arrays),
      fmt::arg("max", s.max_array_size), fmt::arg("cpus", s.cpus));
  if (!s.time.empty()) out += fmt::format("#SBATCH --time={}\n", s.time);
  if (!s.partition.empty()) out += fmt::format("#SBATCH --partition={}\n", s.partition);
  out += fmt::format(
      R"sh(set -euo pipefail
polywall={exe}
sweep={sweep}
out={dir}
script={script}
shards={n}
max_array={max}
case "${{1:-submit}}" in
  shard)
    # Array task A of the array whose first shard is F ($2, default 0) runs shard F + A.
    shard=$(( ${{2:-0}} + SLURM_ARRAY_TASK_ID ))
    exec "$polywall" sweep "$sweep" --out "$out" --shard "$shard/$shards" \
      --jobs "${{SLURM_CPUS_PER_TASK:-1}}"{keep} --quiet >>"$out/slurm/shard-$shard.log" 2>&1 ;;
  merge)
    exec "$polywall" sweep "$sweep" --out "$out" --merge --quiet ;;
  submit)
    mkdir -p "$out/slurm/tasks"
    after=""
    for ((first = 0; first < shards; first += max_array)); do
      count=$(( shards - first < max_array ? shards - first : max_array ))
      array=$(sbatch --parsable --array=0-$((count - 1)) --output="$out/slurm/tasks/%A_%a.log" \
        "$script" shard "$first")
      array=${{array%%;*}}
      after="$after:$array"
      echo "array job $array (shards $first-$((first + count - 1)))"
    done
    merge=$(sbatch --parsable --dependency=afterany"$after" --cpus-per-task=1 \
      --job-name=polywall-{name}-merge --output="$out/slurm/merge.log" "$script" merge)
    merge=${{merge%%;*}}
    echo "merge job $merge" ;;
  *)
    echo "usage: bash $script [submit|shard [FIRST]|merge]" >&2
    exit 2 ;;
esac
)sh",
      fmt::arg("exe", shell_quote(exe)), fmt::arg("sweep", shell_quote(def.file)),
      fmt::arg("dir", shell_quote(dir)), fmt::arg("script", shell_quote(script_path)),
      fmt::arg("n", s.shards), fmt::arg("max", s.max_array_size), fmt::arg("name", def.name),
      fmt::arg("keep", s.keep_trajectories > 0
                           ? fmt::format(" --keep-trajectories --save-every {}", s.keep_trajectories)
                           : ""));
  return out;
}

int cluster_max_array_size(std::string& note) {
  const auto fallback = [&](const std::string& why) {
    note = fmt::format("{}: using Slurm's default MaxArraySize of {} (--max-array-size M sets it)", why,
                       kSlurmDefaultMaxArraySize);
    return kSlurmDefaultMaxArraySize;
  };
  if (!on_path("scontrol")) return fallback("scontrol is not on PATH");
  // A controller that does not answer must not hold the plan up for long.
  const char* cmd = on_path("timeout") ? "timeout 30 scontrol show config 2>&1" : "scontrol show config 2>&1";
  FILE* p = ::popen(cmd, "r");
  if (!p) return fallback("cannot start scontrol");
  std::string text;
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) text.append(buf, n);
  const int status = ::pclose(p);
  static const std::regex line(R"((^|\n)MaxArraySize\s*=\s*(\d+))");
  std::smatch m;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !std::regex_search(text, m, line)) {
    std::string first = text.substr(0, text.find('\n'));
    return fallback(fmt::format("`scontrol show config` gave no MaxArraySize{}",
                                first.empty() ? "" : fmt::format(" ({})", first)));
  }
  const long long max = std::stoll(m[2].str());
  if (max < 1)
    throw ScenarioError(fmt::format("--slurm: this cluster allows no job arrays (MaxArraySize = {})", max));
  return static_cast<int>(std::min<long long>(max, 4'000'001));
}

SlurmScript write_slurm_script(const SweepOptions& opt, const SlurmOptions& slurm) {
  SlurmScript out;
  check_slurm_options(slurm);
  const SweepDef def = load_sweep(opt.sweep_file, opt.max_runs);
  const std::string dir =
      fs::absolute(opt.out_dir.empty() ? default_out_dir(def) : opt.out_dir).lexically_normal().string();
  check_run_layout(dir);
  const Plan plan = make_plan(def, opt.jobs);
  SlurmOptions with = slurm;
  if (slurm.shards > static_cast<long long>(plan.size())) {
    with.shards = static_cast<int>(plan.size());
    out.notes.push_back(
        fmt::format("--slurm {}: the sweep has only {} runs, so it runs in {} shards of one run",
                    slurm.shards, plan.size(), with.shards));
  }
  if (with.max_array_size <= 0) {
    std::string note;
    with.max_array_size = cluster_max_array_size(note);
    if (!note.empty()) out.notes.push_back(note);
  }
  if (opt.keep_trajectories) with.keep_trajectories = opt.save_every;
  ensure_directory((fs::path(dir) / "slurm").string());
  ensure_directory((fs::path(dir) / "runs").string());
  write_plan_json((fs::path(dir) / "plan.json").string(), def, plan);
  write_file_atomic((fs::path(dir) / "shards.json").string(), fmt::format("{{\"count\":{}}}\n", with.shards));
  out.path = (fs::path(dir) / "sweep.sbatch").string();
  write_file_atomic(out.path, slurm_script(def, dir, out.path, with));
  fs::permissions(out.path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  out.shards = with.shards;
  out.max_array_size = with.max_array_size;
  out.arrays = (with.shards + with.max_array_size - 1) / with.max_array_size;
  return out;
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
    if (line.rfind("array job ", 0) == 0) jobs.array_jobs.push_back(line.substr(10, line.find(' ', 10) - 10));
    if (line.rfind("merge job ", 0) == 0) jobs.merge_job = line.substr(10);
  }
  if (jobs.array_jobs.empty() || jobs.merge_job.empty())
    throw RuntimeError(fmt::format("sbatch printed no job ids:\n{}", jobs.output));
  return jobs;
}

}  // namespace polywall::sweep
