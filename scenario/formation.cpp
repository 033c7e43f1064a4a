#include "scenario/formation.h"

#include <algorithm>

namespace polywall {

Lattice make_lattice(const SwarmDef& swarm, const ControlDef& control) {
  Lattice l;
  l.rows = swarm.rows;
  l.cols = swarm.cols;
  const int n = swarm.count(), m = swarm.rows;
  l.neighbour.resize(kSlots, n);
  l.x_goal.resize(n);
  for (int c = 1; c <= swarm.cols; ++c)
    for (int r = 1; r <= m; ++r) {
      int i = robot_id(c, r, m) - 1;
      l.neighbour(kRight, i) = r > 1 ? robot_id(c, r - 1, m) - 1 : -1;
      l.neighbour(kLeft, i) = r < m ? robot_id(c, r + 1, m) - 1 : -1;
      l.neighbour(kFront, i) = c > 1 ? robot_id(c - 1, r, m) - 1 : -1;
      l.neighbour(kBack, i) = c < swarm.cols ? robot_id(c + 1, r, m) - 1 : -1;
      l.x_goal[i] = control.x_goal - (c - 1) * swarm.spacing;
    }
  return l;
}

Eigen::Matrix2Xd start_positions(const SwarmDef& swarm) {
  Eigen::Matrix2Xd p(2, swarm.count());
  for (int c = 1; c <= swarm.cols; ++c)
    for (int r = 1; r <= swarm.rows; ++r)
      p.col(robot_id(c, r, swarm.rows) - 1) << swarm.front_x - (c - 1) * swarm.spacing,
          swarm.bottom_y + (r - 1) * swarm.spacing;
  return p;
}

std::vector<int> neighbour_ids(const Lattice& lattice, int id) {
  std::vector<int> ids;
  for (int s = 0; s < kSlots; ++s)
    if (int j = lattice.neighbour(s, id - 1); j >= 0) ids.push_back(j + 1);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace polywall
