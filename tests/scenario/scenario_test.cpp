// Scenario validation: one test per rule of the format, each asserting the message names the JSON path.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "tests/scenario/scenario_errors.h"

namespace polywall {
namespace {

TEST(Scenario, PaperFilesParseAsTheModelGivesThem) {
  Scenario d = load_scenario(POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json");
  EXPECT_EQ(d.name, "paper-diamond");
  EXPECT_EQ(d.steps, 3000);
  EXPECT_EQ(d.swarm.count(), 1600);
  EXPECT_EQ(d.tracked, std::vector<int>{59});
  EXPECT_EQ(d.snapshots, (std::vector<int>{0, 600, 1200, 1800, 2400, 3000}));
  ASSERT_EQ(d.obstacles.size(), 1u);
  EXPECT_NEAR(d.obstacles[0].size, (3 + 3 * std::sqrt(3.0)) / 2, 1e-12);  // R = (s/2 + t/2)/2
  EXPECT_NEAR(d.obstacles[0].vertices[0].x(), 59.5 - 3 * std::sqrt(3.0), 1e-12);
  Scenario t = load_scenario(POLYWALL_SOURCE_DIR "/scenarios/paper-three-obstacles.json");
  EXPECT_EQ(t.tracked, (std::vector<int>{49, 73}));
  ASSERT_EQ(t.obstacles.size(), 3u);
  EXPECT_EQ(t.obstacles[1].type, ObstacleType::circle);
  EXPECT_DOUBLE_EQ(t.obstacles[1].radius, 2.5);
  EXPECT_NEAR(t.obstacles[2].vertices[0].x(), 78.6 - 2 * std::sqrt(2.0) / 3, 1e-12);
}

TEST(Scenario, DefaultsFillWhatIsLeftOut) {
  json j = diamond_json();
  j.erase("name");
  j.erase("tracked");
  j.erase("snapshots");
  j["control"].erase("weights");
  j["methods"]["potential"].erase("theta_s");
  j["obstacles"][0].erase("center");
  j["obstacles"][0].erase("size");
  j["obstacles"][0].erase("name");
  Scenario sc = parse_scenario(j.dump(), "dir/my-file.json");
  EXPECT_EQ(sc.name, "my-file");
  EXPECT_TRUE(sc.tracked.empty());
  EXPECT_EQ(sc.snapshots, (std::vector<int>{0, 3000}));
  EXPECT_EQ(sc.control.weights, Weights::exponential);
  EXPECT_DOUBLE_EQ(sc.potential->theta_s, M_PI / 2);
  EXPECT_EQ(sc.obstacles[0].name, "obstacle-0");
  EXPECT_NEAR((sc.obstacles[0].center - Eigen::Vector2d(59.5, 170)).norm(), 0, 1e-12);  // a rhombus' centroid
  EXPECT_NEAR(sc.obstacles[0].size, (3 + 3 * std::sqrt(3.0)) / 2, 1e-12);               // gives R of Table 1
}

TEST(Scenario, SyntaxErrorsGiveLineAndColumn) {
  std::string msg = error_of_text("{\n  \"steps\": 3000,\n  \"swarm\": {,\n}");
  EXPECT_NE(msg.find("test.json:3:13"), std::string::npos) << msg;
}

TEST(Scenario, UnknownKeySuggestsTheNearest) {
  json j = diamond_json();
  j["control"]["sigmac"] = 0.5;
  EXPECT_ERROR(j, "control.sigmac", "did you mean \"sigma_c\"");
  j = diamond_json();
  j["obstacles"][0]["vertexes"] = j["obstacles"][0]["vertices"];
  EXPECT_ERROR(j, "obstacles[0].vertexes", "did you mean \"vertices\"");
}

TEST(Scenario, MissingRequiredKeys) {
  for (const char* key : {"rows", "cols", "spacing", "front_x", "bottom_y", "robot_radius"}) {
    json j = diamond_json();
    j["swarm"].erase(key);
    EXPECT_NE(error_of(j).find(std::string("swarm.") + key + ": missing"), std::string::npos) << error_of(j);
  }
  for (const char* key : {"alpha", "epsilon", "sensor_range", "x_goal", "k_g", "k_c", "sigma_c"}) {
    json j = diamond_json();
    j["control"].erase(key);
    EXPECT_NE(error_of(j).find(std::string("control.") + key + ": missing"), std::string::npos)
        << error_of(j);
  }
  json j = diamond_json();
  j["methods"]["potential"].erase("k_theta");
  EXPECT_ERROR(j, "methods.potential.k_theta", "missing");
  j = diamond_json();
  j["methods"]["polygon_wall"].erase("H");
  EXPECT_ERROR(j, "methods.polygon_wall.H", "missing");
  j = diamond_json();
  j.erase("steps");
  EXPECT_ERROR(j, "steps", "missing");
  j = diamond_json();
  j.erase("obstacles");
  EXPECT_ERROR(j, "obstacles", "missing");
}

TEST(Scenario, AtLeastOneMethod) {
  json j = diamond_json();
  j["methods"] = json::object();
  EXPECT_ERROR(j, "methods", "at least one of potential, polygon_wall and orca");
  j["methods"]["polygon_wall"] = {{"k_w", 0.4}, {"H", 1.0}};
  EXPECT_EQ(error_of(j), "");
}

TEST(Scenario, ObstaclesMayBeEmpty) {
  json j = diamond_json();
  j["obstacles"] = json::array();
  EXPECT_EQ(error_of(j), "");
}

TEST(Scenario, NonFiniteNumbers) {
  // JSON has no NaN or infinity, but an overflowing literal reads as one.
  // The parser stops before a JSON path exists, so the message gives the literal's line and column.
  std::string msg = error_of_text("{\n  \"steps\": 10,\n  \"x\": 1e999\n}");
  EXPECT_NE(msg.find("test.json:3:8:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1e999 is not finite"), std::string::npos) << msg;
}

TEST(Scenario, WrongTypes) {
  json j = diamond_json();
  j["control"]["k_g"] = "0.01";
  EXPECT_ERROR(j, "control.k_g", "expected a number");
  j = diamond_json();
  j["swarm"]["rows"] = 40.5;
  EXPECT_ERROR(j, "swarm.rows", "expected an integer");
  j = diamond_json();
  j["obstacles"][0]["vertices"][2] = {1.0};
  EXPECT_ERROR(j, "obstacles[0].vertices[2]", "expected a point");
}

TEST(Scenario, QuantitiesThatMustBePositive) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"swarm", "spacing"}, "swarm.spacing"},
      {{"swarm", "robot_radius"}, "swarm.robot_radius"},
      {{"control", "sigma_c"}, "control.sigma_c"},
      {{"control", "sensor_range"}, "control.sensor_range"},
      {{"methods", "potential", "sigma_o"}, "methods.potential.sigma_o"},
      {{"methods", "polygon_wall", "H"}, "methods.polygon_wall.H"},
  };
  for (const auto& [keys, path] : cases)
    for (double bad : {0.0, -1.0}) {
      json j = diamond_json();
      json* at = &j;
      for (size_t i = 0; i + 1 < keys.size(); ++i) at = &(*at)[keys[i]];
      (*at)[keys.back()] = bad;
      std::string msg = error_of(j);
      EXPECT_NE(msg.find(path + ": expected a positive number"), std::string::npos) << msg;
    }
}

TEST(Scenario, GainsOutOfRange) {
  json j = diamond_json();
  j["control"]["epsilon"] = 1.0;
  EXPECT_ERROR(j, "control.epsilon", "expected a number in (0, 1)");
  j = diamond_json();
  j["control"]["alpha"] = 0;
  EXPECT_ERROR(j, "control.alpha", "expected a positive number");
  for (const auto& [obj, key] :
       std::vector<std::pair<std::string, std::string>>{{"control", "k_g"}, {"control", "k_c"}}) {
    j = diamond_json();
    j[obj][key] = -0.1;
    std::string msg = error_of(j);
    EXPECT_NE(msg.find(obj + "." + key + ": expected a number >= 0"), std::string::npos) << msg;
  }
  j = diamond_json();
  j["methods"]["polygon_wall"]["k_w"] = -0.4;
  EXPECT_ERROR(j, "methods.polygon_wall.k_w", ">= 0");
  j = diamond_json();
  j["methods"]["potential"]["k_o"] = -800;
  EXPECT_ERROR(j, "methods.potential.k_o", ">= 0");
}

TEST(Scenario, CountsAndSteps) {
  json j = diamond_json();
  j["swarm"]["rows"] = 0;
  EXPECT_ERROR(j, "swarm.rows", "expected an integer in 1..");
  j = diamond_json();
  j["swarm"]["cols"] = -3;
  EXPECT_ERROR(j, "swarm.cols", "expected an integer in 1..");
  j = diamond_json();
  j["steps"] = -1;
  EXPECT_ERROR(j, "steps", "expected an integer in 0..");
  j = diamond_json();
  j["steps"] = 0;
  j["snapshots"] = {0};
  EXPECT_EQ(error_of(j), "");
}

TEST(Scenario, SwarmTooLargeForOneSimulation) {
  json j = diamond_json();
  j["swarm"]["rows"] = 100000;
  j["swarm"]["cols"] = 100000;
  EXPECT_ERROR(j, "swarm", "at most");
}

TEST(Scenario, Polygons) {
  json j = diamond_json();
  j["obstacles"][0]["vertices"] = {{0, 0}, {1, 0}};
  EXPECT_ERROR(j, "obstacles[0].vertices", "at least 3 vertices");
  j["obstacles"][0]["vertices"] = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_ERROR(j, "obstacles[0].vertices", "zero area");
  j["obstacles"][0]["vertices"] = {{0, 0}, {4, 2}, {4, 0}, {0, 3}};  // a bow tie with non-zero area
  EXPECT_ERROR(j, "obstacles[0].vertices", "self-intersecting");
  j["obstacles"][0]["vertices"] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};  // concave is fine
  j["obstacles"][0].erase("center");
  EXPECT_EQ(error_of(j), "");
  j = diamond_json();
  j["obstacles"][0]["type"] = "square";
  EXPECT_ERROR(j, "obstacles[0].type", "expected \"polygon\" or \"circle\"");
  j = diamond_json();
  j["obstacles"][1] = {{"type", "circle"}, {"center", {75.0, 180.5}}, {"radius", 0}};
  EXPECT_ERROR(j, "obstacles[1].radius", "positive");
}

TEST(Scenario, TrackedIdsAndSnapshotSteps) {
  json j = diamond_json();
  j["tracked"] = {59, 1601};
  EXPECT_ERROR(j, "tracked[1]", "1..1600");
  j["tracked"] = {0};
  EXPECT_ERROR(j, "tracked[0]", "1..1600");
  j = diamond_json();
  j["snapshots"] = {0, 3001};
  EXPECT_ERROR(j, "snapshots[1]", "0..3000");
}

TEST(Scenario, Weights) {
  json j = diamond_json();
  j["control"]["weights"] = "linear";
  EXPECT_ERROR(j, "control.weights", "\"exponential\" or \"binary\"");
  j["control"]["weights"] = "binary";
  EXPECT_EQ(parse_scenario(j.dump(), "t").control.weights, Weights::binary);
}

TEST(Scenario, View) {
  json j = diamond_json();
  j["view"] = {{"x", {30, 90}}, {"y", {140, 200}}};
  Scenario sc = parse_scenario(j.dump(), "t");
  ASSERT_TRUE(sc.view.has_value());
  EXPECT_EQ(sc.view->x1, 90);
  j["view"]["x"] = {90, 30};
  EXPECT_ERROR(j, "view.x", "x0 < x1");
  j["view"] = {{"x", {30, 90}}};
  EXPECT_ERROR(j, "view.y", "missing");
}

// The name becomes the output folder (sim/names.h): a file's own name is checked, its stem made to fit.
TEST(Scenario, NamesThatWouldLeaveTheOutputFolder) {
  json j = diamond_json();
  for (const char* bad : {"../../escaped", "a/b", "/tmp/absolute", "..", "-rf", ""}) {
    SCOPED_TRACE(bad);
    j["name"] = bad;
    EXPECT_ERROR(j, "name", "a name holds only ASCII letters, digits, '.', '_' and '-'");
  }
  j["name"] = "../../escaped";
  EXPECT_ERROR(j, "name", "'/' (character 3) is not allowed");
  j.erase("name");
  EXPECT_EQ(parse_scenario(j.dump(), "dir/my scenario.json").name, "my_scenario");
  EXPECT_EQ(parse_scenario(j.dump(), "dir/-x.json").name, "_x");
}

TEST(Scenario, HashIgnoresLayoutButNotValues) {
  json j = diamond_json();
  const std::string a = parse_scenario(j.dump(), "a").hash, b = parse_scenario(j.dump(4), "b").hash;
  EXPECT_EQ(a, b);
  j["control"]["k_g"] = 0.02;
  EXPECT_NE(parse_scenario(j.dump(), "a").hash, a);
}

TEST(Scenario, UnreadableFile) {
  try {
    load_scenario("/nonexistent/dir/s.json");
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/s.json: cannot open"), std::string::npos);
  }
}

TEST(Scenario, TruncatedFile) {
  std::string text = diamond_json().dump(2);
  std::string msg = error_of_text(text.substr(0, text.size() / 2));
  EXPECT_NE(msg.find("invalid JSON"), std::string::npos) << msg;
}

}  // namespace
}  // namespace polywall
