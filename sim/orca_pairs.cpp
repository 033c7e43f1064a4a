// ORCA's robot neighbours and their pair lines (docs/model.md, "Extension: ORCA", "Robot lines", "The pair
// line"). Within a run's step each pair is measured and its line computed once, by its lower robot, in a
// first pass (prepare_orca_pairs); each robot then picks its neighbours from its own slots of the table
// (select_orca_neighbours). find_orca_neighbours is the same choice made by one robot alone.
#include <algorithm>

#include "sim/orca.h"

namespace polywall {

namespace {

// (d2, j) before e in the key (|p_i - p_j|^2, j).
bool nearer(double d2, int j, const OrcaNeighbour& e) { return d2 < e.d2 || (d2 == e.d2 && j < e.j); }

// "Robot lines": the max_neighbors smallest by (|p_i - p_j|^2, j), in that order. The key is a total order,
// so the kept list does not depend on the order the candidates come in. `kept` holds n of at most cap.
void keep_nearest(OrcaNeighbour* kept, int& n, int cap, double d2, int j, int slot) {
  int k;
  if (n < cap) {
    k = n++;
  } else {
    if (!nearer(d2, j, kept[n - 1])) return;
    k = n - 1;  // the farthest kept one drops out
  }
  for (; k > 0 && nearer(d2, j, kept[k - 1]); --k) kept[k] = kept[k - 1];
  kept[k] = {d2, j, slot};
}

}  // namespace

int find_orca_neighbours(int i, const Eigen::Matrix2Xd& p, const OrcaDef& def, const OrcaNeighbourList& list,
                         OrcaScratch& sc) {
  const double reach2 = def.neighbor_dist * def.neighbor_dist;
  if (static_cast<int>(sc.neighbours.size()) < def.max_neighbors) sc.neighbours.resize(def.max_neighbors);
  int n = 0;
  for (int t = list.start[i]; t < list.start[i + 1]; ++t) {
    const int j = list.other[t];
    const double dx = p(0, i) - p(0, j), dy = p(1, i) - p(1, j);
    const double d2 = dx * dx + dy * dy;
    if (d2 < reach2) keep_nearest(sc.neighbours.data(), n, def.max_neighbors, d2, j, t);
  }
  return n;
}

void prepare_orca_pairs(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& v, const OrcaDef& def,
                        const OrcaNeighbourList& list, OrcaPairTable& table, RobotRange range,
                        double collision, PairStats& stats) {
  const double col2 = collision * collision, reach2 = def.neighbor_dist * def.neighbor_dist;
  const double R = def.radius + def.radius, iT = 1.0 / def.time_horizon;
  const double* P = p.data();  // x at 2j, y at 2j + 1
  PairStats st = stats;        // in locals, written back once: this is the step's hottest loop
  for (int i = range.lo; i < range.hi; ++i) {
    const double px = P[2 * i], py = P[2 * i + 1];
    // Robot i's higher partners come first in its slots (update_orca_list).
    for (int t = list.start[i], end = list.start[i] + list.higher[i]; t < end; ++t) {
      const int j = list.other[t];
      const double dx = px - P[2 * j], dy = py - P[2 * j + 1];
      const double d2 = dx * dx + dy * dy;  // the same bits from either robot
      table.d2[t] = d2;
      table.d2[list.mirror[t]] = d2;
      count_pair(i, j, d2, col2, st);
      if (d2 < reach2) {  // the pair's line, from i's side (j reads it reflected)
        const OrcaLine off = orca_pair_offset(p.col(j) - p.col(i), v.col(i) - v.col(j), R, iT);
        table.u[t] = off.q;
        table.d[t] = off.d;
      }
    }
  }
  stats = st;
}

int select_orca_neighbours(int i, const OrcaDef& def, const OrcaNeighbourList& list,
                           const OrcaPairTable& table, OrcaScratch& sc, double collision,
                           std::vector<char>& collided) {
  const double col2 = collision * collision, reach2 = def.neighbor_dist * def.neighbor_dist;
  if (static_cast<int>(sc.neighbours.size()) < def.max_neighbors) sc.neighbours.resize(def.max_neighbors);
  OrcaNeighbour* kept = sc.neighbours.data();
  int n = 0;
  bool hit = false;
  for (int s = list.start[i], end = list.start[i + 1]; s < end; ++s) {
    const int t = s;
    const double d2 = table.d2[t];
    hit |= d2 < col2;
    if (d2 < reach2) keep_nearest(kept, n, def.max_neighbors, d2, list.other[t], t);
  }
  if (hit) collided[i] = 1;
  return n;
}

}  // namespace polywall
