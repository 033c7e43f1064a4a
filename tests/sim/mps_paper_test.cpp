// The three-obstacle scenario end to end with the MPS pressure (scenarios/mps/), polygon_wall:
// docs/model.md's reference says the pressure removes the Gaussian's triangle graze, with either solve. The
// figures of each run are printed, for comparison with docs/model.md's table.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sim/run.h"

namespace polywall {
namespace {

RunResult run_polygon_wall(const char* name) {
  const Scenario sc = load_scenario(std::string(POLYWALL_SOURCE_DIR "/scenarios/mps/") + name + ".json");
  RunResult run = simulate(sc, Method::polygon_wall, {});
  const Metrics& m = run.metrics;
  fmt::print(
      "{}: closest pair {:.4f} (step {}), closest wall {:.4f} (step {}, robot {}, {}), residual mean {:.3g} "
      "max {:.3g}, iterations {:.2f}, free surface {:.1f}, {:.2f} s\n",
      name, m.min_pair_distance, m.min_pair_step, m.min_wall_distance, m.min_wall_step, m.min_wall_id,
      m.min_wall_obstacle, m.pressure_residual_mean, m.pressure_residual_max, m.solver_iterations_mean,
      m.free_surface_mean, run.seconds);
  return run;
}

void expect_no_collision(const RunResult& run, const Scenario& sc) {
  const Metrics& m = run.metrics;
  EXPECT_EQ(m.pair_collision_steps, 0);
  EXPECT_EQ(m.wall_collision_steps, 0);
  EXPECT_GT(m.min_pair_distance, 2 * sc.swarm.robot_radius);
  EXPECT_GT(m.min_wall_distance, sc.swarm.robot_radius);
  ASSERT_TRUE(m.cleared_step.has_value());
  EXPECT_EQ(m.stuck_robots, 0);
}

TEST(MpsPaper, TheCentralSolvePassesTheThreeObstaclesWithoutACollision) {
  const RunResult run = run_polygon_wall("paper-three-obstacles-mps-central");
  expect_no_collision(run, load_scenario(POLYWALL_SOURCE_DIR "/scenarios/paper-three-obstacles.json"));
  EXPECT_LT(run.metrics.pressure_residual_max, 1e-12);  // docs/model.md: solved exactly
  EXPECT_TRUE(std::isnan(run.metrics.messages_per_robot));
}

TEST(MpsPaper, FiveJacobiRoundsPassTheThreeObstaclesWithoutACollision) {
  const RunResult run = run_polygon_wall("paper-three-obstacles-mps-distributed");
  expect_no_collision(run, load_scenario(POLYWALL_SOURCE_DIR "/scenarios/paper-three-obstacles.json"));
  EXPECT_EQ(run.metrics.solver_iterations_mean, 5);
  // Each round is one message to each neighbour within r_e: about 5 x 8 in a lattice (r_e = 2.1 d*
  // reaches the 4 sides, 4 diagonals and 4 second neighbours at 2 d*, fewer at the swarm's edge).
  EXPECT_GT(run.metrics.messages_per_robot, 5 * 6);
  EXPECT_LT(run.metrics.messages_per_robot, 5 * 12);
}

}  // namespace
}  // namespace polywall
