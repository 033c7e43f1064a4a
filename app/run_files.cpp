#include "app/run_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "app/cli.h"
#include "app/output_folder.h"
#include "render/output_file.h"
#include "sim/metrics_table.h"

namespace polywall::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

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

std::string npy_header(int frames, int robots) {
  std::string dict =
      fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}, 2), }}", frames, robots);
  // Magic (6) + version (2) + length (2) + dict + '\n' must be a multiple of 64 (the format's alignment).
  size_t total = 10 + dict.size() + 1;
  dict.append((64 - total % 64) % 64, ' ');
  dict += '\n';
  std::string h("\x93NUMPY\x01\x00", 8);
  h += static_cast<char>(dict.size() & 0xff);
  h += static_cast<char>(dict.size() >> 8);
  return h + dict;
}

}  // namespace

json metrics_to_json(const Scenario& sc, const RunResult& run) {
  json j;
  j["scenario"] = sc.name;
  j["scenario_hash"] = sc.hash;
  j["method"] = method_name(run.method);
  j["robots"] = sc.swarm.count();
  j["steps"] = run.steps;
  j["save_every"] = run.save_every;
  j["seconds"] = run.seconds;
  for (const MetricDef& def : metric_defs()) {
    json* slot = &j;  // the key's '.'-separated path, one object per part
    for (size_t begin = 0, end = 0; end != std::string_view::npos; begin = end + 1) {
      end = def.key.find('.', begin);
      slot = &(*slot)[std::string(def.key.substr(begin, end - begin))];
    }
    *slot = metric_json(metric_value(def, run.metrics));
  }
  // A group none of whose metrics applies (robot_obstacle without obstacles) is null as a whole.
  for (auto& [key, group] : j.items())
    if (group.is_object() &&
        std::all_of(group.begin(), group.end(), [](const json& v) { return v.is_null(); }))
      group = nullptr;
  return j;
}

void write_trajectory_npy(const std::string& path, const RunResult& run) {
  AtomicFile f(path);
  f.write(npy_header(run.frames(), run.robots()));
  static_assert(std::endian::native == std::endian::little, ".npy is written as '<f8'");
  f.write(run.trajectory.data(), static_cast<size_t>(run.trajectory.size()) * sizeof(double));
  f.commit();
}

void write_tracked_csv(const std::string& path, const RunResult& run) {
  AtomicFile f(path);
  fmt::memory_buffer buf;
  fmt::format_to(std::back_inserter(buf), "step");
  for (const auto& t : run.tracked) {
    for (int j : t.neighbours) fmt::format_to(std::back_inserter(buf), ",d{}_{}", t.id, j);
    fmt::format_to(std::back_inserter(buf), ",d{}_wall", t.id);
  }
  buf.push_back('\n');
  for (int k = 0; k <= run.steps; ++k) {
    fmt::format_to(std::back_inserter(buf), "{}", k);
    for (const auto& t : run.tracked) {
      for (Eigen::Index c = 0; c < t.neighbour_distance.cols(); ++c)
        fmt::format_to(std::back_inserter(buf), ",{}", t.neighbour_distance(k, c));
      if (std::isfinite(t.wall_distance[k]))
        fmt::format_to(std::back_inserter(buf), ",{}", t.wall_distance[k]);
      else
        fmt::format_to(std::back_inserter(buf),
                       ",");  // no obstacle: an empty field, which numpy reads as nan
    }
    buf.push_back('\n');
    if (buf.size() > (1 << 20)) f.write(buf.data(), buf.size()), buf.clear();
  }
  f.write(buf.data(), buf.size());
  f.commit();
}

void write_run_outputs(const std::string& dir, const Scenario& sc, const std::vector<RunResult>& runs) {
  json summary;
  summary["scenario"] = sc.name;
  summary["scenario_hash"] = sc.hash;
  for (const RunResult& run : runs) {
    const std::string sub = (fs::path(dir) / method_name(run.method)).string();
    ensure_directory(sub);
    write_trajectory_npy(sub + "/trajectory.npy", run);
    write_tracked_csv(sub + "/tracked.csv", run);
    json m = metrics_to_json(sc, run);
    write_file_atomic(sub + "/metrics.json", m.dump(2) + "\n");
    summary["methods"][method_name(run.method)] = m;
  }
  write_file_atomic((fs::path(dir) / "summary.json").string(), summary.dump(2) + "\n");
}

std::optional<RunResult> load_run_trajectory(const std::string& dir, const Scenario& sc, Method method) {
  const fs::path sub = fs::path(dir) / method_name(method);
  const fs::path mpath = sub / "metrics.json", tpath = sub / "trajectory.npy";
  if (!fs::exists(mpath) || !fs::exists(tpath)) return std::nullopt;
  if (std::string why; !folder_finished(dir, &why)) {
    static std::set<std::string> told;  // once a folder, not once a method
    if (told.insert(dir).second) fmt::print(stderr, "polywall: not reusing the runs in {}: {}\n", dir, why);
    return std::nullopt;
  }
  json m;
  try {
    std::ifstream in(mpath);
    m = json::parse(in);
  } catch (const std::exception& e) {
    throw cli::InputError(
        fmt::format("{}: unreadable ({}); delete it or run polywall run again", mpath.string(), e.what()));
  }
  if (!m.is_object() || !m.value("scenario_hash", json()).is_string() ||
      !m.value("steps", json()).is_number_integer() || !m.value("save_every", json()).is_number_integer())
    throw cli::InputError(
        fmt::format("{}: not a polywall metrics.json (scenario_hash, steps and save_every are "
                    "missing or of the wrong type); delete it or run polywall run again",
                    mpath.string()));
  if (m["scenario_hash"].get<std::string>() != sc.hash) return std::nullopt;  // another scenario's outputs
  RunResult run;
  run.method = method;
  run.steps = m["steps"].get<int>();
  run.save_every = m["save_every"].get<int>();
  const int n = sc.swarm.count();
  if (run.steps < 0 || run.save_every < 1)
    throw cli::InputError(fmt::format("{}: steps or save_every missing", mpath.string()));
  const int frames = run.steps / run.save_every + 1;
  const std::string header = npy_header(frames, n);
  const auto want = header.size() + static_cast<uintmax_t>(frames) * n * 2 * sizeof(double);
  std::ifstream in(tpath, std::ios::binary);
  std::string got(header.size(), '\0');
  if (!in.read(got.data(), static_cast<std::streamsize>(got.size())) || got != header)
    throw cli::InputError(
        fmt::format("{}: not the (frames={}, N={}, 2) float64 array its metrics.json describes; "
                    "delete it or run polywall run again",
                    tpath.string(), frames, n));
  if (fs::file_size(tpath) != want)
    throw cli::InputError(
        fmt::format("{}: truncated or padded ({} bytes, expected {}); run polywall run again", tpath.string(),
                    fs::file_size(tpath), want));
  run.trajectory.resize(2 * static_cast<Eigen::Index>(n), frames);
  in.read(reinterpret_cast<char*>(run.trajectory.data()),
          static_cast<std::streamsize>(run.trajectory.size() * sizeof(double)));
  if (!in) throw cli::InputError(fmt::format("{}: cannot read", tpath.string()));
  return run;
}

}  // namespace polywall::app
