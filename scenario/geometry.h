// Signed distance to obstacle boundaries (docs/model.md, "Obstacle, polygon-wall method").
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "scenario/scenario.h"

namespace polywall {

// s: positive outside, negative inside. n: unit vector along grad s, pointing away from the obstacle.
struct SignedDistance {
  double s = 0;
  Eigen::Vector2d n{1, 0};
};

// Exact for any simple polygon, convex or concave, in either vertex order. The nearest point is taken
// on the whole boundary, so a convex vertex is not counted twice.
SignedDistance polygon_signed_distance(const std::vector<Eigen::Vector2d>& vertices,
                                       const Eigen::Vector2d& p);
// s = |p - c| - radius.
SignedDistance circle_signed_distance(const Eigen::Vector2d& center, double radius, const Eigen::Vector2d& p);
SignedDistance signed_distance(const Obstacle& obstacle, const Eigen::Vector2d& p);

// Even-odd point-in-polygon test.
bool polygon_contains(const std::vector<Eigen::Vector2d>& vertices, const Eigen::Vector2d& p);
// Signed area, positive for counter-clockwise vertices.
double polygon_signed_area(const std::vector<Eigen::Vector2d>& vertices);
Eigen::Vector2d polygon_area_centroid(const std::vector<Eigen::Vector2d>& vertices);
// Whether two closed segments share a point.
bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                        const Eigen::Vector2d& d);

// Shapes holding the whole obstacle, for a cheap lower bound of s: a circle around a polygon's vertex
// mean through its farthest vertex, and the axis-aligned box of its vertices.
struct ObstacleBounds {
  Eigen::Vector2d center{0, 0};
  double radius = 0;
  Eigen::Vector2d lo{0, 0}, hi{0, 0};
};
ObstacleBounds obstacle_bounds(const Obstacle& obstacle);
// At most s for a point (x, y) outside both shapes; it may be 0 or negative (no bound) otherwise. Inline, so
// that the obstacle-distance pass's vector loop can use it.
inline double distance_lower_bound(const ObstacleBounds& b, double x, double y) {
  const double ox = std::max(std::max(b.lo.x() - x, x - b.hi.x()), 0.0);
  const double oy = std::max(std::max(b.lo.y() - y, y - b.hi.y()), 0.0);
  // Less a margin far above the rounding of either side (a few ulps of the coordinates), so that the
  // bound never exceeds the exact distance as computed.
  const double slack = 1e-9 * (1 + std::max(std::abs(x), std::abs(y)) +
                               std::max(std::abs(b.center.x()), std::abs(b.center.y())) + b.radius);
  const double cx = x - b.center.x(), cy = y - b.center.y();
  return std::max(std::sqrt(cx * cx + cy * cy) - b.radius, std::sqrt(ox * ox + oy * oy)) - slack;
}
inline double distance_lower_bound(const ObstacleBounds& b, const Eigen::Vector2d& p) {
  return distance_lower_bound(b, p.x(), p.y());
}

// Largest x of an obstacle's boundary.
double obstacle_max_x(const Obstacle& obstacle);

// x_clear of docs/model.md, "Past the obstacles": every obstacle's largest x, plus the scenario's
// clear_margin. A robot is behind while its x is below it. Minus infinity without obstacles: nobody is ever
// behind.
double clear_line_x(const Scenario& scenario);

}  // namespace polywall
