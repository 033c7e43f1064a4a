// Where a run's per-step measures go as the run makes them: series.csv and tracked.csv rows, one a step.
//
// MetricsRecorder (sim/metrics.h) measures every step. Without a sink it keeps the rows for
// RunResult::series and RunResult::tracked, K+1 of them; `polywall run` gives it one (store/step_csv.h)
// through its FrameSink (sim/trajectory.h), which writes each row as it comes, so nothing grows with K.
#pragma once

#include <span>
#include <vector>

namespace polywall {

struct TrackedSeries;  // sim/run.h

// One step's measures: what StepSeries and every TrackedSeries hold at row `step`.
struct StepRow {
  int step = 0;                  // rows come in order, 0 to K, every step
  double min_pair_distance = 0;  // as StepSeries: min over pairs of ||p_i - p_j||
  double min_wall_distance = 0;  // min over robots of s_i; +inf without obstacles
  double formation_rms = 0;      // RMS over edges of ||p_i - p_j - d_j||
  // For each tracked robot in the scenario's order: ||p_i - p_j|| for each of its neighbours (ascending
  // ids), then its signed distance to the nearest obstacle (+inf without obstacles).
  std::span<const double> tracked;
};

// Called on the simulating thread, so each method gets its own sink. It may throw (a full disk); the run
// then stops and the error reaches the caller of simulate().
class StepSink {
 public:
  virtual ~StepSink() = default;
  // Once, before step 0: the tracked robots, their ids and neighbours (their distance arrays are empty).
  virtual void begin(const std::vector<TrackedSeries>& tracked) = 0;
  virtual void record(const StepRow& row) = 0;
};

}  // namespace polywall
