// control.safety in scenario files: "none" by default, the barrier filter with docs/model.md's defaults (from
// r and d*), a message naming the JSON path for every value the guarantee cannot hold with, and a start that
// already breaks a margin refused, naming the robots or the robot and obstacle.
#include <gtest/gtest.h>

#include "scenario/scenario_json.h"
#include "sim/run.h"
#include "tests/scenario/scenario_errors.h"

namespace polywall {
namespace {

json with_safety(const json& safety) {
  json j = diamond_json();
  j["control"]["safety"] = safety;
  return j;
}

TEST(ScenarioSafety, TheDefaultIsNone) {
  EXPECT_EQ(parse_scenario(diamond_json().dump(), "t").control.safety.filter, SafetyFilter::none);
  EXPECT_EQ(parse_scenario(with_safety("none").dump(), "t").control.safety.filter, SafetyFilter::none);
  EXPECT_EQ(parse_scenario(with_safety({{"filter", "none"}}).dump(), "t").control.safety.filter,
            SafetyFilter::none);
}

TEST(ScenarioSafety, BarrierTakesModelMdsDefaultsFromRAndSpacing) {
  json j = with_safety({{"filter", "barrier"}});
  const SafetyDef d = parse_scenario(j.dump(), "t").control.safety;
  EXPECT_EQ(d.filter, SafetyFilter::barrier);
  EXPECT_DOUBLE_EQ(d.gamma, 0.3);
  EXPECT_DOUBLE_EQ(d.pair_margin, 0.22);  // 2.2 r
  EXPECT_DOUBLE_EQ(d.wall_margin, 0.12);  // 1.2 r
  EXPECT_DOUBLE_EQ(d.pair_range, 1.0);    // d*
  EXPECT_DOUBLE_EQ(d.wall_range, 1.0);
  EXPECT_DOUBLE_EQ(d.max_step, 0.39);  // (pair_range - pair_margin) / 2
  j["swarm"]["robot_radius"] = 0.2;
  j["swarm"]["spacing"] = 2.0;
  const SafetyDef e = parse_scenario(j.dump(), "t").control.safety;
  EXPECT_DOUBLE_EQ(e.pair_margin, 0.44);
  EXPECT_DOUBLE_EQ(e.wall_margin, 0.24);
  EXPECT_DOUBLE_EQ(e.pair_range, 2.0);
  EXPECT_DOUBLE_EQ(e.wall_range, 2.0);
  EXPECT_DOUBLE_EQ(e.max_step, (2.0 - 0.44) / 2);
}

TEST(ScenarioSafety, EveryKeyIsReadAndWrittenBack) {
  const json all = {{"filter", "barrier"}, {"gamma", 0.5},      {"pair_margin", 0.3}, {"wall_margin", 0.2},
                    {"pair_range", 1.5},   {"wall_range", 0.9}, {"max_step", 0.25}};
  const Scenario sc = parse_scenario(with_safety(all).dump(), "t");
  const Scenario again = parse_scenario(scenario_to_json(sc).dump(), "again");
  for (const SafetyDef& d : {sc.control.safety, again.control.safety}) {
    EXPECT_EQ(d.filter, SafetyFilter::barrier);
    EXPECT_DOUBLE_EQ(d.gamma, 0.5);
    EXPECT_DOUBLE_EQ(d.pair_margin, 0.3);
    EXPECT_DOUBLE_EQ(d.wall_margin, 0.2);
    EXPECT_DOUBLE_EQ(d.pair_range, 1.5);
    EXPECT_DOUBLE_EQ(d.wall_range, 0.9);
    EXPECT_DOUBLE_EQ(d.max_step, 0.25);
  }
  // The filter off writes nothing: a file without the key reads back as the same scenario.
  EXPECT_FALSE(
      scenario_to_json(parse_scenario(with_safety("none").dump(), "t"))["control"].contains("safety"));
}

TEST(ScenarioSafety, BadValuesNameTheirPath) {
  EXPECT_ERROR(with_safety("barrier"), "control.safety", "expected an object for the barrier filter");
  EXPECT_ERROR(with_safety("cbf"), "control.safety", "expected \"none\" or an object");
  EXPECT_ERROR(with_safety(1), "control.safety", "expected \"none\" or an object");
  EXPECT_ERROR(with_safety(json::object()), "control.safety.filter", "missing required key");
  EXPECT_ERROR(with_safety({{"filter", "cbf"}}), "control.safety.filter", "expected \"none\" or \"barrier\"");
  EXPECT_ERROR(with_safety({{"filter", "none"}, {"gamma", 0.3}}), "control.safety", "takes no other keys");
  EXPECT_ERROR(with_safety({{"filter", "barrier"}, {"gama", 0.3}}), "control.safety.gama", "gamma");
  const auto bad = [](const char* key, const json& value) {
    return with_safety({{"filter", "barrier"}, {key, value}});
  };
  EXPECT_ERROR(bad("gamma", 0), "control.safety.gamma", "expected a number in (0, 1]");
  EXPECT_ERROR(bad("gamma", 1.5), "control.safety.gamma", "expected a number in (0, 1]");
  EXPECT_ERROR(bad("gamma", "x"), "control.safety.gamma", "expected a number");
  EXPECT_ERROR(bad("pair_margin", 0.19), "control.safety.pair_margin", "expected at least 0.2");
  EXPECT_ERROR(bad("pair_margin", -1), "control.safety.pair_margin", "expected at least 0.2");
  EXPECT_ERROR(bad("wall_margin", 0.09), "control.safety.wall_margin", "expected at least 0.1");
  EXPECT_ERROR(bad("wall_margin", 0), "control.safety.wall_margin", "expected at least 0.1");
  EXPECT_ERROR(bad("pair_range", 0.22), "control.safety.pair_range", "expected more than pair_margin");
  EXPECT_ERROR(bad("wall_range", 0.1), "control.safety.wall_range", "expected more than wall_margin");
  EXPECT_ERROR(bad("max_step", 0), "control.safety.max_step", "expected a positive number");
  EXPECT_ERROR(bad("max_step", 0.4), "control.safety.max_step", "(pair_range - pair_margin) / 2 = 0.39");
  EXPECT_ERROR(with_safety({{"filter", "barrier"}, {"wall_range", 0.3}, {"max_step", 0.2}}),
               "control.safety.max_step", "wall_range - wall_margin = 0.18");
}

TEST(ScenarioSafety, AStartThatBreaksAMarginIsRefused) {
  // Robots 0.2 apart against a pair margin of 0.22: the lattice's first pair, robots 1 and 2.
  json close =
      with_safety({{"filter", "barrier"}, {"pair_range", 0.5}, {"wall_range", 0.5}, {"max_step", 0.1}});
  close["swarm"]["spacing"] = 0.2;
  EXPECT_ERROR(close, "control.safety.pair_margin", "robots 1 and 2 start 0.2 apart");
  // A diamond moved onto the formation's front column: robot 20 (column 1, row 20) starts inside it.
  json inside = with_safety({{"filter", "barrier"}});
  inside["obstacles"][0]["transform"] = {{"translate", {-19.5, -0.5}}};
  EXPECT_ERROR(inside, "control.safety.wall_margin", "(\"diamond\")");
  EXPECT_NE(error_of(inside).find("robot "), std::string::npos);
  // Without the filter the same start is the paper's business, not an error.
  inside["control"]["safety"] = "none";
  EXPECT_EQ(error_of(inside), "");
}

}  // namespace
}  // namespace polywall
