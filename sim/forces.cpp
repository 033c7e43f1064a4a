#include "sim/forces.h"

#include <cmath>
#include <limits>

namespace polywall {

using Eigen::Matrix2Xd;
using Eigen::Vector2d;

double formation_weight(double dist, double spacing, const ControlDef& c) {
  if (dist > c.sensor_range) return 0;
  return c.weights == Weights::binary ? 1.0 : std::exp(-std::abs(dist - spacing));
}

void add_formation_input(const Matrix2Xd& p, const Lattice& l, double spacing, const ControlDef& c, Matrix2Xd& u) {
  const int n = static_cast<int>(p.cols());
  for (int i = 0; i < n; ++i) {
    Vector2d sum(0, 0);
    for (int s = 0; s < kSlots; ++s) {
      const int j = l.neighbour(s, i);
      if (j < 0) continue;
      const Vector2d d = p.col(i) - p.col(j);
      sum += formation_weight(d.norm(), spacing, c) * (d - spacing * kSlotOffset[s]);
    }
    u.col(i) -= c.epsilon * sum;
  }
}

void add_goal_input(const Matrix2Xd& p, const Lattice& l, const ControlDef& c, Matrix2Xd& u) {
  u.row(0).array() -= c.alpha * 2 * c.k_g * (p.row(0).transpose() - l.x_goal).array().transpose();
}

Vector2d repulsion_pair_term(const Vector2d& d, const ControlDef& c) {
  const double inv_s2 = 1.0 / (c.sigma_c * c.sigma_c);
  return c.alpha * 2 * c.k_c * inv_s2 * std::exp(-d.squaredNorm() * inv_s2) * d;
}

double repulsion_cutoff(const ControlDef& c) { return std::min(c.sensor_range, kRepulsionCutoffSigmas * c.sigma_c); }

void add_repulsion_input(const NeighbourGrid& g, const ControlDef& c, double collision_distance, Matrix2Xd& u,
                         PairStats& stats, std::vector<char>& collided) {
  const double cut = repulsion_cutoff(c);
  const double cut2 = cut * cut, col2 = collision_distance * collision_distance;
  const double inv_s2 = 1.0 / (c.sigma_c * c.sigma_c);
  const double gain = c.alpha * 2 * c.k_c * inv_s2;
  const int n = static_cast<int>(g.order.size());
  // Accumulate in the grid's order (contiguous per cell), then scatter back once.
  Matrix2Xd acc = Matrix2Xd::Zero(2, n);
  const double* q = g.sorted.data();
  double* f = acc.data();
  stats = PairStats{};
  stats.min_d2 = std::numeric_limits<double>::infinity();
  for_each_candidate_pair(g, [&](int a, int b) {
    const double dx = q[2 * a] - q[2 * b], dy = q[2 * a + 1] - q[2 * b + 1];
    const double d2 = dx * dx + dy * dy;
    if (d2 > cut2 && d2 > col2) return;
    if (d2 < stats.min_d2) {
      stats.min_d2 = d2;
      stats.min_i = std::min(g.order[a], g.order[b]);
      stats.min_j = std::max(g.order[a], g.order[b]);
    }
    if (d2 < col2) {
      stats.collisions++;
      collided[g.order[a]] = collided[g.order[b]] = 1;
    }
    if (d2 > cut2) return;
    const double k = gain * std::exp(-d2 * inv_s2);
    f[2 * a] += k * dx;
    f[2 * a + 1] += k * dy;
    f[2 * b] -= k * dx;
    f[2 * b + 1] -= k * dy;
  });
  for (int s = 0; s < n; ++s) u.col(g.order[s]) += acc.col(s);
}

void compute_obstacle_distances(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles, ObstacleDistances& od) {
  const int n = static_cast<int>(p.cols()), m = static_cast<int>(obstacles.size());
  od.s.resize(m, n);
  od.n.resize(m);
  for (int k = 0; k < m; ++k) {
    od.n[k].resize(2, n);
    for (int i = 0; i < n; ++i) {
      const SignedDistance sd = signed_distance(obstacles[k], p.col(i));
      od.s(k, i) = sd.s;
      od.n[k].col(i) = sd.n;
    }
  }
}

Vector2d polygon_wall_term(const SignedDistance& sd, const PolygonWallDef& w) {
  if (sd.s >= w.H) return Vector2d::Zero();
  return w.k_w * (w.H - sd.s) * sd.n;
}

void add_polygon_wall_input(const ObstacleDistances& od, const PolygonWallDef& w, Matrix2Xd& u) {
  for (int k = 0; k < od.s.rows(); ++k)
    for (int i = 0; i < od.s.cols(); ++i)
      if (od.s(k, i) < w.H) u.col(i) += polygon_wall_term({od.s(k, i), od.n[k].col(i)}, w);
}

Vector2d potential_term(const Vector2d& p, const Obstacle& o, const PotentialDef& pot, double alpha, double r) {
  const Vector2d to_obstacle = o.center - p;
  // Unsigned angle in [0, pi] between the heading (+x) and the robot->obstacle vector (MODEL.md).
  const double theta_go = std::atan2(std::abs(to_obstacle.y()), to_obstacle.x());
  const double delta = std::abs(pot.theta_s - theta_go);
  const double sigma = (pot.k_sigma * o.size / r) * delta;
  const double w = std::exp(pot.k_theta * delta);
  const double a = pot.sigma_o + sigma, b = pot.sigma_o - sigma;
  if (std::abs(b) < 1e-12) return Vector2d::Zero();  // the term's limit as b -> 0
  const double dx = p.x() - o.center.x(), dy = p.y() - o.center.y();
  const double v = pot.k_o * w * std::exp(-(dx / a) * (dx / a) - (dy / b) * (dy / b));
  return alpha * v * Vector2d(2 * dx / (a * a), 2 * dy / (b * b));
}

void add_potential_input(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles, const PotentialDef& pot,
                         double alpha, double r, Matrix2Xd& u) {
  for (const Obstacle& o : obstacles)
    for (int i = 0; i < p.cols(); ++i) u.col(i) += potential_term(p.col(i), o, pot, alpha, r);
}

}  // namespace polywall
