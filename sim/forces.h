// The input terms of one step (docs/model.md, "One step"), one function per equation. Each add_* function
// adds its term for every robot to `u` (2 x N); the *_term functions give one robot's (or pair's) term.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "scenario/formation.h"
#include "scenario/geometry.h"
#include "scenario/scenario.h"
#include "sim/fast_exp.h"
#include "sim/neighbour_grid.h"
#include "sim/step_pool.h"

namespace polywall {

// Beyond 6 sigma_c a repulsion term is below exp(-36) ~ 2e-16 of its peak, under one ulp of a position:
// skipping it keeps the grid sum equal to the exact all-pairs sum (docs/model.md allows ~7 sigma_c).
inline constexpr double kRepulsionCutoffSigmas = 6.0;

// a_ij of eq. 24: exp(-| dist - d* |) (exponential) or 1 (binary) within S (`range`), else 0. Inline, so
// that the formation pass's vector loop can use it. exp_nonpositive is within 2 ulp of std::exp; the clamp
// keeps it in its domain, where the weight is below 1e-304 either way.
inline double formation_weight(double dist, double spacing, double range, bool binary) {
  const double e = exp_nonpositive(std::max(-700.0, -std::abs(dist - spacing)));  // finite
  return (binary ? 1.0 : e) * static_cast<double>(dist <= range);  // no branch: a vector loop calls it
}

// Eq. 24, consensus formation: u_f = -eps sum_j a_ij (p_i - p_j - d_j) over the grid neighbours.
void add_formation_input(const Eigen::Matrix2Xd& p, const Lattice& lattice, double spacing,
                         const ControlDef& control, Eigen::Matrix2Xd& u);
// The same for the robots of `range` only: the same bits as the whole pass gives them.
void add_formation_input(const Eigen::Matrix2Xd& p, const Lattice& lattice, double spacing,
                         const ControlDef& control, Eigen::Matrix2Xd& u, RobotRange range);

// Section 3.2, goal potential: u_g = (-alpha 2 k_g (x_i - xg_i), 0).
// Its x part for one robot at x with target xg: the signed pull, towards the target either way.
inline double goal_pull(const ControlDef& control, double x, double xg) {
  return -control.alpha * 2 * control.k_g * (x - xg);
}
void add_goal_input(const Eigen::Matrix2Xd& p, const Lattice& lattice, const ControlDef& control,
                    Eigen::Matrix2Xd& u);
void add_goal_input(const Eigen::Matrix2Xd& p, const Lattice& lattice, const ControlDef& control,
                    Eigen::Matrix2Xd& u, RobotRange range);

// Section 4.2, robot-robot repulsion of robot i from j, d = p_i - p_j, within S:
// alpha (2 k_c / sigma_c^2) d exp(-|d|^2 / sigma_c^2).
Eigen::Vector2d repulsion_pair_term(const Eigen::Vector2d& d, const ControlDef& control);
// Distance past which pairs are skipped: min(S, kRepulsionCutoffSigmas sigma_c).
double repulsion_cutoff(const ControlDef& control);

// What the repulsion pass saw of the pairs closer than its search radius, for the metrics.
struct PairStats {
  double min_d2 = 0;           // smallest squared distance seen (inf when no pair was near)
  int min_i = -1, min_j = -1;  // its robots (index = id - 1), min_i < min_j; the lowest pair on a tie
  long long collisions = 0;    // pairs closer than the collision distance
};

// The metrics' rule for pair (i, j), i < j, at squared distance d2, seen once from its lower robot: a
// collision below col2, and the closest pair, the lowest (i, j) on a tie whatever order pairs come in.
// Returns whether it became the closest pair.
inline bool count_pair(int i, int j, double d2, double col2, PairStats& st) {
  if (d2 < col2) st.collisions++;
  if (!(d2 < st.min_d2 || (d2 == st.min_d2 && std::pair(i, j) < std::pair(st.min_i, st.min_j)))) return false;
  st.min_d2 = d2, st.min_i = i, st.min_j = j;
  return true;
}

// One part's scratch for a block of robots (sim/repulsion.cpp): each robot's repulsion sum so far and the
// smallest squared distance of its dense pairs, to higher and to lower robots; one offset's pair terms and
// squared distances; the block's extra pairs within the cutoff (p_a - p_b and the kernel value) and where
// each robot's end. Sized to one block, so it stays in L1 and is reused block after block.
struct PairScratch {
  std::vector<double> fx, fy, up, down, tx, ty, d2, ex, ey, k;
  std::vector<int> kept_end;
};

// The pairs within the cutoff plus a skin, kept until the robots have moved apart by half the skin (a
// Verlet list): every pair within the cutoff now was within the list's radius at its build, so the sum is
// the same, and most steps skip the cell grid and its candidate pairs.
// Robots that start as a lattice keep their neighbours at a few fixed id offsets (i + 1 is the next row,
// i + rows the next column: sim/formation.h). An offset under which at least a quarter of the robots have
// a listed pair is "dense": the pass measures the pair (i, i + o) of every robot i, at any distance, in
// vector loops over consecutive robots with no index lists at all. Every other listed pair is an "extra",
// listed under both of its robots. So each robot sums its own terms only, and the split of the robots
// into parts changes no bit.
struct PairList {
  NeighbourGrid grid;
  Eigen::Matrix2Xd built_at;     // positions at the last build (2 x N)
  double radius = -1;            // the list's reach at the last build
  std::vector<int> offsets;      // the dense offsets o > 0, ascending
  std::vector<int> extra_start;  // robot a's extras are extra[extra_start[a] .. extra_start[a + 1]) (N + 1)
  std::vector<int> extra;        // the other robot (index = id - 1), ascending within a robot
  std::vector<int> found;        // scratch for a build: (a, b), a < b, of each pair found
  std::vector<double> xs, ys;    // this step's positions, padded at both ends by the largest offset
  int pad = 0;                   // that offset: robot i's x is xs[pad + i]
  std::vector<PairScratch> scratch;  // per part
  // With the safety filter on, the pairs within its pair_range plus the skin at the last build, under both
  // robots in increasing partner order: valid exactly as long as the list is, so every pair within
  // pair_range now is among them, and a robot's filter looks at a few partners, not the whole list's.
  double near_radius = 0;       // pair_range + skin, or 0 without the filter
  std::vector<int> near_start;  // robot a's are near[near_start[a] .. near_start[a + 1]) (N + 1)
  std::vector<int> near;        // the other robot (index = id - 1)
  // The split of the robots into parts (sim/step_pool.h), balanced by work: part q owns the robots
  // part_start[q] .. part_start[q + 1] - 1 (parts + 1).
  std::vector<int> part_start;
};

// The skin, in sigma_c: a rebuild every 20 steps or so on the paper's diamond. A wider skin rebuilds less
// often but makes more offsets dense, and every dense offset costs a vector loop over the whole swarm.
inline constexpr double kPairListSkinSigmas = 1.0;

// How far the safety filter looks for pairs: pair_range with the filter on, else 0. The step's pair search
// (the Gaussian's pair list, the MPS candidates) reaches at least this far.
inline double safety_pair_reach(const SafetyDef& safety) {
  return safety.filter == SafetyFilter::barrier ? safety.pair_range : 0.0;
}

// Section 4.2 over all pairs within S (and the cutoff), through `list`, which it rebuilds when needed.
// `collided` (N) is set for robots in a collision.
void add_repulsion_input(const Eigen::Matrix2Xd& p, const ControlDef& control, double collision_distance,
                         Eigen::Matrix2Xd& u, PairStats& stats, std::vector<char>& collided, PairList& list);

// The split pass: update_pair_list once (its staleness test split across `pool`, the rebuild on one thread),
// then add_repulsion_input for each part at once.
// Each part writes only its robots' inputs and flags and its own scratch, and `stats` holds the pairs whose
// lower robot is in the part; merged in part order (merge_pair_stats) they are what the whole pass gives,
// and so are the inputs, bit for bit.
void update_pair_list(const Eigen::Matrix2Xd& p, const ControlDef& control, double collision_distance,
                      int parts, PairList& list, StepPool* pool = nullptr);
// The part's pass reads the positions update_pair_list copied into the list.
void add_repulsion_input(const ControlDef& control, double collision_distance, Eigen::Matrix2Xd& u,
                         PairStats& stats, std::vector<char>& collided, PairList& list, int part);
// Folds a later part's stats into `into` (the lowest pair wins a tie).
void merge_pair_stats(PairStats& into, const PairStats& part);

// Signed distance of every robot to every obstacle, once a step, for the wall law and the metrics.
// Only distances below `exact_below` must be exact (the wall's reach H, the collision radius r): where a
// robot is at least that far from a polygon's bounding shapes, s holds that bound instead, which is a
// lower bound of s and no less than `exact_below`, and n is zero. The step's nearest robot is exact.
struct ObstacleDistances {
  Eigen::MatrixXd s;                // s_i of robot i to obstacle k, or its bound (M x N)
  std::vector<Eigen::Matrix2Xd> n;  // unit normal n_i, one (2 x N) array per obstacle; zero with a bound
  double min_s = 0;                 // the step's smallest s (inf without obstacles), exact
  int min_robot = -1, min_obstacle = -1;  // its robot (index = id - 1) and obstacle, the lowest on a tie
};
void compute_obstacle_distances(const Eigen::Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                                ObstacleDistances& out,
                                double exact_below = std::numeric_limits<double>::infinity());

// The same split across threads: prepare (one thread), measure each part's range at once, then
// settle_obstacle_minimum (one thread, with the pool for its last pass) finds the exact minimum.
struct ObstacleNearest {
  double s = std::numeric_limits<double>::infinity();
  int robot = -1, obstacle = -1;
};
struct ObstacleParts {
  std::vector<ObstacleBounds> bounds;                       // per obstacle
  std::vector<ObstacleNearest> nearest_exact, least_bound;  // per part
};
void prepare_obstacle_distances(int robots, const std::vector<Obstacle>& obstacles, int parts,
                                ObstacleDistances& od, ObstacleParts& parts_out);
void measure_obstacle_distances(const Eigen::Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                                ObstacleDistances& od, double exact_below, RobotRange range,
                                ObstacleParts& parts, int part);
void settle_obstacle_minimum(const Eigen::Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                             ObstacleDistances& od, double exact_below, ObstacleParts& parts, StepPool* pool);

// Eq. 26 with the sign of eq. 18-19 (docs/model.md): k_w (H - s) n when s < H, else 0.
Eigen::Vector2d polygon_wall_term(const SignedDistance& sd, const PolygonWallDef& wall);
void add_polygon_wall_input(const ObstacleDistances& od, const PolygonWallDef& wall, Eigen::Matrix2Xd& u);
void add_polygon_wall_input(const ObstacleDistances& od, const PolygonWallDef& wall, Eigen::Matrix2Xd& u,
                            RobotRange range);

// Eq. 25, the time-varying potential of one obstacle: alpha V (2 (x - p_ox) / a^2, 2 (y - p_oy) / b^2),
// with sigma and w held fixed in the gradient (docs/model.md).
Eigen::Vector2d potential_term(const Eigen::Vector2d& p, const Obstacle& obstacle, const PotentialDef& pot,
                               double alpha, double robot_radius);
void add_potential_input(const Eigen::Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                         const PotentialDef& pot, double alpha, double robot_radius, Eigen::Matrix2Xd& u);
void add_potential_input(const Eigen::Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                         const PotentialDef& pot, double alpha, double robot_radius, Eigen::Matrix2Xd& u,
                         RobotRange range);

}  // namespace polywall
