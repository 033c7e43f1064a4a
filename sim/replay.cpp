#include "sim/replay.h"

#include <cmath>

#include "sim/metrics.h"
#include "sim/mps.h"

namespace polywall {

RunResult replay_trajectory(const Scenario& sc, Trajectory trajectory, const std::string& name) {
  const int steps = trajectory.frames() - 1;
  const int n = trajectory.robots();
  const Lattice lattice = make_lattice(sc.swarm, sc.control);
  StepPool pool(1);  // the recorder's sums in the fixed blocks a run's pool gives them
  Eigen::Matrix2Xd p = trajectory.frame(0), moved(2, n);
  MetricsRecorder recorder(sc, lattice, steps, p);
  const double collision = 2 * sc.swarm.robot_radius;
  // The closest pair is the smallest over any reach that holds it, ties broken the same way: look within
  // d* (a lattice's neighbours), and only where no pair is that close as far as the Gaussian's reach.
  const double near = std::max(collision, sc.swarm.spacing);
  const double reach = std::max(near, repulsion_cutoff(sc.control));
  MpsCandidates candidates, far_candidates;
  PairStats pairs;
  ObstacleDistances od;
  ObstacleParts parts;
  const RobotRange all{0, n};
  for (int k = 0; k <= steps; ++k) {
    measure_pairs(p, near, collision, candidates, pairs, recorder.pair_collided());
    if (!std::isfinite(pairs.min_d2) && reach > near)
      measure_pairs(p, reach, collision, far_candidates, pairs, recorder.pair_collided());
    prepare_obstacle_distances(n, sc.obstacles, 1, od, parts);
    measure_obstacle_distances(p, sc.obstacles, od, sc.swarm.robot_radius, all, parts, 0);
    settle_obstacle_minimum(p, sc.obstacles, od, sc.swarm.robot_radius, parts, &pool);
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
