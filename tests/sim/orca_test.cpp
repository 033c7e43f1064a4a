// ORCA's hand-worked cases (docs/model.md, "Extension: ORCA, the field's standard baseline (a third
// method)"): two robots head-on pass point-symmetrically, or stop at twice the ORCA radius when exactly in
// line; a robot driven at a convex edge slides along it and one driven into a concave corner stops, and
// neither enters; a robot meeting a circle goes round it; the lines' order does not depend on the order the
// robots are processed in, nor on whether a pair's line is computed once for both robots; and a whole run,
// the fallback included, gives the same bytes on any number of threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numeric>

#include "scenario/geometry.h"
#include "sim/orca.h"
#include "sim/run.h"
#include "sim/simulation.h"

namespace polywall {
namespace {

// Rounding of a few hundred steps of sums of order 1.
constexpr double kSymmetryTol = 1e-12;
// How far inside its disc ORCA may let a robot's path reach: rounding of the lines, none of substance.
constexpr double kClearanceTol = 1e-9;

// RVO2's Circle: the straight crossing is 400 / 0.25 = 1600 steps; the jam in the centre may take as
// long again.
constexpr int kCircleStepLimit = 4000;
// The Circle's closest pair: LP3 may give up a pair's half-plane in the central jam (RVO2 itself comes to
// 2.38 of the combined 3.0), but never by half the combined radius.
constexpr double kCircleClosestFloor = 1.5;

// docs/model.md's defaults for the paper's units, a little slower: at 0.05 two robots in line meet the
// neighbour distance 2 with a relative speed of exactly 2 / tau, where w = 0 sends both to the right leg and
// they pass instead of stopping.
OrcaDef small_def() {
  OrcaDef d;
  d.max_speed = 0.03;
  return d;
}

// Robots stepped by ORCA alone, each preferring `v_pref` (constant, or towards its goal capped at max_speed).
struct Crowd {
  Eigen::Matrix2Xd p, v, goal;
  OrcaDef def = small_def();
  OrcaObstacles obstacles;
  NeighbourGrid grid;
  OrcaNeighbourList list;
  OrcaScratch scratch;
  OrcaCounts counts;

  Eigen::Vector2d preferred(int i) const {
    const Eigen::Vector2d to = goal.col(i) - p.col(i);
    return to.norm() > def.max_speed ? Eigen::Vector2d(to * (def.max_speed / to.norm())) : to;
  }
  void step() {
    update_orca_list(p, def, 0.0, list, grid);
    Eigen::Matrix2Xd next(2, p.cols());
    for (int i = 0; i < p.cols(); ++i)
      next.col(i) = orca_velocity(i, p, v, preferred(i), obstacles, def, list, scratch, counts);
    v = next;
    p += v;
  }
};

Crowd two_robots(double offset) {
  Crowd c;
  c.p.resize(2, 2);
  c.p << 0, 10, offset, -offset;
  c.goal.resize(2, 2);
  c.goal << 20, -10, offset, -offset;
  c.v.setZero(2, 2);
  return c;
}

TEST(Orca, HeadOnSlightlyOffsetPassPointSymmetrically) {
  Crowd c = two_robots(0.01);
  const Eigen::Vector2d centre(5, 0);
  double closest = 1e9;
  for (int k = 0; k < 600; ++k) {
    c.step();
    closest = std::min(closest, (c.p.col(0) - c.p.col(1)).norm());
    // Robot 2's state is robot 1's turned half round the centre.
    EXPECT_LT((c.p.col(0) - centre + (c.p.col(1) - centre)).norm(), kSymmetryTol) << k;
    EXPECT_LT((c.v.col(0) + c.v.col(1)).norm(), kSymmetryTol) << k;
  }
  EXPECT_GT(c.p(0, 0), 15.0);  // passed each other and on towards the goals
  EXPECT_LT(c.p(0, 1), -5.0);
  EXPECT_GE(closest, 2 * c.def.radius - kClearanceTol);
  EXPECT_EQ(c.counts.lp3_steps, 0);
}

TEST(Orca, ExactlyInLineTheyStopAtTwiceTheRadius) {
  Crowd c = two_robots(0.0);
  for (int k = 0; k < 2000; ++k) c.step();
  const double gap = (c.p.col(0) - c.p.col(1)).norm();
  EXPECT_GE(gap, 2 * c.def.radius - kClearanceTol);
  EXPECT_LT(gap, 2 * c.def.radius + 1e-3);  // the deadlock of exact symmetry docs/model.md names
  EXPECT_LT(c.v.col(0).norm(), 1e-6);
  EXPECT_EQ(c.p(1, 0), 0.0);  // nothing breaks the symmetry
}

Crowd one_robot(Eigen::Vector2d start, Eigen::Vector2d goal, std::vector<Obstacle> obstacles) {
  Crowd c;
  c.p = start;
  c.goal = goal;
  c.v.setZero(2, 1);
  c.obstacles = prepare_orca_obstacles(obstacles);
  return c;
}

Obstacle polygon(std::vector<Eigen::Vector2d> v) {
  Obstacle o;
  o.vertices = std::move(v);
  return o;
}

// The robot's smallest clearance to the polygon's boundary over `steps` steps (negative inside).
double closest_over(Crowd& c, const Obstacle& ob, int steps) {
  double closest = 1e9;
  for (int k = 0; k < steps; ++k) {
    c.step();
    closest = std::min(closest, polygon_signed_distance(ob.vertices, c.p.col(0)).s);
  }
  return closest;
}

TEST(Orca, DrivenAtAConvexEdgeItSlidesAndNeverEnters) {
  // A square, clockwise in the file (it is reversed), the robot driven at its left edge at 45 degrees.
  const Obstacle square = polygon({{10, 0}, {10, 4}, {14, 4}, {14, 0}});
  Crowd c = one_robot({8, 0.5}, {20, 6.5}, {square});
  const double closest = closest_over(c, square, 1500);
  EXPECT_GE(closest, c.def.radius - kClearanceTol);
  EXPECT_LT(closest, c.def.radius + 0.05);  // it reached the edge...
  EXPECT_GT(c.p(0, 0), 14.0);               // ...and slid up and over it
  // Head-on, perpendicular to the edge: it stops at the edge.
  Crowd d = one_robot({8, 2}, {20, 2}, {square});
  const double head_on = closest_over(d, square, 1500);
  EXPECT_GE(head_on, d.def.radius - kClearanceTol);
  EXPECT_LT(d.p(0, 0), 10.0);
  EXPECT_LT(d.v.col(0).norm(), 1e-6);
}

TEST(Orca, DrivenIntoAConcaveCornerItStopsAndNeverEnters) {
  // An L whose inner corner (12, 2) faces the robot coming up its diagonal.
  const Obstacle ell = polygon({{12, 0}, {16, 0}, {16, 6}, {10, 6}, {10, 2}, {12, 2}});
  // The robot starts below-left and is pulled towards a goal behind the corner, up and to the right.
  Crowd c = one_robot({8, -2}, {16, 4}, {ell});
  const double closest = closest_over(c, ell, 2000);
  EXPECT_GE(closest, c.def.radius - kClearanceTol);
  EXPECT_LT((c.p.col(0) - Eigen::Vector2d(12, 2)).norm(), 0.5);  // it went into the corner
  EXPECT_LT(c.v.col(0).norm(), 1e-6);                            // and stopped there
}

TEST(Orca, ARobotMeetingACircleGoesRoundIt) {
  Obstacle circle;
  circle.type = ObstacleType::circle;
  circle.center = {10, 0.05};
  circle.radius = 1.0;
  Crowd c = one_robot({0, 0}, {20, 0}, {circle});
  double closest = 1e9;
  for (int k = 0; k < 1000; ++k) {
    c.step();
    closest = std::min(closest, (c.p.col(0) - circle.center).norm() - circle.radius);
  }
  EXPECT_GE(closest, c.def.radius - kClearanceTol);
  EXPECT_LT(closest, c.def.radius + 0.05);
  EXPECT_GT(c.p(0, 0), 19.0);
}

TEST(Orca, RvoCircleEveryAgentReachesItsAntipode) {
  // RVO2's own example Circle (examples/Circle.cc) in this model's units, one step = its 0.25 s: 250
  // agents on a circle of radius 200, each heading for the antipode at its preferred 1 per second (0.25 a
  // step), radius 1.5, neighbour distance 15, 10 neighbours, horizons of 10 s (40 steps), top speed 2 per
  // second (0.5 a step). RVO2's end: every agent within its radius of its goal.
  Crowd c;
  const int n = 250;
  c.def.neighbor_dist = 15;
  c.def.max_neighbors = 10;
  c.def.time_horizon = 40;
  c.def.time_horizon_obst = 40;
  c.def.radius = 1.5;
  c.def.max_speed = 0.5;
  c.p.resize(2, n);
  for (int i = 0; i < n; ++i) {
    const double a = i * 2 * M_PI * 0.004;
    c.p.col(i) << 200 * std::cos(a), 200 * std::sin(a);
  }
  c.goal = -c.p;
  c.v.setZero(2, n);
  // RVO2's preferred velocity: the unit vector to the goal a second, the goal vector itself within 1.
  const auto preferred = [&](int i) {
    const Eigen::Vector2d to = c.goal.col(i) - c.p.col(i);
    return Eigen::Vector2d(0.25 * (to.squaredNorm() > 1 ? Eigen::Vector2d(to / to.norm()) : to));
  };
  double closest = std::numeric_limits<double>::infinity();
  int steps = 0;
  const auto arrived = [&] {
    for (int i = 0; i < n; ++i)
      if ((c.p.col(i) - c.goal.col(i)).squaredNorm() > c.def.radius * c.def.radius) return false;
    return true;
  };
  for (; steps < kCircleStepLimit && !arrived(); ++steps) {
    update_orca_list(c.p, c.def, 0.0, c.list, c.grid);
    Eigen::Matrix2Xd next(2, n);
    for (int i = 0; i < n; ++i)
      next.col(i) = orca_velocity(i, c.p, c.v, preferred(i), c.obstacles, c.def, c.list, c.scratch, c.counts);
    c.v = next;
    c.p += c.v;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) closest = std::min(closest, (c.p.col(i) - c.p.col(j)).norm());
  }
  EXPECT_LT(steps, kCircleStepLimit);  // every agent arrived
  std::printf("RVO2 Circle: %d steps, closest pair %.4f against %.1f, LP3 robot-steps %lld\n", steps, closest,
              2 * c.def.radius, c.counts.lp3_steps);
  EXPECT_GT(closest, kCircleClosestFloor);
}

TEST(Orca, TheProcessingOrderChangesNoBit) {
  // A packed crowd among both kinds of obstacles, where LP3 runs: each robot's answer, computed in
  // increasing, decreasing and a shuffled order, is the same bits.
  Crowd c;
  const int n = 64;
  c.p.resize(2, n);
  c.goal.resize(2, n);
  for (int i = 0; i < n; ++i) {
    c.p.col(i) << (i % 8) * 0.25, (i / 8) * 0.25;
    c.goal.col(i) << 20, (i / 8) * 0.25;
  }
  c.v.setZero(2, n);
  Obstacle circle;
  circle.type = ObstacleType::circle;
  circle.center = {4, 1};
  circle.radius = 0.6;
  c.obstacles = prepare_orca_obstacles({polygon({{3, -1}, {6, -1}, {6, 0.5}, {4.5, 0}, {3, 0.5}}), circle});
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  long long lp3 = 0;
  for (int k = 0; k < 200; ++k) {
    update_orca_list(c.p, c.def, 0.0, c.list, c.grid);
    Eigen::Matrix2Xd first(2, n);
    for (int pass = 0; pass < 3; ++pass) {
      if (pass == 1) std::reverse(order.begin(), order.end());
      if (pass == 2) std::rotate(order.begin(), order.begin() + 17, order.end());
      Eigen::Matrix2Xd next(2, n);
      OrcaCounts counts;
      for (int i : order)
        next.col(i) =
            orca_velocity(i, c.p, c.v, c.preferred(i), c.obstacles, c.def, c.list, c.scratch, counts);
      if (pass == 0) {
        first = next;
        lp3 += counts.lp3_steps;
      } else {
        ASSERT_EQ(std::memcmp(first.data(), next.data(), sizeof(double) * 2 * n), 0) << k;
      }
    }
    // The step's way: each pair's line computed once, by its lower robot, in two parts, and read by
    // both. The same values (== treats the two zeros alike: a reflected exact zero may change sign,
    // which no position shows).
    OrcaPairTable table;
    table.d2.resize(c.list.other.size());
    table.u.resize(c.list.other.size());
    table.d.resize(c.list.other.size());
    PairStats stats;
    stats.min_d2 = std::numeric_limits<double>::infinity();
    prepare_orca_pairs(c.p, c.v, c.def, c.list, table, {n / 2, n}, 0.2, stats);
    prepare_orca_pairs(c.p, c.v, c.def, c.list, table, {0, n / 2}, 0.2, stats);
    std::vector<char> collided(n, 0);
    OrcaCounts counts;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d x = orca_velocity_from_pairs(i, c.p, c.v, c.preferred(i), c.obstacles, c.def,
                                                         c.list, table, c.scratch, counts, 0.2, collided);
      ASSERT_TRUE(x.x() == first(0, i) && x.y() == first(1, i)) << k << " " << i;
    }
    c.v = first;
    c.p += c.v;
  }
  EXPECT_GT(lp3, 0);  // the fallback was part of what was checked
}

TEST(Orca, ARunGivesTheSameBytesOnAnyNumberOfThreads) {
  // The reference test's notched block and circle (tests/sim/orca_concave.json), where LP3 runs.
  const Scenario sc = load_scenario(POLYWALL_SOURCE_DIR "/tests/sim/orca_concave.json");
  std::vector<Eigen::Matrix2Xd> finals;
  std::vector<Metrics> metrics;
  for (int threads : {1, 2, 3}) {
    Simulation sim(sc, Method::orca, sc.steps, sc.steps, threads);
    while (sim.step()) {
    }
    RunResult out = sim.finish();
    finals.push_back(out.trajectory.frame(out.trajectory.frames() - 1));
    metrics.push_back(out.metrics);
  }
  for (size_t t = 1; t < finals.size(); ++t) {
    EXPECT_EQ(std::memcmp(finals[0].data(), finals[t].data(), sizeof(double) * finals[0].size()), 0);
    EXPECT_EQ(metrics[0].orca_fallback_steps, metrics[t].orca_fallback_steps);
    EXPECT_EQ(metrics[0].orca_max_penetration, metrics[t].orca_max_penetration);
  }
  EXPECT_GT(metrics[0].orca_fallback_steps, 0);
}

}  // namespace
}  // namespace polywall
