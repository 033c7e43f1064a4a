// control.liveness at the scenario boundary (docs/model.md, "Extension: liveness"): "none", or an object
// naming its rule and that rule's parameters. Used by scenario/scenario_parse.cpp only.
#pragma once

#include <nlohmann/json.hpp>

#include "scenario/json_reader.h"
#include "scenario/scenario.h"

namespace polywall {

// The rule `{}` picks, with its defaults: the one that measured best (docs/liveness.md).
inline constexpr LivenessRule kRecommendedLiveness = LivenessRule::tangent;

// "none", or {"rule": NAME, ...} with every key optional ({} is the recommended rule). Throws ScenarioError
// naming the JSON path of the first value it refuses, and a key that belongs to another rule.
LivenessDef read_liveness(const JsonReader<nlohmann::json>& rd, const nlohmann::json& j);

// The field rule reads the navigation field: fails, naming control.liveness.rule, without it. (The stage
// reads the filter's active rows when the filter is on; without it, only its window's tests can find a
// deadlock.)
void check_liveness_needs(const JsonReader<nlohmann::json>& rd, const ControlDef& control);

}  // namespace polywall
