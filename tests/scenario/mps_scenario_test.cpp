// control.collision in scenario files: the Gaussian by default, mps with docs/model.md's defaults, and a
// message naming the JSON path for every bad value.
#include <gtest/gtest.h>

#include "scenario/scenario_json.h"
#include "tests/scenario/scenario_errors.h"

namespace polywall {
namespace {

json with_collision(const json& collision) {
  json j = diamond_json();
  j["control"]["collision"] = collision;
  return j;
}

TEST(ScenarioCollision, TheDefaultIsThePapersGaussian) {
  const Scenario sc = parse_scenario(diamond_json().dump(), "test.json");
  EXPECT_EQ(sc.control.collision.law, CollisionLaw::gaussian);
  const Scenario named = parse_scenario(with_collision("gaussian").dump(), "test.json");
  EXPECT_EQ(named.control.collision.law, CollisionLaw::gaussian);
  EXPECT_EQ(parse_scenario(with_collision({{"law", "gaussian"}}).dump(), "t").control.collision.law,
            CollisionLaw::gaussian);
}

TEST(ScenarioCollision, MpsTakesModelMdsDefaults) {
  json j = with_collision({{"law", "mps"}});
  j["swarm"]["spacing"] = 1.5;
  const CollisionDef c = parse_scenario(j.dump(), "test.json").control.collision;
  EXPECT_EQ(c.law, CollisionLaw::mps);
  EXPECT_EQ(c.solver, PressureSolver::central);
  EXPECT_EQ(c.rounds, 5);
  EXPECT_DOUBLE_EQ(c.r_e, 2.1 * 1.5);  // 2.1 d*
  EXPECT_DOUBLE_EQ(c.beta, 0.97);
  EXPECT_DOUBLE_EQ(c.relaxation, 0.3);
}

TEST(ScenarioCollision, EveryKeyIsRead) {
  const json all = {{"law", "mps"}, {"solver", "distributed"}, {"rounds", 12}, {"r_e", 2.5},
                    {"beta", 1.0},  {"relaxation", 0.5}};
  const Scenario sc = parse_scenario(with_collision(all).dump(), "test.json");
  const CollisionDef& c = sc.control.collision;
  EXPECT_EQ(c.solver, PressureSolver::distributed);
  EXPECT_EQ(c.rounds, 12);
  EXPECT_DOUBLE_EQ(c.r_e, 2.5);
  EXPECT_DOUBLE_EQ(c.beta, 1.0);
  EXPECT_DOUBLE_EQ(c.relaxation, 0.5);
  // validate --print writes it back, and it parses to the same law.
  const Scenario again = parse_scenario(scenario_to_json(sc).dump(), "again.json");
  EXPECT_EQ(again.control.collision.solver, PressureSolver::distributed);
  EXPECT_EQ(again.control.collision.rounds, 12);
  EXPECT_DOUBLE_EQ(again.control.collision.r_e, 2.5);
}

TEST(ScenarioCollision, WithMpsTheGaussiansGainsAreOptional) {
  json j = with_collision({{"law", "mps"}});
  j["control"].erase("k_c");
  j["control"].erase("sigma_c");
  EXPECT_EQ(error_of(j), "");
  json g = diamond_json();
  g["control"].erase("sigma_c");
  EXPECT_ERROR(g, "control.sigma_c", "missing required key");
}

TEST(ScenarioCollision, BadValuesNameTheirPath) {
  EXPECT_ERROR(with_collision("mpss"), "control.collision", "expected \"gaussian\" or an object");
  EXPECT_ERROR(with_collision("mps"), "control.collision", "expected an object for mps");
  EXPECT_ERROR(with_collision(3), "control.collision", "expected \"gaussian\" or an object");
  EXPECT_ERROR(with_collision(json::object()), "control.collision.law", "missing required key");
  EXPECT_ERROR(with_collision({{"law", 1}}), "control.collision.law", "expected a string");
  EXPECT_ERROR(with_collision({{"law", "sph"}}), "control.collision.law", "expected \"gaussian\" or \"mps\"");
  EXPECT_ERROR(with_collision({{"law", "gaussian"}, {"rounds", 3}}), "control.collision",
               "the gaussian law takes no other keys");
  const auto bad = [](const char* key, const json& value) {
    return with_collision({{"law", "mps"}, {key, value}});
  };
  EXPECT_ERROR(bad("solver", "centre"), "control.collision.solver",
               "expected \"central\" or \"distributed\"");
  EXPECT_ERROR(bad("solver", 2), "control.collision.solver", "expected a string");
  EXPECT_ERROR(bad("rounds", 0), "control.collision.rounds", "expected an integer in 1..");
  EXPECT_ERROR(bad("rounds", 2.5), "control.collision.rounds", "expected an integer");
  EXPECT_ERROR(bad("rounds", "5"), "control.collision.rounds", "expected an integer");
  EXPECT_ERROR(bad("r_e", 0), "control.collision.r_e", "expected a positive number");
  EXPECT_ERROR(bad("r_e", -2.1), "control.collision.r_e", "expected a positive number");
  EXPECT_ERROR(bad("r_e", "2.1"), "control.collision.r_e", "expected a number");
  for (const char* key : {"beta", "relaxation"}) {
    const std::string path = std::string("control.collision.") + key;
    for (double v : {0.0, -0.1, 1.01}) {
      const std::string msg = error_of(bad(key, v));
      EXPECT_NE(msg.find("test.json: " + path + ": expected a number in (0, 1]"), std::string::npos) << msg;
    }
    EXPECT_EQ(error_of(bad(key, 1.0)), "");
    EXPECT_NE(error_of(bad(key, true)).find(path + ": expected a number"), std::string::npos);
  }
}

TEST(ScenarioCollision, AnUnknownKeyIsSuggested) {
  EXPECT_ERROR(with_collision({{"law", "mps"}, {"round", 5}}), "control.collision.round", "\"rounds\"");
  EXPECT_ERROR(with_collision({{"law", "mps"}, {"relax", 0.5}}), "control.collision.relax", "relaxation");
  json j = diamond_json();
  j["control"]["colision"] = "gaussian";
  EXPECT_ERROR(j, "control.colision", "collision");
}

}  // namespace
}  // namespace polywall
