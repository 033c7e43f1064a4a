// What a sweep leaves in its folder, and the tables made from it:
//   DIR/plan.json, DIR/runs/<2 hex>/<id>/{metrics.json, scenario.json, trajectory.npy with
//   --keep-trajectories}, DIR/results.csv, DIR/timings.csv.
// Runs fan out over 256 folders by the first two hex digits of their id, so that no folder of a shared
// file system holds more than a few thousand entries, even for a million runs.
#pragma once

#include <cstdint>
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

// Refuses (InputError) a folder whose runs/ holds runs in the layout before the fan-out (runs/<id>/),
// with the shell lines that move them; a folder without runs/ is fine.
void check_run_layout(const std::string& dir);

// A finished run's metrics.json, or nothing when it is absent or not a whole polywall sweep record
// (then the run is not done and is simulated again).
std::optional<nlohmann::json> read_run_metrics(const std::string& dir, const std::string& run_id);

// The metric columns of results.csv, in order: metrics.json keys ('.' between levels).
std::vector<std::string> metric_columns();

// results.csv: index,study,method,run_id,status, one column per axis path (`contender` among them when a
// study names a contender or has a contender axis), then the metrics, one row
// per plan run in plan order. Numbers print in the shortest form that reads back to the same double; a
// missing value is an empty cell. Depends on nothing but the inputs.
std::string results_header(const Plan& plan, const std::vector<std::string>& metrics);
// Appends run `index`'s row (its axis `values`, its metrics.json `record`) to `out`.
void append_results_row(std::string& out, const SweepDef& def, const Plan& plan, size_t index,
                        const std::vector<nlohmann::json>& values, const nlohmann::json& record,
                        const std::vector<std::string>& metrics);
// timings.csv: index,study,method,run_id,status,seconds.
void append_timings_row(std::string& out, const SweepDef& def, const Plan& plan, size_t index,
                        const std::vector<nlohmann::json>& values, const nlohmann::json& record);

// The runs of the plan whose metrics.json is missing: how many, the first few (plan order), and
// whether each shard of `shard_count` (when known, else none) has one.
struct MissingRuns {
  size_t count = 0;
  std::vector<size_t> first;        // at most kFirstMissing indices
  std::vector<bool> shard_missing;  // shard_missing[k]: shard k/N lacks a run
  static constexpr size_t kFirstMissing = 10;
};

// Streams results.csv and timings.csv into DIR in plan order, reading one run's metrics.json at a time
// (memory bounded whatever the plan's size). When runs are missing, nothing is written and they are
// returned. `shard_count` 0: unknown.
MissingRuns write_tables(const std::string& dir, const SweepDef& def, const Plan& plan, int shard_count);

// One CSV cell for a JSON value: numbers shortest round-trip, strings as they are, anything else as
// compact JSON; quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_cell(const nlohmann::json& value);

}  // namespace polywall::sweep
