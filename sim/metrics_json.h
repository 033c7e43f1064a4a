// metrics.json's object for one run, from the metrics table (sim/metrics_table.h): what `polywall run`
// writes and the Python module's Result.metrics returns, made by this one function.
#pragma once

#include <nlohmann/json.hpp>

#include "sim/run.h"
#include "sim/scenario.h"

namespace polywall {

// Ids are 1-based; a metric that does not apply is null, and so is a group none of whose metrics applies.
nlohmann::json metrics_to_json(const Scenario& scenario, const RunResult& run);

}  // namespace polywall
