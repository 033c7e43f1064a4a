#include "sim/forces.h"

#include <cmath>
#include <limits>

#include "sim/fast_exp.h"

namespace polywall {

using Eigen::Matrix2Xd;
using Eigen::Vector2d;

double formation_weight(double dist, double spacing, const ControlDef& c) {
  if (dist > c.sensor_range) return 0;
  return c.weights == Weights::binary ? 1.0 : std::exp(-std::abs(dist - spacing));
}

void add_formation_input(const Matrix2Xd& p, const Lattice& l, double spacing, const ControlDef& c, Matrix2Xd& u) {
  // a_ij = a_ji and d_j flips with the direction, so each edge's term serves both ends with opposite signs.
  const int n = static_cast<int>(p.cols());
  for (int i = 0; i < n; ++i)
    for (int s : {kLeft, kBack}) {
      const int j = l.neighbour(s, i);
      if (j < 0) continue;
      const Vector2d d = p.col(i) - p.col(j);
      const Vector2d e = c.epsilon * formation_weight(d.norm(), spacing, c) * (d - spacing * kSlotOffset[s]);
      u.col(i) -= e;
      u.col(j) += e;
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

namespace {

// k_i = gain exp(-|d_i|^2 / sigma_c^2) over the listed pairs: one vector loop, and on a CPU with AVX2 the
// loader picks a 4-lane build of it. Both builds do the same IEEE operations in the same order (no FMA
// contraction: sim/CMakeLists.txt), so the bits do not depend on the CPU. Listed pairs are within
// 7 sigma_c, so the argument stays far inside exp_nonpositive's domain.
__attribute__((target_clones("avx2", "default"))) void repulsion_kernel(const double* dx, const double* dy,
                                                                        double* k, size_t m, double gain,
                                                                        double inv_s2) {
  for (size_t i = 0; i < m; ++i) k[i] = gain * exp_nonpositive(-(dx[i] * dx[i] + dy[i] * dy[i]) * inv_s2);
}

// Every pair closer than `radius`, through the cell grid, in the grid's (deterministic) order.
void build_pair_list(const Matrix2Xd& p, double radius, PairList& list) {
  NeighbourGrid& g = list.grid;
  build_neighbour_grid(p, radius, g);
  const double r2 = radius * radius;
  const double* q = g.sorted.data();
  list.i.clear();
  list.j.clear();
  for_each_candidate_pair(g, [&](int a, int b) {
    const double dx = q[2 * a] - q[2 * b], dy = q[2 * a + 1] - q[2 * b + 1];
    if (dx * dx + dy * dy > r2) return;
    list.i.push_back(g.order[a]);
    list.j.push_back(g.order[b]);
  });
  list.built_at = p;
  list.radius = radius;
}

bool pair_list_stale(const Matrix2Xd& p, double radius, double skin, const PairList& list) {
  if (list.radius != radius || list.built_at.cols() != p.cols()) return true;
  return (p - list.built_at).colwise().squaredNorm().maxCoeff() > 0.25 * skin * skin;
}

}  // namespace

void add_repulsion_input(const Matrix2Xd& p, const ControlDef& c, double collision_distance, Matrix2Xd& u,
                         PairStats& stats, std::vector<char>& collided, PairList& list) {
  const double cut = repulsion_cutoff(c), skin = kPairListSkinSigmas * c.sigma_c;
  const double reach = std::max(cut, collision_distance);
  if (pair_list_stale(p, reach + skin, skin, list)) build_pair_list(p, reach + skin, list);
  const size_t m = list.i.size();
  list.dx.resize(m), list.dy.resize(m), list.k.resize(m);
  for (size_t t = 0; t < m; ++t) {
    list.dx[t] = p(0, list.i[t]) - p(0, list.j[t]);
    list.dy[t] = p(1, list.i[t]) - p(1, list.j[t]);
  }
  const double inv_s2 = 1.0 / (c.sigma_c * c.sigma_c);
  repulsion_kernel(list.dx.data(), list.dy.data(), list.k.data(), m, c.alpha * 2 * c.k_c * inv_s2, inv_s2);
  // Listed pairs between the 6 sigma_c cutoff and 7 sigma_c add terms below exp(-36): the sum only gets
  // closer to the exact one. Pairs beyond S are another matter: they must not count.
  const double s2 = c.sensor_range * c.sensor_range, col2 = collision_distance * collision_distance;
  const bool beyond_s = c.sensor_range < reach + skin;
  stats = PairStats{};
  stats.min_d2 = std::numeric_limits<double>::infinity();
  double* f = u.data();
  for (size_t t = 0; t < m; ++t) {
    const double dx = list.dx[t], dy = list.dy[t], d2 = dx * dx + dy * dy;
    const int a = list.i[t], b = list.j[t];
    if (d2 < stats.min_d2) {  // rarely true once a close pair is known
      stats.min_d2 = d2;
      stats.min_i = std::min(a, b);
      stats.min_j = std::max(a, b);
    }
    if (d2 < col2) {  // collisions are rare
      stats.collisions++;
      collided[a] = collided[b] = 1;
    }
    const double k = beyond_s && d2 > s2 ? 0.0 : list.k[t];
    f[2 * a] += k * dx;
    f[2 * a + 1] += k * dy;
    f[2 * b] -= k * dx;
    f[2 * b + 1] -= k * dy;
  }
  // The list holds every pair within `reach`; a closer pair beyond it cannot exist, a farther one is not "near".
  if (stats.min_d2 > reach * reach) stats = PairStats{std::numeric_limits<double>::infinity(), -1, -1, 0};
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
  const double a = pot.sigma_o + sigma, b = pot.sigma_o - sigma;
  if (std::abs(b) < 1e-12) return Vector2d::Zero();  // the term's limit as b -> 0
  const double dx = p.x() - o.center.x(), dy = p.y() - o.center.y();
  // V = k_o w exp(-(dx/a)^2 - (dy/b)^2) with w = exp(k_theta delta), as one exp.
  const double v = pot.k_o * std::exp(pot.k_theta * delta - (dx / a) * (dx / a) - (dy / b) * (dy / b));
  return alpha * v * Vector2d(2 * dx / (a * a), 2 * dy / (b * b));
}

void add_potential_input(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles, const PotentialDef& pot,
                         double alpha, double r, Matrix2Xd& u) {
  for (const Obstacle& o : obstacles)
    for (int i = 0; i < p.cols(); ++i) u.col(i) += potential_term(p.col(i), o, pot, alpha, r);
}

}  // namespace polywall
