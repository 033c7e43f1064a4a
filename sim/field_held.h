// Where the straight pull is held (sim/navigation_field.h): the one test that decides where the goal term
// bends. Computed once per field on its grid, so a run reads it as a per-node weight.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/field_grid.h"

namespace polywall {

// The free nodes from which the straight pull never gets past the obstacles. From each free node the walk
// goes +x to the next node while that one is free; where a wall node is ahead it slides one node along the
// wall, to the side the wall's outward normal there (nearest_nx, nearest_ny: per node) turns the pull,
// as the polygon-wall push does. It is held where the normal is within `stuck_angle` of -x (the pull's
// share along the wall, sin(angle), too small to slide a swarm), where the slide runs into a wall (a
// concave corner), or where the walk comes back to a node it passed (a cup); it gets past at the
// downstream edge or the grid's sides. One pass over the nodes: each node's answer is kept.
std::vector<char> find_held_nodes(const NavigationField& field, const Eigen::VectorXd& nearest_nx,
                                  const Eigen::VectorXd& nearest_ny, double stuck_angle);

// The field's weight w at every node: 1 on held nodes, falling linearly to 0 at `blend` from the nearest
// (a chamfer distance over the grid, walls included, so that a robot between a wall node and a held one
// is bent too). With blend 0, 1 on held nodes and 0 elsewhere.
Eigen::VectorXd held_weight(const NavigationField& field, const std::vector<char>& held, double blend);

}  // namespace polywall
