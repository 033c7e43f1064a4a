#include "scenario/obstacle_transform.h"

#include <cmath>

namespace polywall {

namespace {

// cos and sin of `deg` degrees; exact at multiples of 90, where std::cos(pi/2) would leave 6e-17.
Eigen::Vector2d cos_sin_deg(double deg) {
  const double turns = deg / 90.0;
  if (turns == std::floor(turns) && std::abs(turns) < 1e15) {
    static constexpr double kCos[4] = {1, 0, -1, 0}, kSin[4] = {0, 1, 0, -1};
    const long long q = static_cast<long long>(turns);
    const int k = static_cast<int>(((q % 4) + 4) % 4);
    return {kCos[k], kSin[k]};
  }
  const double a = deg * M_PI / 180.0;
  return {std::cos(a), std::sin(a)};
}

}  // namespace

Eigen::Vector2d transform_point(const ObstacleTransform& t, const Eigen::Vector2d& pivot,
                                const Eigen::Vector2d& p) {
  const Eigen::Vector2d cs = cos_sin_deg(t.rotate_deg);
  const Eigen::Vector2d q = t.scale * (p - pivot);
  const Eigen::Vector2d turned{cs[0] * q.x() - cs[1] * q.y(), cs[1] * q.x() + cs[0] * q.y()};
  return pivot + turned + t.translate;
}

void apply_transform(const ObstacleTransform& t, Obstacle& o) {
  for (auto& v : o.vertices) v = transform_point(t, o.center, v);
  o.radius *= t.scale;
  o.size *= t.scale;
  o.center += t.translate;  // the pivot is fixed by the scale and the turn
}

}  // namespace polywall
