// The safety filter (MODEL.md, "Extension: a safety filter"): after every other term of the step, each
// robot replaces its nominal input u_nom by the nearest input that keeps every pair and every wall at a
// margin, u = argmin |u - u_nom|^2 over its rows (sim/safety_solver.h). One function per piece of that
// section: the rows in its order (walls, speed, pairs), then the step. Each robot reads only positions and
// its own u_nom, so robots solve alone and any split across threads gives the same bits.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/forces.h"
#include "sim/run.h"
#include "sim/safety_solver.h"
#include "sim/scenario.h"
#include "sim/step_pool.h"

namespace polywall {

struct MpsCandidates;

// A robot j within pair_range of robot i: its index and p_i - p_j.
struct SafetyNeighbour {
  int j = 0;
  double dx = 0, dy = 0;
};

// 1. Walls. For each polygon robot i is not inside (s_io >= 0), in file order, each edge at a distance
// 0 < d_e < wall_range: a = (p_i - q_e) / d_e, b = -gamma max(d_e - wall_margin, 0), q_e the edge's
// nearest point; for each circle with 0 <= s < wall_range: a = (p_i - c) / |p_i - c|,
// b = -gamma max(s - wall_margin, 0). `od` must hold exact distances below wall_range.
void add_wall_rows(const Eigen::Vector2d& p, int i, const std::vector<Obstacle>& obstacles,
                   const ObstacleDistances& od, const SafetyDef& def, std::vector<HalfPlane>& rows);

// 2. Speed. a = -(cos(q pi/4), sin(q pi/4)), b = -max_step cos(pi/8), q = 0..7: the octagon inside
// |u| <= max_step.
void add_speed_rows(const SafetyDef& def, std::vector<HalfPlane>& rows);

// 3. Pairs, for the robots j within pair_range in ascending j: a = 2 (p_i - p_j),
// b = -(gamma/2) max(|p_i - p_j|^2 - pair_margin^2, 0). Each robot takes half of the pair's constraint.
void add_pair_rows(const std::vector<SafetyNeighbour>& near, const SafetyDef& def,
                   std::vector<HalfPlane>& rows);

// Robot i's neighbours closer than `range` (pair_range), ascending, from the Gaussian's pair list
// (sim/forces.h): its pairs within pair_range plus the skin, kept at each build for the filter.
void pair_list_neighbours(const PairList& list, int i, double range, std::vector<SafetyNeighbour>& near);

// Every pair closer than pair_range at p, each listed under both robots in increasing partner order (a
// symmetric compressed row table), taken from the MPS candidates built at p (sim/mps.h), whose reach is at
// least pair_range when the filter is on.
struct SafetyPairs {
  std::vector<int> row_start;  // robot i's neighbours are partner[row_start[i] .. row_start[i + 1]) (N + 1)
  std::vector<int> partner;    // the other robot (index = id - 1)
  std::vector<int> count;      // scratch (N)
};
void build_safety_pairs(const Eigen::Matrix2Xd& p, const MpsCandidates& candidates, double range,
                        SafetyPairs& out);
void table_neighbours(const Eigen::Matrix2Xd& p, const SafetyPairs& table, int i,
                      std::vector<SafetyNeighbour>& near);

// What the filter did over a run, for metrics.json's `safety` group.
struct SafetyTotals {
  long long changed_steps = 0;  // robot-steps with |u - u_nom| > 0
  double correction_sum = 0;    // of |u - u_nom| over those
  double correction_max = 0;
  long long zeroed_steps = 0;  // robot-steps where rounding left no point and u = 0 was used
};

// The filter's memory, reused every step. Arrays per robot, index = id - 1.
struct SafetyState {
  Eigen::Matrix2Xd u_nom;      // this step's nominal input, every other term summed (2 x N)
  Eigen::VectorXd correction;  // |u_i - u_nom_i| of this step (N)
  std::vector<char> zeroed;    // this step: rounding forced u_i = 0 (N)
  SafetyPairs table;           // the MPS law's pairs within pair_range
  SafetyTotals totals;
};

// Rows that u_nom holds by more than this (relative to the sizes of a . u and b) hold under any rounding
// of their arithmetic.
inline constexpr double kClearSlack = 1e-9;

// Whether u_nom holds every row of robot i by more than kClearSlack, and robot i has no wall row: then the
// solver would return u_nom unchanged, so the rows need not be built. Most robots, most steps.
bool nominal_holds_clearly(int i, const Eigen::Vector2d& u_nom, const std::vector<Obstacle>& obstacles,
                           const ObstacleDistances& od, const SafetyDef& def,
                           const std::vector<SafetyNeighbour>& near);

// Robot i's filtered input: its rows (walls, speed, pairs) and the exact solve; u = 0 when rounding leaves no
// point. Returns whether it did.
bool filter_robot(const Eigen::Vector2d& p, int i, const Eigen::Vector2d& u_nom,
                  const std::vector<Obstacle>& obstacles, const ObstacleDistances& od, const SafetyDef& def,
                  const std::vector<SafetyNeighbour>& near, std::vector<HalfPlane>& rows, Eigen::Vector2d& u);

// The filtered step for the robots of `range`: u holds the nominal inputs and receives the filtered ones;
// state.u_nom, .correction and .zeroed are written for them. `neighbours(i, near)` lists robot i's
// neighbours within pair_range.
template <class Neighbours>
void apply_safety_filter(const Eigen::Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                         const ObstacleDistances& od, const SafetyDef& def, Neighbours&& neighbours,
                         Eigen::Matrix2Xd& u, SafetyState& state, RobotRange range) {
  thread_local std::vector<SafetyNeighbour> near;
  thread_local std::vector<HalfPlane> rows;
  for (int i = range.lo; i < range.hi; ++i) {
    neighbours(i, near);
    const Eigen::Vector2d nominal = u.col(i);
    Eigen::Vector2d out;
    state.zeroed[i] = !filter_robot(p.col(i), i, nominal, obstacles, od, def, near, rows, out);
    state.u_nom.col(i) = nominal;
    u.col(i) = out;
    state.correction[i] = (out - nominal).norm();
  }
}

// metrics.json's `safety` group from the run's totals.
void write_safety_metrics(const SafetyTotals& totals, Metrics& metrics);

// Sizes the state for `robots` robots.
void init_safety_state(int robots, SafetyState& state);

// Adds the step's corrections to the totals, in robot order (the same sum for any thread count).
void count_safety_step(SafetyState& state);

}  // namespace polywall
