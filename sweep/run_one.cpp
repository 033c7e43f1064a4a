#include "sweep/run_one.h"

#include <algorithm>
#include <chrono>

#include "sim/metrics_table.h"
#include "sim/simulation.h"

namespace polywall::sweep {

namespace {

using nlohmann::json;

json metric_json(const MetricValue& value) {
  return std::visit(
      [](const auto& v) -> json {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::monostate>)
          return nullptr;
        else
          return v;
      },
      value);
}

// metrics.json of `polywall run` for one method, from the metrics table.
json metrics_json(const Scenario& sc, const RunResult& run) {
  json j;
  j["scenario"] = sc.name;
  j["scenario_hash"] = sc.hash;
  j["method"] = method_name(run.method);
  j["robots"] = sc.swarm.count();
  j["steps"] = run.steps;
  j["save_every"] = run.save_every;
  for (const MetricDef& def : metric_defs()) {
    std::string pointer = "/" + std::string(def.key);
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    j[json::json_pointer(pointer)] = metric_json(metric_value(def, run.metrics));
  }
  for (auto& [key, group] : j.items())
    if (group.is_object() &&
        std::all_of(group.begin(), group.end(), [](const json& v) { return v.is_null(); }))
      group = nullptr;
  return j;
}

}  // namespace

json simulate_run(const PlannedRun& run, bool keep_trajectory, const std::string& run_folder) {
  (void)run_folder;
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario& sc = run.scenario;
  // Without --keep-trajectories only the first and last states are kept: the metrics use every step.
  Simulation sim(sc, run.method, sc.steps, keep_trajectory ? 1 : std::max(1, sc.steps));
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
    record = metrics_json(sc, result);
    record["status"] = "ok";
  }
  record["run_id"] = run.run_id;
  record["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return record;
}

}  // namespace polywall::sweep
