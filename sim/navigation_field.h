// The navigation field of control.guidance = harmonic (docs/model.md, "Extension: guidance round obstacles"):
// a harmonic function phi on a grid over the obstacles, solved once per run, whose descent -grad phi has
// no trap in free space (the discrete maximum principle), blended into the goal term's direction only
// where the straight +x pull is held by a wall (docs/guidance.md says why, and what else was tried).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "scenario/scenario.h"
#include "sim/field_grid.h"
#include "sim/step_pool.h"

namespace polywall {

// Solves the field for the scenario's obstacles and control.guidance (one sparse LDLT solve of the
// five-point Laplacian). Deterministic: the same scenario gives the same bits.
NavigationField solve_navigation_field(const Scenario& scenario);

// The field's direction at (x, y), bilinear between nodes and normalised. False where the goal term is
// the paper's: outside the grid, or where all four nodes around the point have weight 0.
bool field_direction(const NavigationField& field, double x, double y, double& dx, double& dy);

// phi at (x, y), bilinear between nodes (the point must be inside the grid); for tests and renders.
double field_phi(const NavigationField& field, double x, double y);

// Section 3.2's goal term with the field's direction: it keeps its magnitude alpha 2 k_g |x_i - xg_i| (and
// its sign) and turns to the field's direction where field_direction says so; elsewhere, the paper's
// term bit for bit.
void add_guided_goal_input(const Eigen::Matrix2Xd& p, const Eigen::VectorXd& x_goal,
                           const ControlDef& control, const NavigationField& field, Eigen::Matrix2Xd& u,
                           RobotRange range);

}  // namespace polywall
