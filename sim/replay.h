// The metrics of a run polywall did not simulate (an imported trajectory: store/imported.h), measured
// from its positions alone by the recorder every run uses (sim/metrics.h), with the same passes a run's
// step makes: so a run's own trajectory read back gives its metrics, series and tracked distances to the
// bit (docs/scenarios.md, "Your own method").
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/forces.h"
#include "sim/mps.h"
#include "sim/run.h"
#include "sim/step_pool.h"

namespace polywall {

// What a step measures of p[k] for the metrics when no law of polywall's measured it on the way (an
// imported trajectory, a Python controller): the closest pair and the collisions, and every robot's
// obstacle distances. The closest pair is the same over any reach that holds it, ties broken the same
// way, so it is looked for within `near` and, only where no pair is that close, as far as `far`.
struct MetricPasses {
  double near = 0;         // the pairs' first reach: at least the collision distance 2r
  double far = 0;          // the reach looked in when no pair is within `near` (far <= near: none)
  double exact_below = 0;  // obstacle distances below it are exact (sim/forces.h)
  MpsCandidates candidates, far_candidates;  // near's pair list (a filter may read it), far's
  ObstacleParts parts;
};

// The pair lists' skin, as a share of their reach: the lists hold the pairs within reach + skin and are
// built again only once a robot has moved half of it (sim/mps.h), which leaves the pairs found unchanged.
inline constexpr double kMetricPassSkin = 0.2;
// The near reach for a swarm: the collision distance 2r, or a little past the lattice's spacing d*.
double metric_pass_near(const Scenario& scenario);
// Sets the reaches (and the lists' skins) of `passes`.
void set_pass_reach(MetricPasses& passes, double near, double far);

// The two halves of measure_for_metrics: the pairs (the candidates' lists) and the walls (the parts).
void measure_metric_pairs(const Eigen::Matrix2Xd& p, const Scenario& scenario, MetricPasses& passes,
                          PairStats& pairs, std::vector<char>& collided);
void measure_metric_walls(const Eigen::Matrix2Xd& p, const Scenario& scenario, MetricPasses& passes,
                          ObstacleDistances& od, StepPool* pool);

// The passes for a replay: near metric_pass_near, far the Gaussian's reach, walls exact below r.
MetricPasses replay_passes(const Scenario& scenario);

// pairs, the collided flags (N) and od measured at p, as a run's step leaves them for the
// recorder (MetricsRecorder::record).
void measure_for_metrics(const Eigen::Matrix2Xd& p, const Scenario& scenario, MetricPasses& passes,
                         PairStats& pairs, std::vector<char>& collided, ObstacleDistances& od,
                         StepPool* pool);

// `trajectory` holds steps 0, S, 2S, ... K (S = save_every, K = S (its frames - 1)) of the scenario's swarm,
// measured at those steps (MetricsRecorder::sample_every when S > 1). The run's metrics need no inputs: the
// pressure and the filter's correction are missing (has_pressure and has_safety false), its tunable
// parameters 0. RunResult::method is polygon_wall as a label only.
//
// With `check`, check(f) is called before frame f is measured, frame after frame, on the thread that
// measures it; false stops the replay there, and what it returns is incomplete, for the caller (which
// knows what was wrong with the frame) to drop.
using FrameCheck = std::function<bool(int frame)>;
RunResult replay_trajectory(const Scenario& scenario, Trajectory trajectory, int save_every,
                            const std::string& name, const FrameCheck& check = {});

}  // namespace polywall
