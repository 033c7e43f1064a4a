// An obstacle's optional "transform": scale, then rotate counter-clockwise, then translate, all about the
// obstacle's centre (its given `center`, else the polygon's area centroid, or the circle's centre).
// Scenario files can then turn or move one shape without writing its vertices out again.
#pragma once

#include <Eigen/Core>

#include "scenario/scenario.h"

namespace polywall {

struct ObstacleTransform {
  double scale = 1.0;       // > 0; multiplies the polygon about its centre, a circle's radius and R
  double rotate_deg = 0.0;  // counter-clockwise, in degrees
  Eigen::Vector2d translate{0, 0};
};

// The image of `p` under `t` about `pivot`. Rotations by whole multiples of 90 degrees use exact
// cosines and sines, so a quarter turn of round numbers stays round.
Eigen::Vector2d transform_point(const ObstacleTransform& t, const Eigen::Vector2d& pivot,
                                const Eigen::Vector2d& p);

// Applies `t` to an obstacle whose centre and size are already resolved: polygon vertices are
// transformed, a circle's radius is scaled, the centre moves with the translation, and R is scaled.
void apply_transform(const ObstacleTransform& t, Obstacle& obstacle);

}  // namespace polywall
