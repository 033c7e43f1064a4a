// `stuck`: robots that end before the obstacles and barely move over the last 10% of the steps.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim/metrics_table.h"
#include "sim/run.h"
#include "tests/common/test_scenario.h"

namespace polywall {
namespace {

using nlohmann::json;

// A 3 x 3 swarm at x 38..40, y 169..171, heading for x_goal = 500 with the paper's gains, in front of
// `obstacle`; `more` is merged over the rest (JSON merge patch).
Scenario three_by_three(const json& obstacle, int steps, const json& more = json::object()) {
  json j = {{"steps", steps},
            {"swarm", {{"rows", 3}, {"cols", 3}, {"bottom_y", 169.0}}},
            {"methods", {{"potential", nullptr}}},
            {"obstacles", json::array({obstacle})}};
  j.merge_patch(more);
  return polywall::testing::test_scenario(j.dump());
}

TEST(Stuck, ASwarmAgainstAClosedWallIsAllStuckAndNeverClears) {
  // A wall 140 long across the path: polygon_wall's push balances the goal's pull about 0.9 before it,
  // reached after some 120 steps; the last 100 of 1000 steps move no robot by 1% of 460.
  const json wall = {
      {"name", "wall"}, {"type", "polygon"}, {"vertices", {{45, 100}, {47, 100}, {47, 240}, {45, 240}}}};
  const RunResult run = simulate(three_by_three(wall, 1000), Method::polygon_wall, {});
  EXPECT_EQ(run.metrics.stuck_robots, 9);
  EXPECT_EQ(run.metrics.stuck_first_id, 1);
  EXPECT_FALSE(run.metrics.cleared_step.has_value());
  EXPECT_EQ(
      format_metric(*find_metric("cleared_step"), metric_value(*find_metric("cleared_step"), run.metrics)),
      "not within the run");
  // Physically: every robot sits in front of the wall, within its reach H.
  const auto p = run.positions_at(1000);
  EXPECT_LT(p.row(0).maxCoeff(), 45.0);
  EXPECT_GT(p.row(0).minCoeff(), 40.0);
}

TEST(Stuck, RobotsOnTheirWayAreNotStuck) {
  // The same wall far ahead. The goal input is 2 alpha k_g (x_goal - x) = 1e-4 (500 - x) a step, so after
  // 2000 steps the front is at 500 - 460 e^-0.2 = 123, short of the wall, and the last 200 steps moved
  // it about 200 * 1e-4 * 380 = 7.6, above 1% of 460.
  const json wall = {
      {"name", "wall"}, {"type", "polygon"}, {"vertices", {{300, 100}, {302, 100}, {302, 240}, {300, 240}}}};
  const RunResult run = simulate(three_by_three(wall, 2000), Method::polygon_wall, {});
  EXPECT_EQ(run.metrics.stuck_robots, 0);
  EXPECT_FALSE(run.metrics.stuck_first_id.has_value());
  EXPECT_TRUE(
      std::holds_alternative<std::monostate>(metric_value(*find_metric("stuck.first_robot"), run.metrics)));
}

TEST(Stuck, RobotsPastTheObstaclesAreNotStuck) {
  // A small square behind the swarm: everyone is past it from the start, however slowly they go.
  const json behind = {
      {"name", "behind"}, {"type", "polygon"}, {"vertices", {{10, 170}, {11, 170}, {11, 171}, {10, 171}}}};
  const Scenario sc = three_by_three(behind, 300, {{"control", {{"k_g", 0}}}});  // no goal: nobody moves
  EXPECT_EQ(simulate(sc, Method::polygon_wall, {}).metrics.stuck_robots, 0);
}

}  // namespace
}  // namespace polywall
