#include "sweep/results.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "sim/metrics_table.h"
#include "store/output_file.h"
#include "sweep/study_contenders.h"

namespace polywall::sweep {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The value at a dotted metrics.json key, or null.
json at_key(const json& record, const std::string& key) {
  const json* at = &record;
  size_t start = 0;
  while (start <= key.size()) {
    const size_t dot = std::min(key.find('.', start), key.size());
    const std::string part = key.substr(start, dot - start);
    if (!at->is_object() || !at->contains(part)) return nullptr;
    at = &(*at)[part];
    start = dot + 1;
  }
  return *at;
}

std::string status_of(const json& record) { return record.value("status", std::string()); }

}  // namespace

// Run ids are 16 hex digits of our own hashing, never text from a file, so the path needs no check
// that it stays inside DIR (store/output_path.h), which would cost a few system calls a run.
std::string run_dir(const std::string& dir, const std::string& id) {
  return fmt::format("{}/runs/{}/{}", dir, id.substr(0, 2), id);
}
std::string metrics_path(const std::string& dir, const std::string& id) {
  return run_dir(dir, id) + "/metrics.json";
}
std::string claim_path(const std::string& dir, const std::string& id) { return run_dir(dir, id) + "/claim"; }
std::string trajectory_path(const std::string& dir, const std::string& id) {
  return run_dir(dir, id) + "/trajectory.npy";
}

void check_run_layout(const std::string& dir) {
  const fs::path runs = fs::path(dir) / "runs";
  std::error_code ec;
  // In the fan-out layout runs/ holds only two-digit folders, so the first run-id folder tells.
  for (fs::directory_iterator it(runs, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() != 16 || name.find_first_not_of("0123456789abcdef") != std::string::npos) continue;
    throw InputError(fmt::format(
        "{}: holds runs in the layout of polywall before the fan-out (runs/<id>/, e.g. {}); runs are now "
        "kept in runs/<first two hex digits>/<id>/. Move them (nothing is simulated again) with:\n"
        "  cd '{}' && for d in ????????????????; do mkdir -p \"${{d:0:2}}\" && mv \"$d\" \"${{d:0:2}}/\"; "
        "done",
        runs.string(), name, runs.string()));
  }
}

std::optional<json> read_run_metrics(const std::string& dir, const std::string& id) {
  std::ifstream in(metrics_path(dir, id), std::ios::binary);
  if (!in) return std::nullopt;
  // Read whole, then parsed: a string parses several times faster than a stream.
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  const std::string status = status_of(j);
  if (status != "ok" && status != "diverged") return std::nullopt;
  return j;
}

std::vector<std::string> metric_columns() {
  // The measures of the metrics table (sim/metrics_table.h), not the where-and-when details beside them.
  std::vector<std::string> out;
  for (const MetricDef& def : metric_defs())
    if (def.role != MetricRole::detail) out.emplace_back(def.key);
  return out;
}

std::string csv_cell(const json& v) {
  std::string text;
  if (v.is_null()) return "";
  if (v.is_number_integer())
    text = fmt::format("{}", v.get<long long>());
  else if (v.is_number_unsigned())
    text = fmt::format("{}", v.get<unsigned long long>());
  else if (v.is_number_float())
    text = fmt::format("{}", v.get<double>());  // shortest round trip
  else if (v.is_string())
    text = v.get<std::string>();
  else
    text = v.dump();
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string results_header(const Plan& plan, const std::vector<std::string>& metrics) {
  std::string out = "index,study,method,run_id,status";
  for (const std::string& a : plan.axis_columns) out += fmt::format(",{}", csv_cell(a));
  for (const std::string& m : metrics) out += fmt::format(",{}", m);
  return out + "\n";
}

void append_results_row(std::string& out, const SweepDef& def, const Plan& plan, size_t index,
                        const std::vector<json>& values, const json& rec,
                        const std::vector<std::string>& metrics) {
  const Study& st = def.studies[study_of(plan, index)];
  fmt::format_to(std::back_inserter(out), "{},{},{},{},{}", index, st.name,
                 method_name(run_method(st, values)), run_id_text(plan.ids[index]), status_of(rec));
  for (const std::string& column : plan.axis_columns) {
    out += ",";
    // The contender column holds a study's own contender as it holds a contender axis's value.
    if (column == kContenderAxis && st.contender_axis < 0) out += csv_cell(st.contender);
    for (size_t a = 0; a < st.axes.size(); ++a)
      if (st.axes[a].path == column) out += csv_cell(values[a]);
  }
  for (const std::string& m : metrics) {
    out += ",";
    out += csv_cell(at_key(rec, m));
  }
  out += "\n";
}

void append_timings_row(std::string& out, const SweepDef& def, const Plan& plan, size_t index,
                        const std::vector<json>& values, const json& rec) {
  const Study& st = def.studies[study_of(plan, index)];
  fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{}\n", index, st.name,
                 method_name(run_method(st, values)), run_id_text(plan.ids[index]), status_of(rec),
                 csv_cell(rec.value("seconds", json())));
}

MissingRuns write_tables(const std::string& dir, const SweepDef& def, const Plan& plan, int shard_count) {
  const std::vector<std::string> metrics = metric_columns();
  MissingRuns missing;
  missing.shard_missing.assign(static_cast<size_t>(std::max(0, shard_count)), false);
  AtomicFile results((fs::path(dir) / "results.csv").string());
  AtomicFile timings((fs::path(dir) / "timings.csv").string());
  std::string rows = results_header(plan, metrics), times = "index,study,method,run_id,status,seconds\n";
  for (size_t s = 0; s < def.studies.size(); ++s) {
    for (size_t i = plan.study_begin[s]; i < plan.study_begin[s + 1]; ++i) {
      const std::optional<json> rec = read_run_metrics(dir, run_id_text(plan.ids[i]));
      if (!rec) {
        if (missing.first.size() < MissingRuns::kFirstMissing) missing.first.push_back(i);
        if (shard_count > 0) missing.shard_missing[i % shard_count] = true;
        missing.count++;
        continue;
      }
      if (missing.count) continue;  // nothing is written now: only count what else is missing
      const std::vector<json> values = axis_values(def.studies[s], i - plan.study_begin[s]);
      append_results_row(rows, def, plan, i, values, *rec, metrics);
      append_timings_row(times, def, plan, i, values, *rec);
      if (rows.size() > (1 << 20)) results.write(rows), rows.clear();
      if (times.size() > (1 << 20)) timings.write(times), times.clear();
    }
  }
  if (missing.count) return missing;  // the temporary files go with their AtomicFiles
  timings.write(times);
  results.write(rows);
  timings.commit();
  results.commit();
  return missing;
}

}  // namespace polywall::sweep
