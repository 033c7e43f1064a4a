#include "sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polywall {

using Eigen::Matrix2Xd;

double formation_rms(const Matrix2Xd& p, const Lattice& l, double spacing, StepPool* pool) {
  const int n = static_cast<int>(p.cols());
  const double sum = block_sum(pool, n, [&](RobotRange r) {
    double part = 0;
    for (int i = r.lo; i < r.hi; ++i)
      for (int s : {kLeft, kBack}) {  // each edge once: towards row r+1 and column c+1
        const int j = l.neighbour(s, i);
        if (j >= 0) part += (p.col(i) - p.col(j) - spacing * kSlotOffset[s]).squaredNorm();
      }
    return part;
  });
  const long long edges =
      (l.neighbour.row(kLeft).array() >= 0).count() + (l.neighbour.row(kBack).array() >= 0).count();
  return edges ? std::sqrt(sum / static_cast<double>(edges)) : 0.0;
}

int tunable_parameters(const Scenario& sc, Method method) {
  // ORCA's six keys of methods.orca (docs/model.md, "Extension: ORCA", "Parameters"), for any obstacles.
  if (method == Method::orca) return 6;
  return method == Method::polygon_wall ? 2 : 4 + 2 * static_cast<int>(sc.obstacles.size());
}

MetricsRecorder::MetricsRecorder(const Scenario& sc, const Lattice& l, int steps, const Matrix2Xd& start,
                                 StepSink* rows)
    : sc_(sc), lattice_(l), start_(start), rows_(rows) {
  steps_ = steps;
  const int n = static_cast<int>(start.cols());
  path_length_ = Eigen::VectorXd::Zero(n);
  wall_collided_.assign(n, 0);
  pair_collided_.assign(n, 0);
  clear_x_ = clear_line_x(sc);  // the scenario's line, whichever method runs
  stuck_from_ = steps - std::max(1, steps / 10);
  late_from_ = std::max(0, steps - kLateSteps);
  m_.has_obstacles = !sc.obstacles.empty();
  m_.min_pair_distance = m_.min_wall_distance = std::numeric_limits<double>::infinity();
  size_t row_size = 0;
  for (int id : sc.tracked) {
    TrackedSeries t;
    t.id = id;
    t.neighbours = neighbour_ids(l, id);
    row_size += t.neighbours.size() + 1;
    tracked_.push_back(std::move(t));
  }
  row_tracked_.resize(row_size);
  if (rows_) {
    rows_->begin(tracked_);
    return;
  }
  series_.min_pair_distance.resize(steps + 1);
  series_.min_wall_distance.resize(steps + 1);
  series_.formation_rms.resize(steps + 1);
  for (TrackedSeries& t : tracked_) {
    t.neighbour_distance.resize(steps + 1, static_cast<Eigen::Index>(t.neighbours.size()));
    t.wall_distance.resize(steps + 1);
  }
}

void MetricsRecorder::sample_every(int s) {
  every_ = std::max(1, s);
  stuck_from_ -= stuck_from_ % every_;
  late_from_ -= late_from_ % every_;
  m_.sampled_every = every_;
}

void MetricsRecorder::put_row(int step, double min_pair, double min_wall, double rms, const Matrix2Xd& p) {
  size_t at = 0;
  for (const TrackedSeries& t : tracked_) {
    const int i = t.id - 1;
    for (int j : t.neighbours) row_tracked_[at++] = (p.col(i) - p.col(j - 1)).norm();
    // od may hold only a bound for a far robot; a tracked one is plotted, so measure it exactly.
    double wall = std::numeric_limits<double>::infinity();
    for (const Obstacle& o : sc_.obstacles) wall = std::min(wall, signed_distance(o, p.col(i)).s);
    row_tracked_[at++] = wall;
  }
  // A sampled run's row holds until the next measured step (sample_every).
  const int last = every_ > 1 ? std::min(step + every_ - 1, steps_) : step;
  for (int k = step; k <= last; ++k) {
    if (rows_) {
      rows_->record({k, min_pair, min_wall, rms, row_tracked_});
      continue;
    }
    series_.min_pair_distance[k] = min_pair;
    series_.min_wall_distance[k] = min_wall;
    series_.formation_rms[k] = rms;
    at = 0;
    for (TrackedSeries& t : tracked_) {
      for (Eigen::Index j = 0; j < t.neighbour_distance.cols(); ++j)
        t.neighbour_distance(k, j) = row_tracked_[at++];
      t.wall_distance[k] = row_tracked_[at++];
    }
  }
}

void MetricsRecorder::record(int step, const Matrix2Xd& p, const PairStats& pairs,
                             const ObstacleDistances& od, StepPool* pool) {
  const double inf = std::numeric_limits<double>::infinity();
  const double dmin = std::sqrt(pairs.min_d2);
  if (dmin < m_.min_pair_distance) {
    m_.min_pair_distance = dmin;
    m_.min_pair_step = step;
    m_.min_pair_ids[0] = pairs.min_i + 1;
    m_.min_pair_ids[1] = pairs.min_j + 1;
  }
  m_.pair_collision_steps += pairs.collisions;

  // od's entries are exact below r, so collisions count right; its minimum is exact too.
  const double r = sc_.swarm.robot_radius;
  const int n = static_cast<int>(p.cols()), parts = pool ? pool->size() : 1;
  std::vector<long long> wall_hits(parts, 0);
  std::vector<double> least_x(parts, inf);
  for_ranges(pool, n, [&](int q, RobotRange range) {
    for (int i = range.lo; i < range.hi; ++i)
      if (od.s.rows() && od.s.col(i).minCoeff() < r) {
        wall_hits[q]++;
        wall_collided_[i] = 1;
      }
    if (!m_.cleared_step && range.size()) least_x[q] = p.row(0).segment(range.lo, range.size()).minCoeff();
  });
  for (long long h : wall_hits) m_.wall_collision_steps += h;
  if (od.min_s < m_.min_wall_distance) {
    m_.min_wall_distance = od.min_s;
    m_.min_wall_step = step;
    m_.min_wall_id = od.min_robot + 1;
    m_.min_wall_obstacle = sc_.obstacles[od.min_obstacle].name;
  }

  const double rms = formation_rms(p, lattice_, sc_.swarm.spacing, pool);
  m_.formation_rms_max = std::max(m_.formation_rms_max, rms);
  m_.formation_rms_final = rms;
  put_row(step, dmin, od.min_s, rms, p);

  // docs/model.md, "Past the obstacles": cleared at the first step with no robot behind (x < x_clear).
  if (!m_.cleared_step && *std::min_element(least_x.begin(), least_x.end()) >= clear_x_)
    m_.cleared_step = step;
  if (step == stuck_from_) stuck_start_ = p;
  if (step == late_from_) late_start_ = p;
}

void MetricsRecorder::count_stuck(const Matrix2Xd& final_positions) {
  if (stuck_start_.cols() != final_positions.cols()) return;  // a run of no steps has no last 10%
  // The goal input acts along x only, so every robot's straight start-to-goal distance is the front's.
  const double least_move = 0.01 * std::abs(sc_.control.x_goal - sc_.swarm.front_x);
  for (int i = 0; i < final_positions.cols(); ++i) {
    if (final_positions(0, i) >= clear_x_ ||
        (final_positions.col(i) - stuck_start_.col(i)).norm() >= least_move)
      continue;
    if (m_.stuck_robots++ == 0) m_.stuck_first_id = i + 1;  // ids are 1-based
  }
}

void MetricsRecorder::count_behind(const Matrix2Xd& final_positions) {
  const bool late_known = late_start_.cols() == final_positions.cols();
  for (int i = 0; i < final_positions.cols(); ++i) {
    if (final_positions(0, i) >= clear_x_) continue;  // past: not behind
    if (late_known) {
      const bool moved = (final_positions.col(i) - late_start_.col(i)).norm() >= 0.5 * sc_.swarm.spacing;
      (moved ? m_.behind_late : m_.behind_stalled)++;
    }
    if (m_.behind_robots++ < kBehindIdsShown) m_.behind_first_ids.push_back(i + 1);  // ids are 1-based
  }
}

void MetricsRecorder::add_displacement(const Matrix2Xd& u, StepPool* pool) {
  for_ranges(pool, static_cast<int>(u.cols()), [&](int, RobotRange r) {
    path_length_.segment(r.lo, r.size()) += u.middleCols(r.lo, r.size()).colwise().norm().transpose();
  });
}

void add_frame_displacement(const Matrix2Xd& from, Eigen::Map<const Matrix2Xd> to, Eigen::VectorXd& lengths) {
  const double *a = from.data(), *b = to.data();  // x at 2i, y at 2i + 1
  double* length = lengths.data();
  // Each robot's sqrt(dx^2 + dy^2), as Eigen's norm of the difference's column gives it: a loop the
  // compiler vectorises, with no 2 x N difference written and read back.
  for (Eigen::Index i = 0; i < from.cols(); ++i) {
    const double dx = b[2 * i] - a[2 * i], dy = b[2 * i + 1] - a[2 * i + 1];
    length[i] += std::sqrt(dx * dx + dy * dy);
  }
}

void MetricsRecorder::finish(const Matrix2Xd& final_positions, Method method, RunResult& out) {
  double sum = 0, worst = 0;
  int counted = 0;
  for (int i = 0; i < final_positions.cols(); ++i) {
    const double straight = (final_positions.col(i) - start_.col(i)).norm();
    if (straight <= 0) continue;  // a robot that ends where it began has no detour to speak of
    const double d = path_length_[i] / straight;
    sum += d;
    worst = std::max(worst, d);
    counted++;
  }
  m_.detour_mean = counted ? sum / counted : 1.0;
  m_.detour_max = counted ? worst : 1.0;
  if (!m_.has_obstacles) m_.min_wall_distance = std::numeric_limits<double>::infinity();
  m_.pair_collision_robots = static_cast<int>(std::count(pair_collided_.begin(), pair_collided_.end(), 1));
  m_.wall_collision_robots = static_cast<int>(std::count(wall_collided_.begin(), wall_collided_.end(), 1));
  m_.tunable_parameters = tunable_parameters(sc_, method);
  if (m_.has_obstacles) count_stuck(final_positions), count_behind(final_positions);
  out.metrics = m_;
  out.series = std::move(series_);
  out.tracked = std::move(tracked_);
}

}  // namespace polywall
