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

// k_i = gain exp(-|d_i|^2 / sigma_c^2) over the gathered pairs: one vector loop, and on a CPU with AVX2
// the loader picks a 4-lane build of it. Both builds do the same IEEE operations in the same order (ISO
// C++ mode contracts no FMA), so the bits do not depend on the CPU.
__attribute__((target_clones("avx2", "default"))) void repulsion_kernel(const double* dx, const double* dy,
                                                                        double* k, size_t m, double gain,
                                                                        double inv_s2) {
  for (size_t i = 0; i < m; ++i) k[i] = gain * exp_nonpositive(-(dx[i] * dx[i] + dy[i] * dy[i]) * inv_s2);
}

}  // namespace

void add_repulsion_input(const NeighbourGrid& g, const ControlDef& c, double collision_distance, Matrix2Xd& u,
                         PairStats& stats, std::vector<char>& collided, PairBuffer& pb) {
  const double cut = repulsion_cutoff(c);
  const double cut2 = cut * cut, col2 = collision_distance * collision_distance;
  const double inv_s2 = 1.0 / (c.sigma_c * c.sigma_c);
  const double gain = c.alpha * 2 * c.k_c * inv_s2;
  const double* q = g.sorted.data();
  stats = PairStats{};
  stats.min_d2 = std::numeric_limits<double>::infinity();
  // Branch-free filtering: every candidate is written, and only those within the cutoff advance the
  // count. A taken-or-not branch per candidate is a coin toss the predictor loses a third of the time.
  size_t m = 0;
  auto ensure = [&](size_t want) {
    if (want <= pb.a.size()) return;
    const size_t cap = std::max<size_t>(1024, 2 * want);
    pb.a.resize(cap), pb.b.resize(cap), pb.dx.resize(cap), pb.dy.resize(cap);
  };
  ensure(16 * g.order.size());
  for_each_candidate_pair(g, [&](int a, int b) {
    const double dx = q[2 * a] - q[2 * b], dy = q[2 * a + 1] - q[2 * b + 1];
    const double d2 = dx * dx + dy * dy;
    if (d2 < stats.min_d2) {  // rarely true once a close pair is known
      stats.min_d2 = d2;
      stats.min_i = std::min(g.order[a], g.order[b]);
      stats.min_j = std::max(g.order[a], g.order[b]);
    }
    if (d2 < col2) {  // collisions are rare
      stats.collisions++;
      collided[g.order[a]] = collided[g.order[b]] = 1;
    }
    ensure(m + 1);
    pb.a[m] = a, pb.b[m] = b, pb.dx[m] = dx, pb.dy[m] = dy;
    m += d2 <= cut2;
  });
  // Candidates beyond both radii never count for the minimum either: they are not "near".
  if (stats.min_d2 > std::max(cut2, col2)) stats = PairStats{std::numeric_limits<double>::infinity(), -1, -1, 0};
  pb.k.resize(m);
  repulsion_kernel(pb.dx.data(), pb.dy.data(), pb.k.data(), m, gain, inv_s2);
  // Accumulate in the grid's order, then scatter back once; the pair order is fixed, so is every sum.
  Matrix2Xd acc = Matrix2Xd::Zero(2, static_cast<Eigen::Index>(g.order.size()));
  double* f = acc.data();
  for (size_t i = 0; i < m; ++i) {
    const int a = pb.a[i], b = pb.b[i];
    f[2 * a] += pb.k[i] * pb.dx[i];
    f[2 * a + 1] += pb.k[i] * pb.dy[i];
    f[2 * b] -= pb.k[i] * pb.dx[i];
    f[2 * b + 1] -= pb.k[i] * pb.dy[i];
  }
  for (size_t s = 0; s < g.order.size(); ++s) u.col(g.order[s]) += acc.col(static_cast<Eigen::Index>(s));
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
