#pragma once
// How a figure names a sweep axis: the parameter's symbol and unit ("k_w (1/step)") on the axis, where a
// reader looks; the JSON path it came from goes in the figure's caption.
#include <string>

namespace polywall::report {

// The axis label for a sweep axis path: "H (length units)" for a method's parameter, and the path itself
// for any other path (swarm.rows, obstacles[0].transform.rotate_deg).
std::string axis_label(const std::string& path);

}  // namespace polywall::report
