// control.safety at the scenario boundary (docs/model.md, "Extension: a safety filter"): its keys, their
// defaults from r and d*, and the start every margin must already hold. Used by sim/scenario_parse.cpp only.
#pragma once

#include <nlohmann/json.hpp>

#include "scenario/json_reader.h"
#include "scenario/scenario.h"

namespace polywall {

// docs/model.md's defaults for robots of radius r in a lattice of spacing d*, with the filter off.
SafetyDef default_safety(double robot_radius, double spacing);

// "none", or {"filter": "barrier", ...} with every field optional. Throws ScenarioError with the path of the
// first value the guarantee cannot hold with.
SafetyDef read_safety(const JsonReader<nlohmann::json>& rd, const nlohmann::json& j, double robot_radius,
                      double spacing);

// With the filter on, the start must hold every margin: the guarantee is an induction from it. Fails naming
// the pair of robots, or the robot and the obstacle, that break one.
void check_safety_start(const JsonReader<nlohmann::json>& rd, const Scenario& sc);

}  // namespace polywall
