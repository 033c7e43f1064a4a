// The plan: every run of a sweep, in order, each resolved, validated and hashed into its run id before
// any run starts. Only the ids are kept (8 bytes a run): a run's values follow from its index, and its
// scenario is resolved again when it runs, so a million-run plan fits in a few tens of MB.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sweep/sweep_file.h"

namespace polywall::sweep {

struct Plan {
  std::vector<std::uint64_t> ids;         // the run id of each run, in plan order
  std::vector<size_t> study_begin;        // the index of each study's first run, then the plan's size
  std::vector<std::string> axis_columns;  // every axis path, in order of first appearance over studies
  size_t size() const { return ids.size(); }
};

// One run, whole: what a run needs to be simulated.
struct PlannedRun {
  int index = 0;  // position in the plan, 0-based
  int study = 0;  // index into SweepDef::studies
  Method method = Method::polygon_wall;
  std::string contender;               // the contender it runs (docs/sweeps.md), "" for a study's method
  std::vector<nlohmann::json> values;  // the value of each of the study's axes, in axis order
  std::string run_id;                  // run_id(resolved, method, contender): names runs/<2 hex>/<id>/
  nlohmann::json resolved;             // the scenario's JSON for this run (only the run's method kept)
  Scenario scenario;                   // the same, parsed and validated
};

// Expands every study (cartesian product, the first axis slowest), resolves, validates and hashes each
// scenario, on `threads` threads (0: one per core; the plan does not depend on it). An error names the
// study, the axis, the value and the scenario's own message; of several, the first in plan order.
// Throws ScenarioError.
Plan make_plan(const SweepDef& def, int threads = 0);

// The study of plan index `index`, and the values of its axes (the odometer, the last axis fastest).
int study_of(const Plan& plan, size_t index);
std::vector<nlohmann::json> axis_values(const Study& study, size_t offset_in_study);

// Run `index` of the plan, resolved and validated again (the same as make_plan found it).
PlannedRun planned_run(const SweepDef& def, const Plan& plan, size_t index);

// A stable digest of the canonical scenario JSON (keys sorted, no whitespace), the method and a
// contender's name when it is not the method's: key order and whitespace of the files do not change it,
// any value does. 16 hex digits.
std::string run_id(const nlohmann::json& resolved, Method method, const std::string& contender = "");
std::string run_id_text(std::uint64_t id);

// Writes plan.json to `path` (atomically), one run a line as it goes: name, description, sweep_file,
// studies (with their axes) and runs, as the report reads it.
void write_plan_json(const std::string& path, const SweepDef& def, const Plan& plan);

}  // namespace polywall::sweep
