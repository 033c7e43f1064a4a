#include "sim/mps.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polywall {

using Eigen::Matrix2Xd;
using Eigen::VectorXd;
using SparseRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;

namespace {

constexpr int kDimensions = 2;  // d of eq. 8 and 12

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

double mps_weight(double r, double r_e) {
  if (r > r_e) return 0;
  const double t = 1 - r / r_e;
  return t * t;
}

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
  st.P = VectorXd::Zero(robots);  // MODEL.md: 0 at step 0
  st.P_next = VectorXd::Zero(robots);
  st.solved = VectorXd::Zero(robots);
  st.P_hat = VectorXd::Zero(robots);
  st.g = Matrix2Xd::Zero(2, robots);
  st.n = VectorXd::Zero(robots);
  // A relative residual of 1e-12 or better (MODEL.md): Eigen's tolerance is on its updated residual, so a
  // tenth of it leaves room for the rounding between that and the true one.
  st.cg.setTolerance(1e-13);
  st.totals = MpsTotals{};
}

void tentative_positions(const Matrix2Xd& p, const Matrix2Xd& u, Matrix2Xd& p_star) { p_star = p + u; }

void find_mps_pairs(const Matrix2Xd& q, double r_e, NeighbourGrid& g, MpsPairs& pairs) {
  build_neighbour_grid(q, r_e, g);
  const int n = static_cast<int>(q.cols());
  const double r2 = r_e * r_e;
  std::vector<int>& found = pairs.found;
  found.clear();
  for_each_candidate_pair(g, [&](int a, int b) {
    const double dx = g.sorted(0, a) - g.sorted(0, b), dy = g.sorted(1, a) - g.sorted(1, b);
    const double d2 = dx * dx + dy * dy;
    if (d2 > r2 || d2 == 0) return;  // a robot on top of another has no direction to push along
    found.push_back(g.order[a]);
    found.push_back(g.order[b]);
  });
  pairs.row_start.assign(n + 1, 0);
  for (size_t t = 0; t < found.size(); t += 2)
    pairs.row_start[found[t] + 1]++, pairs.row_start[found[t + 1] + 1]++;
  for (int i = 0; i < n; ++i) pairs.row_start[i + 1] += pairs.row_start[i];
  pairs.partner.resize(found.size());
  pairs.w.resize(found.size());
  std::vector<int> next(pairs.row_start.begin(), pairs.row_start.end() - 1);
  for (size_t t = 0; t < found.size(); t += 2) {
    pairs.partner[next[found[t]]++] = found[t + 1];
    pairs.partner[next[found[t + 1]]++] = found[t];
  }
  for (int i = 0; i < n; ++i) {
    const int t0 = pairs.row_start[i], t1 = pairs.row_start[i + 1];
    std::sort(pairs.partner.begin() + t0, pairs.partner.begin() + t1);
    for (int t = t0; t < t1; ++t) pairs.w[t] = mps_weight((q.col(i) - q.col(pairs.partner[t])).norm(), r_e);
  }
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
                      std::vector<int>& unknown) {
  const int robots = static_cast<int>(n.size());
  unknown.assign(robots, -1);
  int rows = 0;
  for (int i = 0; i < robots; ++i)
    if (n[i] >= beta * n0 && pairs.row_start[i + 1] > pairs.row_start[i]) unknown[i] = rows++;
  return rows;
}

void assemble_ppe(const MpsPairs& pairs, const VectorXd& n, const std::vector<int>& unknown, int unknowns,
                  const MpsConstants& k, std::vector<Eigen::Triplet<double>>& triplets, SparseRows& A,
                  VectorXd& b) {
  triplets.clear();
  b.resize(unknowns);
  for (int i = 0; i < static_cast<int>(unknown.size()); ++i) {
    const int row = unknown[i];
    if (row < 0) continue;
    double diagonal = 0;
    for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t) {
      diagonal += k.c * pairs.w[t];
      const int col = unknown[pairs.partner[t]];
      if (col >= 0) triplets.emplace_back(row, col, -k.c * pairs.w[t]);  // a free-surface P_j is 0
    }
    triplets.emplace_back(row, row, diagonal);
    b[row] = (n[i] - k.n0) / k.n0;
  }
  A.resize(unknowns, unknowns);
  A.setFromTriplets(triplets.begin(), triplets.end());
}

int solve_ppe_central(const SparseRows& A, const VectorXd& b,
                      Eigen::ConjugateGradient<SparseRows, Eigen::Lower | Eigen::Upper>& cg, VectorXd& x) {
  if (A.rows() == 0) return 0;
  cg.compute(A);
  x = cg.solveWithGuess(b, x);
  return static_cast<int>(cg.iterations());
}

void jacobi_sweeps(const MpsPairs& pairs, const VectorXd& n, const std::vector<int>& unknown,
                   const MpsConstants& k, int rounds, VectorXd& P, VectorXd& next) {
  const int robots = static_cast<int>(n.size());
  for (int i = 0; i < robots; ++i)
    if (unknown[i] < 0) P[i] = 0;
  next = P;
  for (int round = 0; round < rounds; ++round) {
    // Each robot, from the pressures its neighbours sent in this round's exchange.
    for (int i = 0; i < robots; ++i) {
      if (unknown[i] < 0) continue;
      double sum_w = 0, sum_wp = 0;
      for (int t = pairs.row_start[i]; t < pairs.row_start[i + 1]; ++t) {
        sum_w += pairs.w[t];
        sum_wp += pairs.w[t] * P[pairs.partner[t]];  // a free-surface neighbour sends 0
      }
      next[i] = ((n[i] - k.n0) / k.n0 + k.c * sum_wp) / (k.c * sum_w);
    }
    P.swap(next);
  }
}

double relative_residual(const SparseRows& A, const VectorXd& x, const VectorXd& b) {
  if (A.rows() == 0) return 0;
  const double r = (A * x - b).norm(), nb = b.norm();
  return nb > 0 ? r / nb : r;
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
  find_mps_pairs(st.p_star, def.r_e, st.grid, st.pairs);
  compute_obstacle_distances(st.p_star, obstacles, st.od, def.r_e);  // exact below r_e
  number_density(st.pairs, st.od, def.r_e, spacing, st.n);
  const int unknowns = mark_free_surface(st.n, st.pairs, def.beta, st.k.n0, st.unknown);
  assemble_ppe(st.pairs, st.n, st.unknown, unknowns, st.k, st.triplets, st.A, st.b);
  if (def.solver == PressureSolver::central) {
    // The previous step's solution, unclamped, is a close start: CG needs a few dozen iterations.
    st.x.resize(unknowns);
    for (int i = 0; i < static_cast<int>(st.unknown.size()); ++i)
      if (st.unknown[i] >= 0) st.x[st.unknown[i]] = st.solved[i];
    st.iterations = solve_ppe_central(st.A, st.b, st.cg, st.x);
    st.P.setZero();
    for (int i = 0; i < static_cast<int>(st.unknown.size()); ++i)
      if (st.unknown[i] >= 0) st.P[i] = st.x[st.unknown[i]];
    st.solved = st.P;
  } else {
    jacobi_sweeps(st.pairs, st.n, st.unknown, st.k, def.rounds, st.P, st.P_next);
    st.iterations = def.rounds;
    st.x.resize(unknowns);
    for (int i = 0; i < static_cast<int>(st.unknown.size()); ++i)
      if (st.unknown[i] >= 0) st.x[st.unknown[i]] = st.P[i];
  }
  st.residual = relative_residual(st.A, st.x, st.b);
  clamp_pressure(st.P);
  least_neighbour_pressure(st.pairs, st.P, st.P_hat);
  pressure_gradient(st.p_star, st.pairs, st.P, st.P_hat, st.od, def.r_e, spacing, st.k.n0, st.g);
  relax(st.g, def.relaxation, u);

  MpsTotals& t = st.totals;
  t.steps++;
  t.residual_sum += st.residual;
  t.residual_max = std::max(t.residual_max, st.residual);
  t.free_surface_sum += static_cast<double>(st.unknown.size()) - unknowns;
  t.iterations_sum += st.iterations;
  if (!st.unknown.empty())
    t.neighbours_sum += static_cast<double>(st.pairs.partner.size()) / static_cast<double>(st.unknown.size());
}

void measure_pairs(const Matrix2Xd& p, double reach, double collision_distance, NeighbourGrid& g,
                   PairStats& stats, std::vector<char>& collided) {
  build_neighbour_grid(p, reach, g);
  const double reach2 = reach * reach, col2 = collision_distance * collision_distance;
  stats = PairStats{std::numeric_limits<double>::infinity(), -1, -1, 0};
  for_each_candidate_pair(g, [&](int a, int b) {
    const double dx = g.sorted(0, a) - g.sorted(0, b), dy = g.sorted(1, a) - g.sorted(1, b);
    const double d2 = dx * dx + dy * dy;
    if (d2 > reach2) return;
    const int i = std::min(g.order[a], g.order[b]), j = std::max(g.order[a], g.order[b]);
    // The lowest (i, j) on a tie, as the Gaussian's pass keeps it.
    if (d2 < stats.min_d2 ||
        (d2 == stats.min_d2 && (i < stats.min_i || (i == stats.min_i && j < stats.min_j)))) {
      stats.min_d2 = d2;
      stats.min_i = i;
      stats.min_j = j;
    }
    if (d2 < col2) {
      stats.collisions++;
      collided[i] = collided[j] = 1;
    }
  });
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
