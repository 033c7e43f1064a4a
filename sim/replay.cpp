#include "sim/replay.h"

#include <algorithm>
#include <cmath>

#include "sim/metrics.h"

namespace polywall {

MetricPasses replay_passes(const Scenario& sc) {
  MetricPasses m;
  m.near = std::max(2 * sc.swarm.robot_radius, sc.swarm.spacing);  // a lattice's neighbours
  m.far = std::max(m.near, repulsion_cutoff(sc.control));
  m.exact_below = sc.swarm.robot_radius;
  return m;
}

void measure_for_metrics(const Eigen::Matrix2Xd& p, const Scenario& sc, MetricPasses& m, PairStats& pairs,
                         std::vector<char>& collided, ObstacleDistances& od, StepPool* pool) {
  const double collision = 2 * sc.swarm.robot_radius;
  measure_pairs(p, m.near, collision, m.candidates, pairs, collided);
  if (!std::isfinite(pairs.min_d2) && m.far > m.near)
    measure_pairs(p, m.far, collision, m.far_candidates, pairs, collided);
  const int n = static_cast<int>(p.cols());
  prepare_obstacle_distances(n, sc.obstacles, 1, od, m.parts);
  measure_obstacle_distances(p, sc.obstacles, od, m.exact_below, RobotRange{0, n}, m.parts, 0);
  settle_obstacle_minimum(p, sc.obstacles, od, m.exact_below, m.parts, pool);
}

RunResult replay_trajectory(const Scenario& sc, Trajectory trajectory, const std::string& name) {
  const int steps = trajectory.frames() - 1;
  const int n = trajectory.robots();
  const Lattice lattice = make_lattice(sc.swarm, sc.control);
  StepPool pool(1);  // the recorder's sums in the fixed blocks a run's pool gives them
  Eigen::Matrix2Xd p = trajectory.frame(0), moved(2, n);
  MetricsRecorder recorder(sc, lattice, steps, p);
  MetricPasses passes = replay_passes(sc);
  PairStats pairs;
  ObstacleDistances od;
  for (int k = 0; k <= steps; ++k) {
    measure_for_metrics(p, sc, passes, pairs, recorder.pair_collided(), od, &pool);
    recorder.record(k, p, pairs, od, &pool);
    if (k == steps) break;
    const auto next = trajectory.frame(k + 1);
    moved = next - p;
    p = next;
    recorder.add_displacement(moved, &pool);
  }
  RunResult out;
  out.method = Method::polygon_wall;
  out.contender = name;
  out.steps = steps;
  out.save_every = 1;
  recorder.finish(p, out.method, out);
  out.metrics.tunable_parameters = 0;
  out.metrics.has_pressure = out.metrics.has_safety = out.metrics.has_field = false;  // they need inputs
  out.trajectory = std::move(trajectory);
  return out;
}

}  // namespace polywall
