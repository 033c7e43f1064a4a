// The navigation field of control.guidance = harmonic (docs/model.md, "Extension: guidance round obstacles"):
// a harmonic function phi on a grid over the obstacles, solved once per run, whose descent -grad phi has
// no trap in free space (the discrete maximum principle), blended into the goal term's direction only
// where the straight +x pull is held by a wall (docs/guidance.md says why, and what else was tried).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "scenario/scenario.h"
#include "sim/step_pool.h"

namespace polywall {

// Node (i, j) sits at (x0 + i h, y0 + j h) and is entry j * nx + i of every array. Everything a run
// reads from the field is here, so a store can keep it and hand it to a later run unchanged.
struct NavigationField {
  double x0 = 0, y0 = 0;  // the first node
  double h = 1;           // grid spacing
  int nx = 0, ny = 0;     // nodes along x and y
  Eigen::VectorXd phi;    // the harmonic function, 1 on walls and the upstream edge, 0 downstream (nx ny)
  // The goal term's direction at each node: (1 - w) x + w (-grad phi), normalised (nx ny each).
  Eigen::VectorXd dir_x, dir_y;
  Eigen::VectorXd weight;    // w: 1 where the straight pull is held, fading to 0 over `blend` (nx ny)
  std::vector<char> wall;    // nodes within the inflation of an obstacle (nx ny)
  std::vector<char> held;    // free nodes whose straight path (+x, sliding along walls) never gets past
  long long unknowns = 0;    // free nodes of the Laplace system
  double solve_seconds = 0;  // wall time of building and solving it (not part of the field's bits)

  int nodes() const { return nx * ny; }
  int index(int i, int j) const { return j * nx + i; }
  double node_x(int i) const { return x0 + i * h; }
  double node_y(int j) const { return y0 + j * h; }
};

// Solves the field for the scenario's obstacles and control.guidance (one sparse LDLT solve of the
// five-point Laplacian). Deterministic: the same scenario gives the same bits.
NavigationField solve_navigation_field(const Scenario& scenario);

// The field's direction at (x, y), bilinear between nodes and normalised. False where the goal term is
// the paper's: outside the grid, or where all four nodes around the point have weight 0.
bool field_direction(const NavigationField& field, double x, double y, double& dx, double& dy);

// The field's descent at (x, y) with weight 1, not the blend: -grad phi of the bilinear interpolant,
// normalised. False outside the grid or where phi is flat. For the liveness stage's field rule.
bool field_descent(const NavigationField& field, double x, double y, double& dx, double& dy);

// phi at (x, y), bilinear between nodes (the point must be inside the grid); for tests and renders.
double field_phi(const NavigationField& field, double x, double y);

// Section 3.2's goal term with the field's direction: it keeps its magnitude alpha 2 k_g |x_i - xg_i| (and
// its sign) and turns to the field's direction where field_direction says so; elsewhere, the paper's
// term bit for bit.
void add_guided_goal_input(const Eigen::Matrix2Xd& p, const Eigen::VectorXd& x_goal,
                           const ControlDef& control, const NavigationField& field, Eigen::Matrix2Xd& u,
                           RobotRange range);

}  // namespace polywall
