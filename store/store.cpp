#include "store/store.h"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>

#include "store/field_file.h"
#include "store/output_file.h"
#include "store/output_folder.h"
#include "store/run_files.h"
#include "store/run_writer.h"
#include "store/step_csv.h"

namespace polywall::store {

namespace fs = std::filesystem;

std::string method_dir(const std::string& dir, Method method) {
  return (fs::path(dir) / method_name(method)).string();
}

void write_runs(const std::string& dir, const Scenario& sc, const std::vector<RunResult>& runs) {
  std::vector<Method> methods;
  for (const RunResult& run : runs) methods.push_back(run.method);
  const int steps = runs.empty() ? 0 : runs.front().steps,
            save_every = runs.empty() ? 1 : runs.front().save_every;
  RunWriter writer(dir, sc, methods, steps, save_every);
  for (const RunResult& run : runs) {
    FrameSink* sink = writer.sink(run.method);
    for (int f = 0; f < run.frames(); ++f) {
      const Eigen::Matrix2Xd p = run.trajectory.frame(f);
      sink->save({f, f * run.save_every, &p});
    }
    replay_steps(run, *sink->step_sink());
  }
  writer.commit(runs);
}

std::optional<RunResult> find_run(const std::string& dir, const Scenario& sc, Method method) {
  const std::string sub = method_dir(dir, method);
  const std::string metrics = sub + "/metrics.json";
  for (const char* name : {"/metrics.json", "/trajectory.npy", "/tracked.csv", "/series.csv"})
    if (!fs::exists(sub + name)) return std::nullopt;
  const bool mps = sc.control.collision.law == CollisionLaw::mps;
  if (mps && !fs::exists(sub + "/pressure.npy")) return std::nullopt;
  const bool filtered = sc.control.safety.filter != SafetyFilter::none;
  if (filtered && !fs::exists(sub + "/correction.npy")) return std::nullopt;
  const bool live = sc.control.liveness.rule != LivenessRule::none;
  if (live && !fs::exists(sub + "/deadlock.npy")) return std::nullopt;
  // A folder whose command was killed or failed holds no run to trust, whatever its files look like.
  if (std::string why; !folder_finished(dir, &why)) {
    static std::set<std::string> told;  // once a folder, not once a method
    if (told.insert(dir).second) fmt::print(stderr, "polywall: not reusing the runs in {}: {}\n", dir, why);
    return std::nullopt;
  }
  std::optional<RunResult> run = read_run_header(metrics, sc, method);
  if (!run) return std::nullopt;  // another scenario's run
  read_trajectory_npy(sub + "/trajectory.npy", sc, *run);
  read_tracked_csv(sub + "/tracked.csv", *run);
  read_series_csv(sub + "/series.csv", *run);
  if (mps) read_pressure_npy(sub + "/pressure.npy", sc, *run);
  if (filtered) read_correction_npy(sub + "/correction.npy", sc, *run);
  if (live) read_deadlock_npy(sub + "/deadlock.npy", sc, *run);
  return run;
}

namespace {

// Keeps every `save_every`-th step of a run kept at a finer stride, so that a reused run draws exactly as
// a fresh one would. A view: nothing is copied.
void thin(RunResult& run, int save_every) {
  run.trajectory = run.trajectory.every(save_every / run.save_every);
  for (Eigen::MatrixXd* values : {&run.pressure, &run.correction, &run.deadlock}) {
    if (!values->size()) continue;
    const int keep = save_every / run.save_every;
    const Eigen::Index frames = run.trajectory.frames();
    Eigen::MatrixXd kept(values->rows(), frames);
    for (Eigen::Index f = 0; f < frames; ++f) kept.col(f) = values->col(f * keep);
    *values = std::move(kept);
  }
  run.save_every = save_every;
}

}  // namespace

int save_every_for(const std::vector<int>& drawn, int at_most) {
  int g = at_most;
  for (int s : drawn) g = std::gcd(g, s);
  return std::max(g, 1);
}

namespace {

// A run of the whole scenario whose kept steps include every step wanted.
bool usable(const std::optional<RunResult>& run, const Scenario& sc, int save_every) {
  return run && run->steps == sc.steps && save_every % run->save_every == 0;
}

}  // namespace

std::vector<Method> runs_to_simulate(const std::string& dir, const Scenario& sc,
                                     const std::vector<Method>& methods, int save_every) {
  std::vector<Method> missing;
  for (Method m : methods)
    if (!usable(find_run(dir, sc, m), sc, save_every)) missing.push_back(m);
  return missing;
}

ObtainedRuns reuse_or_simulate(const std::string& dir, const Scenario& sc, const std::vector<Method>& methods,
                               int save_every, RunOptions options, int threads) {
  ObtainedRuns out;
  out.runs.resize(methods.size());
  std::vector<Method> missing;
  std::vector<size_t> missing_at;
  for (size_t i = 0; i < methods.size(); ++i) {
    std::optional<RunResult> run = find_run(dir, sc, methods[i]);
    if (usable(run, sc, save_every)) {
      out.runs[i] = std::move(*run);
      thin(out.runs[i], save_every);
      out.reused.push_back(methods[i]);
    } else {
      missing.push_back(methods[i]);
      missing_at.push_back(i);
    }
  }
  if (missing.empty()) return out;
  options.steps = sc.steps;
  options.save_every = save_every;
  options.sink = nullptr;
  check_fresh_runs(sc, save_every, missing.size(), dir);
  if (!options.field) options.field = obtain_field(dir, sc, false);  // fresh runs are not written
  std::vector<RunResult> fresh = simulate_methods(sc, missing, options, threads);
  for (size_t k = 0; k < fresh.size(); ++k) out.runs[missing_at[k]] = std::move(fresh[k]);
  return out;
}

}  // namespace polywall::store
