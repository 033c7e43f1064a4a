// The MPS pressure between robots, the paper's future work (docs/model.md, "Extension: MPS pressure instead
// of the Gaussian repulsion"): one function per step of that section, in its order, and the state a run keeps
// from step to step. With `control.collision.law = mps` the step adds no u_c; add_mps_pressure_input turns
// p + u_f + u_g + u_o into p* and the pressure correction.
#pragma once

#include <Eigen/Core>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

#include "scenario/scenario.h"
#include "sim/forces.h"
#include "sim/neighbour_grid.h"
#include "sim/run.h"

namespace polywall {

// ---- Constants (d = 2, rho = 1, Delta t = 1 step) ----

// Eq. 6: w(r) = (1 - r/r_e)^2 for r <= r_e, else 0. Inline: it is called for every pair every step.
inline double mps_weight(double r, double r_e) {
  if (r > r_e) return 0;
  const double t = 1 - r / r_e;
  return t * t;
}

// Eq. 7 and 11 over the infinite square lattice of spacing d* (all points but the origin):
// n0 = sum w(|q|), lambda = sum |q|^2 w(|q|) / n0.
struct MpsConstants {
  double n0 = 0;
  double lambda = 0;
  double c = 0;  // 2d / (lambda n0), the PPE's coefficient (eq. 12-13)
};
MpsConstants mps_constants(double r_e, double spacing);

// Eq. 15, the wall's number density: Z(s) = sum w(rho_ab) over the virtual robots (a d*, -(b + 1/2) d*),
// a any integer, b >= 0, seen from (0, s) with the wall at y = 0. s is taken as max(s, 0); 0 for s >= r_e.
double wall_number_density(double s, double r_e, double spacing);
// The wall's gradient factor: G(s) = sum w(rho_ab) / rho_ab^2 (s + (b + 1/2) d*), over the same robots.
double wall_gradient_factor(double s, double r_e, double spacing);

// ---- The step's state ----

// Candidate pairs: every robot pair within `reach` of each other at the positions `at` the list was built
// from (a Verlet list, as the Gaussian's in sim/forces.h). While the robots have not moved apart by half
// the skin since (spread_since_squared, sim/neighbour_grid.h), every pair within reach - skin is among
// them, so one list serves many steps, at p[k] for the metrics and at p* for the pressure.
struct MpsCandidates {
  double skin = 0;                      // reach less the largest distance asked for
  double reach = 0;                     // the list's cutoff at its last build
  Eigen::Matrix2Xd at;                  // positions at the last build (2 x N); empty before the first
  std::vector<int> row_start, partner;  // pairs (i, j), i < j, under robot i in increasing j (N + 1)
  std::vector<int> owner;               // each pair's i, beside partner: one loop over the pairs, not N rows
  NeighbourGrid grid;                   // over `at`, cells of `reach`
  int builds = 0;
};

// Makes `c` hold every pair within `cutoff` at the positions q (2 x N), rebuilding it only if the robots
// have moved apart by half the skin since the last build or the cutoff has grown.
void update_candidates(const Eigen::Matrix2Xd& q, double cutoff, MpsCandidates& c);

// Robot pairs with 0 < r_ij <= r_e at p*, each listed under both robots (a symmetric compressed sparse
// row table), partners in increasing index, so every robot's sums run in one fixed order.
struct MpsPairs {
  std::vector<int> row_start;  // robot i's pairs are [row_start[i], row_start[i + 1]) (N + 1)
  std::vector<int> partner;    // the other robot j (index = id - 1), per listed pair
  std::vector<double> w;       // w_ij, per listed pair
  std::vector<double> kept;    // scratch: w of each candidate pair, or -1 if it is not a pair
};

// The central solve's memory. The PPE's unknowns are numbered in `order`, an elimination order of the
// robots (approximate minimum degree over the unknowns' graph, then the free surface), so the matrix is
// factorized as it stands. Computing the order costs about a third of a factorization, and a stale one
// only adds fill, so it is computed again every kOrderSteps steps: the swarm's shape changes slowly.
struct CentralSolve {
  // Eigen::Index indices: with them Eigen's SimplicialLDLT sees the natural order and factorizes the
  // matrix where it is (Eigen 3.4 copies it twice for any other index type).
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, Eigen::Index>;
  using Factor = Eigen::SimplicialLDLT<Matrix, Eigen::Upper, Eigen::NaturalOrdering<Eigen::Index>>;
  std::vector<int> order;  // robots in elimination order (N)
  int order_age = 0;       // steps since `order` was computed; kOrderSteps or more: compute it again
  Matrix pattern;          // scratch: the unknowns' graph, for the ordering
  Factor factor;
  Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper> cg;  // if the factorization falls short
};
inline constexpr int kOrderSteps = 5;

// Computes `order` from the pairs and the unknowns of this step.
void compute_elimination_order(const MpsPairs& pairs, const std::vector<int>& unknown, CentralSolve& solve);

// What the pressure pass measured over a run, for metrics.json's `pressure` group.
struct MpsTotals {
  int steps = 0;            // solves counted
  double residual_sum = 0;  // of ||A P - b|| / ||b|| before clamping
  double residual_max = 0;
  double free_surface_sum = 0;  // free-surface robots
  double iterations_sum = 0;    // CG iterations (central) or rounds (distributed)
  double neighbours_sum = 0;    // mean number of pairs within r_e per robot
};

// The pressure pass's memory, reused every step. Arrays are per robot, index = id - 1.
struct MpsState {
  CollisionDef def;
  MpsConstants k;
  // Pairs within r_e at p*, and at p[k] for the metrics' closest pair and collisions.
  MpsCandidates candidates;
  MpsPairs pairs;
  ObstacleDistances od;       // s_io and n_io at p*
  Eigen::Matrix2Xd p_star;    // tentative positions p* (2 x N)
  Eigen::VectorXd n;          // number density n_i (N)
  std::vector<int> unknown;   // row of robot i in the PPE, or -1 for a free-surface robot (N)
  std::vector<int> identity;  // robots in index order: the distributed solve's numbering of the unknowns
  CentralSolve::Matrix A;     // the PPE (unknowns x unknowns), central solve only
  Eigen::VectorXd b;          // its right-hand side (n_i - n0) / n0 (unknowns)
  Eigen::VectorXd x;          // its solution (unknowns)
  CentralSolve central;
  Eigen::VectorXd P;       // pressure P_i, clamped; the previous step's until this step's solve (N)
  Eigen::VectorXd P_next;  // scratch: the Jacobi sweep's new values (N)
  Eigen::VectorXd P_hat;   // P^_i, the least pressure around robot i (N)
  Eigen::Matrix2Xd g;      // pressure gradient g_i (2 x N)
  double residual = 0;     // this step's ||A P - b|| / ||b||, before clamping
  int iterations = 0;      // this step's CG iterations or Jacobi rounds
  MpsTotals totals;
};

// Sets up the state of a run of `robots` robots.
void init_mps_state(const CollisionDef& def, double spacing, int robots, MpsState& state);

// ---- One step, after u_f, u_g and u_o are computed from p[k] (docs/model.md's numbered list) ----

// 1. p* = p + u_f + u_g + u_o: `u` holds the step's inputs without u_c.
void tentative_positions(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& u, Eigen::Matrix2Xd& p_star);

// 2. The pairs with 0 < r_ij <= r_e at p*, from the candidates, with w_ij = w(r_ij).
void find_mps_pairs(const Eigen::Matrix2Xd& p_star, double r_e, MpsCandidates& candidates, MpsPairs& pairs);

// 3. Eq. 14: n_i = sum_j w_ij + sum over obstacles with s_io < r_e of Z(s_io).
void number_density(const MpsPairs& pairs, const ObstacleDistances& od, double r_e, double spacing,
                    Eigen::VectorXd& n);

// 4. Robots with n_i < beta n0 are free surface (P_i = 0); the others are the unknowns, numbered as they
// come in `order` (every robot once). A robot with no pair is free surface too, whatever the walls add: its
// PPE row would be 0 = b_i. Returns the number of unknowns.
int mark_free_surface(const Eigen::VectorXd& n, const MpsPairs& pairs, double beta, double n0,
                      const std::vector<int>& order, std::vector<int>& unknown);

// 5. Eq. 12-13 for each unknown i: c sum_j w_ij (P_i - P_j) = (n_i - n0) / n0, over all of i's pairs, a
// free-surface P_j being 0. The wall adds no term: its mirrored pressure equals P_i.
// A holds the whole symmetric matrix, its row indices increasing in each column.
void assemble_ppe(const MpsPairs& pairs, const Eigen::VectorXd& n, const std::vector<int>& unknown,
                  int unknowns, const MpsConstants& k, CentralSolve::Matrix& A, Eigen::VectorXd& b);

// 5, central: the system solved to a relative residual of 1e-12 or better: a sparse LDL^T factorization
// (Eigen's SimplicialLDLT, in the unknowns' order), then, only if its residual is above 1e-13 (rounding, or
// a singular system), Eigen's conjugate gradients from its solution. Returns the CG iterations (mostly 0).
int solve_ppe_central(const CentralSolve::Matrix& A, const Eigen::VectorXd& b, CentralSolve& solve,
                      Eigen::VectorXd& x);

// 5, distributed: `rounds` Jacobi sweeps, all robots at once from the previous sweep's values, each robot
// from its own pairs and the pressures its neighbours sent:
// P_i <- ((n_i - n0)/n0 + c sum_{j unknown} w_ij P_j) / (c sum_j w_ij). `P` (N) holds the start (the
// previous step's clamped pressures) and receives the result; free-surface robots hold 0.
void jacobi_sweeps(const MpsPairs& pairs, const Eigen::VectorXd& n, const std::vector<int>& unknown,
                   const MpsConstants& k, int rounds, Eigen::VectorXd& P, Eigen::VectorXd& scratch);

// ||A x - b|| / ||b|| (||A x - b|| when b = 0).
double relative_residual(const CentralSolve::Matrix& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b);
// The same for the pressures P (N, 0 on the free surface), from the pairs, as each robot i would find its
// own equation's residual c sum_j w_ij (P_i - P_j) - (n_i - n0) / n0: no matrix is needed.
double ppe_residual(const MpsPairs& pairs, const Eigen::VectorXd& n, const std::vector<int>& unknown,
                    const MpsConstants& k, const Eigen::VectorXd& P);

// 6. P_i = max(P_i, 0).
void clamp_pressure(Eigen::VectorXd& P);

// 7. P^_i = min(P_i, min over i's pairs j of P_j).
void least_neighbour_pressure(const MpsPairs& pairs, const Eigen::VectorXd& P, Eigen::VectorXd& P_hat);

// 8. Eq. 8 and 17, with the wall mirrored:
// g_i = (d/n0) [ sum_j (P_j - P^_i) w_ij / r_ij^2 (p*_j - p*_i)
//              + sum over obstacles with s_io < r_e of (P_i - P^_i) G(s_io) (-n_io) ].
void pressure_gradient(const Eigen::Matrix2Xd& p_star, const MpsPairs& pairs, const Eigen::VectorXd& P,
                       const Eigen::VectorXd& P_hat, const ObstacleDistances& od, double r_e, double spacing,
                       double n0, Eigen::Matrix2Xd& g);

// 9. p[k+1] = p* - gamma g, written as the step's whole displacement: u <- u - gamma g.
void relax(const Eigen::Matrix2Xd& g, double gamma, Eigen::Matrix2Xd& u);

// Steps 1-9 on the state p (2 x N) whose inputs without u_c are in `u`: afterwards `u` is the whole
// displacement p[k+1] - p[k], state.P this step's pressure, and state.totals has counted the step.
void add_mps_pressure_input(const Eigen::Matrix2Xd& p, const std::vector<Obstacle>& obstacles, double spacing,
                            Eigen::Matrix2Xd& u, MpsState& state);

// The closest pair and the collisions of the state p, for the metrics, which the Gaussian's pass measures
// as it goes: every pair within `reach` (at least the collision distance) is seen.
void measure_pairs(const Eigen::Matrix2Xd& p, double reach, double collision_distance,
                   MpsCandidates& candidates, PairStats& stats, std::vector<char>& collided);

// metrics.json's `pressure` group from the run's totals.
void write_pressure_metrics(const MpsState& state, Metrics& metrics);

}  // namespace polywall
