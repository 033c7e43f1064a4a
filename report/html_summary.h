// The report across scenarios: a summary table that opens the page when it holds more than one
// scenario, and report.json, the same figures for scripts and regression checks.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "report/section.h"

namespace polywall::report {

// The metrics the summary shows, in column order, with their short column headings.
struct SummaryColumn {
  std::string_view key;      // a metrics-table key
  std::string_view heading;  // plain text
};
extern const std::vector<SummaryColumn> kSummaryColumns;

// One row per scenario, each metric's methods in adjacent columns; a thumbnail of the scenario's
// trajectory overlays links to its section. Collisions and stuck robots that are not
// zero are red, the better value is marked as in the metrics table, a null cleared step reads "never".
// When a scenario uses the MPS pressure, a column names each row's robot-robot law, and when one uses the
// safety filter, a column names each row's filter; scenarios that differ only in those (the Gaussian, mps
// central, mps distributed; the filter off and on) are grouped in adjacent rows. The filter's own metrics
// get columns only when a scenario of the page has the filter. A page with contenders has a row per
// scenario and contender instead (the scenario's cell spanning its contenders' rows) and a column per
// metric, so six contenders fit a 1400-pixel page; the law and filter columns are then each contender's.
std::string summary_table(const std::vector<ScenarioSection>& sections);

// report.json: {"scenarios": [{"name", "file", "hash", "section", "methods": {METHOD: {KEY: value}}}]},
// with every metrics-table key (its value as in metrics.json: a number, a name, [id, id] or null).
std::string report_json(const std::vector<ScenarioSection>& sections);

}  // namespace polywall::report
