// The safety filter (docs/model.md, "Extension: a safety filter"): after every other term of the step, each
// robot replaces its nominal input u_nom by the nearest input that keeps every pair and every wall at a
// margin, u = argmin |u - u_nom|^2 over its rows (sim/safety_solver.h). One function per piece of that
// section: the rows in its order (walls, speed, pairs), then the step. Each robot reads only positions, its
// own u_nom and what it kept from its own step before, so robots solve alone and any split across threads
// gives the same bits.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <vector>

#include "scenario/scenario.h"
#include "sim/forces.h"
#include "sim/run.h"
#include "sim/safety_solver.h"
#include "sim/step_pool.h"

namespace polywall {

struct MpsCandidates;

// A robot's rows, written into buffers reused robot after robot: their sizes are room, never shrunk (vectors
// that only grow, so a robot costs no clearing), and each writer returns how many rows it wrote. Each row's
// key names what it is for, so that the next step finds it again: a pair's partner j (>= 0), a wall edge
// -1 - e (e counting every obstacle's edges in file order, a circle as one), a speed row kSpeedKey + q.
struct RowBuffer {
  std::vector<HalfPlane> rows;
  std::vector<int> keys;
  // Room for `count` rows from `at` on.
  void make_room(int at, int count) {
    if (rows.size() < static_cast<size_t>(at + count)) grow(at + count);
  }
  void grow(int size);
};
inline constexpr int kSpeedKey = std::numeric_limits<int>::min();

// 1. Walls. For each polygon robot i is not inside (s_io >= 0), in file order, each edge at a distance
// 0 < d_e < wall_range: a = (p_i - q_e) / d_e, b = -gamma max(d_e - wall_margin, 0), q_e the edge's
// nearest point; for each circle with 0 <= s < wall_range: a = (p_i - c) / |p_i - c|,
// b = -gamma max(s - wall_margin, 0). `od` must hold exact distances below wall_range. Written from row 0.
int wall_rows(const Eigen::Vector2d& p, int i, const std::vector<Obstacle>& obstacles,
              const ObstacleDistances& od, const SafetyDef& def, RowBuffer& buffer);

// 2. Speed. a = -(cos(q pi/4), sin(q pi/4)), b = -max_step cos(pi/8), q = 0..7: the octagon inside
// |u| <= max_step.
inline constexpr int kSpeedRows = 8;
void speed_rows(const SafetyDef& def, RowBuffer& buffer, int at);
// The radius of the octagon's inscribed circle, max_step cos(pi/8): every point within it holds the rows.
double speed_radius(const SafetyDef& def);

// 3. Pairs, for a robot j within pair_range, p_i - p_j = (dx, dy): a = 2 (p_i - p_j),
// b = -(gamma/2) max(|p_i - p_j|^2 - pair_margin^2, 0). Each robot takes half of the pair's constraint.
inline HalfPlane pair_row(double dx, double dy, const SafetyDef& def) {
  const double d2 = dx * dx + dy * dy;
  return {2 * dx, 2 * dy, -(def.gamma / 2) * std::max(d2 - def.pair_margin * def.pair_margin, 0.0)};
}

// Robot i's pair rows for the robots j within pair_range, ascending, from the Gaussian's pair list
// (sim/forces.h): its pairs within pair_range plus the skin, kept at each build for the filter. Written
// from row `at`. `rows_before`, how many it had the step before, says how to look (sim/safety.cpp).
int pair_list_rows(const PairList& list, int i, const SafetyDef& def, RowBuffer& buffer, int at,
                   int rows_before);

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
int table_rows(const Eigen::Matrix2Xd& p, const SafetyPairs& table, int i, const SafetyDef& def,
               RowBuffer& buffer, int at);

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
  // What each robot's filter keeps for the step after: the keys of the rows its last answer lay on, where
  // its solve starts (on_keys[i * kWorkingRows ..], N x kWorkingRows; on_count[i] of them, N), and how many
  // pair rows it had (N).
  std::vector<int> on_keys;
  std::vector<unsigned char> on_count;
  std::vector<int> pair_rows;
  SafetyTotals totals;
};

// Rows that u_nom holds by more than this (relative to the sizes of a . u and b) hold under any rounding
// of their arithmetic.
inline constexpr double kClearSlack = 1e-9;

// Whether u_nom holds every one of robot i's rows by more than kClearSlack, when it has no wall row and its
// pair rows are `pairs`: then the solver would return u_nom unchanged, so the other rows need not be
// written. Most robots, most steps.
bool nominal_holds_clearly(const Eigen::Vector2d& u_nom, const SafetyDef& def, const HalfPlane* pairs,
                           int count);

// The rows with these keys, as a working set (sim/safety_solver.h): keys in row order become rows in
// order. Keys no longer among the rows are left out. `walls_and_speed` rows come first, then the pairs in
// increasing partner order.
WorkingSet rows_with_keys(const RowBuffer& buffer, int walls_and_speed, int count, const int* keys, int size);

// Robot i's filtered input: its rows in docs/model.md's order (walls, speed, pairs, which `add_pairs(i,
// buffer, at, rows_before)` writes from row `at` and counts) and the exact solve, started from the rows its
// answer lay on the step before; state's memory of robot i is updated. u = 0 when rounding leaves no point.
// Returns whether it found one.
template <class PairRows>
bool filter_robot(const Eigen::Vector2d& p, int i, const Eigen::Vector2d& u_nom,
                  const std::vector<Obstacle>& obstacles, const ObstacleDistances& od, const SafetyDef& def,
                  PairRows&& add_pairs, RowBuffer& buffer, SafetyState& state, Eigen::Vector2d& u) {
  int* const on_keys = state.on_keys.data() + static_cast<size_t>(i) * kWorkingRows;
  unsigned char& on_count = state.on_count[i];
  const int walls = wall_rows(p, i, obstacles, od, def, buffer);
  buffer.make_room(walls, kSpeedRows);  // the speed rows' place, before the pairs
  const int pairs = add_pairs(i, buffer, walls + kSpeedRows, state.pair_rows[i]);
  state.pair_rows[i] = pairs;
  if (walls == 0 && nominal_holds_clearly(u_nom, def, buffer.rows.data() + walls + kSpeedRows, pairs)) {
    u = u_nom;  // the solver would keep it too: it moves the point only for a row it breaks
    on_count = 0;
    return true;
  }
  speed_rows(def, buffer, walls);
  const int count = walls + kSpeedRows + pairs;
  WorkingSet set = rows_with_keys(buffer, walls + kSpeedRows, count, on_keys, on_count);
  const bool found = solve_two_variable(buffer.rows.data(), count, u_nom.x(), u_nom.y(), u.x(), u.y(), set);
  on_count = static_cast<unsigned char>(set.size);
  for (int w = 0; w < set.size; ++w) on_keys[w] = buffer.keys[set.rows[w]];
  if (!found) u.setZero();  // every row holds u = 0 (each b <= 0)
  return found;
}

// The filtered step for the robots of `range`: u holds the nominal inputs and receives the filtered ones;
// state.u_nom, .correction and .zeroed are written for them. `add_pairs` as for filter_robot.
template <class PairRows>
void apply_safety_filter(const Eigen::Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                         const ObstacleDistances& od, const SafetyDef& def, PairRows&& add_pairs,
                         Eigen::Matrix2Xd& u, SafetyState& state, RobotRange range) {
  thread_local RowBuffer rows;
  RowBuffer& buffer = rows;  // one look-up of this thread's buffer, not one per robot
  for (int i = range.lo; i < range.hi; ++i) {
    const Eigen::Vector2d nominal = u.col(i);
    Eigen::Vector2d out;
    state.zeroed[i] = !filter_robot(p.col(i), i, nominal, obstacles, od, def, add_pairs, buffer, state, out);
    state.u_nom.col(i) = nominal;
    u.col(i) = out;
    state.correction[i] = out == nominal ? 0.0 : (out - nominal).norm();
  }
}

// metrics.json's `safety` group from the run's totals.
void write_safety_metrics(const SafetyTotals& totals, Metrics& metrics);

// Sizes the state for `robots` robots.
void init_safety_state(int robots, SafetyState& state);

// Adds the step's corrections to the totals, in robot order (the same sum for any thread count).
void count_safety_step(SafetyState& state);

}  // namespace polywall
