// ORCA as a method of the step (docs/model.md, "Extension: ORCA, the field's standard baseline (a third
// method)"): each robot's lines (edges, circles, robots, in that order) and its programs; the run's state.
#include "sim/orca.h"

#include <algorithm>
#include <cmath>

namespace polywall {

namespace {

using V2 = Eigen::Vector2d;

// How far x breaks the worst robot line, >= 0 (what LP3 accepted).
double robot_line_penetration(const std::vector<OrcaLine>& lines, int n_obst, const V2& x) {
  double worst = 0;
  for (size_t n = n_obst; n < lines.size(); ++n)
    worst = std::max(worst, orca_det(lines[n].d, lines[n].q - x));
  return worst;
}

}  // namespace

void OrcaCounts::add(const OrcaCounts& o) {
  lp3_steps += o.lp3_steps;
  obstacle_infeasible += o.obstacle_infeasible;
  max_penetration = std::max(max_penetration, o.max_penetration);
}

V2 orca_solve(const std::vector<OrcaLine>& lines, int n_obst, const V2& v_pref, const OrcaDef& def,
              std::vector<OrcaLine>& proj, OrcaCounts& counts) {
  V2 x;
  const int n_fail = orca_lp2(lines, def.max_speed, v_pref, false, x);
  if (n_fail < static_cast<int>(lines.size())) {
    orca_lp3(lines, n_obst, n_fail, def.max_speed, proj, x);
    counts.lp3_steps++;
    if (n_fail < n_obst) counts.obstacle_infeasible++;
    counts.max_penetration = std::max(counts.max_penetration, robot_line_penetration(lines, n_obst, x));
  }
  return x;
}

V2 orca_velocity(int i, const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& v, const V2& v_pref,
                 const OrcaObstacles& obst, const OrcaDef& def, const OrcaNeighbourList& list,
                 OrcaScratch& sc, OrcaCounts& counts) {
  const V2 pi = p.col(i), vi = v.col(i);
  sc.lines.clear();
  add_orca_edge_lines(pi, vi, obst, def, sc);
  add_orca_circle_lines(pi, vi, obst, def, sc);
  const int n_obst = static_cast<int>(sc.lines.size());
  const int kept = find_orca_neighbours(i, p, def, list, sc);
  const double R = def.radius + def.radius, iT = 1.0 / def.time_horizon;
  for (int k = 0; k < kept; ++k) {
    const int j = sc.neighbours[k].j;
    sc.lines.push_back(orca_pair_line(vi, p.col(j) - pi, vi - v.col(j), R, iT, 0.5));
  }
  return orca_solve(sc.lines, n_obst, v_pref, def, sc.proj, counts);
}

V2 orca_velocity_from_pairs(int i, const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& v, const V2& v_pref,
                            const OrcaObstacles& obst, const OrcaDef& def, const OrcaNeighbourList& list,
                            const OrcaPairTable& table, OrcaScratch& sc, OrcaCounts& counts, double collision,
                            std::vector<char>& collided) {
  const V2 pi = p.col(i), vi = v.col(i);
  sc.lines.clear();
  add_orca_edge_lines(pi, vi, obst, def, sc);
  add_orca_circle_lines(pi, vi, obst, def, sc);
  const int n_obst = static_cast<int>(sc.lines.size());
  // orca_pair_line's q = v + f u (f = 1/2), with the pair's u and d from the table. A pair's line was
  // computed from its lower robot's side; the higher robot's is its point reflection. With a -> -a and
  // b -> -b every operation of orca_pair_offset negates its result exactly (rounding to nearest is
  // symmetric), so -u and -d are the bits the higher robot's own computation gives, but for the sign of
  // an exact zero.
  const int kept = select_orca_neighbours(i, def, list, table, sc, collision, collided);
  for (int k = 0; k < kept; ++k) {
    const int slot = sc.neighbours[k].slot;
    if (sc.neighbours[k].j > i) {
      sc.lines.push_back({vi + 0.5 * table.u[slot], table.d[slot]});
    } else {
      const int m = list.mirror[slot];
      sc.lines.push_back({vi + 0.5 * V2(-table.u[m]), V2(-table.d[m])});
    }
  }
  return orca_solve(sc.lines, n_obst, v_pref, def, sc.proj, counts);
}

void init_orca_state(const Scenario& sc, int parts, OrcaState& state) {
  state.v.setZero(2, sc.swarm.count());
  state.obstacles = prepare_orca_obstacles(sc.obstacles);
  state.scratch.assign(parts, {});
  state.part.assign(parts, {});
  state.totals = {};
}

void update_orca_list(const Eigen::Matrix2Xd& p, const OrcaDef& def, double collision,
                      OrcaNeighbourList& list, NeighbourGrid& grid, StepPool* pool) {
  const double need = std::max(def.neighbor_dist, collision);
  if (list.reach > 0 && list.reach - list.skin >= need && list.built_at.cols() == p.cols()) {
    const double half = list.skin / 2;
    if (spread_since_squared(p, list.built_at, pool, half * half) < half * half) return;
  }
  // A tenth of the reach: the lattice's robots move together, so a build still lasts many steps, and each
  // robot has few candidates beyond neighbor_dist to look at (12 on the lattice, 8 of them within it).
  list.skin = 0.1 * need;
  list.reach = need + list.skin;
  list.built_at = p;
  find_pairs_within(p, list.reach, grid, list.found);
  const int n = static_cast<int>(p.cols());
  list.start.assign(n + 1, 0);
  for (size_t t = 0; t < list.found.size(); t += 2) {
    list.start[list.found[t] + 1]++;
    list.start[list.found[t + 1] + 1]++;
  }
  for (int a = 0; a < n; ++a) list.start[a + 1] += list.start[a];
  list.other.resize(list.found.size());
  list.mirror.resize(list.found.size());
  // Robot a's higher partners first, then its lower ones, so the step's first pass visits each pair once
  // from its lower robot without a test.
  list.higher.assign(n, 0);
  for (size_t t = 0; t < list.found.size(); t += 2) list.higher[list.found[t]]++;
  std::vector<int> up(list.start.begin(), list.start.end() - 1), down(n);
  for (int a = 0; a < n; ++a) down[a] = list.start[a] + list.higher[a];
  for (size_t t = 0; t < list.found.size(); t += 2) {
    const int a = list.found[t], b = list.found[t + 1];
    const int sa = up[a]++, sb = down[b]++;
    list.other[sa] = b;
    list.other[sb] = a;
    list.mirror[sa] = sb;
    list.mirror[sb] = sa;
  }
}

void measure_orca_pairs(int i, const Eigen::Matrix2Xd& p, const OrcaNeighbourList& list, double collision,
                        PairStats& stats, std::vector<char>& collided) {
  const double col2 = collision * collision;
  for (int t = list.start[i]; t < list.start[i + 1]; ++t) {
    const int j = list.other[t];
    const double dx = p(0, i) - p(0, j), dy = p(1, i) - p(1, j);
    const double d2 = dx * dx + dy * dy;
    if (d2 < col2) collided[i] = 1;
    if (j > i) count_pair(i, j, d2, col2, stats);
  }
}

void prepare_orca_step(const Eigen::Matrix2Xd& p, const OrcaDef& def, double collision, OrcaState& state,
                       StepPool* pool) {
  update_orca_list(p, def, collision, state.list, state.grid, pool);
  OrcaPairTable& t = state.pairs;
  const size_t slots = state.list.other.size();
  t.d2.resize(slots);
  t.u.resize(slots);
  t.d.resize(slots);
}

void apply_orca(const Eigen::Matrix2Xd& p, const OrcaDef& def, Eigen::Matrix2Xd& u, OrcaState& state,
                RobotRange range, int part, double collision, std::vector<char>& collided) {
  OrcaCounts& counts = state.part[part];
  counts = {};
  for (int i = range.lo; i < range.hi; ++i)
    u.col(i) = orca_velocity_from_pairs(i, p, state.v, u.col(i), state.obstacles, def, state.list,
                                        state.pairs, state.scratch[part], counts, collision, collided);
}

void finish_orca_step(const Eigen::Matrix2Xd& u, OrcaState& state, bool count) {
  state.v = u;
  if (count)
    for (const OrcaCounts& c : state.part) state.totals.add(c);
}

void write_orca_metrics(const OrcaCounts& t, Metrics& m) {
  m.has_orca = true;
  m.orca_fallback_steps = t.lp3_steps;
  m.orca_obstacle_infeasible = t.obstacle_infeasible;
  m.orca_max_penetration = t.max_penetration;
}

}  // namespace polywall
