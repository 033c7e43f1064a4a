// The paper's two scenarios end to end, with docs/model.md's parameters (scenarios/paper-*.json).
#include <gtest/gtest.h>

#include <cstring>

#include "sim/run.h"

namespace polywall {
namespace {

Scenario paper(const char* name) {
  return load_scenario(std::string(POLYWALL_SOURCE_DIR "/scenarios/") + name + ".json");
}

// A run's full output as bytes: trajectory, series and tracked distances.
std::string bytes_of(const RunResult& r) {
  std::string out;
  for (int f = 0; f < r.frames(); ++f) {
    const auto p = r.trajectory.frame(f);
    out.append(reinterpret_cast<const char*>(p.data()), static_cast<size_t>(p.size()) * sizeof(double));
  }
  for (const Eigen::VectorXd* v :
       {&r.series.min_pair_distance, &r.series.min_wall_distance, &r.series.formation_rms})
    out.append(reinterpret_cast<const char*>(v->data()), v->size() * sizeof(double));
  for (const auto& t : r.tracked)
    out.append(reinterpret_cast<const char*>(t.neighbour_distance.data()),
               t.neighbour_distance.size() * sizeof(double));
  return out;
}

class PaperScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperScenario, BothMethodsPassWithoutRobotCollisionsAndHugTheWall) {
  const Scenario sc = paper(GetParam());
  const std::vector<RunResult> runs = simulate_methods(sc, {Method::potential, Method::polygon_wall}, {}, 2);
  const double r = sc.swarm.robot_radius;
  for (const RunResult& run : runs) {
    SCOPED_TRACE(method_name(run.method));
    EXPECT_EQ(run.metrics.pair_collision_steps, 0);
    EXPECT_GT(run.metrics.min_pair_distance, 2 * r);
    ASSERT_TRUE(run.metrics.cleared_step.has_value());  // every robot got past the obstacles
    EXPECT_EQ(run.metrics.stuck_robots, 0);
    EXPECT_LT(*run.metrics.cleared_step, sc.steps);
  }
  // polygon_wall keeps robots within H of the wall (it hugs it) but never reaches it.
  const Metrics& wall = runs[1].metrics;
  EXPECT_LT(wall.min_wall_distance, sc.polygon_wall->H);
  EXPECT_GT(wall.min_wall_distance, 0);
  // The potential turns wide: its closest approach stays well clear of r.
  EXPECT_GT(runs[0].metrics.min_wall_distance, r);
  EXPECT_EQ(runs[0].metrics.wall_collision_steps, 0);
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScenario, ::testing::Values("paper-diamond", "paper-three-obstacles"));

// docs/model.md taken exactly, the three-obstacle polygon_wall run grazes the triangle: robot 168 (column 5,
// row 8) slides down the triangle's lower-left edge while its formation neighbour 169 passed above it,
// and the stretched edge pulls it in to s = 0.0973 < r = 0.1 at step 1036. The row-8 robots of columns
// 4 to 8 (128, 168, 208, 248, 288) do the same, 25 steps apart: 6 robot-steps. The independent NumPy
// implementation, tests/sim/reference_model.py, gives the same 0.0973291469642848 at the same step for
// the same robot, and the same robot-steps and robots (a run of several minutes, so it is quoted here).
constexpr double kReferenceTriangleGraze = 0.0973291469642848;
constexpr int kReferenceGrazeRobotSteps = 6, kReferenceGrazeRobots = 5;

TEST(PaperThreeObstacles, PolygonWallGrazesTheTriangleAsTheReferenceModelDoes) {
  const Scenario sc = paper("paper-three-obstacles");
  const RunResult run = simulate(sc, Method::polygon_wall, {});
  EXPECT_NEAR(run.metrics.min_wall_distance, kReferenceTriangleGraze, 1e-9);
  EXPECT_EQ(run.metrics.min_wall_step, 1036);
  EXPECT_EQ(run.metrics.min_wall_id, 168);
  EXPECT_EQ(run.metrics.min_wall_obstacle, "triangle");
  EXPECT_EQ(run.metrics.wall_collision_steps, kReferenceGrazeRobotSteps);
  EXPECT_EQ(run.metrics.wall_collision_robots, kReferenceGrazeRobots);
}

TEST(PaperDiamond, NoRobotObstacleCollisionsAndClearanceBetweenRAndH) {
  const Scenario sc = paper("paper-diamond");
  const RunResult run = simulate(sc, Method::polygon_wall, {});
  EXPECT_EQ(run.metrics.wall_collision_steps, 0);
  EXPECT_GT(run.metrics.min_wall_distance, sc.swarm.robot_radius);
  EXPECT_LT(run.metrics.min_wall_distance, sc.polygon_wall->H);
}

TEST(PaperDiamond, TwoRunsAndAnyThreadCountGiveIdenticalBytes) {
  const Scenario sc = paper("paper-diamond");
  RunOptions opt;
  opt.steps = 600;
  const auto one = simulate_methods(sc, {Method::potential, Method::polygon_wall}, opt, 1);
  const auto two = simulate_methods(sc, {Method::potential, Method::polygon_wall}, opt, 2);
  const auto again = simulate_methods(sc, {Method::potential, Method::polygon_wall}, opt, 2);
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(bytes_of(one[i]), bytes_of(two[i]));
    EXPECT_EQ(bytes_of(two[i]), bytes_of(again[i]));
  }
  EXPECT_NE(bytes_of(one[0]), bytes_of(one[1]));  // the methods do differ
}

}  // namespace
}  // namespace polywall
