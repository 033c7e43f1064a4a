// The column formation: robot ids, grid neighbours and the start (docs/model.md, "Robots, ids, start").
#pragma once

#include <Eigen/Core>
#include <array>

#include "scenario/scenario.h"

namespace polywall {

// Neighbour slots of eq. 24, in this order: R (row r-1), L (row r+1), F (column c-1), B (column c+1).
enum NeighbourSlot { kRight = 0, kLeft = 1, kFront = 2, kBack = 3, kSlots = 4 };

// Unit offsets d_j of each slot, to be scaled by d*: d_R = (0, d*), d_L = (0, -d*), d_F = (-d*, 0), d_B =
// (d*, 0).
inline const std::array<Eigen::Vector2d, kSlots> kSlotOffset = {
    Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1), Eigen::Vector2d(-1, 0), Eigen::Vector2d(1, 0)};

// The formation graph, fixed for a run. Built once from the swarm definition.
struct Lattice {
  int rows = 0;
  int cols = 0;
  // Index (id - 1) of each slot's neighbour, or -1 where the grid has none (4 x N).
  Eigen::Matrix<int, kSlots, Eigen::Dynamic> neighbour;
  // Target x of each robot's column: x_goal - (c-1) d* (N).
  Eigen::VectorXd x_goal;
};

// id = (c-1) m + r, with c = 1 the front and r = 1 the lowest row.
inline int robot_id(int col, int row, int rows) { return (col - 1) * rows + row; }
inline int robot_col(int id, int rows) { return (id - 1) / rows + 1; }
inline int robot_row(int id, int rows) { return (id - 1) % rows + 1; }

Lattice make_lattice(const SwarmDef& swarm, const ControlDef& control);
// p_id[0] = (front_x - (c-1) d*, bottom_y + (r-1) d*) (2 x N).
Eigen::Matrix2Xd start_positions(const SwarmDef& swarm);
// The ids of N_i, ascending (the paper lists N_59 = {19, 58, 60, 99}).
std::vector<int> neighbour_ids(const Lattice& lattice, int id);

}  // namespace polywall
