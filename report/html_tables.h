// The report's tables: the scenario's parameters (the paper's Tables 1 and 2), the method-specific
// parameters, and the metrics of every method in adjacent columns.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/metrics_table.h"
#include "sim/run.h"

namespace polywall::report {

// Shared and per-method parameters, one row per group of symbols as the paper's tables have them.
std::string parameter_table(const Scenario& scenario);

// Each method's own parameters and their count (Metrics::tunable_parameters).
std::string method_parameter_table(const Scenario& scenario, const std::vector<const RunResult*>& runs);

// One row per metric, one column per run. The better value of a row is marked (bold, with a check mark,
// not by colour alone); a non-zero collision count is shown in red.
std::string metrics_table(const Scenario& scenario, const std::vector<const RunResult*>& runs);

// The better value of a metric over the runs (MetricDef::better), when they differ; a tie marks nobody.
std::optional<double> best_value(const MetricDef& def, const std::vector<const RunResult*>& runs);

}  // namespace polywall::report
