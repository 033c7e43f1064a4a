// methods.orca in scenario files: docs/model.md's defaults from the scenario's own d*, r, alpha, k_g, x_goal
// and front_x, every key read and written back, and a message naming the JSON path for each bad value.
#include <gtest/gtest.h>

#include "scenario/scenario_json.h"
#include "tests/scenario/scenario_errors.h"

namespace polywall {
namespace {

json with_orca(const json& orca) {
  json j = diamond_json();
  j["methods"]["orca"] = orca;
  return j;
}

TEST(ScenarioOrca, ItIsAThirdMethodWithTheSameTokenEverywhere) {
  EXPECT_EQ(parse_method("orca"), Method::orca);
  EXPECT_STREQ(method_name(Method::orca), "orca");
  const Scenario sc = parse_scenario(with_orca(json::object()).dump(), "t");
  EXPECT_TRUE(sc.has_method(Method::orca));
  EXPECT_EQ(sc.methods(), (std::vector<Method>{Method::potential, Method::polygon_wall, Method::orca}));
  EXPECT_FALSE(parse_scenario(diamond_json().dump(), "t").orca.has_value());
  json alone = diamond_json();
  alone["methods"] = {{"orca", json::object()}};
  EXPECT_EQ(parse_scenario(alone.dump(), "t").methods(), std::vector<Method>{Method::orca});
}

TEST(ScenarioOrca, DefaultsAreModelMdsProductsEvaluatedLeftToRight) {
  const OrcaDef d = *parse_scenario(with_orca(json::object()).dump(), "t").orca;
  EXPECT_EQ(d.time_horizon, 20.0);
  EXPECT_EQ(d.time_horizon_obst, 20.0);
  EXPECT_EQ(d.neighbor_dist, 2.0);
  EXPECT_EQ(d.max_neighbors, 10);
  // The paper's alpha = 0.005, k_g = 0.01, x_goal - front_x = 460: 0.092 to the bit of that product.
  EXPECT_EQ(d.max_speed, 2 * 0.005 * 2 * 0.01 * 460.0);
  EXPECT_NEAR(d.max_speed, 0.092, 1e-15);
  EXPECT_EQ(d.radius, 1.1 * 0.1);  // 0.11000000000000001
  json j = with_orca(json::object());
  j["swarm"]["spacing"] = 1.5;
  j["swarm"]["robot_radius"] = 0.2;
  j["control"]["x_goal"] = 100.0;
  const OrcaDef e = *parse_scenario(j.dump(), "t").orca;
  EXPECT_EQ(e.neighbor_dist, 3.0);
  EXPECT_EQ(e.radius, 1.1 * 0.2);
  EXPECT_EQ(e.max_speed, 2 * 0.005 * 2 * 0.01 * 60.0);
}

TEST(ScenarioOrca, EveryKeyIsReadAndWrittenBack) {
  const json all = {{"time_horizon", 10}, {"time_horizon_obst", 5}, {"neighbor_dist", 3.5},
                    {"max_neighbors", 7}, {"max_speed", 0.2},       {"radius", 0.15}};
  const Scenario sc = parse_scenario(with_orca(all).dump(), "t");
  const Scenario again = parse_scenario(scenario_to_json(sc).dump(), "again");
  for (const OrcaDef& d : {*sc.orca, *again.orca}) {
    EXPECT_EQ(d.time_horizon, 10);
    EXPECT_EQ(d.time_horizon_obst, 5);
    EXPECT_EQ(d.neighbor_dist, 3.5);
    EXPECT_EQ(d.max_neighbors, 7);
    EXPECT_EQ(d.max_speed, 0.2);
    EXPECT_EQ(d.radius, 0.15);
  }
}

TEST(ScenarioOrca, BadValuesNameTheirPath) {
  const auto bad = [](const char* key, const json& value) { return with_orca({{key, value}}); };
  EXPECT_ERROR(with_orca(1), "methods.orca", "expected an object");
  EXPECT_ERROR(bad("time_horizn", 3), "methods.orca.time_horizn", "time_horizon");
  for (const char* key : {"time_horizon", "time_horizon_obst", "neighbor_dist", "max_speed", "radius"}) {
    const std::string path = std::string("methods.orca.") + key;
    for (const json& v : {json(0), json(-1), json("x"), json(nullptr)}) {
      const std::string msg = error_of(bad(key, v));
      EXPECT_NE(msg.find("test.json: " + path + ":"), std::string::npos) << msg;
    }
  }
  EXPECT_ERROR(bad("max_neighbors", 0), "methods.orca.max_neighbors", "expected an integer in 1..1000");
  EXPECT_ERROR(bad("max_neighbors", 1001), "methods.orca.max_neighbors", "expected an integer in 1..1000");
  EXPECT_ERROR(bad("max_neighbors", 2.5), "methods.orca.max_neighbors", "expected an integer");
  // The default speed has nothing to cruise towards when the goal is the start.
  json still = with_orca(json::object());
  still["control"]["x_goal"] = still["swarm"]["front_x"];
  EXPECT_ERROR(still, "methods.orca.max_speed", "2 alpha 2 k_g |x_goal - front_x|");
  // ORCA is the collision law: the MPS pressure has nothing to replace.
  json mps = with_orca(json::object());
  mps["control"]["collision"] = {{"law", "mps"}, {"solver", "central"}};
  EXPECT_ERROR(mps, "control.collision.law", "ORCA is itself the collision law");
}

TEST(ScenarioOrca, TheGaussianRuleIsEachOrcaContenders) {
  // An MPS file may compare ORCA when ORCA's own contender runs with the Gaussian default: the rule
  // refuses a contender, at its own path, not the file.
  json j = with_orca(json::object());
  j["control"]["collision"] = {{"law", "mps"}, {"solver", "central"}};
  j["contenders"] = json::array({{{"name", "potential"}},
                                 {{"name", "polygon_wall"}},
                                 {{"name", "orca"}, {"control", {{"collision", "gaussian"}}}}});
  const Scenario sc = parse_scenario(j.dump(), "t");
  ASSERT_EQ(sc.contenders.size(), 3u);
  EXPECT_EQ(sc.contenders[0].control.collision.law, CollisionLaw::mps);
  EXPECT_EQ(sc.contenders[2].control.collision.law, CollisionLaw::gaussian);
  // An ORCA contender that keeps the file's MPS law, or patches it in, is refused at its index.
  j["contenders"][2] = {{"name", "orca"}};
  EXPECT_ERROR(j, "contenders[2].control.collision.law", "ORCA contender \"orca\"");
  json g = with_orca(json::object());
  g["contenders"] = json::array(
      {{{"name", "pw"}, {"method", "polygon_wall"}},
       {{"name", "orca-mps"}, {"method", "orca"}, {"control", {{"collision", {{"law", "mps"}}}}}}});
  EXPECT_ERROR(g, "contenders[1].control.collision.law", "ORCA contender \"orca-mps\"");
  // Another method's MPS contender beside ORCA's Gaussian one is fine.
  g["contenders"][1] = {
      {"name", "pw-mps"}, {"method", "polygon_wall"}, {"control", {{"collision", {{"law", "mps"}}}}}};
  g["contenders"].push_back({{"name", "orca"}});
  EXPECT_NO_THROW(parse_scenario(g.dump(), "t"));
}

}  // namespace
}  // namespace polywall
