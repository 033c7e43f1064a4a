// The grid repulsion against the exact O(N^2) sum of docs/model.md (section 4.2), which lives here so the
// product can't share a bug with its reference.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <tuple>

#include "scenario/formation.h"
#include "sim/forces.h"
#include "sim/simulation.h"
#include "tests/common/test_scenario.h"

namespace polywall {
namespace {

// docs/model.md: the grid's result must match the exact all-pairs sum to within 1e-9 in positions.
constexpr double kPositionTol = 1e-9;
// One step's input: a sum of at most a few hundred terms of size <= 0.04, so rounding stays far below this.
constexpr double kInputTol = 1e-14;

Eigen::Matrix2Xd all_pairs_repulsion(const Eigen::Matrix2Xd& p, const ControlDef& c) {
  Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, p.cols());
  for (int i = 0; i < p.cols(); ++i)
    for (int j = 0; j < p.cols(); ++j) {
      if (i == j) continue;
      Eigen::Vector2d d = p.col(i) - p.col(j);
      if (d.squaredNorm() > c.sensor_range * c.sensor_range) continue;
      u.col(i) += c.alpha * (2 * c.k_c / (c.sigma_c * c.sigma_c)) * d *
                  std::exp(-d.squaredNorm() / (c.sigma_c * c.sigma_c));
    }
  return u;
}

Eigen::Matrix2Xd grid_repulsion(const Eigen::Matrix2Xd& p, const ControlDef& c) {
  Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, p.cols());
  PairStats stats;
  std::vector<char> collided(p.cols(), 0);
  PairList list;
  add_repulsion_input(p, c, 0.2, u, stats, collided, list);
  return u;
}

TEST(RepulsionGrid, MatchesAllPairsOnRandomSwarms) {
  std::mt19937_64 rng(12345);
  for (int n : {1, 2, 3, 7, 50, 300, 1200}) {
    for (double box : {1.0, 10.0, 200.0}) {
      std::uniform_real_distribution<double> pos(-box, box);
      Eigen::Matrix2Xd p(2, n);
      for (int i = 0; i < n; ++i) p.col(i) << pos(rng), pos(rng);
      ControlDef c;
      EXPECT_LT((grid_repulsion(p, c) - all_pairs_repulsion(p, c)).cwiseAbs().maxCoeff(), kInputTol)
          << n << " robots in a box of " << box;
    }
  }
}

TEST(RepulsionGrid, IncludesPairsExactlyAtTheSensorRange) {
  // A wide kernel (sigma_c = 2) and S = 1.5, so S is the cutoff and pairs at exactly S still count.
  ControlDef c;
  c.sigma_c = 2;
  c.sensor_range = 1.5;
  Eigen::Matrix2Xd p(2, 5);
  p << 0, 1.5, 3, 0, 1.5,  //
      0, 0, 0, 1.5, 1.5;   // neighbours at exactly 1.5 (representable), diagonals beyond S
  Eigen::Matrix2Xd exact = all_pairs_repulsion(p, c);
  EXPECT_GT(exact.col(0).norm(), 0);
  EXPECT_LT((grid_repulsion(p, c) - exact).cwiseAbs().maxCoeff(), kInputTol);
  // And a lattice of spacing S on random offsets.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> shift(-100, 100);
  Eigen::Matrix2Xd q(2, 64);
  const double ox = std::floor(shift(rng)), oy = std::floor(shift(rng));
  for (int i = 0; i < 64; ++i) q.col(i) << ox + 1.5 * (i % 8), oy + 1.5 * (i / 8);
  EXPECT_LT((grid_repulsion(q, c) - all_pairs_repulsion(q, c)).cwiseAbs().maxCoeff(), kInputTol);
}

TEST(RepulsionGrid, ListOutlivesACommonMotionAndStaysExact) {
  // A 16 x 16 lattice swept far across the plane with a small random jitter on top: the list may keep
  // its pairs across the sweep (robots moving together keep their distances), and every step's sum
  // must still be the all-pairs one. The skin is sigma_c = 0.5, so robots may drift 0.25 apart in all.
  ControlDef c;
  Eigen::Matrix2Xd p(2, 256);
  for (int i = 0; i < 256; ++i) p.col(i) << i % 16, i / 16;
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  PairList list;
  PairStats stats;
  std::vector<char> collided(p.cols(), 0);
  int builds = 0;
  Eigen::Matrix2Xd built;
  for (int step = 0; step < 120; ++step) {
    Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, p.cols());
    add_repulsion_input(p, c, 0.2, u, stats, collided, list);
    if (step == 0 || list.built_at != built) builds++, built = list.built_at;
    ASSERT_LT((u - all_pairs_repulsion(p, c)).cwiseAbs().maxCoeff(), kInputTol) << "step " << step;
    p.row(0).array() += 0.7;  // 84 units along x in all, far past the skin
    p.row(1).array() -= 0.3;
    for (int i = 0; i < p.cols(); ++i) p.col(i) += Eigen::Vector2d(jitter(rng), jitter(rng));
  }
  // The jitter is a random walk of up to 0.02 a step per axis: it takes a few dozen steps to spread robots
  // 0.25 apart, so the list is rebuilt a few times, not every step as the sweep alone would force.
  EXPECT_GE(builds, 2) << builds << " builds";
  EXPECT_LE(builds, 20) << builds << " builds";
}

TEST(RepulsionGrid, DenseOffsetsAndOtherPairsSumAsAllPairsInAnySplit) {
  // A 20 x 20 lattice in column id order (dense offsets), with its last four columns laid over the first
  // ones half a spacing off (pairs at offsets no quarter of the robots shares), against the all-pairs sum;
  // and the same pass split into three parts, bit for bit.
  ControlDef c;
  Eigen::Matrix2Xd p(2, 400);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int i = 0; i < 400; ++i) {
    const int col = i / 20, row = i % 20;
    p.col(i) << (col < 16 ? col : col - 16 + 0.5) + jitter(rng), row + 0.5 * (col >= 16) + jitter(rng);
  }
  Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, p.cols());
  PairStats stats;
  std::vector<char> collided(p.cols(), 0);
  PairList list;
  add_repulsion_input(p, c, 0.2, u, stats, collided, list);
  EXPECT_FALSE(list.offsets.empty());
  EXPECT_FALSE(list.extra.empty());
  EXPECT_LT((u - all_pairs_repulsion(p, c)).cwiseAbs().maxCoeff(), kInputTol);

  Eigen::Matrix2Xd split = Eigen::Matrix2Xd::Zero(2, p.cols());
  std::vector<char> split_collided(p.cols(), 0);
  PairList split_list;
  update_pair_list(p, c, 0.2, 3, split_list);
  PairStats merged;
  for (int q = 0; q < 3; ++q) {
    PairStats part;
    add_repulsion_input(c, 0.2, split, part, split_collided, split_list, q);
    if (q == 0)
      merged = part;
    else
      merge_pair_stats(merged, part);
  }
  EXPECT_EQ(split, u);  // bit for bit
  EXPECT_EQ(split_collided, collided);
  EXPECT_EQ(std::tie(merged.min_d2, merged.min_i, merged.min_j, merged.collisions),
            std::tie(stats.min_d2, stats.min_i, stats.min_j, stats.collisions));
  // The closest pair, found by brute force.
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < p.cols(); ++i)
    for (int j = i + 1; j < p.cols(); ++j) best = std::min(best, (p.col(i) - p.col(j)).squaredNorm());
  EXPECT_EQ(stats.min_d2, best);
}

TEST(RepulsionGrid, WholeRunMatchesAllPairsWithinTolerance) {
  // A 12 x 12 swarm through a diamond with the paper's gains, 400 steps: the product's Simulation against
  // the same step written here with the all-pairs sum.
  const Scenario sc = polywall::testing::test_scenario(R"({
    "swarm": {"rows": 12, "cols": 12, "bottom_y": 164.5}, "methods": {"potential": null},
    "obstacles": [{"name": "diamond", "type": "polygon",
                   "vertices": [[48.5, 170], [51, 168], [53.5, 170], [51, 172]]}]})");
  const int steps = 400;
  Simulation sim(sc, Method::polygon_wall, steps, 1);
  while (sim.step()) {
  }
  RunResult run = sim.finish();
  // The same run split across three threads (sim/step_pool.h), forced below the size simulate() splits at.
  Simulation split(sc, Method::polygon_wall, steps, 1, 3);
  ASSERT_EQ(split.threads(), 3);
  while (split.step()) {
  }
  EXPECT_EQ(split.finish().trajectory, run.trajectory);  // bit for bit

  const Lattice l = make_lattice(sc.swarm, sc.control);
  Eigen::Matrix2Xd p = start_positions(sc.swarm);
  ObstacleDistances od;
  for (int k = 0; k < steps; ++k) {
    Eigen::Matrix2Xd u = all_pairs_repulsion(p, sc.control);
    add_formation_input(p, l, 1.0, sc.control, u);
    add_goal_input(p, l, sc.control, u);
    compute_obstacle_distances(p, sc.obstacles, od);
    add_polygon_wall_input(od, *sc.polygon_wall, u);
    p += u;
  }
  EXPECT_GT((p - start_positions(sc.swarm)).cwiseAbs().maxCoeff(), 5.0);  // it did move past the obstacle
  EXPECT_LT((run.positions_at(steps) - p).cwiseAbs().maxCoeff(), kPositionTol);
}

}  // namespace
}  // namespace polywall
