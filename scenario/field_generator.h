// Random obstacle fields ahead of a swarm, for `polywall generate field`. The same spec gives the same
// obstacles on every machine: std::mt19937_64's output is fixed by the standard, and the mapping to
// ranges is ours (the standard distributions differ between library implementations).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace polywall {

struct FieldSpec {
  std::uint64_t seed = 0;
  int count = 0;         // obstacles to place
  double gap = 2.0;      // least boundary-to-boundary distance between two obstacles
  double size_lo = 1.0;  // an obstacle's size: the radius of the circle about its centre that holds it
  double size_hi = 4.0;
  double length = 40.0;  // the band's extent along x
};

// The band obstacles lie in: from 10 d* ahead of the swarm's front, `length` along x; across, the
// swarm's y extent with a margin of 5 d* on each side.
struct Band {
  double x0, x1, y0, y1;
};
Band field_band(const SwarmDef& swarm, const FieldSpec& spec);

// A generated obstacle, before the parser resolves it: a polygon's vertices (counter-clockwise) or a circle.
struct FieldShape {
  ObstacleType type = ObstacleType::polygon;
  std::vector<Eigen::Vector2d> vertices;
  Eigen::Vector2d center{0, 0};  // circle only
  double radius = 0;             // circle only
};

struct FieldResult {
  std::vector<FieldShape> shapes;
  std::string error;  // non-empty when the band has no room for `count` obstacles at this gap
};

FieldResult generate_field(const SwarmDef& swarm, const FieldSpec& spec);

// Least distance between two shapes' boundaries; 0 or less when they touch, cross or one holds the other.
double shape_gap(const FieldShape& a, const FieldShape& b);

}  // namespace polywall
