// ORCA, the field's standard baseline as a third method (docs/model.md, "Extension: ORCA, the field's
// standard baseline (a third method)"): each robot picks the velocity nearest its preferred one among those
// that hit no neighbour and no wall within a time horizon, by RVO2's three linear programs. The robot's
// velocity (the last step's input) is its state. Lines, programs and obstacles are in orca_lines.cpp,
// orca_lp.cpp and orca_obstacles.cpp; this header is the whole interface.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "scenario/scenario.h"
#include "sim/forces.h"
#include "sim/neighbour_grid.h"
#include "sim/run.h"
#include "sim/step_pool.h"

namespace polywall {

// RVO2's RVO_EPSILON: the parallel tests of LP1 and LP3 and the already-covered test (docs/model.md,
// "Units, state, update").
inline constexpr double kOrcaEps = 1e-5;

// RVO2's det(a, b) = a.x b.y - a.y b.x, the 2-D cross product.
inline double orca_det(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
// a / |a| as RVO2 computes it: a times the reciprocal of its length (Eigen's normalized() divides).
inline Eigen::Vector2d orca_normalized(const Eigen::Vector2d& a) { return a * (1.0 / a.norm()); }

// A half-plane of velocities: x satisfies it when det(d, q - x) <= 0 (d unit).
struct OrcaLine {
  Eigen::Vector2d q, d;
};

// The obstacles as ORCA sees them, prepared once per run (docs/model.md, "Obstacles, prepared once").
// Vertices are numbered globally, polygon by polygon, each polygon counter-clockwise; arrays are per vertex.
struct OrcaObstacles {
  std::vector<Eigen::Vector2d> point;  // P_g
  std::vector<Eigen::Vector2d> dir;    // D_g = normalize(P_{g+} - P_g)
  std::vector<int> next, prev;         // g+ and g- within the polygon
  std::vector<char> convex;            // leftOf(P_{g-}, P_g, P_{g+}) >= 0
  // Per polygon: its vertices first .. first + count - 1 and its bounding box, so that a robot farther
  // from the box than an edge's reach skips every edge of it (no edge is nearer than its box).
  std::vector<int> poly_first, poly_count;
  std::vector<Eigen::Vector2d> box_lo, box_hi;
  // Circles, in file order: centre, radius and obstacle index (the tie-break of their order).
  std::vector<Eigen::Vector2d> circle_center;
  std::vector<double> circle_radius;
  std::vector<int> circle_obstacle;
};
OrcaObstacles prepare_orca_obstacles(const std::vector<Obstacle>& obstacles);

// What ORCA's fallback did over a run (docs/model.md, "Solving"), or over one part of a step.
struct OrcaCounts {
  long long lp3_steps = 0;            // robot-steps where LP2 failed and LP3 ran
  long long obstacle_infeasible = 0;  // ... of them, where the obstacle lines alone had no solution
  double max_penetration = 0;         // largest det(d, q - x) of a robot line the result broke (>= 0)
  void add(const OrcaCounts& o);
};

// A kept robot neighbour: |p_i - p_j|^2, j, and its slot in the neighbour list.
struct OrcaNeighbour {
  double d2;
  int j, slot;
};

// One thread's scratch for a robot's lines, reused robot after robot (no per-robot allocation).
struct OrcaScratch {
  std::vector<OrcaLine> lines, proj;
  std::vector<std::pair<double, int>> edges, circles;
  std::vector<OrcaNeighbour> neighbours;  // the kept ones first, nearest first
};

// The lines of one robot (docs/model.md, "One robot's new velocity"). Each appends to `lines`.
// The edge lines of every counted polygon edge, nearest first, skipping those already covered.
void add_orca_edge_lines(const Eigen::Vector2d& p, const Eigen::Vector2d& v, const OrcaObstacles& obst,
                         const OrcaDef& def, OrcaScratch& scratch);
// The pair line ("The pair line"): relative position a, relative velocity b, combined radius R, inverse
// horizon iT, share f. Inline: each robot builds one for every neighbour, the step's hottest call.
// orca_pair_offset gives its u (in q) and d; the line is q = v + f u.
inline OrcaLine orca_pair_offset(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double R, double iT) {
  using V2 = Eigen::Vector2d;
  const double a2 = a.squaredNorm(), R2 = R * R;
  V2 d, u;
  if (a2 > R2) {
    const V2 w = b - iT * a;
    const double w2 = w.squaredNorm(), wa = w.dot(a);
    if (wa < 0 && wa * wa > R2 * w2) {  // the cut-off circle
      const double wl = std::sqrt(w2);
      const V2 n = w * (1.0 / wl);
      d = V2(n.y(), -n.x());
      u = (R * iT - wl) * n;
    } else {  // a leg
      const double leg = std::sqrt(a2 - R2);
      if (a.x() * w.y() - a.y() * w.x() > 0)  // det(a, w)
        d = V2(a.x() * leg - a.y() * R, a.x() * R + a.y() * leg) * (1.0 / a2);
      else
        d = -(V2(a.x() * leg + a.y() * R, -a.x() * R + a.y() * leg) * (1.0 / a2));
      u = b.dot(d) * d - b;
    }
  } else {  // overlapping: the cut-off of one step
    const V2 w = b - a;
    const double wl = w.norm();
    const V2 n = w * (1.0 / wl);
    d = V2(n.y(), -n.x());
    u = (R - wl) * n;
  }
  return {u, d};
}
inline OrcaLine orca_pair_line(const Eigen::Vector2d& v, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               double R, double iT, double f) {
  const OrcaLine off = orca_pair_offset(a, b, R, iT);
  return {v + f * off.q, off.d};
}

// Circles within reach, nearest first, each a static robot.
void add_orca_circle_lines(const Eigen::Vector2d& p, const Eigen::Vector2d& v, const OrcaObstacles& obst,
                           const OrcaDef& def, OrcaScratch& scratch);

// RVO2's linear programs over the disc |x| <= max_speed (docs/model.md, "Solving").
bool orca_lp1(const std::vector<OrcaLine>& lines, int n, double max_speed, const Eigen::Vector2d& opt,
              bool dir, Eigen::Vector2d& x);
int orca_lp2(const std::vector<OrcaLine>& lines, double max_speed, const Eigen::Vector2d& opt, bool dir,
             Eigen::Vector2d& x);
void orca_lp3(const std::vector<OrcaLine>& lines, int n_obst, int n_fail, double max_speed,
              std::vector<OrcaLine>& proj, Eigen::Vector2d& x);

// The candidate neighbours of every robot: the pairs within `reach` (neighbor_dist, or the collision
// distance if larger, plus a skin) at the last build, under both robots, in the order the grid found them.
// Kept until the robots have moved apart by half the skin (a Verlet list, as the Gaussian's pair list is), so
// every pair within neighbor_dist now is among them and a step looks at a few partners, not a grid's cells.
struct OrcaNeighbourList {
  Eigen::Matrix2Xd built_at;  // positions at the last build (2 x N)
  double reach = -1;          // the list's radius at the last build
  double skin = 0;
  std::vector<int> start;        // robot a's partners are other[start[a] .. start[a + 1]) (N + 1)
  std::vector<int> other;        // index = id - 1
  std::vector<int> mirror;       // slot t's pair (a, b) as slot mirror[t] under b
  std::vector<int> higher;       // robot a's partners b > a, which come first in its slots (N)
  std::vector<int> by_distance;  // robot a's slots, nearest first at the build (a permutation of each's)
  std::vector<int> found;        // scratch for a build: (a, b), a < b
};

// The robot lines of a step, each pair's computed once (prepare_orca_pairs) and read by both robots: per
// candidate slot t of the list (robot a's partner b), |p_a - p_b|^2 and, from a < b's side, the pair
// line's u and d (d2 < neighbor_dist^2 only).
struct OrcaPairTable {
  std::vector<double> d2;             // per slot
  std::vector<Eigen::Vector2d> u, d;  // per slot whose robot is the pair's lower one
};

// Robot i's new velocity from the positions p and velocities v of step k (2 x N) and its preferred velocity.
// Its neighbours are found among the list's candidates of robot i, which must hold every robot within
// def.neighbor_dist; the list is updated once a step (update_orca_list). The run itself takes
// orca_velocity_from_pairs; this one, robot by robot, is the definition the tests and benchmarks hold it to.
Eigen::Vector2d orca_velocity(int i, const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& v,
                              const Eigen::Vector2d& v_pref, const OrcaObstacles& obst, const OrcaDef& def,
                              const OrcaNeighbourList& list, OrcaScratch& scratch, OrcaCounts& counts);
// The same velocity with the robot lines from a table prepare_orca_pairs filled this step: the bits of
// orca_velocity (an exact zero may differ in sign, which no position shows). Sets robot i's collided flag.
Eigen::Vector2d orca_velocity_from_pairs(int i, const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& v,
                                         const Eigen::Vector2d& v_pref, const OrcaObstacles& obst,
                                         const OrcaDef& def, const OrcaNeighbourList& list,
                                         const OrcaPairTable& table, OrcaScratch& scratch, OrcaCounts& counts,
                                         double collision, std::vector<char>& collided);
// Robot i's kept neighbours at the front of scratch.neighbours; returns how many.
int find_orca_neighbours(int i, const Eigen::Matrix2Xd& p, const OrcaDef& def, const OrcaNeighbourList& list,
                         OrcaScratch& scratch);
// The step's first pass over the robots of `range`: each pair (i, j > i) of the list measured (into
// `stats`, the metrics' rule) and written to both robots' slots, and its line where it is within
// neighbor_dist. Every part must finish it before any robot reads the table.
void prepare_orca_pairs(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& v, const OrcaDef& def,
                        const OrcaNeighbourList& list, OrcaPairTable& table, RobotRange range,
                        double collision, PairStats& stats);
// find_orca_neighbours from the table: robot i's kept neighbours, and its collided flag.
int select_orca_neighbours(int i, const OrcaDef& def, const OrcaNeighbourList& list,
                           const OrcaPairTable& table, OrcaScratch& scratch, double collision,
                           std::vector<char>& collided);
// LP2, then LP3 if it failed, over `lines` (the first n_obst are the obstacles'), counting the fallback.
Eigen::Vector2d orca_solve(const std::vector<OrcaLine>& lines, int n_obst, const Eigen::Vector2d& v_pref,
                           const OrcaDef& def, std::vector<OrcaLine>& proj, OrcaCounts& counts);
// The list over p, rebuilt when it may have missed a pair within neighbor_dist (or `collision`). The
// staleness test is split across `pool`; a rebuild runs on one thread.
void update_orca_list(const Eigen::Matrix2Xd& p, const OrcaDef& def, double collision,
                      OrcaNeighbourList& list, NeighbourGrid& grid, StepPool* pool = nullptr);
// The closest pair and the collisions (pairs closer than `collision`) among robot i's candidates, for the
// metrics: robot i's flag, and once per pair (from its lower robot) the count and the closest pair, the
// lowest pair on a tie whatever the candidates' order (as the Gaussian's pass measures them, sim/forces.h).
void measure_orca_pairs(int i, const Eigen::Matrix2Xd& p, const OrcaNeighbourList& list, double collision,
                        PairStats& stats, std::vector<char>& collided);

// ORCA's state over a run: the velocities (the last step's input), the neighbour grid, one scratch and one
// count per part, and the obstacles prepared once.
struct OrcaState {
  Eigen::Matrix2Xd v;  // velocity of robot (2 x N), v[0] = 0
  NeighbourGrid grid;  // for the list's builds
  OrcaNeighbourList list;
  OrcaPairTable pairs;  // this step's robot lines
  OrcaObstacles obstacles;
  std::vector<OrcaScratch> scratch;  // per part
  std::vector<OrcaCounts> part;      // per part, this step's
  OrcaCounts totals;                 // over the run, summed in part order
};
void init_orca_state(const Scenario& sc, int parts, OrcaState& state);
// Once a step, before the parts: the neighbour list over p.
void prepare_orca_step(const Eigen::Matrix2Xd& p, const OrcaDef& def, double collision, OrcaState& state,
                       StepPool* pool);
// Replaces u (holding u_f + u_g, the preferred velocity) by ORCA's new velocity for the robots of `range`,
// from the table prepare_orca_pairs filled, setting their collided flags.
void apply_orca(const Eigen::Matrix2Xd& p, const OrcaDef& def, Eigen::Matrix2Xd& u, OrcaState& state,
                RobotRange range, int part, double collision, std::vector<char>& collided);
// After the step (and the safety filter): v[k+1] = the applied input; folds the parts' counts in part order.
void finish_orca_step(const Eigen::Matrix2Xd& u, OrcaState& state, bool count);
// The run's fallback counts into its metrics (the group "orca").
void write_orca_metrics(const OrcaCounts& totals, Metrics& metrics);

}  // namespace polywall
