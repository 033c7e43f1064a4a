// Each input term of docs/model.md against values worked out by hand (or by a few lines of Python from the
// docs/model.md formula, given in the comments) on 2 to 5 robots.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scenario/formation.h"
#include "sim/forces.h"

namespace polywall {
namespace {

constexpr double kTol =
    1e-12;  // the terms are a few flops: only rounding separates them from the hand values

ControlDef paper_control() { return ControlDef{}; }  // the defaults are the paper's Table 1 gains

TEST(Formation, TwoRobotsStretchedPullTogether) {
  // One column of two rows, 1.5 apart where d* = 1: each edge is 0.5 too long.
  SwarmDef swarm{2, 1, 1.0, 0, 0, 0.1};
  ControlDef c = paper_control();
  Lattice l = make_lattice(swarm, c);
  Eigen::Matrix2Xd p(2, 2);
  p << 0, 0, 0, 1.5;
  Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, 2);
  add_formation_input(p, l, 1.0, c, u);
  // -eps a (p1 - p2 - d_L) = -0.2 exp(-0.5) (0, -0.5) = (0, 0.0606530659712633)
  EXPECT_NEAR(u(0, 0), 0, kTol);
  EXPECT_NEAR(u(1, 0), 0.06065306597126335, kTol);
  EXPECT_NEAR(u(1, 1), -0.06065306597126335, kTol);
}

TEST(Formation, BinaryWeightsAndSensorRange) {
  SwarmDef swarm{2, 1, 1.0, 0, 0, 0.1};
  ControlDef c = paper_control();
  c.weights = Weights::binary;
  Lattice l = make_lattice(swarm, c);
  Eigen::Matrix2Xd p(2, 2);
  p << 0, 0, 0, 1.5;
  Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, 2);
  add_formation_input(p, l, 1.0, c, u);
  EXPECT_NEAR(u(1, 0), 0.2 * 0.5, kTol);  // a_ij = 1
  c.sensor_range = 1.4;                   // now the neighbour is out of range: a_ij = 0
  u.setZero();
  add_formation_input(p, l, 1.0, c, u);
  EXPECT_EQ(u.norm(), 0.0);
}

TEST(Formation, PerfectLatticeHasNoInput) {
  SwarmDef swarm{3, 3, 1.0, 10, 5, 0.1};
  ControlDef c = paper_control();
  Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, 9);
  add_formation_input(start_positions(swarm), make_lattice(swarm, c), 1.0, c, u);
  EXPECT_LT(u.norm(), kTol);
}

TEST(Goal, PullsEachColumnTowardsItsOwnTarget) {
  // 2 columns x 1 row: column 1 at x = 40 aims at 500, column 2 at x = 39 aims at 499.
  SwarmDef swarm{1, 2, 1.0, 40, 0, 0.1};
  ControlDef c = paper_control();
  Lattice l = make_lattice(swarm, c);
  Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, 2);
  add_goal_input(start_positions(swarm), l, c, u);
  // -alpha 2 k_g (x - xg) = -0.005 * 0.02 * (40 - 500) = 0.046, and no y component.
  EXPECT_NEAR(u(0, 0), 0.046, kTol);
  EXPECT_NEAR(u(0, 1), 0.046, kTol);
  EXPECT_EQ(u(1, 0), 0.0);
}

TEST(Repulsion, PairTermAtUnitDistance) {
  // alpha 2 k_c / sigma_c^2 exp(-1 / 0.25) = 0.04 exp(-4) = 7.326255555493671e-4, pushing apart.
  Eigen::Vector2d f = repulsion_pair_term({1, 0}, paper_control());
  EXPECT_NEAR(f.x(), 0.0007326255555493671, kTol);
  EXPECT_EQ(f.y(), 0.0);
}

// One repulsion pass over `p`, from a fresh pair list.
struct Repulsed {
  Eigen::Matrix2Xd u;
  PairStats stats;
  std::vector<char> collided;
};
Repulsed repulse(const Eigen::Matrix2Xd& p, const ControlDef& c, double collision_distance) {
  Repulsed r{Eigen::Matrix2Xd::Zero(2, p.cols()), {}, std::vector<char>(p.cols(), 0)};
  PairList list;
  add_repulsion_input(p, c, collision_distance, r.u, r.stats, r.collided, list);
  return r;
}

TEST(Repulsion, ThreeRobotsInALineThroughTheGrid) {
  // Robots at x = 0, 1, 2: the middle one is pushed equally both ways, the ends outwards, and the
  // far pair adds 0.04 * 2 exp(-16).
  Eigen::Matrix2Xd p(2, 3);
  p << 0, 1, 2, 0, 0, 0;
  ControlDef c = paper_control();
  const auto [u, stats, collided] = repulse(p, c, 0.2);
  const double near = 0.0007326255555493671, far = 0.04 * 2 * std::exp(-16.0);
  EXPECT_NEAR(u(0, 0), -(near + far), kTol);
  EXPECT_NEAR(u(0, 1), 0, kTol);
  EXPECT_NEAR(u(0, 2), near + far, kTol);
  EXPECT_DOUBLE_EQ(stats.min_d2, 1.0);
  EXPECT_EQ(stats.collisions, 0);
}

TEST(Repulsion, CountsCollisionsBelowTwoRadii) {
  Eigen::Matrix2Xd p(2, 4);
  p << 0, 0.15, 5, 5.3, 0, 0, 0, 0;  // one pair at 0.15 < 0.2, one at 0.3
  ControlDef c = paper_control();
  const auto [u, stats, collided] = repulse(p, c, 0.2);
  EXPECT_EQ(stats.collisions, 1);
  EXPECT_NEAR(std::sqrt(stats.min_d2), 0.15, kTol);
  EXPECT_EQ(stats.min_i, 0);
  EXPECT_EQ(stats.min_j, 1);
  EXPECT_EQ(collided, (std::vector<char>{1, 1, 0, 0}));
}

TEST(Repulsion, ATieGoesToTheLowestPair) {
  // A 40 x 40 lattice of spacing 1 (exact in binary), ids as in docs/model.md: 3120 pairs share the smallest
  // distance, and the closest pair reported is the lowest, robots 1 and 2 (indices 0 and 1).
  const int n = 1600;
  Eigen::Matrix2Xd p(2, n);
  for (int i = 0; i < n; ++i) p.col(i) << -(i / 40), i % 40;
  ControlDef c = paper_control();
  const auto [u, stats, collided] = repulse(p, c, 0.2);
  EXPECT_EQ(stats.min_d2, 1.0);
  EXPECT_EQ(stats.min_i, 0);
  EXPECT_EQ(stats.min_j, 1);
}

TEST(Repulsion, RobotsManySigmaApartWithinTheirCollisionReachAddNothing) {
  // r = 1 and sigma_c = 0.05: a pair 1.5 apart is kept for the collision count (< 2r), and its term,
  // exp(-900) of the peak, is 0 to double precision; it must come out as (next to) nothing, not garbage.
  Eigen::Matrix2Xd p(2, 2);
  p << 0, 1.5, 0, 0;
  ControlDef c = paper_control();
  c.sigma_c = 0.05;
  const auto [u, stats, collided] = repulse(p, c, 2.0);
  EXPECT_TRUE(u.allFinite());
  EXPECT_LT(u.cwiseAbs().maxCoeff(), 1e-290);
  EXPECT_EQ(stats.collisions, 1);
}

TEST(PolygonWall, PushesAwayOutsideInsideAndAtAVertex) {
  const PolygonWallDef wall{0.4, 1.0};
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  auto term = [&](double x, double y) {
    return polygon_wall_term(polygon_signed_distance(square, {x, y}), wall);
  };
  // Outside an edge: s = 0.5, n = +x: 0.4 (1 - 0.5) = 0.2.
  EXPECT_NEAR(term(2.5, 1).x(), 0.2, kTol);
  EXPECT_NEAR(term(2.5, 1).y(), 0, kTol);
  // Inside: s = -0.2, n points from the robot to the nearest boundary point (+x): 0.4 * 1.2 = 0.48.
  EXPECT_NEAR(term(1.8, 1).x(), 0.48, kTol);
  // Vertex region: nearest point (2, 2), distance 0.5, n = (0.6, 0.8): 0.2 (0.6, 0.8).
  EXPECT_NEAR(term(2.3, 2.4).x(), 0.12, kTol);
  EXPECT_NEAR(term(2.3, 2.4).y(), 0.16, kTol);
  // At or beyond H: nothing.
  EXPECT_EQ(term(3.0, 1).norm(), 0.0);
  EXPECT_EQ(term(3.5, 1).norm(), 0.0);
}

TEST(PolygonWall, SumsOverObstacles) {
  // Robot between two circles, 0.5 from each: the pushes cancel.
  std::vector<Obstacle> obs(2);
  obs[0].type = obs[1].type = ObstacleType::circle;
  obs[0].center = {-1.5, 0};
  obs[1].center = {1.5, 0};
  obs[0].radius = obs[1].radius = 1;
  Eigen::Matrix2Xd p = Eigen::Matrix2Xd::Zero(2, 1);
  ObstacleDistances od;
  compute_obstacle_distances(p, obs, od);
  Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, 1);
  add_polygon_wall_input(od, {0.4, 1.0}, u);
  EXPECT_NEAR(u.norm(), 0, kTol);
  obs[1].center = {3, 0};  // only the left one is in reach now: 0.4 (1 - 0.5) to the right
  compute_obstacle_distances(p, obs, od);
  u.setZero();
  add_polygon_wall_input(od, {0.4, 1.0}, u);
  EXPECT_NEAR(u(0, 0), 0.2, kTol);
}

TEST(Potential, HeadOnAndBeside) {
  Obstacle o;
  o.center = {5, 0};
  o.size = 4;              // k_sigma R / r = 0.025 * 4 / 0.1 = 1
  const PotentialDef pot;  // k_o 800, sigma_o 2, k_sigma 0.025, k_theta 0.001, theta_s pi/2
  // Head on: theta_go = 0, delta = pi/2, a = 2 + pi/2, b = 2 - pi/2, w = exp(0.001 pi/2);
  // u_x = alpha V 2 dx / a^2 with V = 800 w exp(-(5/a)^2) = -0.44227600376760035 (pushed back).
  Eigen::Vector2d head_on = potential_term({0, 0}, o, pot, 0.005, 0.1);
  EXPECT_NEAR(head_on.x(), -0.44227600376760035, kTol);
  EXPECT_NEAR(head_on.y(), 0, kTol);
  // Straight below: theta_go = pi/2, delta = 0, a = b = 2, w = 1: u_y = 0.005 * 800 exp(-9/4) * (-6/4).
  Eigen::Vector2d below = potential_term({5, -3}, o, pot, 0.005, 0.1);
  EXPECT_NEAR(below.x(), 0, kTol);
  EXPECT_NEAR(below.y(), -0.632395347371186, kTol);
  // The angle is unsigned: straight above mirrors straight below.
  Eigen::Vector2d above = potential_term({5, 3}, o, pot, 0.005, 0.1);
  EXPECT_NEAR(above.y(), 0.632395347371186, kTol);
}

TEST(Potential, VanishesWhereBIsZero) {
  Obstacle o;
  o.center = {5, 0};
  o.size = 4;
  PotentialDef pot;
  pot.sigma_o = M_PI / 2;  // head on, sigma = pi/2 = sigma_o, so b = 0: the term's limit is 0
  EXPECT_EQ(potential_term({0, 0}, o, pot, 0.005, 0.1).norm(), 0.0);
}

// add_potential_input skips robot-obstacle pairs whose term its bound puts below ~1e-33. Against the
// plain sum of potential_term over a wide field, for the paper's gains and for gains of other signs and
// sizes, no skipped term may be anything but negligible.
TEST(Potential, SkippingFarRobotsLeavesTheSumAsItIs) {
  Obstacle o;
  o.center = {59.5, 170};
  o.size = 4.098076211353316;
  struct Gains {
    double sigma_o, k_sigma, k_theta;
  };
  // The paper's; b crossing 0; a negative k_sigma (a shrinks instead of b); a negative k_theta.
  for (const Gains g :
       {Gains{2, 0.025, 0.001}, Gains{1, 0.025, 0.001}, Gains{2, -0.025, 0.001}, Gains{2, 0.025, -2}}) {
    PotentialDef pot;
    pot.sigma_o = g.sigma_o;
    pot.k_sigma = g.k_sigma;
    pot.k_theta = g.k_theta;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> x(0, 120), y(120, 220);
    Eigen::Matrix2Xd p(2, 20000);
    for (int i = 0; i < p.cols(); ++i) p.col(i) << x(rng), y(rng);
    Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, p.cols());
    add_potential_input(p, {o}, pot, 0.005, 0.1, u);
    int felt = 0;
    for (int i = 0; i < p.cols(); ++i) {
      const Eigen::Vector2d want = potential_term(p.col(i), o, pot, 0.005, 0.1);
      ASSERT_LE((u.col(i) - want).norm(), 1e-30) << "robot at " << p.col(i).transpose();
      felt += want.norm() > 1e-12;
    }
    EXPECT_GT(felt, 100);  // the field does reach the obstacle's surroundings
  }
}

}  // namespace
}  // namespace polywall
