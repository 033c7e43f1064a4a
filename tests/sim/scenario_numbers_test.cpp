// The rules for numbers: magnitudes no step can use, eq. 25's gains, and what a divergence names.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sim/run.h"
#include "tests/scenario/scenario_errors.h"

namespace polywall {
namespace {

TEST(ScenarioNumbers, APositionBeyondTheLargestMagnitudeIsRejectedWhereItIs) {
  json j = diamond_json();
  j["swarm"]["front_x"] = 1e300;  // the issue's case: it used to surface as a divergence at step 0
  EXPECT_ERROR(j, "swarm.front_x", "magnitude at most 1e+12, got 1e+300");
  j = diamond_json();
  j["obstacles"][0]["vertices"][2][1] = -2e12;
  EXPECT_ERROR(j, "obstacles[0].vertices[2][1]", "magnitude at most 1e+12");
  j = diamond_json();
  j["obstacles"][0]["center"][0] = 3e13;
  EXPECT_ERROR(j, "obstacles[0].center[0]", "magnitude at most 1e+12");
  j = diamond_json();
  j["view"] = {{"x", {30, 90}}, {"y", {150, 1e15}}};
  EXPECT_ERROR(j, "view.y[1]", "magnitude at most 1e+12");
}

TEST(ScenarioNumbers, GainsAndSizesBeyondTheLargestMagnitudeAreRejected) {
  json j = diamond_json();
  j["methods"]["potential"]["k_o"] = 1e13;
  EXPECT_ERROR(j, "methods.potential.k_o", "magnitude at most 1e+12");
  j = diamond_json();
  j["control"]["k_c"] = 1e300;
  EXPECT_ERROR(j, "control.k_c", "magnitude at most 1e+12");
  j = diamond_json();
  j["obstacles"][0]["size"] = 5e12;
  EXPECT_ERROR(j, "obstacles[0].size", "magnitude at most 1e+12");
}

TEST(ScenarioNumbers, TheLargestMagnitudeItselfIsAccepted) {
  json j = diamond_json();
  j["control"]["x_goal"] = 1e12;
  j["methods"]["polygon_wall"]["k_w"] = 1e12;
  EXPECT_EQ(error_of(j), "");
}

TEST(ScenarioNumbers, AFormationReachingBeyondTheLargestMagnitudeIsRejected) {
  // Each number is within range, but 40 columns 1e11 apart end at x = 40 - 39e11.
  json j = diamond_json();
  j["swarm"]["spacing"] = 1e11;
  EXPECT_ERROR(j, "swarm", "the formation reaches x = -3.9e+12");
}

TEST(ScenarioNumbers, PotentialWidthAndWeightGainsMustBePositive) {
  // docs/model.md: gains of a width and a weight. k_sigma < 0 lets a = sigma_o + sigma reach 0 in eq. 25.
  for (const char* key : {"k_sigma", "k_theta"})
    for (double bad : {-0.025, 0.0}) {
      json j = diamond_json();
      j["methods"]["potential"][key] = bad;
      std::string msg = error_of(j);
      EXPECT_NE(msg.find(fmt::format("test.json: methods.potential.{}: expected a positive number", key)),
                std::string::npos)
          << msg;
    }
}

// A 2 x 2 swarm at the origin (robot 4, the back column's top row, at (-1, 1)) and a small disc 0.528 from
// robot 4 and more than H = 1 from the others; k_w = 1e10 throws robot 4 by k_w (H - s) at step 0.
constexpr const char* kKickedByTheWall = R"({
  "name": "kick", "steps": 10,
  "swarm": {"rows": 2, "cols": 2, "spacing": 1.0, "front_x": 0, "bottom_y": 0, "robot_radius": 0.1},
  "control": {"alpha": 0.005, "epsilon": 0.2, "sensor_range": 50.0, "x_goal": 500.0, "k_g": 0.01, "k_c": 1.0,
              "sigma_c": 0.5},
  "methods": {"polygon_wall": {"k_w": 1e10, "H": 1.0}},
  "obstacles": [{"type": "circle", "center": [-1.2, 1.7], "radius": 0.2}]
})";

TEST(Divergence, NamesTheStepTheRobotTheInputAndItsSize) {
  const Scenario sc = parse_scenario(kKickedByTheWall, "kick.json");
  const double s = std::sqrt(0.2 * 0.2 + 0.7 * 0.7) - 0.2;  // robot 4's distance to the disc
  try {
    simulate(sc, Method::polygon_wall, {});
    FAIL() << "no divergence";
  } catch (const SimulationError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("diverged at step 0: robot 4 at (-1, 1)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("polygon wall input (eq. 26)"), std::string::npos) << msg;
    EXPECT_NE(msg.find(fmt::format("of size {:.3g}", 1e10 * (1.0 - s))), std::string::npos) << msg;
  }
}

TEST(Divergence, ANonFiniteInputIsNamedAsSuch) {
  // sigma_c = 1e-200: 2 k_c / sigma_c^2 overflows, so the repulsion of touching robots is inf * 0 = nan.
  json j = json::parse(kKickedByTheWall);
  j["methods"]["polygon_wall"]["k_w"] = 0.4;
  j["control"]["sigma_c"] = 1e-200;
  j["swarm"]["spacing"] = 1e-200;
  const Scenario sc = parse_scenario(j.dump(), "nan.json");
  try {
    simulate(sc, Method::polygon_wall, {});
    FAIL() << "no divergence";
  } catch (const SimulationError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("diverged at step 0: robot 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("robot-robot repulsion (section 4.2) of size nan,"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace polywall
