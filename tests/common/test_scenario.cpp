#include "tests/common/test_scenario.h"

#include <nlohmann/json.hpp>

namespace polywall::testing {

Scenario test_scenario(const std::string& json_text) {
  // The paper's swarm, gains and both methods' parameters (Table 1), read from the shipped file rather
  // than copied here; what is left out gets parse_scenario's defaults.
  static const nlohmann::json paper = [] {
    nlohmann::json j =
        nlohmann::json::parse(read_scenario_text(POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json"));
    for (const char* key : {"name", "description", "tracked", "snapshots", "view"}) j.erase(key);
    j["obstacles"] = nlohmann::json::array();
    j["methods"].erase("orca");  // the paper's two: a test that wants ORCA adds {"methods": {"orca": {}}}
    return j;
  }();
  nlohmann::json j = paper;
  j.merge_patch(nlohmann::json::parse(json_text));
  return parse_scenario(j.dump(), "test.json");
}

}  // namespace polywall::testing
