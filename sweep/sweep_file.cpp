#include "sweep/sweep_file.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "scenario/json_reader.h"
#include "scenario/json_text.h"
#include "scenario/names.h"
#include "scenario/scenario_paths.h"
#include "scenario/text.h"
#include "sweep/study_contenders.h"

namespace polywall::sweep {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ojson = nlohmann::ordered_json;

std::string read_text(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(fmt::format("{}: cannot open the {} file", path, what));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(fmt::format("{}: cannot read the {} file", path, what));
  return text.str();
}

// A key that is itself a path reads as overrides["swarm.rows"] in messages.
std::string key_path(const std::string& parent, const std::string& key) {
  return fmt::format("{}[\"{}\"]", parent, key);
}

// The shared checks (sim/json_reader.h), and the sweep's names.
class Reader : public JsonReader<ojson> {
 public:
  using JsonReader::JsonReader;
  // Sweep and study names name folders and jobs: the scenario name's rule (sim/names.h).
  std::string plain_name(const ojson& v, const std::string& path) const {
    std::string s = string(v, path);
    if (std::string problem = path_name_problem(s); !problem.empty()) fail(path, problem);
    return s;
  }
};

Axis read_axis(const Reader& rd, const std::string& path, const std::string& key, const ojson& v) {
  const std::string p = key_path(path, key);
  Axis axis;
  axis.path = key;
  try {
    parse_json_path(key);
  } catch (const JsonPathError& e) {
    rd.fail(p, fmt::format("not a scenario path: {}", e.what()));
  }
  if (v.is_array()) {
    if (v.empty()) rd.fail(p, "expected at least one value");
    for (const auto& x : v) axis.values.push_back(json::parse(x.dump()));
    return axis;
  }
  if (!v.is_object()) rd.fail(p, "expected a list of values or {\"from\", \"to\", \"num\", \"scale\"}");
  rd.check_keys(v, p, {"from", "to", "num", "scale"});
  const double from = rd.number(rd.required(v, p, "from"), p + ".from");
  const double to = rd.number(rd.required(v, p, "to"), p + ".to");
  const ojson& n = rd.required(v, p, "num");
  if (!n.is_number_integer() || n.get<long long>() < 2 || n.get<long long>() > 100000)
    rd.fail(p + ".num", "expected an integer from 2 to 100000 (both ends are included)");
  axis.scale = AxisScale::linear;
  if (v.contains("scale")) {
    const std::string s = rd.string(v["scale"], p + ".scale");
    if (s == "log")
      axis.scale = AxisScale::log;
    else if (s != "linear")
      rd.fail(p + ".scale", fmt::format("expected \"linear\" or \"log\", got \"{}\"", s));
  }
  if (axis.scale == AxisScale::log && !(from > 0 && to > 0))
    rd.fail(p, fmt::format("a log axis needs from > 0 and to > 0, got from {} and to {}", from, to));
  for (double x : expand_range(from, to, static_cast<int>(n.get<long long>()), axis.scale))
    axis.values.push_back(x);
  return axis;
}

// "polygon_wall", or "polygon_wall and potential", for messages.
std::string method_list(const std::vector<Method>& methods) {
  std::vector<std::string> names;
  for (Method m : methods) names.push_back(method_name(m));
  return joined_words(names);
}

// The scenario file's JSON, with the sweep's overrides applied. The scenario is checked whole later,
// run by run, so here only the JSON and the override paths must hold.
json read_base(const Reader& rd, const std::string& path, const std::string& file, const ojson& overrides) {
  json base = parse_json_text(read_text(file, "scenario"), file);
  if (!base.is_object()) rd.fail(path, fmt::format("{} is not a scenario (expected a JSON object)", file));
  for (const auto& [key, value] : overrides.items()) {
    try {
      set_json_path(base, key, json::parse(value.dump()), PathMode::new_last_key);
    } catch (const JsonPathError& e) {
      rd.fail(key_path("overrides", key), fmt::format("in {}: {}", file, e.what()));
    }
  }
  return base;
}

Study read_study(const Reader& rd, const ojson& j, size_t index, const fs::path& dir, const ojson& top) {
  const std::string p = fmt::format("studies[{}]", index);
  if (!j.is_object()) rd.fail(p, "expected an object {\"name\", \"method\", \"axes\"}");
  rd.check_keys(j, p, {"name", "method", "contender", "base", "axes"});
  Study st;
  st.name = rd.plain_name(rd.required(j, p, "name"), p + ".name");
  const ojson* base = j.contains("base") ? &j["base"] : top.contains("base") ? &top["base"] : nullptr;
  if (!base) rd.fail(p + ".base", "missing: give a base scenario here or at the top level");
  const std::string base_path = j.contains("base") ? p + ".base" : "base";
  st.base_file = fs::weakly_canonical(dir / rd.string(*base, base_path)).string();
  st.base = read_base(rd, base_path, st.base_file, top.value("overrides", ojson::object()));
  st.scenario = st.base.contains("name") && st.base["name"].is_string()
                    ? st.base["name"].get<std::string>()
                    : fs::path(st.base_file).stem().string();
  read_study_runs(rd, j, p, st);
  const ojson& axes = rd.required(j, p, "axes");
  if (!axes.is_object() || axes.empty())
    rd.fail(p + ".axes", "expected an object of one or more axes {path: values}");
  // The contender axis first, wherever it stands: the other axes are checked against its methods.
  std::optional<Axis> contender_axis;
  if (axes.contains(kContenderAxis))
    contender_axis = read_contender_axis(rd, key_path(p + ".axes", kContenderAxis), axes[kContenderAxis], st);
  const std::vector<Method> used = study_methods(st);
  for (const auto& [key, value] : axes.items()) {
    if (key == kContenderAxis) {
      st.contender_axis = static_cast<int>(st.axes.size());
      st.axes.push_back(std::move(*contender_axis));
      continue;
    }
    Axis axis = read_axis(rd, p + ".axes", key, value);
    for (Method other : kAllMethods) {
      const std::string at = std::string("methods.") + method_name(other);
      if (std::find(used.begin(), used.end(), other) != used.end()) continue;
      if (key == at || key.rfind(at + ".", 0) == 0 || key.rfind(at + "[", 0) == 0)
        rd.fail(key_path(p + ".axes", key),
                fmt::format("the study runs {} only; this axis would change nothing", method_list(used)));
    }
    // A study of one contender varies that contender's scenario, so its own values are the base's.
    const json& own = st.contender.empty() ? st.base : st.contenders.front().scenario;
    if (const json* at = find_json_path(own, key)) axis.base_value = *at;
    st.axes.push_back(std::move(axis));
  }
  return st;
}

// The runs the file asks for, from the lengths its axes state (a list's size, a range's num), without
// expanding any: a malformed axis counts 1 and is named later by the full reading. Saturates at 2^62.
long long count_runs(const ojson& j, std::string& largest) {
  constexpr long long kCap = 1ll << 62;
  long long total = 0, most = 0;
  const ojson* studies = j.is_object() && j.contains("studies") ? &j["studies"] : nullptr;
  if (!studies || !studies->is_array()) return 0;
  for (size_t i = 0; i < studies->size(); ++i) {
    const ojson& st = (*studies)[i];
    if (!st.is_object() || !st.contains("axes") || !st["axes"].is_object()) continue;
    long long runs = 1;
    std::vector<std::string> lengths;
    for (const auto& [key, v] : st["axes"].items()) {
      long long n = 1;
      if (v.is_array())
        n = static_cast<long long>(v.size());
      else if (v.is_object() && v.contains("num") && v["num"].is_number_integer())
        n = v["num"].get<long long>();
      n = std::max(1ll, n);
      lengths.push_back(fmt::format("{}", n));
      runs = runs > kCap / n ? kCap : runs * n;
    }
    total = std::min(kCap, total + runs);
    if (runs > most) most = runs, largest = fmt::format("studies[{}]: {}", i, fmt::join(lengths, " x "));
  }
  return total;
}

}  // namespace

SweepDef load_sweep(const std::string& path, long long max_runs) {
  SweepDef def;
  def.file = fs::weakly_canonical(fs::absolute(path)).string();
  const Reader rd(path);
  const ojson j = parse_ordered_json_text(read_text(path, "sweep"), path);
  if (!j.is_object()) rd.fail("", "expected a JSON object {\"name\", \"base\", \"studies\"}");
  std::string largest;
  if (const long long runs = count_runs(j, largest); runs > max_runs)
    throw ScenarioError(fmt::format(
        "{}: the sweep has {} runs (the largest study, {}), more than the limit of {}; split it into "
        "smaller sweeps, or raise the limit with --max-runs N (at most {})",
        path, runs, largest, max_runs, kMaxRunsCeiling));
  rd.check_keys(j, "", {"name", "description", "base", "overrides", "studies"});
  def.name = j.contains("name") ? rd.plain_name(j["name"], "name")
                                : sanitized_path_name(fs::path(path).stem().string());
  if (j.contains("description")) def.description = rd.string(j["description"], "description");
  if (j.contains("base")) rd.string(j["base"], "base");
  if (j.contains("overrides") && !j["overrides"].is_object())
    rd.fail("overrides", "expected an object {path: value}");
  const ojson& studies = rd.required(j, "", "studies");
  if (!studies.is_array() || studies.empty()) rd.fail("studies", "expected a list of one or more studies");
  const fs::path dir = fs::path(def.file).parent_path();
  for (size_t i = 0; i < studies.size(); ++i) {
    def.studies.push_back(read_study(rd, studies[i], i, dir, j));
    for (size_t k = 0; k + 1 < def.studies.size(); ++k)
      if (def.studies[k].name == def.studies.back().name)
        rd.fail(fmt::format("studies[{}].name", i),
                fmt::format("\"{}\" is already the name of studies[{}]", def.studies.back().name, k));
  }
  return def;
}

}  // namespace polywall::sweep
