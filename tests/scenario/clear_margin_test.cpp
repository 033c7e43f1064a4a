// The line past the obstacles (docs/model.md, "Past the obstacles"): clear_margin, its default, its checks,
// writing it back, and the sweep's one-method scenario keeping the base's margin.
#include <gtest/gtest.h>

#include <limits>

#include "scenario/geometry.h"
#include "scenario/scenario_json.h"
#include "scenario/scenario_paths.h"
#include "tests/scenario/scenario_errors.h"

namespace polywall {
namespace {

// The paper's diamond scenario with a square at x 57..62 and a circle reaching x 50 + 2 = 52 instead.
json two_obstacles(double H) {
  json j = diamond_json();
  j["methods"]["polygon_wall"]["H"] = H;
  j["obstacles"] = {
      {{"name", "square"}, {"type", "polygon"}, {"vertices", {{57, 100}, {62, 100}, {62, 102}, {57, 102}}}},
      {{"name", "disc"}, {"type", "circle"}, {"center", {50, 100}}, {"radius", 2}}};
  return j;
}

Scenario parsed(const json& j) { return parse_scenario(j.dump(), "test.json"); }

TEST(ClearMargin, DefaultsToPolygonWallsH) {
  const Scenario sc = parsed(two_obstacles(1.5));
  EXPECT_EQ(sc.clear_margin, 1.5);
  EXPECT_FALSE(sc.clear_margin_given);
  // The square's right side is at x = 62, beyond the circle's 52.
  EXPECT_EQ(clear_line_x(sc), 62 + 1.5);
}

TEST(ClearMargin, IsZeroWithoutPolygonWall) {
  json j = two_obstacles(1.5);
  j["methods"].erase("polygon_wall");
  const Scenario sc = parsed(j);
  EXPECT_EQ(sc.clear_margin, 0.0);
  EXPECT_EQ(clear_line_x(sc), 62.0);
}

TEST(ClearMargin, AGivenMarginServesEveryMethod) {
  json j = two_obstacles(1.5);
  j["clear_margin"] = 0.25;
  EXPECT_EQ(parsed(j).clear_margin, 0.25);
  EXPECT_EQ(clear_line_x(parsed(j)), 62.25);
  j["clear_margin"] = 0;  // the bare edge, asked for
  EXPECT_EQ(clear_line_x(parsed(j)), 62.0);
  j["methods"].erase("polygon_wall");
  j["clear_margin"] = 3;
  EXPECT_EQ(clear_line_x(parsed(j)), 65.0);
}

TEST(ClearMargin, NoObstaclesNoLine) {
  json j = diamond_json();
  j["obstacles"] = json::array();
  EXPECT_EQ(clear_line_x(parsed(j)), -std::numeric_limits<double>::infinity());
}

TEST(ClearMargin, ErrorsNameItsPath) {
  json j = diamond_json();
  j["clear_margin"] = -0.5;
  EXPECT_ERROR(j, "clear_margin", "expected a number >= 0, got -0.5");
  j["clear_margin"] = "H";
  EXPECT_ERROR(j, "clear_margin", "expected a number");
  j["clear_margin"] = 1e300;
  EXPECT_ERROR(j, "clear_margin", "magnitude");
  j.erase("clear_margin");
  j["clear_margn"] = 1;
  EXPECT_ERROR(j, "clear_margn", "clear_margin");  // the nearest key is suggested
}

TEST(ClearMargin, WrittenBackOnlyWhenGiven) {
  json j = two_obstacles(1.5);
  EXPECT_FALSE(scenario_to_json(parsed(j)).contains("clear_margin"));
  j["clear_margin"] = 0.75;
  const nlohmann::ordered_json back = scenario_to_json(parsed(j));
  ASSERT_TRUE(back.contains("clear_margin"));
  EXPECT_EQ(back["clear_margin"], 0.75);
  const Scenario again = parse_scenario(back.dump(), "again.json");
  EXPECT_EQ(again.clear_margin, 0.75);
  EXPECT_TRUE(again.clear_margin_given);
}

TEST(ClearMargin, OneMethodsScenarioKeepsTheBasesMargin) {
  json j = two_obstacles(1.5);
  json potential = j;
  ASSERT_TRUE(keep_only_method(potential, Method::potential));
  EXPECT_FALSE(potential["methods"].contains("polygon_wall"));
  EXPECT_EQ(potential["clear_margin"], 1.5);
  EXPECT_EQ(clear_line_x(parsed(potential)), clear_line_x(parsed(j)));

  // polygon_wall keeps its own H: nothing to add, so its document (and a sweep's run id) is unchanged.
  json wall = j;
  ASSERT_TRUE(keep_only_method(wall, Method::polygon_wall));
  EXPECT_FALSE(wall.contains("clear_margin"));
  EXPECT_FALSE(wall["methods"].contains("potential"));

  // A margin the scenario gives is its own.
  j["clear_margin"] = 0.5;
  ASSERT_TRUE(keep_only_method(j, Method::potential));
  EXPECT_EQ(j["clear_margin"], 0.5);
  // A method the document lacks.
  EXPECT_FALSE(keep_only_method(j, Method::polygon_wall));
}

}  // namespace
}  // namespace polywall
