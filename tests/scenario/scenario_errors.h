// Helpers of the scenario validation tests: the paper's diamond as JSON to edit, and the message a
// scenario gets.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"

namespace polywall {

using nlohmann::json;

inline json diamond_json() {
  std::ifstream in(POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json");
  json j = json::parse(in);
  // The paper's two methods: the shipped file also compares ORCA, which the tests that want it add back
  // (an ORCA contender refuses the MPS law that many of them set).
  j["methods"].erase("orca");
  return j;
}

// The ScenarioError message for `j`, or "" when it parses.
inline std::string error_of(const json& j) {
  try {
    parse_scenario(j.dump(), "test.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

inline std::string error_of_text(const std::string& text) {
  try {
    parse_scenario(text, "test.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_ERROR(j, path, words)                                       \
  do {                                                                     \
    std::string msg = error_of(j);                                         \
    EXPECT_NE(msg.find("test.json: " path ":"), std::string::npos) << msg; \
    EXPECT_NE(msg.find(words), std::string::npos) << msg;                  \
  } while (0)

}  // namespace polywall
