// Paths into a scenario's JSON (sim/scenario_paths.h), as sweep axes use them.
#include "scenario/scenario_paths.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace polywall {
namespace {

using nlohmann::json;

json doc() {
  return json::parse(R"({"steps": 10, "swarm": {"rows": 4},
    "methods": {"polygon_wall": {"k_w": 0.4, "H": 1.0}},
    "obstacles": [{"type": "circle"}, {"type": "polygon", "vertices": [[0, 0], [1, 0], [0, 1]]}]})");
}

// The message of the JsonPathError that `f` throws, or "" when it throws none.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const JsonPathError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioPaths, ParsesKeysAndIndices) {
  const auto steps = parse_json_path("obstacles[2].vertices[0][1]");
  ASSERT_EQ(steps.size(), 5u);
  EXPECT_EQ(std::get<std::string>(steps[0]), "obstacles");
  EXPECT_EQ(std::get<size_t>(steps[1]), 2u);
  EXPECT_EQ(std::get<std::string>(steps[2]), "vertices");
  EXPECT_EQ(std::get<size_t>(steps[3]), 0u);
  EXPECT_EQ(std::get<size_t>(steps[4]), 1u);
}

TEST(ScenarioPaths, SetsNestedKeysAndListElements) {
  json d = doc();
  set_json_path(d, "methods.polygon_wall.k_w", 0.8);
  set_json_path(d, "swarm.rows", 7);
  set_json_path(d, "obstacles[1].vertices[2][1]", 3.5);
  set_json_path(d, "steps", 20);
  EXPECT_EQ(d["methods"]["polygon_wall"]["k_w"], 0.8);
  EXPECT_EQ(d["methods"]["polygon_wall"]["H"], 1.0);
  EXPECT_EQ(d["swarm"]["rows"], 7);
  EXPECT_EQ(d["obstacles"][1]["vertices"][2], json::parse("[0, 3.5]"));
  EXPECT_EQ(d["steps"], 20);
}

TEST(ScenarioPaths, SetsAWholeObjectOrList) {
  json d = doc();
  set_json_path(d, "obstacles[0]", json::parse(R"({"type": "circle", "radius": 2})"));
  set_json_path(d, "obstacles[1].vertices", json::parse("[[5, 5], [6, 5], [5, 6]]"));
  EXPECT_EQ(d["obstacles"][0]["radius"], 2);
  EXPECT_EQ(d["obstacles"][1]["vertices"][0], json::parse("[5, 5]"));
}

TEST(ScenarioPaths, FindsValuesAndNothingWhereThereIsNone) {
  const json d = doc();
  ASSERT_NE(find_json_path(d, "obstacles[1].vertices[1][0]"), nullptr);
  EXPECT_EQ(*find_json_path(d, "obstacles[1].vertices[1][0]"), 1);
  EXPECT_EQ(find_json_path(d, "methods.potential.k_o"), nullptr);
  EXPECT_EQ(find_json_path(d, "obstacles[5]"), nullptr);
  EXPECT_EQ(find_json_path(d, "steps.x"), nullptr);
}

TEST(ScenarioPaths, AnUnknownKeyIsNamedWithTheNearestOne) {
  json d = doc();
  const std::string msg = error_of([&] { set_json_path(d, "methods.polygon_wall.kw", 1.0); });
  EXPECT_NE(msg.find("methods.polygon_wall.kw"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean \"k_w\""), std::string::npos) << msg;
  EXPECT_EQ(d, doc()) << "a failed set changes nothing";
}

TEST(ScenarioPaths, AnIndexOutOfRangeIsNamed) {
  json d = doc();
  const std::string msg = error_of([&] { set_json_path(d, "obstacles[2].vertices[0][1]", 1.0); });
  EXPECT_NE(msg.find("obstacles[2].vertices[0][1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("index 2 is out of range: obstacles has 2 elements"), std::string::npos) << msg;
  const std::string inner = error_of([&] { set_json_path(d, "obstacles[1].vertices[0][2]", 1.0); });
  EXPECT_NE(inner.find("obstacles[1].vertices[0] has 2 elements"), std::string::npos) << inner;
}

TEST(ScenarioPaths, AStepIntoTheWrongKindOfValueIsNamed) {
  json d = doc();
  EXPECT_NE(error_of([&] { set_json_path(d, "steps.x", 1); }).find("steps is a number, not an object"),
            std::string::npos);
  EXPECT_NE(error_of([&] { set_json_path(d, "swarm[0]", 1); }).find("swarm is an object, not a list"),
            std::string::npos);
}

TEST(ScenarioPaths, MalformedPathsAreRejected) {
  for (const char* bad : {"", "a..b", "a.", "a[", "a[x]", "a[-1]", "a]b", ".a", "a[0]b"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_json_path(bad), JsonPathError);
  }
}

TEST(ScenarioPaths, ANewLastKeyOnlyWhenAsked) {
  json d = doc();
  EXPECT_THROW(set_json_path(d, "control.weights", "binary"), JsonPathError) << "no control object";
  EXPECT_THROW(set_json_path(d, "swarm.cols", 3), JsonPathError);
  set_json_path(d, "swarm.cols", 3, PathMode::new_last_key);
  EXPECT_EQ(d["swarm"]["cols"], 3);
  EXPECT_THROW(set_json_path(d, "control.weights", "binary", PathMode::new_last_key), JsonPathError)
      << "only the last step may be new";
}

}  // namespace
}  // namespace polywall
