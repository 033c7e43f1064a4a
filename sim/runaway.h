// What ran away when a step diverged: the step, the robot, the input term and its size, so that the
// message points at the gain or the coordinate to change rather than just "the run diverged".
#pragma once

#include <Eigen/Core>
#include <string>

#include "scenario/formation.h"
#include "scenario/scenario.h"

namespace polywall {

struct MpsState;
struct NavigationField;

// An input this large means the step is unstable (the paper's world spans a few hundred units): a run
// stops before positions overflow, stop resolving a robot's radius, or feed NaN to the grid.
inline constexpr double kRunawayDistance = 1e9;

struct Runaway {
  int step = 0;              // the state whose input ran away
  int robot = 0;             // 1-based id of the robot with the largest term
  std::string input;         // that term's name, with its equation
  double size = 0;           // |term| for that robot (inf or nan when not finite)
  Eigen::Vector2d position;  // the robot's position at that step
};

// Recomputes each input term of the state `p` on its own and picks the robot and term of largest size
// (a non-finite one first). Called once, when a run has diverged: it costs one extra step. With the MPS
// pressure (control.collision.law "mps") the run's own state `mps` of that step is given, and its pressure
// correction -gamma g (sim/mps.h, step 9) takes the Gaussian repulsion's place. That correction is
// computed from p* = p + the other terms, so a non-finite other term is named before it.
// With the safety filter on, `filter_term` (2 x N) is the step's u - u_nom: it is named when no other term
// ran away, since the filter alone then made the input what it is. With guidance along a navigation field,
// `field` is the run's: the goal term weighed is the guided one, and named so.
Runaway find_runaway(const Scenario& scenario, Method method, const Lattice& lattice,
                     const Eigen::Matrix2Xd& p, int step, const MpsState* mps = nullptr,
                     const Eigen::Matrix2Xd* filter_term = nullptr, const NavigationField* field = nullptr);

// "the potential run diverged at step 12: robot 7 at (41.2, 170) got a potential input (eq. 25) of size
// 3.1e+11 ..."
std::string describe_runaway(const Scenario& scenario, Method method, const Runaway& runaway);

}  // namespace polywall
