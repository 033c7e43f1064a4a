// The report's plot builders: what a distance plot and a comparison plot hold, from synthetic runs.
#include <gtest/gtest.h>

#include <algorithm>

#include "report/plot_compare.h"
#include "report/plot_distance.h"
#include "tests/common/test_scenario.h"

namespace polywall::report {
namespace {

constexpr int kSteps = 50;

// The plots read the robot radius (0.1: contact lines at 2r = 0.2 and r = 0.1) and whether there is a wall.
Scenario one_obstacle() {
  return polywall::testing::test_scenario(R"({"swarm": {"robot_radius": 0.1},
    "obstacles": [{"type": "circle", "center": [60, 170], "radius": 2}]})");
}

TrackedSeries tracked(double dip) {
  TrackedSeries t;
  t.id = 59;
  t.neighbours = {19, 58, 60, 99};
  t.neighbour_distance = Eigen::MatrixXd::Constant(kSteps + 1, 4, 1.0);
  t.neighbour_distance(25, 1) = dip;
  t.wall_distance = Eigen::VectorXd::LinSpaced(kSteps + 1, 15.0, 0.5);
  return t;
}

TEST(DistancePlot, HasEveryNeighbourTheWallAndBothContactLines) {
  const TrackedSeries t = tracked(0.6);
  const PlotSpec p = distance_plot(one_obstacle(), "polygon_wall", t);
  ASSERT_EQ(p.series.size(), 5u);
  EXPECT_EQ(p.series[0].label, "to robot 19");
  EXPECT_EQ(p.series[3].label, "to robot 99");
  EXPECT_EQ(p.series[4].label, "to nearest wall (signed)");
  EXPECT_EQ(p.series[1].y[25], 0.6);
  EXPECT_EQ(p.series[4].x.size(), static_cast<size_t>(kSteps + 1));
  ASSERT_EQ(p.refs.size(), 2u);
  EXPECT_DOUBLE_EQ(p.refs[0].y, 0.2);  // 2r
  EXPECT_DOUBLE_EQ(p.refs[1].y, 0.1);  // r
  EXPECT_NE(p.title.find("Robot 59"), std::string::npos);
  EXPECT_NE(p.title.find("polygon_wall"), std::string::npos);
}

TEST(DistancePlot, SharesItsRangeWithTheOtherMethod) {
  const TrackedSeries mine = tracked(0.6), other = tracked(0.05);
  const PlotSpec p = distance_plot(one_obstacle(), "potential", mine, {&other});
  EXPECT_NE(std::find(p.y_include.begin(), p.y_include.end(), 0.05), p.y_include.end());
}

TEST(DistancePlot, NoWallWithoutObstacles) {
  const Scenario sc =
      polywall::testing::test_scenario(R"({"swarm": {"robot_radius": 0.1}, "obstacles": []})");
  const PlotSpec p = distance_plot(sc, "potential", tracked(0.6));
  EXPECT_EQ(p.series.size(), 4u);
  EXPECT_EQ(p.refs.size(), 1u);
}

TEST(ComparisonPlots, OneSeriesPerMethodInItsColour) {
  RunResult a, b;
  a.method = Method::potential;
  b.method = Method::polygon_wall;
  for (RunResult* r : {&a, &b}) {
    r->series.min_pair_distance = Eigen::VectorXd::Constant(kSteps + 1, 0.9);
    r->series.min_wall_distance = Eigen::VectorXd::Constant(kSteps + 1, 0.5);
    r->series.formation_rms = Eigen::VectorXd::Zero(kSteps + 1);
  }
  const Scenario sc = one_obstacle();
  for (const PlotSpec& p :
       {min_pair_plot(sc, {&a, &b}), min_wall_plot(sc, {&a, &b}), formation_plot(sc, {&a, &b})}) {
    ASSERT_EQ(p.series.size(), 2u) << p.title;
    EXPECT_EQ(p.series[0].label, "potential");
    EXPECT_EQ(p.series[1].label, "polygon_wall");
    EXPECT_EQ(p.series[1].colour.b, method_colour(Method::polygon_wall).b);
  }
  EXPECT_DOUBLE_EQ(min_pair_plot(sc, {&a, &b}).refs.at(0).y, 0.2);
  EXPECT_DOUBLE_EQ(min_wall_plot(sc, {&a, &b}).refs.at(0).y, 0.1);
  EXPECT_EQ(formation_plot(sc, {&a, &b}).y_scale, YScale::linear);
}

}  // namespace
}  // namespace polywall::report
