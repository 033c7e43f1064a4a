// Obstacle transforms: every expected vertex below is worked out by hand (scale about the centre, then a
// counter-clockwise turn, then the translation), not taken from the code.
#include "scenario/obstacle_transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "scenario/scenario.h"

namespace polywall {
namespace {

using nlohmann::json;
constexpr double kTol = 1e-12;

// The paper's diamond scenario with `obstacle` as its only obstacle.
Scenario with_obstacle(const json& obstacle) {
  std::ifstream in(POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json");
  json j = json::parse(in);
  j["obstacles"] = json::array({obstacle});
  return parse_scenario(j.dump(), "test.json");
}

// A 4 x 2 rectangle with its centroid at (2, 1).
json rectangle(const json& transform) {
  json o = {{"type", "polygon"}, {"vertices", {{0, 0}, {4, 0}, {4, 2}, {0, 2}}}};
  if (!transform.is_null()) o["transform"] = transform;
  return o;
}

std::string error_of(const json& obstacle) {
  try {
    with_obstacle(obstacle);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

void expect_vertices(const Obstacle& o, const std::vector<Eigen::Vector2d>& want) {
  ASSERT_EQ(o.vertices.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(o.vertices[i].x(), want[i].x(), kTol) << "vertex " << i;
    EXPECT_NEAR(o.vertices[i].y(), want[i].y(), kTol) << "vertex " << i;
  }
}

TEST(ObstacleTransform, ScaleAlone) {
  const Obstacle o = with_obstacle(rectangle({{"scale", 3}})).obstacles[0];
  // Offsets from (2, 1) are tripled: (-2, -1) -> (-6, -3).
  expect_vertices(o, {{-4, -2}, {8, -2}, {8, 4}, {-4, 4}});
  EXPECT_NEAR(o.center.x(), 2, kTol);
  EXPECT_NEAR(o.center.y(), 1, kTol);
  EXPECT_NEAR(o.size, 3 * std::sqrt(5.0), kTol);  // the default R, |(2, 1)|, times the scale
}

TEST(ObstacleTransform, RotationAlone) {
  // A quarter turn maps an offset (x, y) to (-y, x).
  expect_vertices(with_obstacle(rectangle({{"rotate_deg", 90}})).obstacles[0],
                  {{3, -1}, {3, 3}, {1, 3}, {1, -1}});
  // 30 degrees: (-2, -1) -> (-2 cos30 + sin30, -2 sin30 - cos30) = (0.5 - sqrt3, -1 - sqrt3/2), and so on.
  const double c = std::sqrt(3.0) / 2, s = 0.5;
  auto turn = [&](double x, double y) { return Eigen::Vector2d(2 + c * x - s * y, 1 + s * x + c * y); };
  const Obstacle o = with_obstacle(rectangle({{"rotate_deg", 30}})).obstacles[0];
  expect_vertices(o, {turn(-2, -1), turn(2, -1), turn(2, 1), turn(-2, 1)});
  EXPECT_NEAR(o.vertices[0].x(), 2.5 - std::sqrt(3.0), kTol);
  EXPECT_NEAR(o.vertices[0].y(), -std::sqrt(3.0) / 2, kTol);
  EXPECT_NEAR(o.size, std::sqrt(5.0), kTol);  // a turn changes no distance
}

TEST(ObstacleTransform, TranslationAlone) {
  const Obstacle o = with_obstacle(rectangle({{"translate", {5, -3}}})).obstacles[0];
  expect_vertices(o, {{5, -3}, {9, -3}, {9, -1}, {5, -1}});
  EXPECT_NEAR(o.center.x(), 7, kTol);
  EXPECT_NEAR(o.center.y(), -2, kTol);
}

TEST(ObstacleTransform, CombinedScalesThenTurnsThenTranslates) {
  const Obstacle o =
      with_obstacle(rectangle({{"scale", 2}, {"rotate_deg", 90}, {"translate", {10, 0}}})).obstacles[0];
  // (0, 0): offset (-2, -1), scaled (-4, -2), turned (2, -4), back at (4, -3), moved to (14, -3).
  // Translating before the turn would instead give (4, 17) for that vertex.
  expect_vertices(o, {{14, -3}, {14, 5}, {10, 5}, {10, -3}});
  EXPECT_NEAR(o.center.x(), 12, kTol);
  EXPECT_NEAR(o.center.y(), 1, kTol);
  EXPECT_NEAR(o.size, 2 * std::sqrt(5.0), kTol);
}

TEST(ObstacleTransform, TurnsAboutTheGivenCenterAndScalesTheGivenSize) {
  json o = rectangle({{"rotate_deg", 90}, {"scale", 0.5}, {"translate", {1, 1}}});
  o["center"] = {0, 0};
  o["size"] = 4;
  const Obstacle t = with_obstacle(o).obstacles[0];
  // About (0, 0): (4, 0) -> (2, 0) -> (0, 2) -> (1, 3).
  expect_vertices(t, {{1, 1}, {1, 3}, {0, 3}, {0, 1}});
  EXPECT_NEAR(t.center.x(), 1, kTol);
  EXPECT_NEAR(t.center.y(), 1, kTol);
  EXPECT_NEAR(t.size, 2, kTol);
}

TEST(ObstacleTransform, CircleMovesItsCentreAndScalesRadiusAndSize) {
  json c = {{"type", "circle"},
            {"center", {5, 5}},
            {"radius", 2},
            {"transform", {{"scale", 1.5}, {"rotate_deg", 45}, {"translate", {1, 2}}}}};
  const Obstacle o = with_obstacle(c).obstacles[0];
  EXPECT_NEAR(o.center.x(), 6, kTol);
  EXPECT_NEAR(o.center.y(), 7, kTol);
  EXPECT_NEAR(o.radius, 3, kTol);
  EXPECT_NEAR(o.size, 3, kTol);  // the default R is the radius
  c["size"] = 4;
  EXPECT_NEAR(with_obstacle(c).obstacles[0].size, 6, kTol);
}

TEST(ObstacleTransform, DefaultsChangeNothing) {
  const Obstacle o = with_obstacle(rectangle(json::object())).obstacles[0];
  expect_vertices(o, {{0, 0}, {4, 0}, {4, 2}, {0, 2}});
}

TEST(ObstacleTransform, Validation) {
  auto expect_error = [](const json& o, const std::string& path, const std::string& words) {
    const std::string msg = error_of(o);
    EXPECT_NE(msg.find("test.json: " + path + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
  };
  expect_error(rectangle({{"scale", 0}}), "obstacles[0].transform.scale", "positive");
  expect_error(rectangle({{"scale", -1}}), "obstacles[0].transform.scale", "positive");
  expect_error(rectangle({{"rotate_dg", 30}}), "obstacles[0].transform.rotate_dg",
               "did you mean \"rotate_deg\"");
  expect_error(rectangle({{"translate", {1}}}), "obstacles[0].transform.translate", "expected a point");
  expect_error(rectangle({{"rotate_deg", "30"}}), "obstacles[0].transform.rotate_deg", "expected a number");
  expect_error(rectangle(json::array()), "obstacles[0].transform", "expected an object");
  // A scale this small collapses every vertex onto the centre: the result is no polygon.
  expect_error(rectangle({{"scale", 1e-300}}), "obstacles[0].transform", "zero area");
  // One this large would overflow the coordinates: the magnitude rule refuses it first.
  expect_error(rectangle({{"scale", 1e308}}), "obstacles[0].transform.scale", "magnitude at most 1e+12");
}

TEST(ObstacleTransform, QuarterTurnsAreExact) {
  const ObstacleTransform t{1.0, -270.0, {0, 0}};
  const Eigen::Vector2d p = transform_point(t, {0, 0}, {1, 0});
  EXPECT_EQ(p.x(), 0.0);
  EXPECT_EQ(p.y(), 1.0);
}

}  // namespace
}  // namespace polywall
