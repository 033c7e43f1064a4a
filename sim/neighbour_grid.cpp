#include "sim/neighbour_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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

void find_pairs_within(const Eigen::Matrix2Xd& p, double radius, NeighbourGrid& g, std::vector<int>& found) {
  build_neighbour_grid(p, radius, g);
  const double r2 = radius * radius;
  const double* q = g.sorted.data();
  found.clear();
  for_each_candidate_pair(g, [&](int a, int b) {
    const double dx = q[2 * a] - q[2 * b], dy = q[2 * a + 1] - q[2 * b + 1];
    if (dx * dx + dy * dy > r2) return;
    found.push_back(std::min(g.order[a], g.order[b]));
    found.push_back(std::max(g.order[a], g.order[b]));
  });
}

double spread_since_squared(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& built_at, StepPool* pool,
                            double enough) {
  const int n = static_cast<int>(p.cols()), parts = pool ? pool->size() : 1;
  const double inf = std::numeric_limits<double>::infinity();
  const double *q = p.data(), *b = built_at.data();  // x at 2i, y at 2i + 1
  // Per part: the largest and the negated smallest displacement along x and y.
  std::vector<std::array<double, 4>> box(parts, {-inf, -inf, -inf, -inf});
  // Order-free maxima: each robot's (dx, dy) as one 2-vector, into four independent pairs of running
  // maxima (a single pair waits on the one before at every robot).
  for_ranges(pool, n, [&](int part, RobotRange r) {
    using Eigen::Array2d;
    constexpr int kLanes = 4;
    std::array<Array2d, kLanes> high, low;  // max of (dx, dy) and of (-dx, -dy)
    high.fill(Array2d::Constant(-inf));
    low.fill(Array2d::Constant(-inf));
    auto take = [&](int lane, int i) {
      const Array2d d = Eigen::Map<const Array2d>(q + 2 * i) - Eigen::Map<const Array2d>(b + 2 * i);
      high[lane] = high[lane].max(d);
      low[lane] = low[lane].max(-d);
    };
    int i = r.lo;
    for (; i + kLanes <= r.hi; i += kLanes)
      for (int lane = 0; lane < kLanes; ++lane) take(lane, i + lane);
    for (; i < r.hi; ++i) take(0, i);
    for (int lane = 1; lane < kLanes; ++lane)
      high[0] = high[0].max(high[lane]), low[0] = low[0].max(low[lane]);
    box[part] = {high[0].x(), high[0].y(), low[0].x(), low[0].y()};
  });
  std::array<double, 4> all = box[0];
  for (const auto& m : box)
    for (int k = 0; k < 4; ++k) all[k] = std::max(all[k], m[k]);
  const double cx = 0.5 * (all[0] - all[2]), cy = 0.5 * (all[1] - all[3]);
  // Every displacement is within the box's half-widths of its centre c.
  constexpr double kRoundingMargin = 1 + 1e-9;
  const double wx = 0.5 * (all[0] + all[2]), wy = 0.5 * (all[1] + all[3]);
  const double box_bound = kRoundingMargin * (wx * wx + wy * wy);
  if (enough > 0 && box_bound <= enough) return box_bound;
  std::vector<double> worst(parts, 0.0);
  for_ranges(pool, n, [&](int part, RobotRange r) {
    double w = 0;
#pragma omp simd reduction(max : w)
    for (int i = r.lo; i < r.hi; ++i) {
      const double dx = q[2 * i] - b[2 * i] - cx, dy = q[2 * i + 1] - b[2 * i + 1] - cy;
      w = std::max(w, dx * dx + dy * dy);
    }
    worst[part] = w;
  });
  return *std::max_element(worst.begin(), worst.end());
}

}  // namespace polywall
