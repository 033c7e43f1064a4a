#include "sweep/plan.h"

#include <fmt/format.h>

#include "sim/scenario_paths.h"

namespace polywall::sweep {

namespace {

using nlohmann::json;

// FNV-1a, 64 bits: enough for the runs of any sweep, and the same on every machine.
unsigned long long fnv1a(std::string_view bytes, unsigned long long h = 1469598103934665603ull) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string value_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// The message of a scenario that does not validate, with what made it: the study, the axis whose path
// the scenario's message names (or every axis value when it names none), and the value.
std::string describe_failure(const SweepDef& def, const Study& st, const std::vector<json>& values,
                             const std::string& scenario_message) {
  std::vector<std::string> parts;
  for (size_t a = 0; a < st.axes.size(); ++a)
    if (scenario_message.find(": " + st.axes[a].path) != std::string::npos)
      parts.push_back(fmt::format("axis {} = {}", st.axes[a].path, value_text(values[a])));
  if (parts.empty())
    for (size_t a = 0; a < st.axes.size(); ++a)
      parts.push_back(fmt::format("{} = {}", st.axes[a].path, value_text(values[a])));
  return fmt::format("{}: study \"{}\", {}: {}", def.file, st.name, fmt::join(parts, ", "), scenario_message);
}

PlannedRun resolve(const SweepDef& def, int study, const std::vector<json>& values) {
  const Study& st = def.studies[study];
  PlannedRun run;
  run.study = study;
  run.method = st.method;
  run.values = values;
  run.resolved = st.base;
  for (size_t a = 0; a < st.axes.size(); ++a) {
    try {
      set_json_path(run.resolved, st.axes[a].path, values[a], PathMode::new_last_key);
    } catch (const JsonPathError& e) {
      throw ScenarioError(fmt::format("{}: study \"{}\", axis {}: in {}: {}", def.file, st.name,
                                      st.axes[a].path, st.base_file, e.what()));
    }
  }
  // Only the study's method runs, so only its parameters belong to the run (and to its id).
  if (json* methods = run.resolved.contains("methods") ? &run.resolved["methods"] : nullptr;
      methods && methods->is_object()) {
    const char* keep = method_name(st.method);
    if (!methods->contains(keep))
      throw ScenarioError(fmt::format("{}: study \"{}\": {} defines no methods.{} parameters", def.file,
                                      st.name, st.base_file, keep));
    *methods = json{{keep, (*methods)[keep]}};
  }
  try {
    run.scenario = parse_scenario(run.resolved.dump(), st.base_file);
  } catch (const ScenarioError& e) {
    throw ScenarioError(describe_failure(def, st, values, e.what()));
  }
  run.run_id = run_id(run.resolved, st.method);
  return run;
}

}  // namespace

std::string run_id(const json& resolved, Method method) {
  // nlohmann::json keeps object keys sorted, so dump() is canonical whatever the files' order and spacing.
  const std::string canonical = resolved.dump();
  return fmt::format("{:016x}", fnv1a(canonical, fnv1a(std::string(method_name(method)) + "\n")));
}

Plan make_plan(const SweepDef& def) {
  Plan plan;
  for (int s = 0; s < static_cast<int>(def.studies.size()); ++s) {
    const Study& st = def.studies[s];
    for (const Axis& a : st.axes)
      if (std::find(plan.axis_columns.begin(), plan.axis_columns.end(), a.path) == plan.axis_columns.end())
        plan.axis_columns.push_back(a.path);
    // An odometer over the axes, the last digit fastest.
    std::vector<size_t> digit(st.axes.size(), 0);
    for (bool more = true; more;) {
      std::vector<json> values;
      for (size_t a = 0; a < st.axes.size(); ++a) values.push_back(st.axes[a].values[digit[a]]);
      PlannedRun run = resolve(def, s, values);
      run.index = static_cast<int>(plan.runs.size());
      plan.runs.push_back(std::move(run));
      more = false;
      for (size_t a = st.axes.size(); a-- > 0;) {
        if (++digit[a] < st.axes[a].values.size()) {
          more = true;
          break;
        }
        digit[a] = 0;
      }
    }
  }
  return plan;
}

std::string plan_json(const SweepDef& def, const Plan& plan) {
  using ojson = nlohmann::ordered_json;
  ojson j;
  j["name"] = def.name;
  j["description"] = def.description;
  j["sweep_file"] = def.file;
  j["studies"] = ojson::array();
  for (const Study& st : def.studies) {
    ojson axes = ojson::array();
    for (const Axis& a : st.axes) {
      ojson values = ojson::array();
      for (const json& v : a.values) values.push_back(ojson::parse(v.dump()));
      axes.push_back({{"path", a.path},
                      {"scale", scale_name(a.scale)},
                      {"values", values},
                      {"base_value", ojson::parse(a.base_value.dump())}});
    }
    j["studies"].push_back({{"name", st.name},
                            {"method", method_name(st.method)},
                            {"base", st.base_file},
                            {"scenario", st.scenario},
                            {"axes", axes}});
  }
  j["runs"] = ojson::array();
  for (const PlannedRun& r : plan.runs) {
    const Study& st = def.studies[r.study];
    ojson values = ojson::object();
    for (size_t a = 0; a < st.axes.size(); ++a) values[st.axes[a].path] = ojson::parse(r.values[a].dump());
    j["runs"].push_back({{"index", r.index},
                         {"study", st.name},
                         {"method", method_name(r.method)},
                         {"values", values},
                         {"run_id", r.run_id}});
  }
  return j.dump(2) + "\n";
}

}  // namespace polywall::sweep
