// The metrics table: one entry per metric, each reading its own field, missing where it does not apply.
#include "sim/metrics_table.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace polywall {
namespace {

TEST(MetricsTable, KeysAreUniqueAndDetailsFollowAMeasure) {
  std::set<std::string> keys;
  bool after_measure = false;
  for (const MetricDef& def : metric_defs()) {
    EXPECT_TRUE(keys.insert(std::string(def.key)).second) << def.key;
    EXPECT_FALSE(def.text.empty()) << def.key;
    EXPECT_FALSE(def.reading.empty()) << def.key;
    if (def.role == MetricRole::detail) {
      EXPECT_TRUE(after_measure) << def.key << " follows no measure";
    } else {
      after_measure = true;
    }
  }
  ASSERT_NE(find_metric("detour.mean"), nullptr);
  EXPECT_EQ(find_metric("detour.mean")->key, "detour.mean");
  EXPECT_EQ(find_metric("detour.mean "), nullptr);
}

TEST(MetricsTable, ReadsEachValueFromItsField) {
  Metrics m;
  m.has_obstacles = true;
  m.min_pair_distance = 0.25;
  m.min_pair_ids[0] = 59, m.min_pair_ids[1] = 60;
  m.wall_collision_steps = 6;
  m.min_wall_obstacle = "diamond";
  m.detour_max = 1.5;
  m.tunable_parameters = 2;
  EXPECT_EQ(metric_value(*find_metric("robot_robot.min_distance"), m), MetricValue(0.25));
  EXPECT_EQ(metric_value(*find_metric("robot_robot.min_pair"), m), MetricValue(std::array<int, 2>{59, 60}));
  EXPECT_EQ(metric_value(*find_metric("robot_obstacle.collision_robot_steps"), m), MetricValue(6LL));
  EXPECT_EQ(metric_value(*find_metric("robot_obstacle.min_obstacle"), m),
            MetricValue(std::string("diamond")));
  EXPECT_EQ(metric_value(*find_metric("detour.max"), m), MetricValue(1.5));
  EXPECT_EQ(metric_number(metric_value(*find_metric("tunable_parameters"), m)), 2.0);
  EXPECT_EQ(metric_number(metric_value(*find_metric("robot_obstacle.min_obstacle"), m)), std::nullopt);
}

TEST(MetricsTable, ObstacleMetricsAndUnreachedStepsAreMissing) {
  Metrics m;  // no obstacles, never cleared
  m.wall_collision_steps = 3;
  for (const MetricDef& def : metric_defs())
    if (def.scope == MetricScope::obstacles) {
      EXPECT_TRUE(std::holds_alternative<std::monostate>(metric_value(def, m))) << def.key;
    }
  m.has_obstacles = true;
  const MetricDef& cleared = *find_metric("cleared_step");
  EXPECT_TRUE(std::holds_alternative<std::monostate>(metric_value(cleared, m)));
  EXPECT_EQ(format_metric(cleared, metric_value(cleared, m)), "not within the run");
  m.cleared_step = 2400;
  EXPECT_EQ(format_metric(cleared, metric_value(cleared, m)), "2400");
}

TEST(MetricsTable, EveryValueWrittenBackReadsTheSame) {
  Metrics m;
  m.has_obstacles = true;
  m.min_pair_distance = 0.25, m.min_pair_step = 7, m.min_pair_ids[0] = 3, m.min_pair_ids[1] = 4;
  m.pair_collision_steps = 11, m.pair_collision_robots = 2;
  m.min_wall_distance = -0.5, m.min_wall_step = 9, m.min_wall_id = 12, m.min_wall_obstacle = "disc";
  m.wall_collision_steps = 5, m.wall_collision_robots = 1;
  m.detour_mean = 1.25, m.detour_max = 1.5, m.formation_rms_final = 0.125, m.formation_rms_max = 0.75;
  m.cleared_step = 30, m.tunable_parameters = 6;
  Metrics back;
  back.has_obstacles = true;
  for (const MetricDef& def : metric_defs()) set_metric(def, back, metric_value(def, m));
  for (const MetricDef& def : metric_defs())
    EXPECT_EQ(metric_value(def, back), metric_value(def, m)) << def.key;
  EXPECT_EQ(back.min_wall_obstacle, "disc");
  EXPECT_EQ(back.cleared_step, 30);
}

TEST(MetricsTable, FormatsWithTheEntrysDigits) {
  Metrics m;
  m.detour_mean = 1.00114;  // 5 significant digits
  m.min_pair_distance = 0.281349;
  m.min_pair_ids[0] = 3, m.min_pair_ids[1] = 4;
  const MetricDef& detour = *find_metric("detour.mean");
  EXPECT_EQ(format_metric(detour, metric_value(detour, m)), "1.0011");
  const MetricDef& pair = *find_metric("robot_robot.min_distance");
  EXPECT_EQ(format_metric(pair, metric_value(pair, m)), "0.2813");
  const MetricDef& ids = *find_metric("robot_robot.min_pair");
  EXPECT_EQ(format_metric(ids, metric_value(ids, m)), "3-4");
}

}  // namespace
}  // namespace polywall
