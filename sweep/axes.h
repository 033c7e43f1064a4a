// A sweep axis: a path into the scenario and the values it takes (the "axis value": a list, or
// {"from", "to", "num", "scale"}).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace polywall::sweep {

enum class AxisScale { linear, log, list };
const char* scale_name(AxisScale scale);  // "linear", "log" or "list", as plan.json spells them

struct Axis {
  std::string path;  // e.g. "methods.polygon_wall.k_w" (sim/scenario_paths.h)
  AxisScale scale = AxisScale::list;
  std::vector<nlohmann::json> values;  // in sweep order; numbers, or any JSON value for a list axis
  nlohmann::json base_value;           // the value at `path` in the study's base after overrides, or null
};

// `num` >= 2 values from `from` to `to`, both ends exactly. Linear: from + (to - from) i / (num - 1);
// log: from (to / from)^(i / (num - 1)), which needs from and to of one sign and non-zero (the caller
// checks). Interior values are the formula's; the ends are pinned so that `to` reads back as written.
std::vector<double> expand_range(double from, double to, int num, AxisScale scale);

}  // namespace polywall::sweep
