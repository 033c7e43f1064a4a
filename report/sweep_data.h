// What `polywall sweep` leaves in its folder, read back for the report: DIR/plan.json (the studies, their
// axes and the ordered runs) and DIR/results.csv (one row per run). Both are checked here, once, like
// any input; the rest of the report trusts these structs.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenario/error.h"
#include "scenario/scenario.h"

namespace polywall::report {

// A sweep folder that can't be read: bad input (exit code 2). what() reads "FILE: where: what was
// expected".
class SweepDataError : public InputError {
 public:
  using InputError::InputError;
};

enum class AxisScale { linear, log, list };

struct SweepAxis {
  std::string path;  // into the scenario's JSON: "methods.polygon_wall.k_w"
  AxisScale scale = AxisScale::list;
  std::vector<double> values;        // in plan order (at least one)
  std::optional<double> base_value;  // the base scenario's own value at `path`, when it has one
  // A list of other values than numbers (strings, objects such as {"law": "mps", "solver": "central"}):
  // each value's text, in plan order, and `values` holds their positions 0, 1, 2, ...; empty otherwise.
  std::vector<std::string> labels;
  std::vector<nlohmann::json> raw;  // those values as the plan gives them, to match runs to (labels only)
};

// An axis value for tables: the number to `digits` significant digits, or the label of a labelled axis.
std::string axis_value_text(const SweepAxis& axis, size_t index, int digits);

// The axis that varies a study's contender (docs/sweeps.md, "Contenders"): a labelled axis of names.
inline constexpr const char* kContenderAxisPath = "contender";

struct SweepStudy {
  std::string name;
  // The study's method: the one it runs, or its contender's; with a contender axis, that of the axis's
  // first contender (each run has its own, SweepRow::method).
  Method method = Method::polygon_wall;
  std::string contender;  // the contender the study runs, "" for a study of a method or a contender axis
  // A contender axis's names and their methods, in the axis's order; empty otherwise.
  std::vector<std::pair<std::string, Method>> contenders;
  // Names the study in titles and tables: its contender, "contenders" for a contender axis, else its method.
  std::string label() const;
  bool of_method() const { return contender.empty() && contenders.empty(); }
  std::string base;      // the study's scenario file (absolute)
  std::string scenario;  // that scenario's name: studies on the same scenario are compared
  std::vector<SweepAxis> axes;
  // Runs per axis value combination is one: the plan is the cartesian product, first axis slowest.
  size_t runs() const;
};

// One row of results.csv. Metric cells are NaN where the file leaves them empty (a diverged run, or a
// metric that does not apply, such as wall distances without obstacles).
struct SweepRow {
  int index = 0;
  std::string study;
  Method method = Method::polygon_wall;
  std::string contender;  // the contender it ran (its study's, or its contender axis's value), or ""
  std::string label() const { return contender.empty() ? std::string(method_name(method)) : contender; }
  std::string run_id;
  bool diverged = false;
  std::vector<size_t> cell;                     // per axis of its study, the index into SweepAxis::values
  std::map<std::string, double> cols;           // every column after status, by name
  double get(const std::string& column) const;  // NaN when absent or empty
};

struct SweepData {
  std::string dir;
  std::string name, description;
  std::vector<SweepStudy> studies;  // in plan order
  std::vector<SweepRow> rows;       // in plan order, one per run of the plan
};

// The metric columns of results.csv that the report reads; keys as in metrics.json, flattened with '.'.
inline constexpr const char* kColMinPair = "robot_robot.min_distance";
inline constexpr const char* kColPairSteps = "robot_robot.collision_pair_steps";
inline constexpr const char* kColMinWall = "robot_obstacle.min_distance";
inline constexpr const char* kColWallSteps = "robot_obstacle.collision_robot_steps";
inline constexpr const char* kColDetourMean = "detour.mean";
inline constexpr const char* kColTunable = "tunable_parameters";

// Reads and checks DIR/plan.json and DIR/results.csv. Throws SweepDataError naming the file and what is
// wrong: missing or unreadable, malformed, or the two disagreeing with each other.
SweepData load_sweep(const std::string& dir);

// The same from text already in memory; `dir` names the files in messages.
SweepData parse_sweep(const std::string& plan_json, const std::string& results_csv, const std::string& dir);

}  // namespace polywall::report
