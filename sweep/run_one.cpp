#include "sweep/run_one.h"

#include <algorithm>
#include <chrono>

#include "sim/simulation.h"
#include "store/run_files.h"

namespace polywall::sweep {

using nlohmann::json;

json simulate_run(const PlannedRun& run) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario& sc = run.scenario;
  // Only the first and last states are kept: the metrics use every step, and a sweep keeps no trajectory.
  Simulation sim(sc, run.method, sc.steps, std::max(1, sc.steps));
  while (sim.step()) {
  }
  const std::optional<int> diverged = sim.diverged_at();
  RunResult result = sim.finish();
  json record;
  if (diverged) {
    record = {{"scenario", sc.name},        {"scenario_hash", sc.hash}, {"method", method_name(run.method)},
              {"robots", sc.swarm.count()}, {"steps", sc.steps},        {"diverged_step", *diverged}};
    record["status"] = "diverged";
  } else {
    record = store::metrics_to_json(sc, result);
    record["status"] = "ok";
  }
  record["run_id"] = run.run_id;
  record["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return record;
}

}  // namespace polywall::sweep
