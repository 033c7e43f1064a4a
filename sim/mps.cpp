#include "sim/mps.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polywall {

using Eigen::Matrix2Xd;
using Eigen::VectorXd;
using SparseColumns = CentralSolve::Matrix;

namespace {

constexpr int kDimensions = 2;  // d of eq. 8 and 12
// The candidates' skin, in r_e: a few robots at the free surface swing by up to 0.3 d* a step between p[k]
// and p*, so a thinner skin is rebuilt every step; with this one a rebuild comes every few steps, and the
// list is about 1.7x the pairs.
constexpr double kSkin = 0.3;
// A relative residual of 1e-12 or better (docs/model.md): Eigen's tolerance is on its updated residual, so a
// tenth of it leaves room for the rounding between that and the true one.
constexpr double kCentralTolerance = 1e-13;

// The wall's virtual robots seen from (0, max(s, 0)), each as (rho_ab, s + (b + 1/2) d*): the sum over
// a and b of f(rho, dy), for the rows b within r_e.
template <class F>
double sum_over_wall_robots(double s, double r_e, double spacing, F&& f) {
  s = std::max(s, 0.0);
  if (s >= r_e) return 0;
  const int a_max = static_cast<int>(std::floor(r_e / spacing));
  double sum = 0;
  for (int b = 0;; ++b) {
    const double dy = s + (b + 0.5) * spacing;
    if (dy > r_e) break;
    for (int a = -a_max; a <= a_max; ++a) {
      const double dx = a * spacing, rho = std::sqrt(dx * dx + dy * dy);
      if (rho <= r_e) sum += f(rho, dy);
    }
  }
  return sum;
}

}  // namespace

MpsConstants mps_constants(double r_e, double spacing) {
  const int a_max = static_cast<int>(std::floor(r_e / spacing));
  double sum_w = 0, sum_r2w = 0;
  for (int a = -a_max; a <= a_max; ++a)
    for (int b = -a_max; b <= a_max; ++b) {
      if (a == 0 && b == 0) continue;
      const double r2 = (a * a + b * b) * spacing * spacing, w = mps_weight(std::sqrt(r2), r_e);
      sum_w += w;
      sum_r2w += r2 * w;
    }
  MpsConstants k;
  k.n0 = sum_w;
  k.lambda = sum_r2w / sum_w;
  k.c = 2.0 * kDimensions / (k.lambda * k.n0);
  return k;
}

double wall_number_density(double s, double r_e, double spacing) {
  return sum_over_wall_robots(s, r_e, spacing, [&](double rho, double) { return mps_weight(rho, r_e); });
}

double wall_gradient_factor(double s, double r_e, double spacing) {
  return sum_over_wall_robots(s, r_e, spacing,
                              [&](double rho, double dy) { return mps_weight(rho, r_e) / (rho * rho) * dy; });
}

void init_mps_state(const CollisionDef& def, double spacing, int robots, MpsState& st) {
  st.def = def;
  st.k = mps_constants(def.r_e, spacing);
  st.P = VectorXd::Zero(robots);  // docs/model.md: 0 at step 0
  st.P_next = VectorXd::Zero(robots);
  st.P_hat = VectorXd::Zero(robots);
  st.g = Matrix2Xd::Zero(2, robots);
  st.n = VectorXd::Zero(robots);
  st.candidates = MpsCandidates{};
  st.candidates.skin = kSkin * def.r_e;
  st.identity.resize(robots);
  for (int i = 0; i < robots; ++i) st.identity[i] = i;
  st.central.order = st.identity;
  st.central.order_age = kOrderSteps;  // computed at the first central solve
  st.central.cg.setTolerance(kCentralTolerance);
  st.totals = MpsTotals{};
}

void tentative_positions(const Matrix2Xd& p, const Matrix2Xd& u, Matrix2Xd& p_star) { p_star = p + u; }

void update_candidates(const Matrix2Xd& q, double cutoff, MpsCandidates& c) {
  const int n = static_cast<int>(q.cols());
  // Half the skin, less a margin for the rounding of the distances (sim/neighbour_grid.h).
  const double moved2 = 0.45 * c.skin * 0.45 * c.skin;
  if (c.at.cols() == n && cutoff + c.skin <= c.reach &&
      spread_since_squared(q, c.at, nullptr, moved2) <= moved2)
    return;
  c.reach = cutoff + c.skin;
  c.at = q;
  c.builds++;
  // Counted per lower robot, then placed in rows and sorted: the order of the grid's visit is lost.
  std::vector<int>& found = c.partner;
  find_pairs_within(q, c.reach, c.grid, found);
  c.row_start.assign(n + 1, 0);
  for (size_t t = 0; t < found.size(); t += 2) c.row_start[found[t] + 1]++;
  for (int i = 0; i < n; ++i) c.row_start[i + 1] += c.row_start[i];
  std::vector<int> partner(found.size() / 2), next(c.row_start.begin(), c.row_start.end() - 1);
  for (size_t t = 0; t < found.size(); t += 2) partner[next[found[t]]++] = found[t + 1];
  for (int i = 0; i < n; ++i)
    std::sort(partner.begin() + c.row_start[i], partner.begin() + c.row_start[i + 1]);
  c.partner.swap(partner);
  c.owner.resize(c.partner.size());
  for (int i = 0; i < n; ++i)
    std::fill(c.owner.begin() + c.row_start[i], c.owner.begin() + c.row_start[i + 1], i);
}

void find_mps_pairs(const Matrix2Xd& q, double r_e, MpsCandidates& c, MpsPairs& pairs) {
  update_candidates(q, r_e, c);
  const int n = static_cast<int>(q.cols());
  const double r2 = r_e * r_e;
  // Each candidate once: its weight, or -1, and a count for both of its robots.
  pairs.kept.resize(c.partner.size());
  pairs.row_start.assign(n + 1, 0);
  for (int i = 0; i < n; ++i)
    for (int t = c.row_start[i]; t < c.row_start[i + 1]; ++t) {
      const int j = c.partner[t];
      const double dx = q(0, i) - q(0, j), dy = q(1, i) - q(1, j), d2 = dx * dx + dy * dy;
      // A robot on top of another has no direction to push along.
      if (d2 > r2 || d2 == 0) {
        pairs.kept[t] = -1;
        continue;
      }
      pairs.kept[t] = mps_weight(std::sqrt(d2), r_e);
      pairs.row_start[i + 1]++;
      pairs.row_start[j + 1]++;
    }
  for (int i = 0; i < n; ++i) pairs.row_start[i + 1] += pairs.row_start[i];
  pairs.partner.resize(pairs.row_start[n]);
  pairs.w.resize(pairs.row_start[n]);
  // Row i gets its partners below i from the earlier rows, in increasing order, then its own above i.
  std::vector<int> next(pairs.row_start.begin(), pairs.row_start.end() - 1);
  for (int i = 0; i < n; ++i)
    for (int t = c.row_start[i]; t < c.row_start[i + 1]; ++t) {
      if (pairs.kept[t] < 0) continue;
      const int j = c.partner[t];
      pairs.partner[next[i]] = j;
      pairs.w[next[i]++] = pairs.kept[t];
      pairs.partner[next[j]] = i;
      pairs.w[next[j]++] = pairs.kept[t];
    }
}

void compute_elimination_order(const MpsPairs& pairs, const std::vector<int>& unknown, CentralSolve& solve) {
  const int n = static_cast<int>(unknown.size());
  std::vector<int> robot_of(n);
  int unknowns = 0;
  for (int i = 0; i < n; ++i)
    if (unknown[i] >= 0) robot_of[unknown[i]] = i, ++unknowns;
  // The unknowns' graph with its diagonal (Eigen's AMD needs it to see the graph), in compressed columns.
  SparseColumns& m = solve.pattern;
  m.resize(unknowns, unknowns);
  m.resizeNonZeros(pairs.row_start[n] + unknowns);
  Eigen::Index* rows = m.innerIndexPtr();
  int e = 0;
  for (int c = 0; c < unknowns; ++c) {
    const int i = robot_of[c];
    m.outerIndexPtr()[c] = e;
    rows[e++] = c;
    for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t)
      if (unknown[pairs.partner[t]] >= 0) rows[e++] = unknown[pairs.partner[t]];
    std::sort(rows + m.outerIndexPtr()[c], rows + e);
  }
  m.outerIndexPtr()[unknowns] = e;
  std::fill_n(m.valuePtr(), e, 1.0);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, Eigen::Index> perm;
  // Eigen's AMD itself (AMDOrdering would first add the symmetric pattern to its transpose).
  Eigen::internal::minimum_degree_ordering(m, perm);  // perm[k]: the unknown eliminated k-th
  solve.order.clear();
  for (int k = 0; k < unknowns; ++k) solve.order.push_back(robot_of[perm.indices()[k]]);
  // Free-surface robots last: the few that will be unknowns before the next order add little fill there.
  for (int i = 0; i < n; ++i)
    if (unknown[i] < 0) solve.order.push_back(i);
  solve.order_age = 0;
}

void number_density(const MpsPairs& pairs, const ObstacleDistances& od, double r_e, double spacing,
                    VectorXd& n) {
  const int robots = static_cast<int>(pairs.row_start.size()) - 1;
  n.resize(robots);
  for (int i = 0; i < robots; ++i) {
    double sum = 0;
    for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t) sum += pairs.w[t];
    for (int o = 0; o < od.s.rows(); ++o)
      if (od.s(o, i) < r_e) sum += wall_number_density(od.s(o, i), r_e, spacing);
    n[i] = sum;
  }
}

int mark_free_surface(const VectorXd& n, const MpsPairs& pairs, double beta, double n0,
                      const std::vector<int>& order, std::vector<int>& unknown) {
  unknown.assign(n.size(), -1);
  int rows = 0;
  for (const int i : order)
    if (n[i] >= beta * n0 && pairs.row_start[i + 1] > pairs.row_start[i]) unknown[i] = rows++;
  return rows;
}

void assemble_ppe(const MpsPairs& pairs, const VectorXd& n, const std::vector<int>& unknown, int unknowns,
                  const MpsConstants& k, SparseColumns& A, VectorXd& b) {
  // Robot i's equation is row unknown[i]; the matrix is symmetric, so its entries are scattered into the
  // columns row by row, in increasing rows, and each column's row indices come out sorted.
  std::vector<int> robot_of(unknowns);
  std::vector<Eigen::Index> next(unknowns + 1, 0);
  for (int i = 0; i < static_cast<int>(unknown.size()); ++i) {
    if (unknown[i] < 0) continue;
    robot_of[unknown[i]] = i;
    next[unknown[i] + 1]++;  // the diagonal
    for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t)
      if (unknown[pairs.partner[t]] >= 0) next[unknown[pairs.partner[t]] + 1]++;
  }
  for (int r = 0; r < unknowns; ++r) next[r + 1] += next[r];
  A.resize(unknowns, unknowns);
  A.resizeNonZeros(next[unknowns]);
  std::copy(next.begin(), next.end(), A.outerIndexPtr());
  Eigen::Index* rows = A.innerIndexPtr();
  double* values = A.valuePtr();
  b.resize(unknowns);
  for (int row = 0; row < unknowns; ++row) {
    const int i = robot_of[row];
    double diagonal = 0;
    for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t) {
      diagonal += k.c * pairs.w[t];
      const int col = unknown[pairs.partner[t]];
      if (col < 0) continue;  // a free-surface P_j is 0
      rows[next[col]] = row;
      values[next[col]++] = -k.c * pairs.w[t];
    }
    rows[next[row]] = row;
    values[next[row]++] = diagonal;
    b[row] = (n[i] - k.n0) / k.n0;
  }
}

int solve_ppe_central(const SparseColumns& A, const VectorXd& b, CentralSolve& s, VectorXd& x) {
  x.setZero(A.rows());
  if (A.rows() == 0) return 0;
  s.factor.compute(A);
  const bool factorized = s.factor.info() == Eigen::Success;
  if (factorized) {
    x = s.factor.solve(b);
    if (relative_residual(A, x, b) <= kCentralTolerance) return 0;
  }
  // Rounding left too much, or the system is singular (a cluster of unknowns with no free surface around
  // it): conjugate gradients from there.
  s.cg.compute(A);
  x = s.cg.solveWithGuess(b, factorized ? x : VectorXd::Zero(A.rows()));
  return static_cast<int>(s.cg.iterations());
}

void jacobi_sweeps(const MpsPairs& pairs, const VectorXd& n, const std::vector<int>& unknown,
                   const MpsConstants& k, int rounds, VectorXd& P, VectorXd& next) {
  const int robots = static_cast<int>(n.size());
  // What each robot knows of itself before any message: (n_i - n0) / n0 and c sum_j w_ij.
  VectorXd own(robots), diagonal(robots);
  for (int i = 0; i < robots; ++i) {
    if (unknown[i] < 0) {
      P[i] = 0;
      continue;
    }
    double sum_w = 0;
    for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t) sum_w += pairs.w[t];
    own[i] = (n[i] - k.n0) / k.n0;
    diagonal[i] = k.c * sum_w;
  }
  next = P;
  for (int round = 0; round < rounds; ++round) {
    // Each robot, from the pressures its neighbours sent in this round's exchange.
    for (int i = 0; i < robots; ++i) {
      if (unknown[i] < 0) continue;
      double sum_wp = 0;
      for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t)
        sum_wp += pairs.w[t] * P[pairs.partner[t]];  // a free-surface neighbour sends 0
      next[i] = (own[i] + k.c * sum_wp) / diagonal[i];
    }
    P.swap(next);
  }
}

double relative_residual(const SparseColumns& A, const VectorXd& x, const VectorXd& b) {
  if (A.rows() == 0) return 0;
  const double r = (A * x - b).norm(), nb = b.norm();
  return nb > 0 ? r / nb : r;
}

double ppe_residual(const MpsPairs& pairs, const VectorXd& n, const std::vector<int>& unknown,
                    const MpsConstants& k, const VectorXd& P) {
  double r2 = 0, b2 = 0;
  for (int i = 0; i < static_cast<int>(unknown.size()); ++i) {
    if (unknown[i] < 0) continue;
    double sum = 0;
    for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t)
      sum += pairs.w[t] * (P[i] - (unknown[pairs.partner[t]] >= 0 ? P[pairs.partner[t]] : 0.0));
    const double b = (n[i] - k.n0) / k.n0, r = k.c * sum - b;
    r2 += r * r;
    b2 += b * b;
  }
  return b2 > 0 ? std::sqrt(r2 / b2) : std::sqrt(r2);
}

void clamp_pressure(VectorXd& P) { P = P.cwiseMax(0.0); }

void least_neighbour_pressure(const MpsPairs& pairs, const VectorXd& P, VectorXd& P_hat) {
  const int robots = static_cast<int>(P.size());
  P_hat.resize(robots);
  for (int i = 0; i < robots; ++i) {
    double least = P[i];
    for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t)
      least = std::min(least, P[pairs.partner[t]]);
    P_hat[i] = least;
  }
}

void pressure_gradient(const Matrix2Xd& q, const MpsPairs& pairs, const VectorXd& P, const VectorXd& P_hat,
                       const ObstacleDistances& od, double r_e, double spacing, double n0, Matrix2Xd& g) {
  const int robots = static_cast<int>(P.size());
  g.resize(2, robots);
  for (int i = 0; i < robots; ++i) {
    Eigen::Vector2d sum(0, 0);
    for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t) {
      const int j = pairs.partner[t];
      const Eigen::Vector2d d = q.col(j) - q.col(i);
      sum += (P[j] - P_hat[i]) * pairs.w[t] / d.squaredNorm() * d;
    }
    // The mirrored wall robots hold P_i; they push along the wall's outward normal.
    for (int o = 0; o < od.s.rows(); ++o)
      if (od.s(o, i) < r_e)
        sum -= (P[i] - P_hat[i]) * wall_gradient_factor(od.s(o, i), r_e, spacing) * od.n[o].col(i);
    g.col(i) = (kDimensions / n0) * sum;
  }
}

void relax(const Matrix2Xd& g, double gamma, Matrix2Xd& u) { u -= gamma * g; }

void add_mps_pressure_input(const Matrix2Xd& p, const std::vector<Obstacle>& obstacles, double spacing,
                            Matrix2Xd& u, MpsState& st) {
  const CollisionDef& def = st.def;
  tentative_positions(p, u, st.p_star);
  find_mps_pairs(st.p_star, def.r_e, st.candidates, st.pairs);
  compute_obstacle_distances(st.p_star, obstacles, st.od, def.r_e);  // exact below r_e
  number_density(st.pairs, st.od, def.r_e, spacing, st.n);
  if (def.solver == PressureSolver::central) {
    int unknowns = mark_free_surface(st.n, st.pairs, def.beta, st.k.n0, st.central.order, st.unknown);
    if (st.central.order_age >= kOrderSteps) {
      compute_elimination_order(st.pairs, st.unknown, st.central);
      unknowns = mark_free_surface(st.n, st.pairs, def.beta, st.k.n0, st.central.order, st.unknown);
    }
    st.central.order_age++;
    assemble_ppe(st.pairs, st.n, st.unknown, unknowns, st.k, st.A, st.b);
    st.iterations = solve_ppe_central(st.A, st.b, st.central, st.x);
    for (int i = 0; i < static_cast<int>(st.unknown.size()); ++i)
      st.P[i] = st.unknown[i] >= 0 ? st.x[st.unknown[i]] : 0.0;
  } else {
    mark_free_surface(st.n, st.pairs, def.beta, st.k.n0, st.identity, st.unknown);
    jacobi_sweeps(st.pairs, st.n, st.unknown, st.k, def.rounds, st.P, st.P_next);
    st.iterations = def.rounds;
  }
  st.residual = ppe_residual(st.pairs, st.n, st.unknown, st.k, st.P);
  clamp_pressure(st.P);
  least_neighbour_pressure(st.pairs, st.P, st.P_hat);
  pressure_gradient(st.p_star, st.pairs, st.P, st.P_hat, st.od, def.r_e, spacing, st.k.n0, st.g);
  relax(st.g, def.relaxation, u);

  MpsTotals& t = st.totals;
  t.steps++;
  t.residual_sum += st.residual;
  t.residual_max = std::max(t.residual_max, st.residual);
  t.free_surface_sum += static_cast<double>(std::count(st.unknown.begin(), st.unknown.end(), -1));
  t.iterations_sum += st.iterations;
  if (!st.unknown.empty())
    t.neighbours_sum += static_cast<double>(st.pairs.partner.size()) / static_cast<double>(st.unknown.size());
}

void measure_pairs(const Matrix2Xd& p, double reach, double collision_distance, MpsCandidates& c,
                   PairStats& stats, std::vector<char>& collided) {
  update_candidates(p, reach, c);
  const double reach2 = reach * reach, col2 = collision_distance * collision_distance;
  stats = PairStats{std::numeric_limits<double>::infinity(), -1, -1, 0};
  // The pairs come in increasing (i, j): the first of equally close pairs is the lowest, as the Gaussian's
  // pass keeps it. One flat loop over them (owner beside partner): a robot's few pairs make the inner loop
  // of a loop over robots a branch mispredicted at almost every robot. The closest is kept as its index t,
  // the pair read back once at the end.
  const double* q = p.data();  // x at 2i, y at 2i + 1
  const int* owner = c.owner.data();
  const int* partner = c.partner.data();
  const int pairs = static_cast<int>(c.partner.size());
  double least = stats.min_d2;
  int closest = -1;
  long long hits = 0;
  for (int t = 0; t < pairs; ++t) {
    const int i = owner[t], j = partner[t];
    const double dx = q[2 * i] - q[2 * j], dy = q[2 * i + 1] - q[2 * j + 1], d2 = dx * dx + dy * dy;
    if (d2 > reach2) continue;
    if (d2 < least) least = d2, closest = t;
    if (d2 < col2) {
      hits++;
      collided[i] = collided[j] = 1;
    }
  }
  stats.collisions = hits;
  if (closest >= 0) stats.min_d2 = least, stats.min_i = owner[closest], stats.min_j = partner[closest];
}

void write_pressure_metrics(const MpsState& st, Metrics& m) {
  const MpsTotals& t = st.totals;
  const double steps = std::max(1, t.steps);
  m.has_pressure = true;
  m.pressure_residual_mean = t.residual_sum / steps;
  m.pressure_residual_max = t.residual_max;
  m.free_surface_mean = t.free_surface_sum / steps;
  m.solver_iterations_mean = t.iterations_sum / steps;
  // A central solve gathers every robot's pairs in one place: no robot-to-robot exchange to count.
  m.messages_per_robot = st.def.solver == PressureSolver::distributed
                             ? st.def.rounds * t.neighbours_sum / steps
                             : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace polywall
