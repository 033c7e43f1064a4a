#include "sweep/run_one.h"

#include <algorithm>
#include <chrono>

#include "sim/simulation.h"
#include "store/npy.h"
#include "store/run_files.h"

namespace polywall::sweep {

using nlohmann::json;

json simulate_run(const PlannedRun& run, const std::string& trajectory_npy, int save_every) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario& sc = run.scenario;
  // The metrics use every step whatever is kept: without a trajectory, only the first and last states.
  // Kept frames stream to trajectory.npy, renamed only for a run that ends well.
  const int every = trajectory_npy.empty() ? std::max(1, sc.steps) : save_every;
  std::optional<store::TrajectoryNpy> kept;
  if (!trajectory_npy.empty()) kept.emplace(trajectory_npy, sc.steps / every + 1, sc.swarm.count());
  Simulation sim(sc, run.method, sc.steps, every, 1, kept ? &*kept : nullptr);
  while (sim.step()) {
  }
  const std::optional<int> diverged = sim.diverged_at();
  RunResult result = sim.finish();
  // A contender's run is named as `polywall run` names it (store/run_files.h).
  result.contender = run.contender;
  json record;
  if (diverged) {
    record = {{"scenario", sc.name},        {"scenario_hash", sc.hash}, {"method", method_name(run.method)},
              {"robots", sc.swarm.count()}, {"steps", sc.steps},        {"diverged_step", *diverged}};
    if (renamed(run.contender, run.method)) record["contender"] = run.contender;
    record["status"] = "diverged";
  } else {
    if (kept) kept->commit();
    record = store::metrics_to_json(sc, result);
    record["status"] = "ok";
  }
  record["run_id"] = run.run_id;
  record["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return record;
}

}  // namespace polywall::sweep
