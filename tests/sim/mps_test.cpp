// The MPS pressure of docs/model.md's extension, step by step: the constants against an independent
// implementation, the PPE against a dense system built from docs/model.md's text, the distributed solve
// against the central one, the free surface, and one whole step on three robots worked out by hand.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/mps.h"

namespace polywall {
namespace {

using Eigen::Matrix2Xd;
using Eigen::VectorXd;

constexpr double kIssueTol = 1e-6;   // the independent implementation's figures carry 6 decimals
constexpr double kSolveTol = 1e-10;  // two exact solves of one well-conditioned system
constexpr double kHandTol = 1e-9;    // hand values below carry 10 or more digits

// A polygon wall whose top edge is the line y = 0 from x = -10 to 10.
Obstacle floor_wall() {
  Obstacle o;
  o.name = "floor";
  o.type = ObstacleType::polygon;
  o.vertices = {{-10, -5}, {10, -5}, {10, 0}, {-10, 0}};
  o.center = {0, -2.5};
  o.size = 10;
  return o;
}

CollisionDef mps_def(PressureSolver solver, int rounds = 5) {
  CollisionDef d;
  d.law = CollisionLaw::mps;
  d.solver = solver;
  d.rounds = rounds;
  return d;  // r_e 2.1, beta 0.97, relaxation 0.3: docs/model.md's defaults for d* = 1
}

TEST(MpsConstants, MatchTheIndependentImplementation) {
  const MpsConstants k = mps_constants(2.1, 1.0);
  EXPECT_NEAR(k.n0, 1.533155, kIssueTol);
  EXPECT_NEAR(k.lambda, 1.295984, kIssueTol);
  EXPECT_NEAR(k.c, 4 / (k.lambda * k.n0), 1e-15);  // 2d / (lambda n0), d = 2
  EXPECT_NEAR(wall_number_density(0.5, 2.1, 1.0), 0.489933, kIssueTol);
  EXPECT_NEAR(wall_number_density(0.0, 2.1, 1.0), 1.140171, kIssueTol);
  EXPECT_EQ(wall_number_density(1.6, 2.1, 1.0), 0.0);  // the nearest virtual robot is at 2.1: w = 0
  EXPECT_NEAR(wall_gradient_factor(0.5, 2.1, 1.0), 0.382155, kIssueTol);
  EXPECT_NEAR(wall_gradient_factor(0.25, 2.1, 1.0), 0.725565, kIssueTol);
}

TEST(MpsConstants, AWallAtHalfASpacingIsTheLatticesMissingHalf) {
  // Physical check of Z: a lattice row d*/2 above the wall sees the virtual robots exactly where its lower
  // half-lattice would be, so n0 = (upper half + own row) + Z(d*/2). The upper half and own row are the
  // lattice points with b >= 0 (but the origin).
  for (double re : {1.5, 2.1, 3.3}) {
    double upper = 0;
    for (int a = -4; a <= 4; ++a)
      for (int b = 0; b <= 4; ++b)
        if (a || b) upper += mps_weight(std::hypot(a, b), re);
    EXPECT_NEAR(upper + wall_number_density(0.5, re, 1.0), mps_constants(re, 1.0).n0, 1e-12) << re;
  }
  EXPECT_EQ(wall_number_density(-0.3, 2.1, 1.0), wall_number_density(0.0, 2.1, 1.0));  // max(s, 0)
  EXPECT_EQ(wall_number_density(2.5, 2.1, 1.0), 0.0);
  EXPECT_EQ(wall_gradient_factor(2.5, 2.1, 1.0), 0.0);
}

// Eight hand-placed robots: a tight hexagon of seven 0.6 apart (its robots are all dense enough to be
// unknowns) and one 0.9 beyond its right corner, which is free surface and keeps the system regular,
// all 0.4 above the floor wall, so that Z enters every n_i.
Matrix2Xd eight_robots() {
  Matrix2Xd p(2, 8);
  const double h = 0.6 * std::sqrt(3.0) / 2;
  p << 0, 0.6, 0.3, -0.3, -0.6, -0.3, 0.3, 1.5,  //
      1, 1, 1 + h, 1 + h, 1, 1 - h, 1 - h, 1;    // the lowest robots 1 - h = 0.48 above the wall
  return p;
}

struct Prepared {
  MpsState st;
  int unknowns = 0;
};

// Steps 2-5 of the pass on positions q (no inputs: p* = q).
void prepare(const Matrix2Xd& q, const std::vector<Obstacle>& obstacles, Prepared& out) {
  MpsState& st = out.st;
  init_mps_state(mps_def(PressureSolver::central), 1.0, static_cast<int>(q.cols()), st);
  find_mps_pairs(q, st.def.r_e, st.candidates, st.pairs);
  compute_obstacle_distances(q, obstacles, st.od, st.def.r_e);
  number_density(st.pairs, st.od, st.def.r_e, 1.0, st.n);
  out.unknowns = mark_free_surface(st.n, st.pairs, st.def.beta, st.k.n0, st.identity, st.unknown);
  assemble_ppe(st.pairs, st.n, st.unknown, out.unknowns, st.k, st.A, st.b);
}

TEST(MpsPpe, TheSparseSystemIsTheDenseOneOfModelMd) {
  const Matrix2Xd q = eight_robots();
  Prepared pr;
  prepare(q, {floor_wall()}, pr);
  MpsState& st = pr.st;
  // The dense system, straight from docs/model.md's text: every pair, w = (1 - r/r_e)^2, n_i with Z of the
  // floor at s = y, free surface below beta n0, then c sum_j w_ij (P_i - P_j) = (n_i - n0) / n0.
  const int n = 8;
  const double re = 2.1, n0 = st.k.n0, c = 4 / (st.k.lambda * n0);
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double r = (q.col(i) - q.col(j)).norm();
      if (i != j && r <= re) W(i, j) = (1 - r / re) * (1 - r / re);
    }
  std::vector<int> rows;  // robot of each unknown
  VectorXd dens(n);
  for (int i = 0; i < n; ++i) {
    dens[i] = W.row(i).sum() + wall_number_density(q(1, i), re, 1.0);
    if (dens[i] >= 0.97 * n0) rows.push_back(i);
  }
  ASSERT_EQ(rows.size(), 7u);  // the hexagon, not the lone robot 8
  ASSERT_EQ(pr.unknowns, 7);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(7, 7);
  VectorXd b(7);
  for (int r = 0; r < 7; ++r) {
    const int i = rows[r];
    A(r, r) = c * W.row(i).sum();
    for (int s = 0; s < 7; ++s)
      if (s != r) A(r, s) = -c * W(i, rows[s]);
    b[r] = (dens[i] - n0) / n0;
  }
  const Eigen::MatrixXd sparse_as_dense = Eigen::MatrixXd(st.A);
  EXPECT_LT((sparse_as_dense - A).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((st.b - b).cwiseAbs().maxCoeff(), 1e-14);

  const VectorXd dense = A.partialPivLu().solve(b);
  VectorXd x = VectorXd::Zero(7);
  EXPECT_EQ(solve_ppe_central(pr.st.A, pr.st.b, pr.st.central, x), 0);  // the factorization is enough
  EXPECT_LT((x - dense).cwiseAbs().maxCoeff(), kSolveTol);
  EXPECT_LT(relative_residual(pr.st.A, x, pr.st.b), 1e-12);  // docs/model.md's bound for the central solve
  EXPECT_GT(dense.minCoeff(), 0);                            // a squeezed cluster is under pressure

  // The step numbers the unknowns in an elimination order instead: the same equations, the same P_i.
  compute_elimination_order(st.pairs, st.unknown, st.central);
  std::vector<int> sorted = st.central.order;
  std::sort(sorted.begin(), sorted.end());
  ASSERT_EQ(sorted, st.identity);  // every robot once
  std::vector<int> by_order;
  ASSERT_EQ(mark_free_surface(st.n, st.pairs, st.def.beta, n0, st.central.order, by_order), 7);
  assemble_ppe(st.pairs, st.n, by_order, 7, st.k, st.A, st.b);
  VectorXd y;
  solve_ppe_central(st.A, st.b, st.central, y);
  for (int r = 0; r < 7; ++r) {
    EXPECT_NEAR(y[by_order[rows[r]]], dense[r], kSolveTol) << r;
    for (int s = 0; s < 7; ++s) EXPECT_NEAR(st.A.coeff(by_order[rows[r]], by_order[rows[s]]), A(r, s), 1e-14);
  }
}

TEST(MpsPpe, ManyJacobiRoundsReachTheCentralSolution) {
  Prepared pr;
  prepare(eight_robots(), {floor_wall()}, pr);
  MpsState& st = pr.st;
  VectorXd central = VectorXd::Zero(pr.unknowns);
  solve_ppe_central(st.A, st.b, st.central, central);
  VectorXd P = VectorXd::Zero(8), scratch;
  jacobi_sweeps(st.pairs, st.n, st.unknown, st.k, 2000, P, scratch);
  for (int i = 0; i < 8; ++i)
    if (st.unknown[i] >= 0) {
      EXPECT_NEAR(P[i], central[st.unknown[i]], kSolveTol) << i;
    } else {
      EXPECT_EQ(P[i], 0.0) << i;
    }
  // Five rounds are not there yet: the distributed solve trades residual for messages.
  VectorXd five = VectorXd::Zero(8);
  jacobi_sweeps(st.pairs, st.n, st.unknown, st.k, 5, five, scratch);
  VectorXd x5(pr.unknowns);
  for (int i = 0; i < 8; ++i)
    if (st.unknown[i] >= 0) x5[st.unknown[i]] = five[i];
  EXPECT_GT(relative_residual(st.A, x5, st.b), 1e-3);
  // Each robot's own equation, from its pairs, gives the matrix's residual.
  EXPECT_NEAR(ppe_residual(st.pairs, st.n, st.unknown, st.k, five), relative_residual(st.A, x5, st.b), 1e-14);
}

// The pairs within r_e and the metrics' pass, from the candidates that outlive a step, against every pair
// of a cloud tried one by one, as its robots drift and some jump.
TEST(MpsPairs, TheCandidatesFindEveryPairAsTheRobotsMove) {
  const int n = 300;
  Matrix2Xd q = 10 * Matrix2Xd::Random(2, n);
  MpsCandidates c;
  c.skin = 0.3 * 2.1;
  MpsPairs pairs;
  std::vector<char> collided(n);
  for (int step = 0; step < 30; ++step) {
    q += 0.05 * Matrix2Xd::Random(2, n);
    if (step % 7 == 3) q.col(step) += Eigen::Vector2d(1.5, -0.5);  // past half the skin: a rebuild
    find_mps_pairs(q, 2.1, c, pairs);
    PairStats stats;
    std::fill(collided.begin(), collided.end(), 0);
    measure_pairs(q, 2.1, 0.2, c, stats, collided);
    double least = std::numeric_limits<double>::infinity();
    int least_i = -1, close = 0, listed = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const double d2 = (q.col(i) - q.col(j)).squaredNorm(), d = std::sqrt(d2);
        if (d > 2.1) continue;
        ASSERT_LT(listed, static_cast<int>(pairs.partner.size()));
        EXPECT_EQ(pairs.partner[listed], j) << step << ": pair " << i << ", " << j;  // in increasing j
        EXPECT_NEAR(pairs.w[listed++], (1 - d / 2.1) * (1 - d / 2.1), 1e-15);
        if (j < i) continue;
        if (d2 < least) least = d2, least_i = i;
        close += d < 0.2;
      }
    EXPECT_EQ(listed, static_cast<int>(pairs.partner.size())) << step;
    EXPECT_EQ(stats.min_d2, least) << step;
    EXPECT_EQ(stats.min_i, least_i) << step;
    EXPECT_EQ(stats.collisions, close) << step;
  }
  EXPECT_GT(c.builds, 4);   // the jumps
  EXPECT_LT(c.builds, 25);  // but not every step
}

// A lattice of `side` x `side` robots, spacing 1, its lowest row at y = y0.
Matrix2Xd lattice(int side, double y0) {
  Matrix2Xd p(2, side * side);
  for (int r = 0; r < side; ++r)
    for (int k = 0; k < side; ++k) p.col(r * side + k) = Eigen::Vector2d(k - side / 2, y0 + r);
  return p;
}

TEST(MpsFreeSurface, ALoneRobotAndALatticesEdgeHoldNoPressure) {
  Matrix2Xd lone(2, 1);
  lone << 0, 5;
  Prepared one;
  prepare(lone, {}, one);
  EXPECT_EQ(one.unknowns, 0);
  EXPECT_EQ(one.st.unknown[0], -1);

  // 7 x 7 at spacing 1, far from any wall: a perfect lattice's inside has n_i = n0 exactly (b = 0), its
  // edge misses part of its neighbourhood (n_i ~ 0.68 n0 on a side) and is free surface.
  const Matrix2Xd q = lattice(7, 20);
  Prepared pr;
  prepare(q, {}, pr);
  const MpsState& st = pr.st;
  for (int r = 0; r < 7; ++r)
    for (int k = 0; k < 7; ++k) {
      const int i = r * 7 + k;
      const bool edge = r == 0 || r == 6 || k == 0 || k == 6;
      if (edge) {
        EXPECT_EQ(st.unknown[i], -1) << i;
      } else {
        EXPECT_GE(st.unknown[i], 0) << i;
      }
      const bool deep = r >= 2 && r <= 4 && k >= 2 && k <= 4;  // the whole r_e neighbourhood is there
      if (deep) {
        EXPECT_NEAR(st.n[i], st.k.n0, 1e-14) << i;
      }
    }
}

TEST(MpsFreeSurface, ARobotSqueezedAgainstAWallIsNotFreeSurface) {
  // The same lattice with its lowest row d*/2 above the floor: Z(d*/2) fills in the missing half, so the
  // row's inner robots are back at n0 and are unknowns; without the wall's term they were free surface.
  const Matrix2Xd q = lattice(7, 0.5);
  Prepared with_wall, without;
  prepare(q, {floor_wall()}, with_wall);
  prepare(q, {}, without);
  for (int k = 2; k <= 4; ++k) {
    EXPECT_NEAR(with_wall.st.n[k], with_wall.st.k.n0, 1e-12) << k;
    EXPECT_GE(with_wall.st.unknown[k], 0) << k;
    EXPECT_EQ(without.st.unknown[k], -1) << k;
  }
}

TEST(MpsStep, ThreeRobotsAboveAWallByHand) {
  // Robots A, B, C in a row along x, 0.45 apart, 0.5 above the floor (normal (0, 1)), with the same input
  // u = (0.02, -0.01) each, so p* = p + u is the row below. docs/model.md's constants: n0 = 1.5331546830,
  // lambda = 1.2959842270, c = 4 / (lambda n0) = 2.0131414991, Z(0.5) = 0.4899333506, G(0.5) = 0.3821548839.
  //   w1 = w(0.45) = (1 - 0.45/2.1)^2 = 0.6173469388,  w2 = w(0.9) = (1 - 0.9/2.1)^2 = 0.3265306122
  //   n_A = n_C = w1 + w2 + Z = 1.4338109016 < beta n0 = 1.4871600425: free surface, P = 0
  //   n_B = 2 w1 + Z = 1.7246272281: unknown
  //   PPE of B: c (w1 + w1) P_B = (n_B - n0) / n0 = 0.1248879498  =>  P_B = 0.0502443162
  //   P^_B = min(P_B, 0, 0) = 0; P^_A = 0
  //   g_B = (2/n0) [ (0 - 0) ... + (P_B - 0) G(0.5) (0, -1) ] = (0, -0.0250478455)
  //   g_A = (2/n0) [ (P_B - 0) w1 / 0.45^2 (0.45, 0) + (0 - 0) ... ] = (0.0899182295, 0); g_C mirrored
  //   displacement = u - 0.3 g:  A (0.02 - 0.0269754688, -0.01), B (0.02, -0.01 + 0.0075143537), C mirrored
  Matrix2Xd p_star(2, 3);
  p_star << -0.45, 0, 0.45,  //
      0.5, 0.5, 0.5;
  Matrix2Xd u(2, 3);
  u.row(0).setConstant(0.02);
  u.row(1).setConstant(-0.01);
  const Matrix2Xd p = p_star - u;
  MpsState st;
  init_mps_state(mps_def(PressureSolver::central), 1.0, 3, st);
  Matrix2Xd d = u;
  add_mps_pressure_input(p, {floor_wall()}, 1.0, d, st);

  EXPECT_NEAR(st.n[0], 1.4338109016, kHandTol);
  EXPECT_NEAR(st.n[1], 1.7246272281, kHandTol);
  EXPECT_EQ(st.unknown[0], -1);
  EXPECT_EQ(st.unknown[2], -1);
  EXPECT_NEAR(st.P[1], 0.0502443162, kHandTol);
  EXPECT_EQ(st.P[0], 0.0);
  EXPECT_NEAR(d(0, 0), 0.02 - 0.0269754688, kHandTol);
  EXPECT_NEAR(d(1, 0), -0.01, kHandTol);
  EXPECT_NEAR(d(0, 1), 0.02, kHandTol);
  EXPECT_NEAR(d(1, 1), -0.01 + 0.0075143537, kHandTol);
  EXPECT_NEAR(d(0, 2), 0.02 + 0.0269754688, kHandTol);
  EXPECT_NEAR(d(1, 2), -0.01, kHandTol);
  EXPECT_EQ(st.totals.steps, 1);
  EXPECT_EQ(st.totals.free_surface_sum, 2.0);
  EXPECT_LT(st.residual, 1e-12);
}

TEST(MpsStep, FiveJacobiRoundsFromZeroOnOneUnknownAreExact) {
  // With one unknown and free-surface neighbours, a Jacobi sweep is the exact solve: the same P_B.
  Matrix2Xd p(2, 3);
  p << -0.45, 0, 0.45,  //
      0.5, 0.5, 0.5;
  MpsState st;
  init_mps_state(mps_def(PressureSolver::distributed, 5), 1.0, 3, st);
  Matrix2Xd u = Matrix2Xd::Zero(2, 3);
  add_mps_pressure_input(p, {floor_wall()}, 1.0, u, st);
  EXPECT_NEAR(st.P[1], 0.0502443162, kHandTol);
  EXPECT_EQ(st.iterations, 5);
}

}  // namespace
}  // namespace polywall
