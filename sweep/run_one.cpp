#include "sweep/run_one.h"

#include <chrono>
#include <cmath>

#include "sim/simulation.h"

namespace polywall::sweep {

namespace {

using nlohmann::json;

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// metrics.json of `polywall run` for one method.
json metrics_json(const Scenario& sc, const RunResult& run) {
  const Metrics& m = run.metrics;
  json j;
  j["scenario"] = sc.name;
  j["scenario_hash"] = sc.hash;
  j["method"] = method_name(run.method);
  j["robots"] = sc.swarm.count();
  j["steps"] = run.steps;
  j["save_every"] = run.save_every;
  j["robot_robot"] = {{"min_distance", finite_or_null(m.min_pair_distance)},
                      {"min_step", m.min_pair_step},
                      {"min_pair", {m.min_pair_ids[0], m.min_pair_ids[1]}},
                      {"collision_pair_steps", m.pair_collision_steps},
                      {"collision_robots", m.pair_collision_robots}};
  j["robot_obstacle"] = m.has_obstacles ? json{{"min_distance", m.min_wall_distance},
                                               {"min_step", m.min_wall_step},
                                               {"min_robot", m.min_wall_id},
                                               {"min_obstacle", m.min_wall_obstacle},
                                               {"collision_robot_steps", m.wall_collision_steps},
                                               {"collision_robots", m.wall_collision_robots}}
                                        : json(nullptr);
  j["detour"] = {{"mean", m.detour_mean}, {"max", m.detour_max}};
  j["formation_rms"] = {{"final", m.formation_rms_final}, {"max", m.formation_rms_max}};
  j["cleared_step"] = m.cleared_step ? json(*m.cleared_step) : json(nullptr);
  j["tunable_parameters"] = m.tunable_parameters;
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
