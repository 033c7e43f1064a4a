// control.liveness in scenario files (docs/model.md, "Extension: liveness"): off by default, {} the
// recommended rule with its defaults, each rule's own keys, and a message naming the JSON path for every
// value refused.
#include <gtest/gtest.h>

#include "scenario/scenario_json.h"
#include "tests/scenario/scenario_errors.h"

namespace polywall {
namespace {

json with_liveness(const json& liveness, bool filter = true) {
  json j = diamond_json();
  if (filter) j["control"]["safety"] = {{"filter", "barrier"}};
  j["control"]["liveness"] = liveness;
  return j;
}

LivenessDef read(const json& liveness) {
  return parse_scenario(with_liveness(liveness).dump(), "test.json").control.liveness;
}

TEST(ScenarioLiveness, OffByDefault) {
  EXPECT_EQ(parse_scenario(diamond_json().dump(), "t").control.liveness.rule, LivenessRule::none);
  EXPECT_EQ(read("none").rule, LivenessRule::none);
  EXPECT_EQ(read({{"rule", "none"}}).rule, LivenessRule::none);
  // "none" needs no filter.
  EXPECT_EQ(error_of(with_liveness("none", false)), "");
}

TEST(ScenarioLiveness, AnEmptyObjectIsTheRecommendedRuleWithItsDefaults) {
  const LivenessDef d = read(json::object());
  EXPECT_EQ(d.rule, LivenessRule::tangent);
  EXPECT_EQ(d.window, 50);
  EXPECT_DOUBLE_EQ(d.progress, 0.1);
  EXPECT_DOUBLE_EQ(d.removed, 0.5);
  EXPECT_EQ(d.hold, 100);
  EXPECT_EQ(d.flips, 3);
  EXPECT_EQ(d.lag, 5);
}

TEST(ScenarioLiveness, EachRuleReadsItsOwnKeys) {
  const LivenessDef t = read({{"rule", "tangent"}, {"window", 20}, {"hold", 40}, {"flips", 0}, {"lag", 1}});
  EXPECT_EQ(t.window, 20);
  EXPECT_EQ(t.lag, 1);
  EXPECT_EQ(t.hold, 40);
  EXPECT_EQ(t.flips, 0);
  EXPECT_DOUBLE_EQ(read({{"rule", "yield"}, {"yield", 0.5}}).yield, 0.5);
  EXPECT_DOUBLE_EQ(read({{"rule", "noise"}, {"noise", 0.02}}).noise, 0.02);
}

TEST(ScenarioLiveness, ItWritesBackToTheSameRule) {
  const Scenario sc =
      parse_scenario(with_liveness({{"rule", "noise"}, {"noise", 0.02}, {"lag", 3}}).dump(), "t");
  const Scenario back = parse_scenario(scenario_to_json(sc).dump(), "back");
  EXPECT_EQ(back.control.liveness.rule, LivenessRule::noise);
  EXPECT_DOUBLE_EQ(back.control.liveness.noise, 0.02);
  EXPECT_EQ(back.control.liveness.lag, 3);
  // Off, it writes nothing: the scenario's text (and so its hash) is as without the key.
  EXPECT_FALSE(
      scenario_to_json(parse_scenario(with_liveness("none").dump(), "t"))["control"].contains("liveness"));
}

TEST(ScenarioLiveness, BadValuesNameTheirPath) {
  const auto err = [](const json& l) { return error_of(with_liveness(l)); };
  EXPECT_NE(err("tangent").find("control.liveness: expected an object for the rule"), std::string::npos);
  EXPECT_NE(err("sideways").find("control.liveness: expected \"none\" or an object"), std::string::npos);
  EXPECT_NE(err({{"rule", "sideways"}}).find("control.liveness.rule: expected"), std::string::npos);
  EXPECT_NE(err({{"windw", 3}}).find("control.liveness.windw: unknown key"), std::string::npos);
  EXPECT_NE(err({{"window", 2.5}}).find("control.liveness.window: expected an integer"), std::string::npos);
  EXPECT_NE(err({{"window", 0}}).find("control.liveness.window"), std::string::npos);
  EXPECT_NE(err({{"lag", 0}}).find("control.liveness.lag: expected an integer in 1..1000, got 0"),
            std::string::npos);
  EXPECT_NE(err({{"progress", 0}}).find("control.liveness.progress: expected a number in (0, 1]"),
            std::string::npos);
  EXPECT_NE(err({{"removed", 1.5}}).find("control.liveness.removed: expected a number in [0, 1]"),
            std::string::npos);
  EXPECT_NE(err({{"rule", "noise"}, {"flips", 2}})
                .find("control.liveness.flips: belongs to the rule \"tangent\", not \"noise\""),
            std::string::npos);
  EXPECT_NE(
      err({{"rule", "none"}, {"window", 2}}).find("control.liveness: the rule \"none\" takes no other keys"),
      std::string::npos);
}

TEST(ScenarioLiveness, ItRunsWithoutTheFilterAndTheFieldRuleNeedsTheField) {
  // Without the filter only the window's tests find a deadlock, but the stage is a valid choice: the safety
  // matrix crosses it with the filter off.
  EXPECT_EQ(error_of(with_liveness(json::object(), false)), "");
  EXPECT_NE(error_of(with_liveness({{"rule", "field"}}))
                .find("control.liveness.rule: \"field\" needs the navigation field"),
            std::string::npos);
  json j = with_liveness({{"rule", "field"}});
  j["control"]["guidance"] = {{"field", "harmonic"}};
  EXPECT_EQ(error_of(j), "");
}

}  // namespace
}  // namespace polywall
