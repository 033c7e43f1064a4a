// The one reader of a control stage's "off, or an object naming its law" shape, on a made-up stage with
// two laws and a default one, so that the wording for more than one law and for `{}` is checked too (the
// shipped stages' messages are checked word for word in scenario_test.cpp and its neighbours).
#include "scenario/stage_reader.h"

#include <gtest/gtest.h>

namespace polywall {
namespace {

using nlohmann::json;

const StageShape kShape{"control.demo",
                        "rule",
                        "none",
                        {"spin", "wait"},
                        {"rule", "turns"},
                        "an object for the rule: {\"rule\": \"spin\"}",
                        "the rule \"none\" takes no other keys",
                        "spin"};

std::string message_of(const json& j) {
  try {
    read_stage_law(JsonReader<json>("demo.json"), j, kShape);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(StageReader, ReadsEveryShapeOfAChoice) {
  const JsonReader<json> rd("demo.json");
  EXPECT_EQ(read_stage_law(rd, json("none"), kShape), "none");
  EXPECT_EQ(read_stage_law(rd, json::parse(R"({"rule": "none"})"), kShape), "none");
  EXPECT_EQ(read_stage_law(rd, json::parse(R"({"rule": "wait", "turns": 2})"), kShape), "wait");
  EXPECT_EQ(read_stage_law(rd, json::object(), kShape), "spin");  // `{}`: the default law
}

TEST(StageReader, NamesWhatIsWrongAndWhere) {
  EXPECT_EQ(message_of(json("spin")),
            "demo.json: control.demo: expected an object for the rule: {\"rule\": \"spin\"}");
  EXPECT_EQ(
      message_of(json("fast")),
      "demo.json: control.demo: expected \"none\" or an object {\"rule\": \"spin\", ...}, got \"fast\"");
  EXPECT_EQ(message_of(json(3)),
            "demo.json: control.demo: expected \"none\" or an object {\"rule\": \"spin\", ...}");
  EXPECT_EQ(message_of(json::parse(R"({"rule": "fast"})")),
            "demo.json: control.demo.rule: expected \"none\", \"spin\" or \"wait\", got \"fast\"");
  EXPECT_EQ(message_of(json::parse(R"({"rule": "none", "turns": 1})")),
            "demo.json: control.demo: the rule \"none\" takes no other keys");
  EXPECT_NE(message_of(json::parse(R"({"turnz": 1})")).find("control.demo.turnz"), std::string::npos);
}

}  // namespace
}  // namespace polywall
