#include "scenario/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polywall {

using Eigen::Vector2d;

namespace {

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Orientation of c relative to the line a->b: +1 left, -1 right, 0 on it.
int orientation(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  double v = cross(b - a, c - a);
  return (v > 0) - (v < 0);
}

bool on_segment(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
}

}  // namespace

bool segments_intersect(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a),
      o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

double polygon_signed_area(const std::vector<Vector2d>& v) {
  double a = 0;
  for (size_t i = 0, n = v.size(); i < n; ++i) a += cross(v[i], v[(i + 1) % n]);
  return a / 2;
}

Vector2d polygon_area_centroid(const std::vector<Vector2d>& v) {
  double a = 0;
  Vector2d c(0, 0);
  for (size_t i = 0, n = v.size(); i < n; ++i) {
    double w = cross(v[i], v[(i + 1) % n]);
    a += w;
    c += w * (v[i] + v[(i + 1) % n]);
  }
  return c / (3 * a);
}

bool polygon_contains(const std::vector<Vector2d>& v, const Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, n = v.size(), j = n - 1; i < n; j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
      inside = !inside;
  }
  return inside;
}

SignedDistance polygon_signed_distance(const std::vector<Vector2d>& v, const Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  Vector2d nearest = v[0];
  size_t best_edge = 0;
  for (size_t i = 0, n = v.size(); i < n; ++i) {
    const Vector2d& a = v[i];
    Vector2d e = v[(i + 1) % n] - a;
    double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    Vector2d q = a + t * e;
    double d2 = (p - q).squaredNorm();
    if (d2 < best) best = d2, nearest = q, best_edge = i;
  }
  bool inside = polygon_contains(v, p);
  double dist = std::sqrt(best);
  SignedDistance out;
  out.s = inside ? -dist : dist;
  if (dist > 0) {
    out.n = inside ? Vector2d((nearest - p) / dist) : Vector2d((p - nearest) / dist);
  } else {
    // On the boundary grad s is the outward normal of the edge.
    Vector2d e = v[(best_edge + 1) % v.size()] - v[best_edge];
    Vector2d normal(e.y(), -e.x());  // right of the edge: outward for counter-clockwise vertices
    if (polygon_signed_area(v) < 0) normal = -normal;
    out.n = normal.normalized();
  }
  return out;
}

SignedDistance circle_signed_distance(const Vector2d& center, double radius, const Vector2d& p) {
  Vector2d d = p - center;
  double len = d.norm();
  SignedDistance out;
  out.s = len - radius;
  if (len > 0) out.n = d / len;  // at the very centre every direction is as good: keep +x
  return out;
}

SignedDistance signed_distance(const Obstacle& o, const Vector2d& p) {
  return o.type == ObstacleType::circle ? circle_signed_distance(o.center, o.radius, p)
                                        : polygon_signed_distance(o.vertices, p);
}

ObstacleBounds obstacle_bounds(const Obstacle& o) {
  ObstacleBounds b;
  if (o.type == ObstacleType::circle) {
    b.center = o.center;
    b.radius = o.radius;
    b.lo = o.center.array() - o.radius;
    b.hi = o.center.array() + o.radius;
    return b;
  }
  b.lo = b.hi = o.vertices[0];
  for (const auto& v : o.vertices) {
    b.center += v;
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  b.center /= static_cast<double>(o.vertices.size());
  for (const auto& v : o.vertices) b.radius = std::max(b.radius, (v - b.center).norm());
  return b;
}

double obstacle_max_x(const Obstacle& o) {
  if (o.type == ObstacleType::circle) return o.center.x() + o.radius;
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& v : o.vertices) m = std::max(m, v.x());
  return m;
}

double clear_line_x(const Scenario& sc) {
  double x = -std::numeric_limits<double>::infinity();
  for (const auto& o : sc.obstacles) x = std::max(x, obstacle_max_x(o) + sc.clear_margin);
  return x;
}

}  // namespace polywall
