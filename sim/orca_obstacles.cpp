// ORCA's obstacles, prepared once per run (docs/model.md, "Extension: ORCA", "Obstacles, prepared once").
#include <algorithm>

#include "sim/orca.h"

namespace polywall {

namespace {

double det(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// normalize(a) = a * (1/|a|), as RVO2 writes it.
Eigen::Vector2d normalized(const Eigen::Vector2d& a) { return a * (1.0 / a.norm()); }

}  // namespace

OrcaObstacles prepare_orca_obstacles(const std::vector<Obstacle>& obstacles) {
  OrcaObstacles o;
  for (int k = 0; k < static_cast<int>(obstacles.size()); ++k) {
    const Obstacle& ob = obstacles[k];
    if (ob.type == ObstacleType::circle) {
      o.circle_center.push_back(ob.center);
      o.circle_radius.push_back(ob.radius);
      o.circle_obstacle.push_back(k);
      continue;
    }
    std::vector<Eigen::Vector2d> v = ob.vertices;
    const int n = static_cast<int>(v.size());
    double area2 = 0;  // twice the signed area
    for (int j = 0; j < n; ++j) area2 += det(v[j], v[(j + 1) % n]);
    if (area2 < 0) std::reverse(v.begin(), v.end());  // counter-clockwise, as RVO2 expects
    const int first = static_cast<int>(o.point.size());
    o.poly_first.push_back(first);
    o.poly_count.push_back(n);
    Eigen::Vector2d lo = v[0], hi = v[0];
    for (int j = 0; j < n; ++j) {
      o.point.push_back(v[j]);
      o.next.push_back(first + (j + 1) % n);
      o.prev.push_back(first + (j + n - 1) % n);
      lo = lo.cwiseMin(v[j]);
      hi = hi.cwiseMax(v[j]);
    }
    o.box_lo.push_back(lo);
    o.box_hi.push_back(hi);
    for (int j = 0; j < n; ++j) {
      const int g = first + j;
      const Eigen::Vector2d& pg = o.point[g];
      const Eigen::Vector2d& pn = o.point[o.next[g]];
      const Eigen::Vector2d& pp = o.point[o.prev[g]];
      o.dir.push_back(normalized(pn - pg));
      // leftOf(P_{g-}, P_g, P_{g+}) = det(P_{g-} - P_{g+}, P_g - P_{g-}); collinear counts as convex.
      o.convex.push_back(n == 2 || det(pp - pn, pg - pp) >= 0.0);
    }
  }
  return o;
}

}  // namespace polywall
