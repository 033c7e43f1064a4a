// A uniform cell grid over the robots, built by counting sort each time a pair list is rebuilt (the
// repulsion's, sim/forces.h, and the MPS candidates, sim/mps.h). Visiting a cell and its neighbours finds
// every pair closer than the cell size, so listing the pairs costs O(N), not O(N^2).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/step_pool.h"

namespace polywall {

struct NeighbourGrid {
  double cell = 0;              // cell edge, at least the search radius
  double x0 = 0, y0 = 0;        // lower-left corner of cell (0, 0)
  int nx = 0, ny = 0;           // cells along x and y
  std::vector<int> cell_start;  // first slot of each cell in `order`, plus an end marker (nx*ny + 1)
  std::vector<int> order;       // robot indices sorted by cell (N)
  Eigen::Matrix2Xd sorted;      // positions in `order`'s order, so a cell's robots are contiguous (2 x N)
  std::vector<int> cell_of;     // scratch: cell of each robot (N)
};

// Fills `grid` for positions `p` (2 x N) with cells no smaller than `radius`. Memory is reused across calls.
void build_neighbour_grid(const Eigen::Matrix2Xd& p, double radius, NeighbourGrid& grid);

// Every pair of robots closer than `radius` (at most it), through `grid`, which it rebuilds over p: as
// (lower index, higher index) pairs appended two ints at a time to `found`, which it clears first, in the
// grid's visiting order.
void find_pairs_within(const Eigen::Matrix2Xd& p, double radius, NeighbourGrid& grid,
                       std::vector<int>& found);

// How far the robots have moved apart since `built_at`, squared: the largest distance between one robot's
// displacement and a common one, c. Robots moving together keep their distances, so while this stays
// below (skin / 2)^2 no distance has shrunk by more than the skin, and a pair list built at `built_at`
// with that skin still holds every pair it must. c is the centre of the displacements' bounding box,
// which makes the largest difference as small as such a c can make it per axis. Minima and maxima do not
// depend on the order they are taken in, so the answer is the same for any split across `pool`.
// With `enough` > 0: when the box alone bounds the answer by `enough` (its half-diagonal, squared, with a
// margin over the rounding), that bound is returned and the second pass skipped: a caller asking only
// whether the spread is within `enough` gets the same answer for half the reading.
double spread_since_squared(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& built_at, StepPool* pool,
                            double enough = 0);

// Calls f(a, b) once for every unordered pair of slots a != b in neighbouring cells (a candidate pair;
// the caller tests the distance). Slots index grid.order / grid.sorted.
template <class F>
void for_each_candidate_pair(const NeighbourGrid& g, F&& f) {
  // Half of the 3x3 stencil (this cell, east, and the three cells above) visits each pair once.
  static constexpr int kDx[4] = {1, -1, 0, 1}, kDy[4] = {0, 1, 1, 1};
  for (int cy = 0; cy < g.ny; ++cy)
    for (int cx = 0; cx < g.nx; ++cx) {
      const int c = cy * g.nx + cx;
      const int a0 = g.cell_start[c], a1 = g.cell_start[c + 1];
      if (a0 == a1) continue;
      for (int a = a0; a < a1; ++a)
        for (int b = a + 1; b < a1; ++b) f(a, b);
      for (int k = 0; k < 4; ++k) {
        const int qx = cx + kDx[k], qy = cy + kDy[k];
        if (qx < 0 || qx >= g.nx || qy >= g.ny) continue;
        const int q = qy * g.nx + qx;
        const int b0 = g.cell_start[q], b1 = g.cell_start[q + 1];
        for (int a = a0; a < a1; ++a)
          for (int b = b0; b < b1; ++b) f(a, b);
      }
    }
}

}  // namespace polywall
