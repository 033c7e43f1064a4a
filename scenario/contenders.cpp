#include "scenario/contenders.h"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "scenario/names.h"

namespace polywall {

using nlohmann::json;

json merge_control_patch(const json& base, const json& patch) {
  if (!base.is_object() || !patch.is_object()) return patch;
  json out = base;
  for (const auto& [key, value] : patch.items())
    out[key] = out.contains(key) ? merge_control_patch(out[key], value) : value;
  return out;
}

std::string contender_name_problem(const std::string& name) {
  const std::string rule =
      fmt::format("expected 1 to {} characters of a-z, 0-9, '_' and '-'", kMaxContenderName);
  if (name.empty() || name.size() > kMaxContenderName) return fmt::format("{}, got {}", rule, name.size());
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
      return fmt::format("{}; character {} is not one of them", rule, i + 1);
  }
  return "";
}

// A contender of the user's own method (docs/scenarios.md, "Your own method"): a run folder or a
// trajectory file, which polywall reads instead of simulating.
void read_own_method(const JsonReader<json>& rd, const json& e, const std::string& p, const Scenario& sc,
                     const json& base_control, ContenderEntry& entry) {
  if (e.contains("run") && e.contains("trajectory"))
    rd.fail(p, "give \"run\" (a run folder) or \"trajectory\" (a file), not both");
  for (const char* key : {"method", "control"})
    if (e.contains(key))
      rd.fail(p + "." + key, "a run or trajectory of your own method has no polywall method or control");
  const bool run = e.contains("run");
  const std::string key = run ? "run" : "trajectory";
  entry.source = run ? ContenderSource::run : ContenderSource::trajectory;
  entry.path = rd.string(e[key], p + "." + key);
  if (entry.path.empty()) rd.fail(p + "." + key, "expected a path, relative to the scenario file");
  if (!run && !entry.path.ends_with(".npy") && !entry.path.ends_with(".csv"))
    rd.fail(p + ".trajectory", fmt::format("expected a .npy or .csv file, got \"{}\"", entry.path));
  if (run)
    for (const char* k : {"save_every", "check_start"})
      if (e.contains(k)) rd.fail(p + "." + k, "applies to a \"trajectory\" contender only");
  if (e.contains("save_every")) {
    const json& v = e["save_every"];
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > 1'000'000)
      rd.fail(p + ".save_every", "expected a whole number of steps from 1 (every step) up");
    entry.save_every = v.get<int>();
  }
  if (e.contains("check_start")) {
    if (!e["check_start"].is_boolean()) rd.fail(p + ".check_start", "expected true or false");
    entry.check_start = e["check_start"].get<bool>();
  }
  // A label for the run's metrics: any method the scenario has.
  entry.method = sc.methods().empty() ? Method::polygon_wall : sc.methods().front();
  entry.control = base_control;
}

std::vector<ContenderEntry> read_contender_entries(const JsonReader<json>& rd, const json& list,
                                                   const json& base_control, const Scenario& sc) {
  if (!list.is_array()) rd.fail("contenders", "expected an array of {\"name\": ..., \"method\": ...}");
  if (list.empty()) rd.fail("contenders", "expected at least one contender");
  std::vector<ContenderEntry> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = fmt::format("contenders[{}]", i);
    const json& e = list[i];
    if (!e.is_object()) rd.fail(p, "expected an object {\"name\": ..., \"method\": ..., \"control\": {...}}");
    rd.check_keys(e, p, {"name", "method", "control", "run", "trajectory", "save_every", "check_start"});
    ContenderEntry entry;
    entry.name = rd.string(rd.required(e, p, "name"), p + ".name");
    if (std::string problem = contender_name_problem(entry.name); !problem.empty())
      rd.fail(p + ".name", problem);
    for (size_t k = 0; k < out.size(); ++k)
      if (out[k].name == entry.name)
        rd.fail(p + ".name", fmt::format("\"{}\" is already the name of contenders[{}]", entry.name, k));
    if (e.contains("run") || e.contains("trajectory")) {
      read_own_method(rd, e, p, sc, base_control, entry);
      out.push_back(std::move(entry));
      continue;
    }
    for (const char* key : {"save_every", "check_start"})
      if (e.contains(key)) rd.fail(p + "." + key, "applies to a \"trajectory\" contender only");
    const bool named = e.contains("method");
    const std::string method = named ? rd.string(e["method"], p + ".method") : entry.name;
    const std::optional<Method> m = parse_method(method);
    if (!m && named) rd.fail(p + ".method", fmt::format("expected {}, got \"{}\"", method_choices(), method));
    if (!m)
      rd.fail(p, fmt::format("missing \"method\": the name \"{}\" is not a method ({})", entry.name,
                             method_choices()));
    if (!sc.has_method(*m))
      rd.fail(named ? p + ".method" : p + ".name",
              fmt::format("the method {} has no parameters: add methods.{}", method, method));
    entry.method = *m;
    if (e.contains("control") && !e["control"].is_object())
      rd.fail(p + ".control", "expected an object: keys of `control` to change");
    entry.control = e.contains("control") ? merge_control_patch(base_control, e["control"]) : base_control;
    out.push_back(std::move(entry));
  }
  return out;
}

std::vector<Contender> default_contenders(const Scenario& sc) {
  std::vector<Contender> out;
  for (Method m : sc.methods()) out.push_back({method_name(m), m, sc.control, sc.hash});
  return out;
}

}  // namespace polywall
