// A Scenario written back as scenario JSON, resolved: transforms applied and every default filled in.
// `polywall validate --print` shows it, and `polywall generate` writes its obstacles with it; the text
// parses back to the same scenario.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"

namespace polywall {

// Keys in the order docs/scenarios.md documents them.
nlohmann::ordered_json obstacle_to_json(const Obstacle& obstacle);
nlohmann::ordered_json scenario_to_json(const Scenario& scenario);

// Two-space indented JSON with arrays of plain numbers on one line ([x, y], vertex lists stay short),
// ending in a newline. Numbers print in their shortest round-trip form.
std::string pretty_json(const nlohmann::ordered_json& j);

}  // namespace polywall
