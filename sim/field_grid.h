// The navigation field's grid and what a run reads from it (docs/model.md, "Extension: guidance round
// obstacles"), apart from how it is solved (sim/navigation_field.h) and where its pull is held
// (sim/field_held.h), so that neither of those includes the other.
#pragma once

#include <Eigen/Core>
#include <vector>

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

}  // namespace polywall
