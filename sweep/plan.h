// The plan: every run of a sweep, in order, each a resolved and validated scenario with its run id.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/scenario.h"
#include "sweep/sweep_file.h"

namespace polywall::sweep {

struct PlannedRun {
  int index = 0;  // position in the plan, 0-based
  int study = 0;  // index into SweepDef::studies
  Method method = Method::polygon_wall;
  std::vector<nlohmann::json> values;  // the value of each of the study's axes, in axis order
  std::string run_id;                  // run_id(resolved, method): names runs/<id>/
  nlohmann::json resolved;             // the scenario's JSON for this run (only the study's method kept)
  Scenario scenario;                   // the same, parsed and validated
};

struct Plan {
  std::vector<PlannedRun> runs;
  std::vector<std::string> axis_columns;  // every axis path, in order of first appearance over studies
};

// Expands every study (cartesian product, the first axis slowest), resolves and validates each
// scenario before any run starts. An error names the study, the axis, the value and the scenario's
// own message. Throws ScenarioError.
Plan make_plan(const SweepDef& def);

// A stable digest of the canonical scenario JSON (keys sorted, no whitespace) and the method: key
// order and whitespace of the files do not change it, any value does. 16 hex digits.
std::string run_id(const nlohmann::json& resolved, Method method);

// plan.json: name, description, sweep_file, studies (with their axes) and runs, as the report reads it.
std::string plan_json(const SweepDef& def, const Plan& plan);

}  // namespace polywall::sweep
