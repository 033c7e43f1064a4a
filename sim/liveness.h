// The liveness stage (docs/model.md, "Extension: liveness"): between the nominal input and the safety
// filter, a robot that finds itself deadlocked turns its own nominal input until it makes progress again.
// It changes only the nominal input, so the filter's margins hold whatever it does. Each robot reads its
// own state, its own position and what its own filter kept of the step before (its active rows): nothing
// of another robot, so any split across threads gives the same bits.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "scenario/scenario.h"
#include "sim/run.h"
#include "sim/step_pool.h"

namespace polywall {

struct NavigationField;
struct ObstacleDistances;
struct SafetyState;

// What the stage reads of the run: fixed for the run.
struct LivenessContext {
  const ControlDef* control = nullptr;
  const Eigen::VectorXd* x_goal = nullptr;       // each robot's goal x (the lattice's, N)
  const NavigationField* field = nullptr;        // the navigation field, or null with the straight goal term
  double clear_x = 0;                            // past the obstacles beyond this x (docs/model.md)
  const ObstacleDistances* obstacles = nullptr;  // this step's distances to the obstacles, or null
};

inline constexpr char kHeldByWall = 0, kHeldByPair = 1, kBalanced = 2;

// Each robot's own state, kept like the positions (index = id - 1).
struct LivenessState {
  // The window the detection measures over (and, in an escape, the hold the judgement measures over).
  Eigen::Matrix2Xd anchor;    // position where the window opened (2 x N)
  Eigen::Matrix2Xd previous;  // position of the step before (2 x N)
  std::vector<int> since;     // steps since the window opened (N)
  std::vector<int> held;      // consecutive steps its nominal input lay in its active rows' cone (N)
  std::vector<int> lag;       // consecutive windows that ended without progress down the field (N)
  // The escape: side 0 when free, else the hand (+1 left of the binding row's normal, -1 right).
  std::vector<signed char> side;  // (N)
  std::vector<int> timer;         // steps left in the hold (N)
  std::vector<int> flips;         // flips so far in this escape (N)
  // The unit normal of the most binding active row of the last step that had one (the escape's tangent and
  // the yield read it; kept while no row is active), and what holds the robot: a wall row, a pair row, or
  // its own terms (kHeldByWall, kHeldByPair, kBalanced).
  Eigen::Matrix2Xd normal;       // (2 x N)
  std::vector<char> cause;       // (N)
  std::vector<char> ever;        // ever deadlocked (N)
  long long deadlock_steps = 0;  // robot-steps in an escape, summed in robot order after each step
};

// Sizes the state for the robots at `p`, every robot free.
void init_liveness_state(const Eigen::Matrix2Xd& p, LivenessState& state);

// The stage for the robots of `range`, at step `step` from positions `p`: first each robot's detection and
// judgement from the step before (its nominal input state.u_nom and active rows in `filter`, its move since
// `previous`), then its rule turns u (the nominal inputs, in place) for the robots in an escape.
void apply_liveness(const LivenessContext& ctx, const Eigen::Matrix2Xd& p, int step,
                    const SafetyState& filter, Eigen::Matrix2Xd& u, LivenessState& state, RobotRange range);

// Adds this step's robots in an escape to state.deadlock_steps, in robot order.
void count_liveness_step(LivenessState& state);

// metrics.json's `liveness` group: robot-steps in deadlock, robots ever deadlocked and how many of those
// ended past the obstacles.
void write_liveness_metrics(const LivenessState& state, const Eigen::Matrix2Xd& final_positions,
                            double clear_x, Metrics& metrics);

}  // namespace polywall
