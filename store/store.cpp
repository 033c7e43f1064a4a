#include "store/store.h"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>

#include "sim/contenders.h"
#include "store/field_file.h"
#include "store/imported.h"
#include "store/output_file.h"
#include "store/output_folder.h"
#include "store/run_files.h"
#include "store/run_writer.h"
#include "store/step_csv.h"

namespace polywall::store {

namespace fs = std::filesystem;

void write_runs(const std::string& dir, const Scenario& sc, const std::vector<RunResult>& runs,
                bool keep_other_runs) {
  std::vector<Contender> contenders;
  for (const RunResult& run : runs) contenders.push_back(run_contender(sc, run));
  const int steps = runs.empty() ? 0 : runs.front().steps,
            save_every = runs.empty() ? 1 : runs.front().save_every;
  RunWriter writer(dir, sc, contenders, steps, save_every);
  if (keep_other_runs) writer.keep_other_runs();
  for (const RunResult& run : runs) {
    FrameSink* sink = writer.sink(contenders[&run - runs.data()].name);
    for (int f = 0; f < run.frames(); ++f) {
      const Eigen::Matrix2Xd p = run.trajectory.frame(f);
      sink->save({f, f * run.save_every, &p});
    }
    replay_steps(run, *sink->step_sink());
  }
  writer.commit(runs);
}

std::optional<RunResult> find_run(const std::string& dir, const Scenario& whole, const Contender& contender) {
  const Scenario sc = contender_scenario(whole, contender);
  const std::string sub = contender_dir(dir, contender.name);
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
  std::optional<RunResult> run = read_run_header(metrics, sc, contender.method);
  if (!run) return std::nullopt;  // another scenario's run
  run->contender = contender.name;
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

std::vector<Contender> runs_to_simulate(const std::string& dir, const Scenario& sc,
                                        const std::vector<Contender>& contenders, int save_every) {
  std::vector<Contender> missing;
  for (const Contender& c : contenders)
    if (c.simulated() && !usable(find_run(dir, sc, c), sc, save_every)) missing.push_back(c);
  return missing;
}

ObtainedRuns reuse_or_simulate(const std::string& dir, const Scenario& sc,
                               const std::vector<Contender>& contenders, int save_every,
                               const std::function<RunOptions(const Contender&)>& options_for, int threads) {
  ObtainedRuns out;
  out.runs.resize(contenders.size());
  std::vector<Contender> missing;
  std::vector<size_t> missing_at;
  for (size_t i = 0; i < contenders.size(); ++i) {
    if (!contenders[i].simulated()) {  // the user's own method: read, never simulated (store/imported.h)
      out.runs[i] = read_own_run(sc, contenders[i]);
      if (save_every % out.runs[i].save_every != 0)
        throw InputError(
            fmt::format("{}: kept every {} steps, the report draws every {}: save it with "
                        "save_every dividing {}",
                        contenders[i].path, out.runs[i].save_every, save_every, save_every));
      thin(out.runs[i], save_every);
      continue;
    }
    std::optional<RunResult> run = find_run(dir, sc, contenders[i]);
    if (usable(run, sc, save_every)) {
      out.runs[i] = std::move(*run);
      thin(out.runs[i], save_every);
      out.reused.push_back(contenders[i].name);
    } else {
      missing.push_back(contenders[i]);
      missing_at.push_back(i);
    }
  }
  if (missing.empty()) return out;
  check_fresh_runs(sc, missing, save_every, dir);
  // Fresh runs are not written. A contender given no field takes the one stored for it, or solves one.
  std::vector<RunOptions> opts;
  std::vector<Contender> unsteered;
  for (const Contender& c : missing) {
    opts.push_back(options_for ? options_for(c) : RunOptions{});
    opts.back().steps = sc.steps;
    opts.back().save_every = save_every;
    opts.back().sink = nullptr;
    if (!opts.back().field) unsteered.push_back(c);
  }
  const auto fields = contender_fields(dir, sc, unsteered, false);
  for (size_t k = 0, u = 0; k < missing.size(); ++k)
    if (!opts[k].field) opts[k].field = fields[u++];
  std::vector<RunResult> fresh = simulate_contenders(
      sc, missing, [&](const Contender& c) { return opts[&c - missing.data()]; }, threads);
  for (size_t k = 0; k < fresh.size(); ++k) out.runs[missing_at[k]] = std::move(fresh[k]);
  return out;
}

}  // namespace polywall::store
