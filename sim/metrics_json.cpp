#include "sim/metrics_json.h"

#include <algorithm>
#include <string_view>
#include <type_traits>
#include <variant>

#include "sim/metrics_table.h"

namespace polywall {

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

}  // namespace polywall
