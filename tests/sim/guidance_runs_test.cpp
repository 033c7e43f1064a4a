// Whole runs with the safety filter and the navigation field (docs/model.md, "Extension: guidance round
// obstacles"): the suite's u-trap and narrow gap, where the filter alone leaves 560 and 1600 robots behind,
// are passed with no collision and nobody behind; and the field's step is the same bits on 1, 2 or 3
// threads. Seconds per run: labelled slow.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall {
namespace {

using nlohmann::json;

Scenario guided(const std::string& file) {
  json j = json::parse(read_scenario_text(POLYWALL_SOURCE_DIR "/scenarios/" + file));
  j["control"]["safety"] = {{"filter", "barrier"}};
  j["control"]["guidance"] = {{"field", "harmonic"}};
  return parse_scenario(j.dump(), file);
}

void expect_safe_and_through(const Scenario& sc, Method method) {
  const RunResult r =
      simulate(sc, method, {.steps = {}, .save_every = sc.steps, .progress = {}, .sink = {}, .field = {}}, 2);
  SCOPED_TRACE(sc.name + " " + method_name(method));
  EXPECT_EQ(r.metrics.pair_collision_steps, 0);
  EXPECT_EQ(r.metrics.wall_collision_steps, 0);
  EXPECT_EQ(r.metrics.behind_robots, 0);
  EXPECT_TRUE(r.metrics.cleared_step.has_value());
  EXPECT_TRUE(r.metrics.has_field);
}

TEST(GuidanceRuns, TheUTrapIsPassedSafelyByBothMethods) {
  // The paper's two methods: ORCA under the filter and the field leaves 49 robots of the cup behind
  // (docs/orca.md, the safety matrix), which this test does not claim.
  const Scenario sc = guided("suite/u-trap.json");
  for (Method m : {Method::potential, Method::polygon_wall}) expect_safe_and_through(sc, m);
}

TEST(GuidanceRuns, TheNarrowGapIsPassedSafelyByPolygonWall) {
  expect_safe_and_through(guided("suite/narrow-gap.json"), Method::polygon_wall);
}

TEST(GuidanceRuns, ThreadsGiveTheSameBitsWithTheField) {
  // 25,600 robots, so that the step splits into parts (sim/simulation.h, kMinRobotsPerThread), in front of
  // a wall square to their path that the field leads them round from the first step.
  json j = json::parse(read_scenario_text(POLYWALL_SOURCE_DIR "/scenarios/suite/u-trap.json"));
  j["swarm"]["rows"] = 160;
  j["swarm"]["cols"] = 160;
  j["swarm"]["bottom_y"] = 90.5;
  j["steps"] = 30;
  j["snapshots"] = {0, 30};
  j["control"]["safety"] = {{"filter", "barrier"}};
  j["control"]["guidance"] = {{"field", "harmonic"}};
  const Scenario sc = parse_scenario(j.dump(), "threads.json");
  const RunResult one = simulate(sc, Method::polygon_wall, {}, 1);
  ASSERT_GT(one.frames(), 1);
  // The field bent someone: some robot moved in y.
  EXPECT_GT((one.positions_at(30).row(1) - one.positions_at(0).row(1)).cwiseAbs().maxCoeff(), 1e-3);
  for (int threads : {2, 3}) {
    const RunResult other = simulate(sc, Method::polygon_wall, {}, threads);
    for (int f = 0; f < one.frames(); ++f)
      EXPECT_EQ(one.trajectory.frame(f), other.trajectory.frame(f)) << threads;
  }
}

}  // namespace
}  // namespace polywall
