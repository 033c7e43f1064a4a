// Watches a run step by step and condenses it into Metrics, StepSeries and TrackedSeries (sim/run.h).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/forces.h"
#include "sim/formation.h"
#include "sim/run.h"
#include "sim/step_pool.h"

namespace polywall {

// RMS over formation edges of ||p_i - p_j - d_j||, each edge counted once. With a pool, the sum is split
// over fixed blocks (sim/step_pool.h), so its bits do not depend on the thread count.
double formation_rms(const Eigen::Matrix2Xd& p, const Lattice& lattice, double spacing,
                     StepPool* pool = nullptr);

// Method-specific parameters a user must tune (the paper's headline comparison): the potential needs
// k_o, sigma_o, k_sigma, k_theta and each obstacle's centre and size; polygon_wall needs k_w and H.
int tunable_parameters(const Scenario& scenario, Method method);

class MetricsRecorder {
 public:
  MetricsRecorder(const Scenario& scenario, const Lattice& lattice, int steps, const Eigen::Matrix2Xd& start);
  // The state after `step` steps, with what the step's passes measured of it; the pool, if any, shares
  // the per-robot work.
  void record(int step, const Eigen::Matrix2Xd& p, const PairStats& pairs, const ObstacleDistances& od,
              StepPool* pool = nullptr);
  // Robots ever in a robot-robot collision (N); the repulsion pass marks them.
  std::vector<char>& pair_collided() { return pair_collided_; }
  // The displacement applied after a recorded step, for path lengths.
  void add_displacement(const Eigen::Matrix2Xd& u, StepPool* pool = nullptr);
  void finish(const Eigen::Matrix2Xd& final_positions, Method method, RunResult& out);

 private:
  void count_stuck(const Eigen::Matrix2Xd& final_positions);

  const Scenario& sc_;
  const Lattice& lattice_;
  Eigen::Matrix2Xd start_;
  Eigen::VectorXd path_length_;      // (N)
  std::vector<char> wall_collided_;  // (N)
  std::vector<char> pair_collided_;  // (N)
  double clear_x_;                   // x every robot must pass for the run to count as cleared
  int stuck_from_ = 0;               // the step that opens the last 10% of the run, for `stuck`
  Eigen::Matrix2Xd stuck_start_;     // positions at that step (2 x N)
  Metrics m_;
  StepSeries series_;
  std::vector<TrackedSeries> tracked_;
};

}  // namespace polywall
