#include "sim/neighbour_grid.h"

#include <algorithm>
#include <cmath>

namespace polywall {

void build_neighbour_grid(const Eigen::Matrix2Xd& p, double radius, NeighbourGrid& g) {
  const int n = static_cast<int>(p.cols());
  g.order.resize(n);
  g.cell_of.resize(n);
  g.sorted.resize(2, n);
  if (n == 0) {
    g.nx = g.ny = 0;
    g.cell_start.assign(1, 0);
    return;
  }
  const Eigen::Vector2d lo = p.rowwise().minCoeff(), hi = p.rowwise().maxCoeff();
  // A scattered swarm would need a huge sparse grid; larger cells keep the grid within ~2 cells a robot
  // and stay correct, because the stencil still covers the search radius.
  double cell = radius;
  const double max_cells = 2.0 * n + 64;
  const double w = hi.x() - lo.x(), h = hi.y() - lo.y();
  while ((std::floor(w / cell) + 1) * (std::floor(h / cell) + 1) > max_cells) cell *= 2;
  g.cell = cell;
  g.x0 = lo.x();
  g.y0 = lo.y();
  g.nx = static_cast<int>(std::floor(w / cell)) + 1;
  g.ny = static_cast<int>(std::floor(h / cell)) + 1;
  const int cells = g.nx * g.ny;
  g.cell_start.assign(cells + 1, 0);
  const double inv = 1.0 / cell;
  for (int i = 0; i < n; ++i) {
    int cx = std::min(g.nx - 1, static_cast<int>((p(0, i) - g.x0) * inv));
    int cy = std::min(g.ny - 1, static_cast<int>((p(1, i) - g.y0) * inv));
    g.cell_of[i] = cy * g.nx + cx;
    g.cell_start[g.cell_of[i] + 1]++;
  }
  for (int c = 0; c < cells; ++c) g.cell_start[c + 1] += g.cell_start[c];
  // Counting sort, stable in robot index, so the pair order (and every sum) is deterministic.
  std::vector<int>& fill = g.cell_of;  // reused: becomes the next free slot of each robot's cell
  std::vector<int> next(g.cell_start.begin(), g.cell_start.end() - 1);
  for (int i = 0; i < n; ++i) {
    int slot = next[fill[i]]++;
    g.order[slot] = i;
    g.sorted.col(slot) = p.col(i);
  }
}

}  // namespace polywall
