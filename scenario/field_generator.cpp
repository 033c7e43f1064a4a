#include "scenario/field_generator.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <random>

#include "scenario/geometry.h"

namespace polywall {

namespace {

// Tries per obstacle before the band counts as full.
constexpr int kTries = 2000;

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  // Uniform in [lo, hi): the top 53 bits of one draw as a fraction.
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1p-53;
  }
  // Uniform in lo..hi; the modulo bias of a 64-bit draw over at most a few values is negligible.
  int integer(int lo, int hi) {
    return lo + static_cast<int>(rng_() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::mt19937_64 rng_;
};

// n vertices at evenly spaced angles with jitter, counter-clockwise around `c`. Radii all `size` give a
// convex polygon; every other radius pulled in gives a concave star of 3 or 4 points (6 or 8 vertices).
// Sorted angles and positive radii keep the polygon simple.
FieldShape polygon(Draw& d, const Eigen::Vector2d& c, double size, bool concave) {
  const int n = concave ? 2 * d.integer(3, 4) : d.integer(3, 8);
  const double step = 2 * M_PI / n, phase = d.uniform(0, 2 * M_PI);
  FieldShape s;
  for (int k = 0; k < n; ++k) {
    const double a = phase + step * (k + d.uniform(-0.3, 0.3));
    const double r = concave && k % 2 ? size * d.uniform(0.25, 0.45) : size;
    s.vertices.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  return s;
}

FieldShape random_shape(Draw& d, const Band& band, const FieldSpec& spec) {
  const double size = d.uniform(spec.size_lo, spec.size_hi);
  const Eigen::Vector2d c(d.uniform(band.x0 + size, band.x1 - size),
                          d.uniform(band.y0 + size, band.y1 - size));
  switch (d.integer(0, 2)) {
    case 0:
      return polygon(d, c, size, false);
    case 1:
      return polygon(d, c, size, true);
    default: {
      FieldShape s;
      s.type = ObstacleType::circle;
      s.center = c;
      s.radius = size;
      return s;
    }
  }
}

// Signed distance from p to a shape's boundary.
double distance_to(const FieldShape& s, const Eigen::Vector2d& p) {
  return s.type == ObstacleType::circle ? circle_signed_distance(s.center, s.radius, p).s
                                        : polygon_signed_distance(s.vertices, p).s;
}

bool edges_cross(const FieldShape& a, const FieldShape& b) {
  const size_t n = a.vertices.size(), m = b.vertices.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < m; ++k)
      if (segments_intersect(a.vertices[i], a.vertices[(i + 1) % n], b.vertices[k], b.vertices[(k + 1) % m]))
        return true;
  return false;
}

}  // namespace

Band field_band(const SwarmDef& sw, const FieldSpec& spec) {
  const double x0 = sw.front_x + 10 * sw.spacing, margin = 5 * sw.spacing;
  return {x0, x0 + spec.length, sw.bottom_y - margin, sw.bottom_y + (sw.rows - 1) * sw.spacing + margin};
}

double shape_gap(const FieldShape& a, const FieldShape& b) {
  using T = ObstacleType;
  if (a.type == T::circle && b.type == T::circle) return (a.center - b.center).norm() - a.radius - b.radius;
  if (a.type == T::circle) return distance_to(b, a.center) - a.radius;
  if (b.type == T::circle) return distance_to(a, b.center) - b.radius;
  // Two polygons that neither cross nor hold one another are nearest at a vertex of one of them.
  if (edges_cross(a, b)) return 0;
  double g = std::numeric_limits<double>::infinity();
  for (const auto& v : a.vertices) g = std::min(g, distance_to(b, v));
  for (const auto& v : b.vertices) g = std::min(g, distance_to(a, v));
  return g;
}

FieldResult generate_field(const SwarmDef& swarm, const FieldSpec& spec) {
  const Band band = field_band(swarm, spec);
  Draw draw(spec.seed);
  FieldResult out;
  for (int k = 0; k < spec.count; ++k) {
    bool placed = false;
    for (int t = 0; t < kTries && !placed; ++t) {
      FieldShape s = random_shape(draw, band, spec);
      placed = true;
      for (const auto& other : out.shapes) placed = placed && shape_gap(s, other) >= spec.gap;
      if (placed) out.shapes.push_back(std::move(s));
    }
    if (!placed) {
      out.error = fmt::format(
          "placed {} of {} obstacles; after {} tries there was no room for another in the band "
          "x {:g}..{:g}, y {:g}..{:g} with gaps of {:g} (try a larger --length, a smaller "
          "--count, --gap or --size-range)",
          k, spec.count, kTries, band.x0, band.x1, band.y0, band.y1, spec.gap);
      out.shapes.clear();
      return out;
    }
  }
  return out;
}

}  // namespace polywall
