#include "sim/replay.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "sim/metrics.h"

namespace polywall {

double metric_pass_near(const Scenario& sc) {
  constexpr double kNearSpacings = 1.15;  // a lattice's neighbours, stretched a little: the far pass is rare
  return std::max(2 * sc.swarm.robot_radius, kNearSpacings * sc.swarm.spacing);
}

void set_pass_reach(MetricPasses& m, double near, double far) {
  m.near = near;
  m.far = far;
  m.candidates.skin = kMetricPassSkin * near;
  m.far_candidates.skin = kMetricPassSkin * far;
}

MetricPasses replay_passes(const Scenario& sc) {
  MetricPasses m;
  const double near = metric_pass_near(sc);
  set_pass_reach(m, near, std::max(near, repulsion_cutoff(sc.control)));
  m.exact_below = sc.swarm.robot_radius;
  return m;
}

void measure_for_metrics(const Eigen::Matrix2Xd& p, const Scenario& sc, MetricPasses& m, PairStats& pairs,
                         std::vector<char>& collided, ObstacleDistances& od, StepPool* pool) {
  measure_metric_pairs(p, sc, m, pairs, collided);
  measure_metric_walls(p, sc, m, od, pool);
}

void measure_metric_pairs(const Eigen::Matrix2Xd& p, const Scenario& sc, MetricPasses& m, PairStats& pairs,
                          std::vector<char>& collided) {
  const double collision = 2 * sc.swarm.robot_radius;
  measure_pairs(p, m.near, collision, m.candidates, pairs, collided);
  if (!std::isfinite(pairs.min_d2) && m.far > m.near)
    measure_pairs(p, m.far, collision, m.far_candidates, pairs, collided);
}

void measure_metric_walls(const Eigen::Matrix2Xd& p, const Scenario& sc, MetricPasses& m,
                          ObstacleDistances& od, StepPool* pool) {
  const int n = static_cast<int>(p.cols());
  prepare_obstacle_distances(n, sc.obstacles, 1, od, m.parts);
  measure_obstacle_distances(p, sc.obstacles, od, m.exact_below, RobotRange{0, n}, m.parts, 0);
  settle_obstacle_minimum(p, sc.obstacles, od, m.exact_below, m.parts, pool);
}

namespace {

// One frame's pairs, handed from the measuring thread to the recording one.
struct MeasuredFrame {
  Eigen::Matrix2Xd p;  // the frame's positions (2 x N)
  PairStats pairs;
};

// Frames measured ahead of the recorder: enough to ride over a stall of either thread.
constexpr int kAhead = 32;
// Robot-frames below which the second thread costs more than it saves.
constexpr double kThreadedFrom = 1e5;

}  // namespace

// Two threads, one measuring each frame's pairs (they depend on that frame alone) ahead of the other,
// which measures its walls and records it (MetricsRecorder, as a run's step), frame after frame: the same
// values in the same order as one thread would give, so the same bits. The two halves take about as long
// (the check, the frame read from memory, the pairs and their lists; the walls, the recorder and the path
// lengths, from frames still in the cache). The collided flags are the measuring thread's own, merged
// before the run's totals are taken.
RunResult replay_trajectory(const Scenario& sc, Trajectory trajectory, int save_every,
                            const std::string& name, const FrameCheck& check) {
  if (check && !check(0)) return {};
  const int frames = trajectory.frames(), steps = (frames - 1) * save_every;
  const int n = trajectory.robots();
  const Lattice lattice = make_lattice(sc.swarm, sc.control);
  StepPool pool(1);  // the recorder's sums in the fixed blocks a run's pool gives them
  MetricsRecorder recorder(sc, lattice, steps, trajectory.frame(0));
  recorder.sample_every(save_every);

  std::vector<char> collided(n, 0);
  Eigen::VectorXd path_length = Eigen::VectorXd::Zero(n);
  MetricPasses pair_passes = replay_passes(sc), wall_passes = pair_passes;
  ObstacleDistances od;
  // Frame f's pairs, and the next frame checked (frame 0 is, above), before the recorder reads it for the
  // path lengths; false if it fails.
  auto measure = [&](int f, MeasuredFrame& slot) {
    slot.p = trajectory.frame(f);
    measure_metric_pairs(slot.p, sc, pair_passes, slot.pairs, collided);
    return f + 1 == frames || !check || check(f + 1);
  };
  auto record = [&](int f, const MeasuredFrame& slot) {
    measure_metric_walls(slot.p, sc, wall_passes, od, &pool);
    recorder.record(f * save_every, slot.p, slot.pairs, od, &pool);
    if (f + 1 < frames) add_frame_displacement(slot.p, trajectory.frame(f + 1), path_length);
  };
  if (static_cast<double>(frames) * n < kThreadedFrom) {
    MeasuredFrame slot;
    for (int f = 0; f < frames; ++f) {
      if (!measure(f, slot)) return {};
      record(f, slot);
    }
  } else {
    std::vector<MeasuredFrame> ring(std::min(kAhead, frames));
    std::atomic<int> measured{0}, recorded{0};  // frames done by each thread
    std::atomic<bool> stopped{false};           // a frame failed the check: no more frames come
    std::thread measurer([&] {
      for (int f = 0; f < frames; ++f) {
        for (int r = recorded.load(); f - r >= static_cast<int>(ring.size()); r = recorded.load())
          recorded.wait(r);  // the ring is full: wait for the recorder to free a slot
        const bool ok = measure(f, ring[f % ring.size()]);
        if (!ok) stopped.store(true);  // before `measured` moves, so the recorder sees it when it wakes
        measured.store(ok ? f + 1 : frames + 1);
        measured.notify_one();
        if (!ok) return;
      }
    });
    for (int f = 0; f < frames; ++f) {
      for (int m = measured.load(); m <= f; m = measured.load()) measured.wait(m);
      if (stopped.load()) break;
      record(f, ring[f % ring.size()]);
      recorded.store(f + 1);
      recorded.notify_one();
    }
    measurer.join();
    if (stopped.load()) return {};
  }
  for (int i = 0; i < n; ++i) recorder.pair_collided()[i] |= collided[i];
  recorder.add_path_lengths(path_length);

  RunResult out;
  out.method = Method::polygon_wall;
  out.contender = name;
  out.steps = steps;
  out.save_every = save_every;
  recorder.finish(trajectory.frame(frames - 1), out.method, out);
  out.metrics.tunable_parameters = 0;
  out.metrics.has_pressure = out.metrics.has_safety = out.metrics.has_field = false;  // they need inputs
  out.trajectory = std::move(trajectory);
  return out;
}

}  // namespace polywall
