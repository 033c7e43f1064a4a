#include <gtest/gtest.h>

#include "scenario/formation.h"

namespace polywall {
namespace {

TEST(Formation, PaperRobot59HasTheNeighboursThePaperLists) {
  SwarmDef swarm;  // 40 x 40
  Lattice l = make_lattice(swarm, ControlDef{});
  EXPECT_EQ(neighbour_ids(l, 59), (std::vector<int>{19, 58, 60, 99}));
  EXPECT_EQ(neighbour_ids(l, 49), (std::vector<int>{9, 48, 50, 89}));
  EXPECT_EQ(neighbour_ids(l, 73), (std::vector<int>{33, 72, 74, 113}));
  EXPECT_EQ(robot_col(59, 40), 2);
  EXPECT_EQ(robot_row(59, 40), 19);
}

TEST(Formation, CornersHaveTwoNeighbours) {
  Lattice l = make_lattice(SwarmDef{}, ControlDef{});
  EXPECT_EQ(neighbour_ids(l, 1), (std::vector<int>{2, 41}));
  EXPECT_EQ(neighbour_ids(l, 1600), (std::vector<int>{1560, 1599}));
}

TEST(Formation, StartIsTheColumnBlock) {
  SwarmDef swarm;  // front_x 40, bottom_y 150.5, d* 1
  Eigen::Matrix2Xd p = start_positions(swarm);
  EXPECT_EQ(p.col(0), Eigen::Vector2d(40, 150.5));        // id 1: front, lowest row
  EXPECT_EQ(p.col(39), Eigen::Vector2d(40, 189.5));       // id 40: front, top row
  EXPECT_EQ(p.col(58), Eigen::Vector2d(39, 150.5 + 18));  // id 59: column 2, row 19
  EXPECT_DOUBLE_EQ(p.row(1).mean(), 170.0);               // centred on y = 170 (docs/model.md)
}

}  // namespace
}  // namespace polywall
