// A short verdict per scenario, put together from the metrics alone (never hand-written), e.g.
// "Both methods avoid every collision; polygon_wall's mean detour is 0.4% shorter; it needs 2 tunable
// parameters against 6."
#pragma once

#include <string>
#include <vector>

#include "sim/run.h"

namespace polywall::report {

// Plain text (not HTML). Compares polygon_wall against potential when both ran; otherwise sums up the
// runs there are.
std::string verdict(const std::vector<const RunResult*>& runs, bool has_obstacles);

}  // namespace polywall::report
