// The harmonic navigation field (sim/navigation_field.h): the grid, the Laplace solve, and reading the
// field's direction at a robot.
#include "sim/navigation_field.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "scenario/field_box.h"
#include "scenario/geometry.h"
#include "sim/field_held.h"
#include "sim/forces.h"

namespace polywall {

namespace {

// Free nodes that no path of free nodes joins to the upstream or downstream edge: with no-flux walls
// their equations hold no boundary value (a singular block), so they count as walls.
void close_enclosed_pockets(NavigationField& f) {
  std::vector<char> reached(f.nodes(), 0);
  std::vector<int> stack;
  for (int j = 0; j < f.ny; ++j)
    for (int i : {0, f.nx - 1})
      if (!f.wall[f.index(i, j)]) {
        reached[f.index(i, j)] = 1;
        stack.push_back(f.index(i, j));
      }
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    const int i = k % f.nx, j = k / f.nx;
    const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
    for (const auto& q : nb) {
      if (q[0] < 0 || q[0] >= f.nx || q[1] < 0 || q[1] >= f.ny) continue;
      const int m = f.index(q[0], q[1]);
      if (f.wall[m] || reached[m]) continue;
      reached[m] = 1;
      stack.push_back(m);
    }
  }
  for (int k = 0; k < f.nodes(); ++k)
    if (!reached[k]) f.wall[k] = 1;
}

// Laplace's equation, five-point stencil: phi = 1 on the upstream edge (i = 0), 0 on the downstream edge
// (i = nx - 1), no flux through the sides (a missing neighbour drops out of the stencil); on walls phi = 1
// (Dirichlet) or, with no-flux walls, a wall neighbour drops out too. Symmetric positive definite, so one
// sparse LDLT solve, whose bits do not depend on threads.
void solve_laplace(NavigationField& f, FieldWalls walls) {
  const bool no_flux = walls == FieldWalls::no_flux;
  std::vector<int> unknown(f.nodes(), -1);
  f.phi.setZero(f.nodes());
  int count = 0;
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const int k = f.index(i, j);
      if (f.wall[k])
        f.phi[k] = 1;
      else if (i == 0)
        f.phi[k] = 1;
      else if (i < f.nx - 1)
        unknown[k] = count++;
    }
  f.unknowns = count;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(count) * 5);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(count);
  for (int j = 0; j < f.ny; ++j)
    for (int i = 1; i < f.nx - 1; ++i) {
      const int k = f.index(i, j), row = unknown[k];
      if (row < 0) continue;
      double diagonal = 0;
      const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& q : nb) {
        if (q[1] < 0 || q[1] >= f.ny) continue;  // the sides: no flux
        const int m = f.index(q[0], q[1]);
        if (no_flux && f.wall[m]) continue;
        diagonal += 1;
        if (unknown[m] >= 0)
          entries.emplace_back(row, unknown[m], -1.0);
        else
          rhs[row] += f.phi[m];
      }
      entries.emplace_back(row, row, diagonal);
    }
  if (count == 0) return;
  Eigen::SparseMatrix<double> a(count, count);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
  const Eigen::VectorXd x = ldlt.solve(rhs);
  for (int k = 0; k < f.nodes(); ++k)
    if (unknown[k] >= 0) f.phi[k] = x[unknown[k]];
}

// -grad phi at every node by central differences (one-sided at the grid's edge, or next to a no-flux
// wall, whose nodes hold no phi of the flow), blended with +x by the weight and normalised.
void set_directions(NavigationField& f, FieldWalls walls) {
  const bool no_flux = walls == FieldWalls::no_flux;
  f.dir_x.setZero(f.nodes());
  f.dir_y.setZero(f.nodes());
  const auto has_phi = [&](int i, int j) {
    return i >= 0 && i < f.nx && j >= 0 && j < f.ny && !(no_flux && f.wall[f.index(i, j)]);
  };
  const auto slope = [&](int k, bool lo, bool hi, int klo, int khi) {
    if (lo && hi) return (f.phi[khi] - f.phi[klo]) / (2 * f.h);
    if (hi) return (f.phi[khi] - f.phi[k]) / f.h;
    if (lo) return (f.phi[k] - f.phi[klo]) / f.h;
    return 0.0;
  };
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const int k = f.index(i, j);
      double gx = 0, gy = 0;
      if (has_phi(i, j)) {
        gx = -slope(k, has_phi(i - 1, j), has_phi(i + 1, j), k - 1, k + 1);
        // The sides mirror phi (no flux), so its slope across them is 0.
        if (j > 0 && j < f.ny - 1) gy = -slope(k, has_phi(i, j - 1), has_phi(i, j + 1), k - f.nx, k + f.nx);
      }
      const double g = std::hypot(gx, gy);
      if (g > 0) {
        gx /= g;
        gy /= g;
      } else {
        gx = 1;  // a flat spot (deep inside a wall): no direction of its own
        gy = 0;
      }
      const double w = f.weight[k];
      double dx = (1 - w) + w * gx, dy = w * gy;
      const double d = std::hypot(dx, dy);
      if (d > 1e-9) {
        dx /= d;
        dy /= d;
      } else {  // the field points straight back: follow it
        dx = gx;
        dy = gy;
      }
      f.dir_x[k] = dx;
      f.dir_y[k] = dy;
    }
}

}  // namespace

NavigationField solve_navigation_field(const Scenario& sc) {
  const auto t0 = std::chrono::steady_clock::now();
  const GuidanceDef& g = sc.control.guidance;
  NavigationField f;
  f.h = g.spacing;
  const FieldBox box = field_box(sc);
  f.x0 = box.x0;
  f.y0 = box.y0;
  f.nx = static_cast<int>(box.nx);  // at most kMaxFieldNodes (the scenario's check)
  f.ny = static_cast<int>(box.ny);
  if (f.nodes() == 0) return f;
  // Each node's nearest obstacle: whether it is a wall node, and the normal the straight path meets there.
  Eigen::VectorXd nearest_nx(f.nodes()), nearest_ny(f.nodes());
  f.wall.assign(f.nodes(), 0);
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const Eigen::Vector2d q(f.node_x(i), f.node_y(j));
      SignedDistance best;
      best.s = std::numeric_limits<double>::infinity();
      for (const Obstacle& o : sc.obstacles) {
        const SignedDistance sd = signed_distance(o, q);
        if (sd.s < best.s) best = sd;
      }
      const int k = f.index(i, j);
      f.wall[k] = best.s < g.inflation;
      nearest_nx[k] = best.n.x();
      nearest_ny[k] = best.n.y();
    }
  if (g.walls == FieldWalls::no_flux) close_enclosed_pockets(f);
  solve_laplace(f, g.walls);
  f.held = find_held_nodes(f, nearest_nx, nearest_ny, g.stuck_angle);
  f.weight = held_weight(f, f.held, g.blend);
  set_directions(f, g.walls);
  f.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return f;
}

bool field_direction(const NavigationField& f, double x, double y, double& dx, double& dy) {
  const double fx = (x - f.x0) / f.h, fy = (y - f.y0) / f.h;
  if (!(fx >= 0 && fy >= 0 && fx < f.nx - 1 && fy < f.ny - 1)) return false;
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const int k = f.index(i, j);
  const int ks[4] = {k, k + 1, k + f.nx, k + f.nx + 1};
  if (f.weight[ks[0]] == 0 && f.weight[ks[1]] == 0 && f.weight[ks[2]] == 0 && f.weight[ks[3]] == 0)
    return false;
  const double ax = fx - i, ay = fy - j;
  const double c[4] = {(1 - ax) * (1 - ay), ax * (1 - ay), (1 - ax) * ay, ax * ay};
  double vx = 0, vy = 0;
  for (int q = 0; q < 4; ++q) {
    vx += c[q] * f.dir_x[ks[q]];
    vy += c[q] * f.dir_y[ks[q]];
  }
  const double v = std::hypot(vx, vy);
  if (!(v > 1e-12)) return false;  // opposite directions cancel: no way is better than the straight one
  dx = vx / v;
  dy = vy / v;
  return true;
}

bool field_descent(const NavigationField& f, double x, double y, double& dx, double& dy) {
  const double fx = (x - f.x0) / f.h, fy = (y - f.y0) / f.h;
  if (!(fx >= 0 && fy >= 0 && fx < f.nx - 1 && fy < f.ny - 1)) return false;
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const int k = f.index(i, j);
  const double ax = fx - i, ay = fy - j;
  const double gx = (1 - ay) * (f.phi[k + 1] - f.phi[k]) + ay * (f.phi[k + f.nx + 1] - f.phi[k + f.nx]);
  const double gy = (1 - ax) * (f.phi[k + f.nx] - f.phi[k]) + ax * (f.phi[k + f.nx + 1] - f.phi[k + 1]);
  const double g = std::hypot(gx, gy);
  if (!(g > 1e-15)) return false;
  dx = -gx / g;
  dy = -gy / g;
  return true;
}

double field_phi(const NavigationField& f, double x, double y) {
  const double fx = std::clamp((x - f.x0) / f.h, 0.0, f.nx - 1.000001);
  const double fy = std::clamp((y - f.y0) / f.h, 0.0, f.ny - 1.000001);
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double ax = fx - i, ay = fy - j;
  const int k = f.index(i, j);
  return (1 - ax) * (1 - ay) * f.phi[k] + ax * (1 - ay) * f.phi[k + 1] + (1 - ax) * ay * f.phi[k + f.nx] +
         ax * ay * f.phi[k + f.nx + 1];
}

void add_guided_goal_input(const Eigen::Matrix2Xd& p, const Eigen::VectorXd& x_goal, const ControlDef& c,
                           const NavigationField& field, Eigen::Matrix2Xd& u, RobotRange r) {
  for (int i = r.lo; i < r.hi; ++i) {
    // Section 3.2's term along +x, signed: it pulls towards the column's target either way.
    const double pull = goal_pull(c, p(0, i), x_goal[i]);
    double dx, dy;
    if (field_direction(field, p(0, i), p(1, i), dx, dy)) {
      u(0, i) += pull * dx;
      u(1, i) += pull * dy;
    } else {
      u(0, i) -= c.alpha * 2 * c.k_g * (p(0, i) - x_goal[i]);  // the paper's term, as add_goal_input sums it
    }
  }
}

}  // namespace polywall
