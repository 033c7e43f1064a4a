// Watches a run step by step and condenses it into Metrics, StepSeries and TrackedSeries (sim/run.h), or
// hands each step's series row to a StepSink (sim/step_sink.h) instead of keeping them.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "scenario/formation.h"
#include "sim/forces.h"
#include "sim/run.h"
#include "sim/step_pool.h"
#include "sim/step_sink.h"

namespace polywall {

// RMS over formation edges of ||p_i - p_j - d_j||, each edge counted once. With a pool, the sum is split
// over fixed blocks (sim/step_pool.h), so its bits do not depend on the thread count.
double formation_rms(const Eigen::Matrix2Xd& p, const Lattice& lattice, double spacing,
                     StepPool* pool = nullptr);

// Method-specific parameters a user must tune (the paper's headline comparison): the potential needs
// k_o, sigma_o, k_sigma, k_theta and each obstacle's centre and size; polygon_wall needs k_w and H.
int tunable_parameters(const Scenario& scenario, Method method);

// lengths_i += ||to_i - from_i|| for every robot, as MetricsRecorder::add_displacement(to - from) adds
// them, without the difference stored: a trajectory's frame and the next (sim/replay.h).
void add_frame_displacement(const Eigen::Matrix2Xd& from, Eigen::Map<const Eigen::Matrix2Xd> to,
                            Eigen::VectorXd& lengths);

class MetricsRecorder {
 public:
  // With `rows` (which must outlive the recorder), each step's series go there as they are measured, and
  // RunResult::series and the tracked distances stay empty; without, they are kept for RunResult.
  MetricsRecorder(const Scenario& scenario, const Lattice& lattice, int steps, const Eigen::Matrix2Xd& start,
                  StepSink* rows = nullptr);
  // The run is measured at steps 0, S, 2S, ... only (S divides the steps): the stuck and late windows open
  // at a measured step (rounded down), each measured row stands for the S - 1 steps after it as well, and
  // the displacements given are a frame's to the next.
  void sample_every(int s);
  // The state after `step` steps, with what the step's passes measured of it; the pool, if any, shares
  // the per-robot work.
  void record(int step, const Eigen::Matrix2Xd& p, const PairStats& pairs, const ObstacleDistances& od,
              StepPool* pool = nullptr);
  // Robots ever in a robot-robot collision (N); the repulsion pass marks them.
  std::vector<char>& pair_collided() { return pair_collided_; }
  // The displacement applied after a recorded step, for path lengths.
  void add_displacement(const Eigen::Matrix2Xd& u, StepPool* pool = nullptr);
  // Path lengths summed elsewhere, from zero, frame after frame (add_frame_displacement): with none added
  // here, the same bits as add_displacement's sums.
  void add_path_lengths(const Eigen::VectorXd& lengths) { path_length_ += lengths; }
  void finish(const Eigen::Matrix2Xd& final_positions, Method method, RunResult& out);

 private:
  void count_stuck(const Eigen::Matrix2Xd& final_positions);
  // `behind`: the stuck test without its movement clause, so a stalled swarm shows in every run.
  void count_behind(const Eigen::Matrix2Xd& final_positions);
  // The step's row: the swarm-wide figures given, the tracked robots' distances measured in p.
  void put_row(int step, double min_pair, double min_wall, double rms, const Eigen::Matrix2Xd& p);

  const Scenario& sc_;
  const Lattice& lattice_;
  Eigen::Matrix2Xd start_;
  Eigen::VectorXd path_length_;      // (N)
  std::vector<char> wall_collided_;  // (N)
  std::vector<char> pair_collided_;  // (N)
  double clear_x_;                   // x_clear: a robot below it is behind (docs/model.md)
  int stuck_from_ = 0;               // the step that opens the last 10% of the run, for `stuck`
  Eigen::Matrix2Xd stuck_start_;     // positions at that step (2 x N)
  int late_from_ = 0;                // the step kLateSteps before the end, for behind's late and stalled
  Eigen::Matrix2Xd late_start_;      // positions at that step (2 x N)
  int every_ = 1;                    // S: steps 0, S, 2S, ... are measured (sample_every)
  int steps_ = 0;                    // K
  Metrics m_;
  StepSeries series_;
  std::vector<TrackedSeries> tracked_;
  StepSink* rows_;                   // where each step's row goes, or null to keep them in series_, tracked_
  std::vector<double> row_tracked_;  // this step's StepRow::tracked
};

}  // namespace polywall
