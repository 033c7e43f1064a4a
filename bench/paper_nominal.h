// The paper's nominal input on one thread, as the filter's and the liveness stage's benchmarks time it
// before their own stage: u = u_f + u_g + u_c + u_o (docs/model.md, "One step").
#pragma once

#include <Eigen/Core>
#include <vector>

#include "scenario/formation.h"
#include "scenario/scenario.h"
#include "sim/forces.h"

namespace polywall {

// `od` is measured exactly below `exact_below` on the way (the filter reads it); `list` is the pair list
// of p, which the repulsion brings up to date.
inline void paper_nominal_input(const Eigen::Matrix2Xd& p, const Scenario& sc, const Lattice& lattice,
                                Method method, PairList& list, double exact_below, PairStats& stats,
                                std::vector<char>& collided, ObstacleDistances& od, Eigen::Matrix2Xd& u) {
  u.setZero();
  add_formation_input(p, lattice, sc.swarm.spacing, sc.control, u);
  add_goal_input(p, lattice, sc.control, u);
  add_repulsion_input(p, sc.control, 2 * sc.swarm.robot_radius, u, stats, collided, list);
  compute_obstacle_distances(p, sc.obstacles, od, exact_below);
  if (method == Method::polygon_wall)
    add_polygon_wall_input(od, *sc.polygon_wall, u);
  else
    add_potential_input(p, sc.obstacles, *sc.potential, sc.control.alpha, sc.swarm.robot_radius, u);
}

}  // namespace polywall
