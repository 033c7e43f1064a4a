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

#include "sim/run.h"

namespace polywall {

// One metric of one run: nothing (it does not apply: no obstacles, never cleared, a single robot), a
// real number, a count, a name, or a pair of robot ids.
using MetricValue = std::variant<std::monostate, double, long long, std::string, std::array<int, 2>>;

enum class Better { higher, lower, none };  // none: a where or a when, not a quality

// What a metric is for the tables that show it.
enum class MetricRole {
  measure,    // a row of the report's table and of the run summary; a column of every results table
  collision,  // a measure that counts collisions: non-zero is a failure, shown in red
  detail,     // where or when the measure before it happened (step, robots, obstacle): shown beside it
};

struct MetricDef {
  std::string_view key;    // path in metrics.json, '.'-separated: "robot_robot.min_distance"
  std::string_view label;  // for people, HTML allowed (<sub>, entities): the report's row header
  std::string_view text;   // the same in plain text: the run summary, CSV headers' notes
  std::string_view unit;   // "" for counts and ratios; else the paper's length unit or "step"
  Better better;
  MetricRole role;
  bool obstacles;            // about obstacles: does not apply (missing) to a scenario without any
  int digits;                // significant digits of a real; 0 for counts, names and ids, shown whole
  std::string_view missing;  // the text of a missing value ("not within the run"), usually ""
  std::string_view reading;  // how to read the value, one sentence
  MetricValue (*value)(const Metrics&);  // use metric_value(), which knows when it does not apply
};

// The metrics, in the order every table shows them.
std::span<const MetricDef> metric_defs();

// The value of `def` in a run's metrics; missing (std::monostate) where it does not apply.
MetricValue metric_value(const MetricDef& def, const Metrics& metrics);

// The entry of `key`; nullptr when there is none.
const MetricDef* find_metric(std::string_view key);

// The value as a number, for comparing runs: counts and reals; nothing for names, ids and missing values.
std::optional<double> metric_number(const MetricValue& value);

// Plain text of a value: `digits` significant digits, no exponent within 1e-4..1e6 ("0.2813", "1.0011",
// "3000"); ids as "59-60"; a missing value as def.missing.
std::string format_metric(const MetricDef& def, const MetricValue& value);

}  // namespace polywall
