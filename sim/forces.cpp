#include "sim/forces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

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

// Pairs per block of the repulsion pass: three scratch arrays of this many doubles fit in L1.
constexpr int kBlockPairs = 512;

// gain exp(-|d|^2 / sigma_c^2) for d = (dx, dy): the one expression every pass uses, so that a pair's
// term has the same bits wherever it is summed.
inline double repulsion_weight(double dx, double dy, double gain, double inv_s2) {
  return gain * exp_nonpositive(std::max(-700.0, -(dx * dx + dy * dy) * inv_s2));
}

// k_i = repulsion_weight over the kept pairs: one vector loop, and on a CPU with AVX-512 or AVX2 the loader
// picks an 8- or 4-lane build of it. All builds do the same IEEE operations in the same order (no FMA
// contraction: sim/CMakeLists.txt), so the bits do not depend on the CPU. Kept pairs are within the 6 sigma_c
// cutoff, so the argument stays in [-36, 0], far inside exp_nonpositive's domain.
__attribute__((target_clones("avx512f", "avx2", "default"))) void repulsion_kernel(
    const double* dx, const double* dy, double* k, size_t m, double gain, double inv_s2) {
  for (size_t i = 0; i < m; ++i) k[i] = repulsion_weight(dx[i], dy[i], gain, inv_s2);
}

// Every pair closer than `radius`, through the cell grid, filed under its lower robot index by counting
// sort; within a row the grid's (deterministic) order is kept.
void build_pair_list(const Matrix2Xd& p, double radius, PairList& list) {
  NeighbourGrid& g = list.grid;
  build_neighbour_grid(p, radius, g);
  const double r2 = radius * radius;
  const double* q = g.sorted.data();
  const int n = static_cast<int>(p.cols());
  std::vector<int>& found = list.found;
  found.clear();
  for_each_candidate_pair(g, [&](int a, int b) {
    const double dx = q[2 * a] - q[2 * b], dy = q[2 * a + 1] - q[2 * b + 1];
    if (dx * dx + dy * dy > r2) return;
    found.push_back(std::min(g.order[a], g.order[b]));
    found.push_back(std::max(g.order[a], g.order[b]));
  });
  list.row_start.assign(n + 1, 0);
  for (size_t t = 0; t < found.size(); t += 2) list.row_start[found[t] + 1]++;
  for (int a = 0; a < n; ++a) list.row_start[a + 1] += list.row_start[a];
  list.partner.resize(found.size() / 2);
  std::vector<int> next(list.row_start.begin(), list.row_start.end() - 1);  // each row's fill position
  for (size_t t = 0; t < found.size(); t += 2) list.partner[next[found[t]]++] = found[t + 1];
  list.built_at = p;
  list.radius = radius;
}

// Parts of near-equal pair counts, and the pairs each part takes from earlier parts' rows.
void split_pair_list(int parts, PairList& list) {
  const int n = static_cast<int>(list.row_start.size()) - 1;
  const long long m = static_cast<long long>(list.partner.size());
  list.part_start.assign(parts + 1, n);
  list.part_start[0] = 0;
  for (int q = 1; q < parts; ++q) {
    const auto at =
        std::lower_bound(list.row_start.begin(), list.row_start.end(), static_cast<int>(m * q / parts));
    list.part_start[q] = std::max(list.part_start[q - 1], static_cast<int>(at - list.row_start.begin()));
  }
  list.foreign.assign(parts, {});
  if (parts == 1) return;
  for (int q = 0; q < parts; ++q)
    for (int a = list.part_start[q]; a < list.part_start[q + 1]; ++a)
      for (int t = list.row_start[a]; t < list.row_start[a + 1]; ++t) {
        const int b = list.partner[t];
        if (b < list.part_start[q + 1]) continue;
        const int owner =
            static_cast<int>(std::upper_bound(list.part_start.begin(), list.part_start.end(), b) -
                             list.part_start.begin() - 1);
        list.foreign[owner].push_back(a);
        list.foreign[owner].push_back(b);
      }
}

// Robots moving together keep their distances: the list stays valid while every robot's displacement since
// the build differs from one common vector c by at most half the skin, since then no distance has shrunk
// by more than the skin. c is the centre of the displacements' bounding box, which makes the largest
// difference as small as such a c can make it per axis. Minimum and maximum do not depend on the order
// they are taken in, so the answer is the same for any split.
bool pair_list_stale(const Matrix2Xd& p, double radius, double skin, const PairList& list, StepPool* pool) {
  if (list.radius != radius || list.built_at.cols() != p.cols()) return true;
  const int n = static_cast<int>(p.cols()), parts = pool ? pool->size() : 1;
  const double inf = std::numeric_limits<double>::infinity();
  const double *q = p.data(), *b = list.built_at.data();  // x at 2i, y at 2i + 1
  // Per part: the largest and the negated smallest displacement along x and y.
  std::vector<std::array<double, 4>> box(parts, {-inf, -inf, -inf, -inf});
  for_ranges(pool, n, [&](int part, RobotRange r) {
    auto& m = box[part];
    for (int i = r.lo; i < r.hi; ++i) {
      const double dx = q[2 * i] - b[2 * i], dy = q[2 * i + 1] - b[2 * i + 1];
      m = {std::max(m[0], dx), std::max(m[1], dy), std::max(m[2], -dx), std::max(m[3], -dy)};
    }
  });
  std::array<double, 4> all = box[0];
  for (const auto& m : box)
    for (int k = 0; k < 4; ++k) all[k] = std::max(all[k], m[k]);
  const double cx = 0.5 * (all[0] - all[2]), cy = 0.5 * (all[1] - all[3]);
  std::vector<double> worst(parts, 0.0);
  for_ranges(pool, n, [&](int part, RobotRange r) {
    double w = 0;
    for (int i = r.lo; i < r.hi; ++i) {
      const double dx = q[2 * i] - b[2 * i] - cx, dy = q[2 * i + 1] - b[2 * i + 1] - cy;
      w = std::max(w, dx * dx + dy * dy);
    }
    worst[part] = w;
  });
  return *std::max_element(worst.begin(), worst.end()) > 0.25 * skin * skin;
}

}  // namespace

void update_pair_list(const Matrix2Xd& p, const ControlDef& c, double collision_distance, int parts,
                      PairList& list, StepPool* pool) {
  const double cut = repulsion_cutoff(c), skin = kPairListSkinSigmas * c.sigma_c;
  const double reach = std::max(cut, collision_distance);
  const bool stale = pair_list_stale(p, reach + skin, skin, list, pool);
  if (stale) build_pair_list(p, reach + skin, list);
  if (stale || static_cast<int>(list.part_start.size()) != parts + 1) split_pair_list(parts, list);
  list.scratch.resize(parts);
}

void merge_pair_stats(PairStats& into, const PairStats& part) {
  if (part.min_d2 < into.min_d2 ||
      (part.min_d2 == into.min_d2 && std::pair(part.min_i, part.min_j) < std::pair(into.min_i, into.min_j)))
    into.min_d2 = part.min_d2, into.min_i = part.min_i, into.min_j = part.min_j;
  into.collisions += part.collisions;
}

void add_repulsion_input(const Matrix2Xd& p, const ControlDef& c, double collision_distance, Matrix2Xd& u,
                         PairStats& stats, std::vector<char>& collided, PairList& list) {
  update_pair_list(p, c, collision_distance, 1, list);
  add_repulsion_input(p, c, collision_distance, u, stats, collided, list, 0);
}

void add_repulsion_input(const Matrix2Xd& p, const ControlDef& c, double collision_distance, Matrix2Xd& u,
                         PairStats& stats, std::vector<char>& collided, PairList& list, int part) {
  const double cut = repulsion_cutoff(c), reach = std::max(cut, collision_distance);
  const double inv_s2 = 1.0 / (c.sigma_c * c.sigma_c), gain = c.alpha * 2 * c.k_c * inv_s2;
  // Every listed pair is measured for the metrics; only those within the cutoff (so within S) get a term.
  const double cut2 = cut * cut, col2 = collision_distance * collision_distance;
  stats = PairStats{};
  stats.min_d2 = std::numeric_limits<double>::infinity();
  const int lo = list.part_start[part], hi = list.part_start[part + 1];
  const int* start = list.row_start.data();
  const int* partner = list.partner.data();
  const double* x = p.data();  // x of robot a at 2a, y at 2a + 1
  double* f = u.data();
  // First the pairs from earlier parts' rows, in row order: the whole pass adds them to this part's
  // robots before any of this part's rows. Their rows' parts count them for the metrics.
  const std::vector<int>& foreign = list.foreign[part];
  for (size_t t = 0; t < foreign.size(); t += 2) {
    const int a = foreign[t], b = foreign[t + 1];
    const double ex = x[2 * a] - x[2 * b], ey = x[2 * a + 1] - x[2 * b + 1], d2 = ex * ex + ey * ey;
    if (d2 < col2) collided[b] = 1;
    if (d2 > cut2) continue;
    const double w = repulsion_weight(ex, ey, gain, inv_s2);
    f[2 * b] -= w * ex;
    f[2 * b + 1] -= w * ey;
  }
  PairScratch& s = list.scratch[part];
  double near2 = std::numeric_limits<double>::infinity();  // max(stats.min_d2, col2)
  for (int a0 = lo; a0 < hi;) {
    // A block of whole rows, about kBlockPairs pairs, in three passes over the part's scratch, which stays
    // in L1: gather and measure the pairs, keeping those within the cutoff; weigh them (the vector
    // kernel); add their terms.
    int a1 = a0;
    while (a1 < hi && start[a1] - start[a0] < kBlockPairs) ++a1;
    const int t0 = start[a0];
    if (static_cast<int>(s.dx.size()) < start[a1] - t0)
      for (auto* v : {&s.dx, &s.dy, &s.k}) v->resize(start[a1] - t0);
    s.kept.resize(std::max(s.kept.size(), s.dx.size()));
    s.kept_end.resize(std::max(s.kept_end.size(), static_cast<size_t>(a1 - a0)));
    double *dx = s.dx.data(), *dy = s.dy.data(), *k = s.k.data();
    int *kept = s.kept.data(), *kept_end = s.kept_end.data();
    int w = 0;
    for (int a = a0; a < a1; ++a) {
      const double xa = x[2 * a], ya = x[2 * a + 1];
      for (int t = start[a]; t < start[a + 1]; ++t) {
        const int b = partner[t];
        const double ex = xa - x[2 * b], ey = ya - x[2 * b + 1], d2 = ex * ex + ey * ey;
        // One test, rarely true once a close pair is known: a new closest pair or a collision. Rows come
        // in increasing a, so on a tie the lowest (a, b) stays.
        if (d2 <= near2) {
          if (d2 <= stats.min_d2 && (d2 < stats.min_d2 || (a == stats.min_i && b < stats.min_j))) {
            stats.min_d2 = d2;
            stats.min_i = a;  // rows hold the lower index
            stats.min_j = b;
            near2 = std::max(d2, col2);
          }
          if (d2 < col2) {
            stats.collisions++;
            collided[a] = 1;
            if (b < hi) collided[b] = 1;  // else b's part marks it
          }
        }
        dx[w] = ex;
        dy[w] = ey;
        kept[w] = b;
        w += d2 <= cut2;  // no branch: which pairs go is unpredictable
      }
      kept_end[a - a0] = w;
    }
    repulsion_kernel(dx, dy, k, static_cast<size_t>(w), gain, inv_s2);
    for (int a = a0, t = 0; a < a1; ++a) {
      double fx = 0, fy = 0;  // robot a's share, stored once after its row
      for (; t < kept_end[a - a0]; ++t) {
        const int b = kept[t];
        const double ex = k[t] * dx[t], ey = k[t] * dy[t];
        fx += ex;
        fy += ey;
        if (b >= hi) continue;  // a later part's robot: that part adds this term itself
        f[2 * b] -= ex;
        f[2 * b + 1] -= ey;
      }
      f[2 * a] += fx;
      f[2 * a + 1] += fy;
    }
    a0 = a1;
  }
  // Every pair within `reach` is listed; a farther one is not "near".
  if (stats.min_d2 > reach * reach) stats = PairStats{std::numeric_limits<double>::infinity(), -1, -1, 0};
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

Vector2d potential_term(const Vector2d& p, const Obstacle& o, const PotentialDef& pot, double alpha,
                        double r) {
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

}  // namespace

void add_potential_input(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles, const PotentialDef& pot,
                         double alpha, double r, Matrix2Xd& u) {
  add_potential_input(p, obstacles, pot, alpha, r, u, RobotRange{0, static_cast<int>(p.cols())});
}

void add_potential_input(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles, const PotentialDef& pot,
                         double alpha, double r, Matrix2Xd& u, RobotRange range) {
  for (const Obstacle& o : obstacles) {
    const PotentialReach reach = potential_reach(o, pot, alpha, r);
    for (int i = range.lo; i < range.hi; ++i) {
      const double dx = p(0, i) - o.center.x(), dy = p(1, i) - o.center.y();
      if (dx * dx * reach.inv_a2 + dy * dy * reach.inv_b2 > reach.skip_q) continue;
      u.col(i) += potential_term(p.col(i), o, pot, alpha, r);
    }
  }
}

}  // namespace polywall
