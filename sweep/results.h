// What a sweep leaves in its folder, and the tables made from it:
//   DIR/plan.json, DIR/runs/<id>/{metrics.json, scenario.json, trajectory.npy with --keep-trajectories},
//   DIR/results.csv, DIR/timings.csv.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sweep/plan.h"

namespace polywall::sweep {

// The folder of one run, and its files.
std::string run_dir(const std::string& dir, const std::string& run_id);
std::string metrics_path(const std::string& dir, const std::string& run_id);
std::string claim_path(const std::string& dir, const std::string& run_id);
std::string trajectory_path(const std::string& dir, const std::string& run_id);

// A finished run's metrics.json, or nothing when it is absent or not a whole polywall sweep record
// (then the run is not done and is simulated again).
std::optional<nlohmann::json> read_run_metrics(const std::string& dir, const std::string& run_id);

// The metric columns of results.csv, in order: metrics.json keys ('.' between levels).
std::vector<std::string> metric_columns();

// results.csv: index,study,method,run_id,status, one column per axis path, then the metrics. `records`
// holds each plan run's metrics.json, in plan order. Numbers print in the shortest form that reads
// back to the same double; a missing value is an empty cell. Depends on nothing but the inputs.
std::string results_csv(const SweepDef& def, const Plan& plan, const std::vector<nlohmann::json>& records);
// timings.csv: index,study,method,run_id,status,seconds.
std::string timings_csv(const SweepDef& def, const Plan& plan, const std::vector<nlohmann::json>& records);

// One CSV cell for a JSON value: numbers shortest round-trip, strings as they are, anything else as
// compact JSON; quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_cell(const nlohmann::json& value);

}  // namespace polywall::sweep
