#include "store/run_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "sim/metrics_table.h"
#include "store/npy.h"
#include "store/output_file.h"

namespace polywall::store {

std::string contender_dir(const std::string& dir, const std::string& contender) {
  return (std::filesystem::path(dir) / contender).string();
}

Contender run_contender(const Scenario& sc, const RunResult& run) {
  if (const Contender* c = find_contender(sc, run.contender)) return *c;
  // A method of the user's own (a Python controller): its name, under the scenario's control.
  if (!run.contender.empty()) return {run.contender, run.method, sc.control, sc.hash};
  // A run of simulate() alone: the scenario's control, named after its method.
  return {method_name(run.method), run.method, sc.control, sc.hash};
}

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kRunAgain = "delete it or run polywall run again";

json metric_json(const MetricValue& value) {
  return std::visit(
      [](const auto& v) -> json {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::monostate>)
          return nullptr;
        else
          return v;
      },
      value);
}

MetricValue metric_from_json(const json& j) {
  if (j.is_number_integer()) return j.get<long long>();
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) return j.get<std::string>();
  const bool ids =
      j.is_array() && std::all_of(j.begin(), j.end(), [](const json& v) { return v.is_number_integer(); });
  if (ids && j.size() == 2) return std::array<int, 2>{j[0].get<int>(), j[1].get<int>()};
  if (ids) return j.get<std::vector<int>>();
  return {};
}

// The slot of a '.'-separated key in `j`, one object per part.
json* slot_of(json& j, std::string_view key) {
  json* slot = &j;
  for (size_t begin = 0, end = 0; end != std::string_view::npos; begin = end + 1) {
    end = key.find('.', begin);
    slot = &(*slot)[std::string(key.substr(begin, end - begin))];
  }
  return slot;
}

const json* find_slot(const json& j, std::string_view key) {
  const json* slot = &j;
  for (size_t begin = 0, end = 0; end != std::string_view::npos; begin = end + 1) {
    end = key.find('.', begin);
    if (!slot->is_object()) return nullptr;
    auto it = slot->find(std::string(key.substr(begin, end - begin)));
    if (it == slot->end()) return nullptr;
    slot = &*it;
  }
  return slot;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;  // after the step column; an empty field is +inf
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

Csv read_csv(const std::string& path, int rows) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) throw InputError(fmt::format("{}: cannot read; {}", path, kRunAgain));
  Csv csv;
  csv.header = split(line);
  csv.columns.assign(csv.header.size() - 1, std::vector<double>(static_cast<size_t>(rows)));
  for (int k = 0; k < rows; ++k) {
    if (!std::getline(in, line))
      throw InputError(fmt::format("{}: truncated ({} of {} rows); {}", path, k, rows, kRunAgain));
    const std::vector<std::string> fields = split(line);
    if (fields.size() != csv.header.size())
      throw InputError(fmt::format("{}: row {} has {} fields, expected {}; {}", path, k + 1, fields.size(),
                                   csv.header.size(), kRunAgain));
    for (size_t c = 1; c < fields.size(); ++c) {
      char* end = nullptr;
      const double x =
          fields[c].empty() ? std::numeric_limits<double>::infinity() : std::strtod(fields[c].c_str(), &end);
      if (!fields[c].empty() && *end != '\0')
        throw InputError(
            fmt::format("{}: row {}: '{}' is not a number; {}", path, k + 1, fields[c], kRunAgain));
      csv.columns[c - 1][static_cast<size_t>(k)] = x;
    }
  }
  return csv;
}

Eigen::VectorXd vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

json metrics_to_json(const Scenario& sc, const RunResult& run) {
  json j;
  j["scenario"] = sc.name;
  j["scenario_hash"] = sc.hash;
  j["method"] = method_name(run.method);
  // A contender named otherwise than its method (a scenario's `contenders`) says so.
  if (renamed(run)) j["contender"] = run.contender;
  j["robots"] = sc.swarm.count();
  j["steps"] = run.steps;
  j["save_every"] = run.save_every;
  j["seconds"] = run.seconds;
  for (const MetricDef& def : metric_defs())
    *slot_of(j, def.key) = metric_json(metric_value(def, run.metrics));
  // A trajectory kept every S steps was measured at those steps alone (sim/metrics.h, sample_every).
  if (const int every = run.metrics.sampled_every; every > 1)
    j["sampled"] = {{"every", every},
                    {"note", fmt::format("measured at steps 0, {0}, {1}, ... only (the trajectory's frames): "
                                         "the closest pair and wall and the collisions at those steps, the "
                                         "detour along straight segments between them, stuck and behind "
                                         "over windows that open at one; each series row holds for {0} "
                                         "steps",
                                         every, 2 * every)}};
  // A group none of whose metrics applies (robot_obstacle without obstacles) is null as a whole.
  for (auto& [key, group] : j.items())
    if (group.is_object() &&
        std::all_of(group.begin(), group.end(), [](const json& v) { return v.is_null(); }))
      group = nullptr;
  return j;
}

std::optional<RunResult> read_run_header(const std::string& path, const Scenario& sc, Method method,
                                         bool any_scenario) {
  json m;
  try {
    std::ifstream in(path);
    m = json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: unreadable ({}); {}", path, e.what(), kRunAgain));
  }
  if (!m.is_object() || !m.value("scenario_hash", json()).is_string() ||
      !m.value("steps", json()).is_number_integer() || !m.value("save_every", json()).is_number_integer())
    throw InputError(
        fmt::format("{}: not a polywall metrics.json (scenario_hash, steps and save_every are "
                    "missing or of the wrong type); {}",
                    path, kRunAgain));
  if (!any_scenario && m["scenario_hash"].get<std::string>() != sc.hash)
    return std::nullopt;  // another scenario's outputs
  RunResult run;
  run.method = method;
  run.steps = m["steps"].get<int>();
  run.save_every = m["save_every"].get<int>();
  run.seconds = m.value("seconds", 0.0);
  if (run.steps < 0 || run.save_every < 1)
    throw InputError(fmt::format("{}: steps or save_every out of range; {}", path, kRunAgain));
  run.metrics.has_obstacles = !sc.obstacles.empty();
  run.metrics.has_pressure = sc.control.collision.law == CollisionLaw::mps;
  run.metrics.has_field = sc.control.guidance.field == Guidance::harmonic && !sc.obstacles.empty();
  run.metrics.has_safety = sc.control.safety.filter != SafetyFilter::none;
  run.metrics.has_liveness = sc.control.liveness.rule != LivenessRule::none;
  run.metrics.has_orca = method == Method::orca;
  for (const MetricDef& def : metric_defs()) {
    const json* v = find_slot(m, def.key);
    set_metric(def, run.metrics, v ? metric_from_json(*v) : MetricValue());
  }
  return run;
}

void read_trajectory_npy(const std::string& path, const Scenario& sc, RunResult& run) {
  run.trajectory = map_trajectory_npy(path, run.steps / run.save_every + 1, sc.swarm.count());
}

void read_tracked_csv(const std::string& path, RunResult& run) {
  const Csv csv = read_csv(path, run.steps + 1);
  run.tracked.clear();
  // The header names the columns: d<id>_<neighbour> for each neighbour, then d<id>_wall.
  for (size_t c = 1; c < csv.header.size(); ++c) {
    int id = 0, other = 0;
    char rest = 0;
    const std::string& h = csv.header[c];
    if (std::sscanf(h.c_str(), "d%d_wall%c", &id, &rest) == 1 && h.ends_with("_wall")) {
      if (run.tracked.empty() || run.tracked.back().id != id) run.tracked.push_back({id, {}, {}, {}});
      TrackedSeries& t = run.tracked.back();
      t.wall_distance = vec(csv.columns[c - 1]);
      t.neighbour_distance.resize(run.steps + 1, static_cast<Eigen::Index>(t.neighbours.size()));
      for (size_t j = 0; j < t.neighbours.size(); ++j)
        t.neighbour_distance.col(static_cast<Eigen::Index>(j)) =
            vec(csv.columns[c - 1 - t.neighbours.size() + j]);
    } else if (std::sscanf(h.c_str(), "d%d_%d%c", &id, &other, &rest) == 2) {
      if (run.tracked.empty() || run.tracked.back().id != id || run.tracked.back().wall_distance.size() > 0)
        run.tracked.push_back({id, {}, {}, {}});
      run.tracked.back().neighbours.push_back(other);
    } else {
      throw InputError(fmt::format("{}: unexpected column '{}'; {}", path, h, kRunAgain));
    }
  }
}

void read_series_csv(const std::string& path, RunResult& run) {
  const Csv csv = read_csv(path, run.steps + 1);
  if (csv.header !=
      std::vector<std::string>{"step", "min_pair_distance", "min_wall_distance", "formation_rms"})
    throw InputError(fmt::format("{}: not a polywall series.csv; {}", path, kRunAgain));
  run.series.min_pair_distance = vec(csv.columns[0]);
  run.series.min_wall_distance = vec(csv.columns[1]);
  run.series.formation_rms = vec(csv.columns[2]);
}

// ---- pressure.npy and correction.npy: one value a robot and kept frame (sim/run.h) ----

namespace {

// A (N x frames) matrix as a (frames, N) array: column f is the file's row f.
void write_frame_values_npy(const std::string& path, const Eigen::MatrixXd& values) {
  AtomicFile f(path);
  f.write(npy_header({values.cols(), values.rows()}));
  f.write(values.data(), static_cast<size_t>(values.size()) * sizeof(double));
  f.commit();
}

void read_frame_values_npy(const std::string& path, const Scenario& sc, const RunResult& run,
                           Eigen::MatrixXd& values) {
  const int n = sc.swarm.count(), frames = run.frames();
  // Through the trajectory's mapped reader, with its checks; the values are copied out of the map
  // (N x frames, column f = frame f: the file's C-order rows), half a trajectory's size.
  const auto mapped = map_npy(path, {frames, n}, fmt::format("(frames={}, N={})", frames, n));
  values = Eigen::Map<const Eigen::MatrixXd>(mapped->data, n, frames);
}

}  // namespace

void write_pressure_npy(const std::string& path, const RunResult& run) {
  write_frame_values_npy(path, run.pressure);
}

void read_pressure_npy(const std::string& path, const Scenario& sc, RunResult& run) {
  read_frame_values_npy(path, sc, run, run.pressure);
}

void write_correction_npy(const std::string& path, const RunResult& run) {
  write_frame_values_npy(path, run.correction);
}

void read_correction_npy(const std::string& path, const Scenario& sc, RunResult& run) {
  read_frame_values_npy(path, sc, run, run.correction);
}

void write_deadlock_npy(const std::string& path, const RunResult& run) {
  write_frame_values_npy(path, run.deadlock);
}

void read_deadlock_npy(const std::string& path, const Scenario& sc, RunResult& run) {
  read_frame_values_npy(path, sc, run, run.deadlock);
}

}  // namespace polywall::store
