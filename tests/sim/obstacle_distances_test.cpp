// compute_obstacle_distances with exact_below: what it skips must never change what the wall law and the
// metrics read, compared with the same pass computing every distance exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/forces.h"

namespace polywall {
namespace {

std::vector<Obstacle> mixed_obstacles() {
  std::vector<Obstacle> obs(3);
  obs[0].type = ObstacleType::polygon;  // the paper's diamond
  obs[0].vertices = {{54.30384757729337, 170.0}, {59.5, 167.0}, {64.69615242270663, 170.0}, {59.5, 173.0}};
  obs[1].type = ObstacleType::polygon;  // a concave L, clockwise
  obs[1].vertices = {{70, 160}, {70, 164}, {72, 164}, {72, 162}, {74, 162}, {74, 160}};
  std::reverse(obs[1].vertices.begin(), obs[1].vertices.end());
  obs[2].type = ObstacleType::circle;
  obs[2].center = {75, 180.5};
  obs[2].radius = 2.5;
  return obs;
}

void expect_same_reading(const Eigen::Matrix2Xd& p, const std::vector<Obstacle>& obs, double exact_below) {
  ObstacleDistances all, some;
  compute_obstacle_distances(p, obs, all);
  compute_obstacle_distances(p, obs, some, exact_below);
  EXPECT_EQ(some.min_s, all.min_s);
  EXPECT_EQ(some.min_robot, all.min_robot);
  EXPECT_EQ(some.min_obstacle, all.min_obstacle);
  for (int k = 0; k < all.s.rows(); ++k)
    for (int i = 0; i < all.s.cols(); ++i) {
      if (all.s(k, i) < exact_below) {  // what the wall law and the collision count read: bit for bit
        ASSERT_EQ(some.s(k, i), all.s(k, i)) << "robot " << i << " obstacle " << k;
        ASSERT_EQ(some.n[k].col(i), all.n[k].col(i));
      } else if (some.s(k, i) != all.s(k, i)) {  // a bound: at or past the threshold, and not above s
        ASSERT_GE(some.s(k, i), exact_below);
        ASSERT_LE(some.s(k, i), all.s(k, i));
        ASSERT_TRUE(some.n[k].col(i).isZero());
      }
    }
}

TEST(ObstacleDistances, ExactBelowTheThresholdAndTheSameNearestRobot) {
  const std::vector<Obstacle> obs = mixed_obstacles();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(40, 90), y(150, 190);
  for (double exact_below : {0.1, 1.0, 4.0}) {
    Eigen::Matrix2Xd p(2, 400);
    for (int i = 0; i < p.cols(); ++i) p.col(i) << x(rng), y(rng);
    expect_same_reading(p, obs, exact_below);
  }
}

TEST(ObstacleDistances, AFarSwarmStillGetsItsExactNearestRobot) {
  // Every robot beyond the threshold: the minimum has to come from the second pass.
  const std::vector<Obstacle> obs = mixed_obstacles();
  Eigen::Matrix2Xd p(2, 60);
  for (int i = 0; i < p.cols(); ++i) p.col(i) << 10.0 + (i % 6), 150.5 + i;
  expect_same_reading(p, obs, 1.0);
}

TEST(ObstacleDistances, TiesGoToTheLowestRobot) {
  // Two robots mirrored about the diamond's axis y = 170, both far: the lower id is the nearest.
  const std::vector<Obstacle> obs = {mixed_obstacles()[0]};
  Eigen::Matrix2Xd p(2, 3);
  p << 40, 40, 30, 175, 165, 170;
  ObstacleDistances od;
  compute_obstacle_distances(p, obs, od, 1.0);
  ASSERT_EQ(od.s(0, 0), od.s(0, 1));  // the mirror image is exact in floating point here
  EXPECT_EQ(od.min_robot, 0);
  expect_same_reading(p, obs, 1.0);
}

TEST(ObstacleDistances, TheBoundNeverExceedsTheDistanceAsComputed) {
  // Just past a polygon's farthest vertex, along the line from the bounding circle's centre, the circle
  // bound and the exact distance agree but for rounding: the bound's margin must cover it.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int it = 0; it < 100000; ++it) {
    Obstacle o;
    o.type = ObstacleType::polygon;
    const Eigen::Vector2d c(60 + 40 * u(rng), 170 + 20 * u(rng));
    for (int k = 0; k < 3; ++k) {
      const double a = 2 * M_PI * (k + 0.3 * u(rng)) / 3, radius = 2 + u(rng);
      o.vertices.push_back(c + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    const ObstacleBounds b = obstacle_bounds(o);
    for (const auto& v : o.vertices) {
      const Eigen::Vector2d p = v + (1 + u(rng)) * (v - b.center).normalized();
      ASSERT_LE(distance_lower_bound(b, p), signed_distance(o, p).s) << "iteration " << it;
    }
  }
}

}  // namespace
}  // namespace polywall
