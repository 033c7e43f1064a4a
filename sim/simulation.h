// One method's simulation, stepped by the caller (simulate() in sim/run.h loops it to the end).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "sim/forces.h"
#include "sim/formation.h"
#include "sim/metrics.h"
#include "sim/neighbour_grid.h"
#include "sim/run.h"
#include "sim/runaway.h"

namespace polywall {

struct MpsState;

class Simulation {
 public:
  // `scenario` must outlive the simulation. Runs `steps` steps, keeping every `save_every`-th state.
  Simulation(const Scenario& scenario, Method method, int steps, int save_every);
  ~Simulation();

  // Measures the state of step k and, before the last step, advances it to k+1 (MODEL.md, "One step":
  // every input reads the positions of step k and their sum is applied at once). False once done.
  bool step();
  int steps_done() const { return k_; }
  // Set when a step's input ran away (not finite, or absurdly large) and the run stopped there: the step,
  // the robot, the input term and its size.
  const std::optional<Runaway>& runaway() const { return runaway_; }
  std::optional<int> diverged_at() const {
    return runaway_ ? std::optional<int>(runaway_->step) : std::nullopt;
  }
  const Eigen::Matrix2Xd& positions() const { return p_; }
  // The run, once step() has returned false.
  RunResult finish();

 private:
  const Scenario& sc_;
  Method method_;
  int steps_, save_every_;
  int k_ = 0;
  std::optional<Runaway> runaway_;
  Lattice lattice_;
  Eigen::Matrix2Xd p_;  // position of robot (2 x N)
  Eigen::Matrix2Xd u_;  // this step's input, all terms summed (2 x N)
  ObstacleDistances od_;
  double exact_below_;  // obstacle distances below this are exact (sim/forces.h)
  PairStats pairs_;
  PairList pair_list_;
  MetricsRecorder recorder_;
  RunResult out_;
  // The MPS pressure's state (sim/mps.h) when control.collision.law is mps, else null. Behind a pointer so
  // that Eigen's sparse solvers stay out of this header.
  std::unique_ptr<MpsState> mps_;
};

}  // namespace polywall
