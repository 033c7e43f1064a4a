// Every metric of a run, once: its metrics.json key, its label and unit, which way is better, how it
// prints and how to read it. metrics.json, the run summary, the report's table and verdict, and every
// other list of metrics iterate metric_defs(); a new metric is one line there (and its field in Metrics).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sim/run.h"

namespace polywall {

// One metric of one run: nothing (it does not apply: no obstacles, never cleared, a single robot), a
// real number, a count, a name, or a pair of robot ids.
// A list of robot ids (behind.first_ids) is the last kind.
using MetricValue =
    std::variant<std::monostate, double, long long, std::string, std::array<int, 2>, std::vector<int>>;

// The field of Metrics a metric lives in, so one entry both reads it (metric_value) and writes it back
// (set_metric, for a run read from its files).
using MetricField =
    std::variant<double Metrics::*, int Metrics::*, long long Metrics::*, std::string Metrics::*,
                 int (Metrics::*)[2], std::optional<int> Metrics::*, std::vector<int> Metrics::*>;

enum class Better { higher, lower, none };  // none: a where or a when, not a quality

// What a metric is for the tables that show it.
enum class MetricRole {
  measure,    // a row of the report's table and of the run summary; a column of every results table
  collision,  // a measure that counts collisions: non-zero is a failure, shown in red
  detail,     // where or when the measure before it happened (step, robots, obstacle): shown beside it
};

// Which runs a metric applies to; elsewhere it is missing.
enum class MetricScope {
  any,
  obstacles,  // a scenario with obstacles
  pressure,   // a run with the MPS pressure (control.collision.law = mps)
  field,      // a run steered by the navigation field (control.guidance = harmonic, with obstacles)
  safety,     // a run with the safety filter (control.safety is not none)
  orca,       // a run of the method orca (a scenario that defines it)
};

struct MetricDef {
  std::string_view key;    // path in metrics.json, '.'-separated: "robot_robot.min_distance"
  std::string_view label;  // for people, HTML allowed (<sub>, entities): the report's row header
  std::string_view text;   // the same in plain text: the run summary, CSV headers' notes
  std::string_view unit;   // "" for counts and ratios; else the paper's length unit or "step"
  Better better;
  MetricRole role;
  MetricScope scope;         // the runs it applies to: missing (and not shown) in any other
  int digits;                // significant digits of a real; 0 for counts, names and ids, shown whole
  std::string_view missing;  // the text of a missing value ("not within the run"), usually ""
  std::string_view reading;  // how to read the value, one sentence
  MetricField field;         // read it with metric_value(), which knows when it does not apply
};

// The metrics, in the order every table shows them.
std::span<const MetricDef> metric_defs();

// Whether `def` applies to the runs of `scenario` (its obstacles, its collision law): tables show it then.
bool metric_applies(const MetricDef& def, const Scenario& scenario);

// The value of `def` in a run's metrics; missing (std::monostate) where it does not apply.
MetricValue metric_value(const MetricDef& def, const Metrics& metrics);

// Stores `value` (as metric_value() gave it) in its field; a missing real becomes NaN, a missing
// count 0, a missing step std::nullopt.
void set_metric(const MetricDef& def, Metrics& metrics, const MetricValue& value);

// The entry of `key`; nullptr when there is none.
const MetricDef* find_metric(std::string_view key);

// The value as a number, for comparing runs: counts and reals; nothing for names, ids and missing values.
std::optional<double> metric_number(const MetricValue& value);

// Plain text of a value: `digits` significant digits, no exponent within 1e-4..1e6 ("0.2813", "1.0011",
// "3000"); ids as "59-60", a list of ids as "3, 7, 12"; a missing value as def.missing.
std::string format_metric(const MetricDef& def, const MetricValue& value);

}  // namespace polywall
