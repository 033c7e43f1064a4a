// ORCA as a method of the step (docs/model.md, "Extension: ORCA, the field's standard baseline (a third
// method)"): each robot's lines (edges, circles, robots, in that order) and its programs; the run's state.
#include "sim/orca.h"

#include <algorithm>
#include <cmath>

namespace polywall {

namespace {

using V2 = Eigen::Vector2d;

double det(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

// "Robot lines": the robots j != i with |p_i - p_j|^2 < neighbor_dist^2, the max_neighbors smallest by
// (|p_i - p_j|^2, j), in that order. The key is a total order, so the kept list does not depend on the
// order the candidates come in.
// With `watch`, each candidate's pair is also measured for the metrics (measure_orca_pairs's rule).
void find_orca_neighbours(int i, const Eigen::Matrix2Xd& p, const OrcaDef& def, const OrcaNeighbourList& list,
                          std::vector<std::pair<double, int>>& out, const OrcaPairWatch* watch) {
  out.clear();
  const double col2 = watch ? watch->collision * watch->collision : -1.0;
  const double reach2 = def.neighbor_dist * def.neighbor_dist;
  const size_t cap = static_cast<size_t>(def.max_neighbors);
  const double px = p(0, i), py = p(1, i);
  for (int t = list.start[i]; t < list.start[i + 1]; ++t) {
    const int j = list.other[t];
    const double dx = px - p(0, j), dy = py - p(1, j);
    const double d2 = dx * dx + dy * dy;
    if (watch) {
      if (d2 < col2) (*watch->collided)[i] = 1;
      if (j > i) {
        PairStats& st = *watch->stats;
        if (d2 < col2) st.collisions++;
        if (d2 < st.min_d2 || (d2 == st.min_d2 && std::pair(i, j) < std::pair(st.min_i, st.min_j)))
          st.min_d2 = d2, st.min_i = i, st.min_j = j;
      }
    }
    if (!(d2 < reach2)) continue;
    const std::pair<double, int> key{d2, j};
    if (out.size() == cap && !(key < out.back())) continue;
    if (out.size() < cap) out.push_back(key);
    size_t k = out.size() - 1;  // insert in order, dropping the largest when full
    for (; k > 0 && key < out[k - 1]; --k) out[k] = out[k - 1];
    out[k] = key;
  }
}

// How far x breaks the worst robot line, >= 0 (what LP3 accepted).
double robot_line_penetration(const std::vector<OrcaLine>& lines, int n_obst, const V2& x) {
  double worst = 0;
  for (size_t n = n_obst; n < lines.size(); ++n) worst = std::max(worst, det(lines[n].d, lines[n].q - x));
  return worst;
}

}  // namespace

void OrcaCounts::add(const OrcaCounts& o) {
  lp3_steps += o.lp3_steps;
  obstacle_infeasible += o.obstacle_infeasible;
  max_penetration = std::max(max_penetration, o.max_penetration);
}

V2 orca_velocity(int i, const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& v, const V2& v_pref,
                 const OrcaObstacles& obst, const OrcaDef& def, const OrcaNeighbourList& list,
                 OrcaScratch& sc, OrcaCounts& counts, const OrcaPairWatch* watch) {
  const V2 pi = p.col(i), vi = v.col(i);
  sc.lines.clear();
  add_orca_edge_lines(pi, vi, obst, def, sc);
  add_orca_circle_lines(pi, vi, obst, def, sc);
  const int n_obst = static_cast<int>(sc.lines.size());
  find_orca_neighbours(i, p, def, list, sc.neighbours, watch);
  const double R = def.radius + def.radius, iT = 1.0 / def.time_horizon;
  for (const auto& [d2, j] : sc.neighbours)
    sc.lines.push_back(orca_pair_line(vi, p.col(j) - pi, vi - v.col(j), R, iT, 0.5));
  V2 x;
  const int n_fail = orca_lp2(sc.lines, def.max_speed, v_pref, false, x);
  if (n_fail < static_cast<int>(sc.lines.size())) {
    orca_lp3(sc.lines, n_obst, n_fail, def.max_speed, sc.proj, x);
    counts.lp3_steps++;
    if (n_fail < n_obst) counts.obstacle_infeasible++;
    counts.max_penetration = std::max(counts.max_penetration, robot_line_penetration(sc.lines, n_obst, x));
  }
  return x;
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
    if (spread_since_squared(p, list.built_at, pool) < half * half) return;
  }
  // A quarter of the reach: the lattice's robots move together, so a build lasts many steps.
  list.skin = 0.25 * need;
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
  std::vector<int> next(list.start.begin(), list.start.end() - 1);
  for (size_t t = 0; t < list.found.size(); t += 2) {
    const int a = list.found[t], b = list.found[t + 1];
    list.other[next[a]++] = b;
    list.other[next[b]++] = a;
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
    if (j < i) continue;
    if (d2 < col2) stats.collisions++;
    if (d2 < stats.min_d2 || (d2 == stats.min_d2 && std::pair(i, j) < std::pair(stats.min_i, stats.min_j))) {
      stats.min_d2 = d2;
      stats.min_i = i;
      stats.min_j = j;
    }
  }
}

void prepare_orca_step(const Eigen::Matrix2Xd& p, const OrcaDef& def, double collision, OrcaState& state,
                       StepPool* pool) {
  update_orca_list(p, def, collision, state.list, state.grid, pool);
}

void apply_orca(const Eigen::Matrix2Xd& p, const OrcaDef& def, Eigen::Matrix2Xd& u, OrcaState& state,
                RobotRange range, int part, const OrcaPairWatch* watch) {
  OrcaCounts& counts = state.part[part];
  counts = {};
  for (int i = range.lo; i < range.hi; ++i)
    u.col(i) = orca_velocity(i, p, state.v, u.col(i), state.obstacles, def, state.list, state.scratch[part],
                             counts, watch);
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
