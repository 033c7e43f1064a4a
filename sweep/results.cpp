#include "sweep/results.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "sim/metrics_table.h"
#include "store/output_path.h"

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

std::string run_dir(const std::string& dir, const std::string& id) {
  return path_inside((fs::path(dir) / "runs").string(), id);
}
std::string metrics_path(const std::string& dir, const std::string& id) {
  return run_dir(dir, id) + "/metrics.json";
}
std::string claim_path(const std::string& dir, const std::string& id) { return run_dir(dir, id) + "/claim"; }
std::string trajectory_path(const std::string& dir, const std::string& id) {
  return run_dir(dir, id) + "/trajectory.npy";
}

std::optional<json> read_run_metrics(const std::string& dir, const std::string& id) {
  std::ifstream in(metrics_path(dir, id), std::ios::binary);
  if (!in) return std::nullopt;
  json j = json::parse(in, nullptr, false);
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

std::string results_csv(const SweepDef& def, const Plan& plan, const std::vector<json>& records) {
  const std::vector<std::string> metrics = metric_columns();
  std::string out = "index,study,method,run_id,status";
  for (const std::string& a : plan.axis_columns) out += fmt::format(",{}", csv_cell(a));
  for (const std::string& m : metrics) out += fmt::format(",{}", m);
  out += "\n";
  for (const PlannedRun& r : plan.runs) {
    const Study& st = def.studies[r.study];
    const json& rec = records[r.index];
    out += fmt::format("{},{},{},{},{}", r.index, st.name, method_name(r.method), r.run_id, status_of(rec));
    for (const std::string& column : plan.axis_columns) {
      out += ",";
      for (size_t a = 0; a < st.axes.size(); ++a)
        if (st.axes[a].path == column) out += csv_cell(r.values[a]);
    }
    for (const std::string& m : metrics) out += fmt::format(",{}", csv_cell(at_key(rec, m)));
    out += "\n";
  }
  return out;
}

std::string timings_csv(const SweepDef& def, const Plan& plan, const std::vector<json>& records) {
  std::string out = "index,study,method,run_id,status,seconds\n";
  for (const PlannedRun& r : plan.runs) {
    const json& rec = records[r.index];
    out += fmt::format("{},{},{},{},{},{}\n", r.index, def.studies[r.study].name, method_name(r.method),
                       r.run_id, status_of(rec), csv_cell(rec.value("seconds", json())));
  }
  return out;
}

}  // namespace polywall::sweep
