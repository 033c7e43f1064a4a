#include "sim/forces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "sim/fast_atan.h"
#include "sim/fast_exp.h"

namespace polywall {

using Eigen::Matrix2Xd;
using Eigen::Vector2d;

namespace {

// The term eq. 24 adds for one formation edge, e = eps a_ij (p_i - p_j - d_j), for j = i + stride and the
// slot's offset d_j, i = lo .. hi-1, into e[2 (i - lo)] and e[2 (i - lo) + 1]. In the lattice's id order
// the neighbour in row r+1 is i + 1 and the one in column c+1 is i + rows (sim/formation.h); pairs that are
// no edge (a top row's i + 1) are weighed too, and the caller skips them. One vector loop (AVX-512 or AVX2
// where the CPU has it, the same IEEE operations in every build, so the same bits).
template <bool kBinary>
[[gnu::always_inline]] inline void formation_edge_loop(const double* __restrict p, int stride, int lo, int hi,
                                                       double spacing, double epsilon, double range,
                                                       double ox, double oy, double* __restrict e) {
  for (int i = lo; i < hi; ++i) {
    const double dx = p[2 * i] - p[2 * (i + stride)], dy = p[2 * i + 1] - p[2 * (i + stride) + 1];
    const double w = epsilon * formation_weight(std::sqrt(dx * dx + dy * dy), spacing, range, kBinary);
    e[2 * (i - lo)] = w * (dx - ox);
    e[2 * (i - lo) + 1] = w * (dy - oy);
  }
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void formation_edge_terms(
    const double* __restrict p, int stride, NeighbourSlot slot, int lo, int hi, double spacing,
    double epsilon, double range, bool binary, double* __restrict e) {
  // One loop per weighting: GCC does not vectorise a select on a loop-invariant flag.
  const double ox = spacing * kSlotOffset[slot].x(), oy = spacing * kSlotOffset[slot].y();
  if (binary)
    formation_edge_loop<true>(p, stride, lo, hi, spacing, epsilon, range, ox, oy, e);
  else
    formation_edge_loop<false>(p, stride, lo, hi, spacing, epsilon, range, ox, oy, e);
}

}  // namespace

void add_formation_input(const Matrix2Xd& p, const Lattice& l, double spacing, const ControlDef& c,
                         Matrix2Xd& u) {
  add_formation_input(p, l, spacing, c, u, RobotRange{0, static_cast<int>(p.cols())});
}

void add_formation_input(const Matrix2Xd& p, const Lattice& l, double spacing, const ControlDef& c,
                         Matrix2Xd& u, RobotRange range) {
  // a_ij = a_ji and d_j flips with the direction, so each edge's term serves both ends with opposite signs.
  // The edges touching the range start at most `rows` robots before it (column c-1). Each is weighed
  // once in a vector pass, then every robot adds its four in the order of one loop over the edges: from
  // column c-1, from row r-1, then its own towards row r+1 and column c+1.
  if (range.size() <= 0) return;
  const int lo = std::max(0, range.lo - l.rows), m = range.hi - lo;
  thread_local std::vector<double> up, back;  // the edges towards row r+1 and column c+1, from lo on
  up.resize(2 * m);
  back.resize(2 * m);
  const bool binary = c.weights == Weights::binary;
  const int n = static_cast<int>(p.cols());
  formation_edge_terms(p.data(), 1, kLeft, lo, std::min(range.hi, n - 1), spacing, c.epsilon, c.sensor_range,
                       binary, up.data());
  formation_edge_terms(p.data(), l.rows, kBack, lo, std::min(range.hi, n - l.rows), spacing, c.epsilon,
                       c.sensor_range, binary, back.data());
  for (int i = range.lo; i < range.hi; ++i) {
    double ux = u(0, i), uy = u(1, i);
    if (const int f = l.neighbour(kFront, i); f >= 0) ux += back[2 * (f - lo)], uy += back[2 * (f - lo) + 1];
    if (const int r = l.neighbour(kRight, i); r >= 0) ux += up[2 * (r - lo)], uy += up[2 * (r - lo) + 1];
    if (l.neighbour(kLeft, i) >= 0) ux -= up[2 * (i - lo)], uy -= up[2 * (i - lo) + 1];
    if (l.neighbour(kBack, i) >= 0) ux -= back[2 * (i - lo)], uy -= back[2 * (i - lo) + 1];
    u(0, i) = ux;
    u(1, i) = uy;
  }
}

void add_goal_input(const Matrix2Xd& p, const Lattice& l, const ControlDef& c, Matrix2Xd& u) {
  add_goal_input(p, l, c, u, RobotRange{0, static_cast<int>(p.cols())});
}

void add_goal_input(const Matrix2Xd& p, const Lattice& l, const ControlDef& c, Matrix2Xd& u, RobotRange r) {
  u.row(0).segment(r.lo, r.size()).array() -=
      c.alpha * 2 * c.k_g *
      (p.row(0).segment(r.lo, r.size()).transpose() - l.x_goal.segment(r.lo, r.size())).array().transpose();
}

Vector2d repulsion_pair_term(const Vector2d& d, const ControlDef& c) {
  const double inv_s2 = 1.0 / (c.sigma_c * c.sigma_c);
  return c.alpha * 2 * c.k_c * inv_s2 * std::exp(-d.squaredNorm() * inv_s2) * d;
}

double repulsion_cutoff(const ControlDef& c) {
  return std::min(c.sensor_range, kRepulsionCutoffSigmas * c.sigma_c);
}

namespace {

// Ties go to the lowest robot, then the lowest obstacle.
void take_if_nearer(double s, int i, int k, ObstacleNearest& best) {
  if (s < best.s || (s == best.s && std::pair(i, k) < std::pair(best.robot, best.obstacle))) best = {s, i, k};
}

// A circle's exact distance costs no more than a bound, so circles are always exact.
bool bounded(const Obstacle& o, double bound, double exact_below) {
  return o.type == ObstacleType::polygon && bound > 0 && bound >= exact_below;
}

void exact_distance(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles, int i, int k,
                    ObstacleDistances& od) {
  const SignedDistance sd = signed_distance(obstacles[k], p.col(i));
  od.s(k, i) = sd.s;
  od.n[k].col(i) = sd.n;
}

// The bounds in `range` that may hide a robot nearer than `best`, made exact; `best` follows.
void refine_obstacle_minimum(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                             ObstacleDistances& od, double exact_below, RobotRange range,
                             ObstacleNearest& best) {
  for (int i = range.lo; i < range.hi; ++i)
    for (int k = 0; k < od.s.rows(); ++k)
      if (bounded(obstacles[k], od.s(k, i), exact_below) && od.s(k, i) <= best.s) {
        exact_distance(p, obstacles, i, k, od);
        take_if_nearer(od.s(k, i), i, k, best);
      }
}

// s[stride i] = distance_lower_bound of robot i, for the robots of `range`. AVX-512 or AVX2 where the CPU
// has it, the same IEEE operations in every build.
__attribute__((target_clones("avx512f", "avx2", "default"))) void obstacle_bounds_pass(
    const double* __restrict p, const ObstacleBounds& b, RobotRange range, double* __restrict s, int stride) {
  for (int i = range.lo; i < range.hi; ++i) s[stride * i] = distance_lower_bound(b, p[2 * i], p[2 * i + 1]);
}

}  // namespace

void prepare_obstacle_distances(int n, const std::vector<Obstacle>& obstacles, int parts,
                                ObstacleDistances& od, ObstacleParts& op) {
  const int m = static_cast<int>(obstacles.size());
  od.s.resize(m, n);
  od.n.resize(m);
  op.bounds.resize(m);
  for (int k = 0; k < m; ++k) {
    od.n[k].resize(2, n);
    op.bounds[k] = obstacle_bounds(obstacles[k]);
  }
  op.nearest_exact.assign(parts, {});
  op.least_bound.assign(parts, {});
}

void measure_obstacle_distances(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                                ObstacleDistances& od, double exact_below, RobotRange range,
                                ObstacleParts& op, int part) {
  ObstacleNearest exact, least;
  // Every robot's bound first, in one vector loop per obstacle; then the robots near a polygon made exact.
  const int m = static_cast<int>(od.s.rows());
  for (int k = 0; k < m; ++k) obstacle_bounds_pass(p.data(), op.bounds[k], range, od.s.data() + k, m);
  for (int i = range.lo; i < range.hi; ++i)
    for (int k = 0; k < m; ++k) {
      const double bound = od.s(k, i);
      if (bounded(obstacles[k], bound, exact_below)) {
        od.s(k, i) = bound;
        od.n[k].col(i).setZero();
        take_if_nearer(bound, i, k, least);
      } else {
        exact_distance(p, obstacles, i, k, od);
        take_if_nearer(od.s(k, i), i, k, exact);
      }
    }
  op.nearest_exact[part] = exact;
  op.least_bound[part] = least;
}

void settle_obstacle_minimum(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                             ObstacleDistances& od, double exact_below, ObstacleParts& op, StepPool* pool) {
  ObstacleNearest best, least;
  for (const auto& e : op.nearest_exact) take_if_nearer(e.s, e.robot, e.obstacle, best);
  for (const auto& b : op.least_bound) take_if_nearer(b.s, b.robot, b.obstacle, least);
  // A bound below the exact minimum so far may hide a nearer robot (while the whole swarm is beyond
  // exact_below). The robot with the smallest bound goes first: it is usually the nearest, and the
  // minimum it sets leaves few bounds below it.
  if (least.robot >= 0 && least.s < best.s) {
    exact_distance(p, obstacles, least.robot, least.obstacle, od);
    take_if_nearer(od.s(least.obstacle, least.robot), least.robot, least.obstacle, best);
  }
  // Each part refines from the same minimum; the nearest of their results is the exact minimum, whichever
  // bounds each part had to make exact on the way.
  if (least.robot >= 0 && least.s <= best.s) {
    std::vector<ObstacleNearest> found(pool ? pool->size() : 1, best);
    for_ranges(pool, static_cast<int>(p.cols()), [&](int q, RobotRange r) {
      refine_obstacle_minimum(p, obstacles, od, exact_below, r, found[q]);
    });
    for (const auto& f : found) take_if_nearer(f.s, f.robot, f.obstacle, best);
  }
  od.min_s = best.s;
  od.min_robot = best.robot;
  od.min_obstacle = best.obstacle;
}

void compute_obstacle_distances(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles,
                                ObstacleDistances& od, double exact_below) {
  ObstacleParts op;
  prepare_obstacle_distances(static_cast<int>(p.cols()), obstacles, 1, od, op);
  measure_obstacle_distances(p, obstacles, od, exact_below, RobotRange{0, static_cast<int>(p.cols())}, op, 0);
  settle_obstacle_minimum(p, obstacles, od, exact_below, op, nullptr);
}

Vector2d polygon_wall_term(const SignedDistance& sd, const PolygonWallDef& w) {
  if (sd.s >= w.H) return Vector2d::Zero();
  return w.k_w * (w.H - sd.s) * sd.n;
}

void add_polygon_wall_input(const ObstacleDistances& od, const PolygonWallDef& w, Matrix2Xd& u) {
  add_polygon_wall_input(od, w, u, RobotRange{0, static_cast<int>(od.s.cols())});
}

void add_polygon_wall_input(const ObstacleDistances& od, const PolygonWallDef& w, Matrix2Xd& u,
                            RobotRange r) {
  for (int k = 0; k < od.s.rows(); ++k)
    for (int i = r.lo; i < r.hi; ++i)
      if (od.s(k, i) < w.H) u.col(i) += polygon_wall_term({od.s(k, i), od.n[k].col(i)}, w);
}

namespace {

// What eq. 25 needs of one obstacle's gains, with sigma = sigma_per_delta delta.
struct PotentialGains {
  double k_o, sigma_o, k_theta, theta_s, sigma_per_delta, alpha;
};

PotentialGains potential_gains(const Obstacle& o, const PotentialDef& pot, double alpha, double r) {
  return {pot.k_o, pot.sigma_o, pot.k_theta, pot.theta_s, pot.k_sigma * o.size / r, alpha};
}

// Eq. 25's term for the robot at (dx, dy) from the obstacle's centre, into (ux, uy); zero where b is
// within 1e-12 of 0, the term's limit there. No branches and no libm (atan2_upper, exp_nonpositive), so
// that a loop over robots vectorises; every build does the same IEEE operations.
[[gnu::always_inline]] inline void potential_xy(double dx, double dy, const PotentialGains& g, double& ux,
                                                double& uy) {
  // Unsigned angle in [0, pi] between the heading (+x) and the robot->obstacle vector, -(dx, dy)
  // (docs/model.md).
  const double theta_go = atan2_upper(std::abs(dy), -dx);
  const double delta = std::abs(g.theta_s - theta_go);
  const double sigma = g.sigma_per_delta * delta;
  const double a = g.sigma_o + sigma, b = g.sigma_o - sigma;
  // V = k_o w exp(-(dx/a)^2 - (dy/b)^2) with w = exp(k_theta delta), as one exp. The exponent is at most
  // k_theta pi; exp_nonpositive's reduction holds up to 700 as well (tests/sim/fast_exp_test.cpp), and the
  // clamp keeps a far robot's term (skipped anyway) and an absurd k_theta's finite.
  const double ea = dx / a, eb = dy / b;
  const double v = g.k_o * exp_nonpositive(std::clamp(g.k_theta * delta - ea * ea - eb * eb, -700.0, 700.0));
  const bool live = std::abs(b) >= 1e-12;
  const double tx = g.alpha * v * (2 * dx / (a * a)), ty = g.alpha * v * (2 * dy / (b * b));
  ux = live ? tx : 0.0;
  uy = live ? ty : 0.0;
}

}  // namespace

Vector2d potential_term(const Vector2d& p, const Obstacle& o, const PotentialDef& pot, double alpha,
                        double r) {
  Vector2d term;
  potential_xy(p.x() - o.center.x(), p.y() - o.center.y(), potential_gains(o, pot, alpha, r), term.x(),
               term.y());
  return term;
}

namespace {

// Where eq. 25's term is negligible, without its atan2 and exp. sigma = (k_sigma R / r) delta runs
// between 0 and its value at delta_max, which bounds |a| and |b| from both sides; then
// q = (dx/|a|max)^2 + (dy/|b|max)^2 bounds the exponent from below and |term| <= peak sqrt(q) e^-q. Past
// skip_q that is under e^-76 (about 1e-33), far below one ulp of any input, so the term is skipped, as
// the repulsion skips pairs past its cutoff. Where a can reach 0 nothing is skipped.
struct PotentialReach {
  double inv_a2, inv_b2, skip_q;
};

// The smallest and largest |v| for v in [lo, hi].
std::pair<double, double> abs_range(double lo, double hi) {
  const double least = lo > 0 ? lo : hi < 0 ? -hi : 0.0;
  return {least, std::max(std::abs(lo), std::abs(hi))};
}

PotentialReach potential_reach(const Obstacle& o, const PotentialDef& pot, double alpha, double r) {
  const double delta_max = std::max(std::abs(pot.theta_s), std::abs(pot.theta_s - std::numbers::pi));
  const double sigma_end = (pot.k_sigma * o.size / r) * delta_max;
  const double sigma_lo = std::min(0.0, sigma_end), sigma_hi = std::max(0.0, sigma_end);
  const auto [a_min, a_max] = abs_range(pot.sigma_o + sigma_lo, pot.sigma_o + sigma_hi);
  auto [b_min, b_max] = abs_range(pot.sigma_o - sigma_hi, pot.sigma_o - sigma_lo);
  const double inf = std::numeric_limits<double>::infinity();
  if (!(a_min > 0)) return {0, 0, inf};
  b_min = std::max(b_min, 1e-12);  // below 1e-12 potential_term gives 0
  const double least = std::min(a_min, b_min), w_max = std::exp(std::max(0.0, pot.k_theta * delta_max));
  const double peak = std::abs(alpha * pot.k_o) * w_max * 2 * std::max(a_max, b_max) / (least * least);
  // sqrt(q) < e^3.4 for any q up to 80 + ln(DBL_MAX): the 80 leaves e^-76 after it.
  return {1 / (a_max * a_max), 1 / (b_max * b_max), 80 + std::log(std::max(1.0, peak))};
}

// Robots per chunk of potential_pass: a chunk with no robot within the reach (most of a big swarm, whose
// ids run along its columns) is skipped after one cheap loop.
constexpr int kPotentialChunk = 64;

// Eq. 25 of one obstacle for the robots of `range`, added to u where the reach does not rule it out: vector
// loops (AVX-512 or AVX2 where the CPU has it), the same IEEE operations in every build.
__attribute__((target_clones("avx512f", "avx2", "default"))) void potential_pass(const double* __restrict p,
                                                                                 RobotRange range, double cx,
                                                                                 double cy, PotentialGains g,
                                                                                 PotentialReach reach,
                                                                                 double* __restrict u) {
  const auto near = [&](int i) {
    const double dx = p[2 * i] - cx, dy = p[2 * i + 1] - cy;
    return dx * dx * reach.inv_a2 + dy * dy * reach.inv_b2 <= reach.skip_q;
  };
  for (int c0 = range.lo; c0 < range.hi; c0 += kPotentialChunk) {
    const int c1 = std::min(range.hi, c0 + kPotentialChunk);
    int any = 0;
    for (int i = c0; i < c1; ++i) any |= near(i);
    if (!any) continue;
    for (int i = c0; i < c1; ++i) {
      double ux, uy;
      potential_xy(p[2 * i] - cx, p[2 * i + 1] - cy, g, ux, uy);
      const bool keep = near(i);
      u[2 * i] += keep ? ux : 0.0;  // adding 0 changes no input (GCC does not vectorise a select of u)
      u[2 * i + 1] += keep ? uy : 0.0;
    }
  }
}

}  // namespace

void add_potential_input(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles, const PotentialDef& pot,
                         double alpha, double r, Matrix2Xd& u) {
  add_potential_input(p, obstacles, pot, alpha, r, u, RobotRange{0, static_cast<int>(p.cols())});
}

void add_potential_input(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles, const PotentialDef& pot,
                         double alpha, double r, Matrix2Xd& u, RobotRange range) {
  for (const Obstacle& o : obstacles)
    potential_pass(p.data(), range, o.center.x(), o.center.y(), potential_gains(o, pot, alpha, r),
                   potential_reach(o, pot, alpha, r), u.data());
}

}  // namespace polywall
