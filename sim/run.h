// Running a scenario: one Simulation per method, and what a run leaves behind.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenario/error.h"
#include "scenario/scenario.h"
#include "sim/trajectory.h"

namespace polywall {

// Distances of one tracked robot, every step (the lower parts of Figs. 7, 9 and 10).
struct TrackedSeries {
  int id = 0;                          // 1-based robot id
  std::vector<int> neighbours;         // ids of N_i, ascending
  Eigen::MatrixXd neighbour_distance;  // ||p_i - p_j|| (steps+1 x neighbours.size())
  Eigen::VectorXd wall_distance;       // signed distance s_i to the nearest obstacle (steps+1)
};

// Per-step swarm-wide figures, for the comparison plots.
struct StepSeries {
  Eigen::VectorXd min_pair_distance;  // min over pairs of ||p_i - p_j|| (steps+1)
  Eigen::VectorXd min_wall_distance;  // min over robots of s_i; +inf without obstacles (steps+1)
  Eigen::VectorXd formation_rms;      // RMS over edges of ||p_i - p_j - d_j|| (steps+1)
};

// How many ids of the robots left behind metrics.json lists.
inline constexpr int kBehindIdsShown = 5;

// metrics.json, per method. Ids are 1-based; a step is the state after that many steps.
struct Metrics {
  double min_pair_distance = 0;
  int min_pair_step = 0;
  int min_pair_ids[2] = {0, 0};
  long long pair_collision_steps = 0;  // pair-steps with distance < 2r
  int pair_collision_robots = 0;       // distinct robots ever in one

  bool has_obstacles = false;
  double min_wall_distance = 0;
  int min_wall_step = 0;
  int min_wall_id = 0;
  std::string min_wall_obstacle;
  long long wall_collision_steps = 0;  // robot-steps with s < r
  int wall_collision_robots = 0;

  double detour_mean = 0;  // path length / straight start-to-end distance
  double detour_max = 0;

  double formation_rms_final = 0;
  double formation_rms_max = 0;

  // First step with no robot behind the obstacles (x < x_clear, docs/model.md, "Past the obstacles").
  std::optional<int> cleared_step;
  // Robots that end behind the obstacles (x < x_clear) and moved less than 1% of their start-to-goal
  // distance over the last 10% of the steps: a trap holds them. The lowest such id, none when none.
  int stuck_robots = 0;
  std::optional<int> stuck_first_id;

  // Robots behind the obstacles at the last step (x < x_clear), moving or not: the stuck test
  // without its movement clause. Their lowest ids, at most kBehindIdsShown of them.
  int behind_robots = 0;
  std::vector<int> behind_first_ids;

  int tunable_parameters = 0;  // the paper's headline comparison; 0 (missing) for a method of the user's own

  // 1: every step measured. S > 1: a trajectory kept every S steps (an imported one), measured at those
  // steps alone (MetricsRecorder::sample_every): docs/scenarios.md, "Frames every S steps", says which
  // metrics that changes and how.
  int sampled_every = 1;

  // The navigation field (control.guidance = harmonic, sim/navigation_field.h); unset, and missing, with
  // the straight goal term.
  bool has_field = false;
  long long field_nodes = 0;       // grid nodes
  long long field_unknowns = 0;    // free nodes of its Laplace system
  double field_solve_seconds = 0;  // wall time of its solve (in this run, or the run that stored it)

  // The MPS pressure (control.collision.law = mps, sim/mps.h); unset, and missing, with the Gaussian.
  bool has_pressure = false;
  double pressure_residual_mean = 0;  // mean over steps of ||A P - b|| / ||b||, before clamping
  double pressure_residual_max = 0;   // its largest
  double free_surface_mean = 0;       // free-surface robots, mean over steps
  double solver_iterations_mean = 0;  // CG iterations (central) or Jacobi rounds (distributed), a step
  double messages_per_robot = 0;      // distributed: rounds x mean neighbours within r_e; NaN if central

  // The safety filter (control.safety, sim/safety.h); unset, and missing, with the filter off.
  bool has_safety = false;
  long long safety_changed_steps = 0;  // robot-steps where |u - u_nom| > 0
  double safety_correction_mean = 0;   // mean |u - u_nom| over those; NaN when there are none
  double safety_correction_max = 0;    // the largest |u - u_nom|
  long long safety_zeroed_steps = 0;   // robot-steps where rounding left no point and u = 0 was used
  // Of the robots behind at the last step (filtered runs): those that moved at least half a spacing over the
  // last kLateSteps steps (late: on their way) and those that did not (stalled).
  int behind_late = 0;
  int behind_stalled = 0;

  // The liveness stage (control.liveness, sim/liveness.h); unset, and missing, with it off.
  bool has_liveness = false;
  long long liveness_deadlock_steps = 0;  // robot-steps in an escape
  int liveness_deadlocked_robots = 0;     // robots ever found deadlocked
  int liveness_escaped_robots = 0;        // of those, the robots past the obstacles at the last step

  // ORCA's fallback (method orca, sim/orca.h); unset, and missing, for the other methods.
  bool has_orca = false;
  long long orca_fallback_steps = 0;       // robot-steps where LP2 failed and LP3 ran
  long long orca_obstacle_infeasible = 0;  // ... of them, where the obstacle lines alone had no solution
  double orca_max_penetration = 0;         // the largest violation of a robot line LP3 accepted (length)
};

// The last steps over which a robot behind must move half a spacing to count as late rather than stalled.
inline constexpr int kLateSteps = 300;

struct RunResult {
  Method method = Method::polygon_wall;
  // The contender this is the run of (sim/contenders.h): its folder, column and caption. The method's
  // name for a scenario without `contenders`; empty for a run of simulate() alone.
  std::string contender;
  int steps = 0;       // K: steps simulated
  int save_every = 1;  // S: trajectory keeps steps 0, S, 2S, ...
  // Positions kept every S steps (frames x N x 2): in memory, or mapped from trajectory.npy. Empty when the
  // run streamed them to a sink (RunOptions::sink) instead.
  Trajectory trajectory;
  // The MPS pressure P_i (clamped) of the step that starts from each kept frame: column f belongs to
  // trajectory's frame f (N x frames); empty with the Gaussian.
  Eigen::MatrixXd pressure;
  // The safety filter's |u_i - u_nom_i| of the step that starts from each kept frame, like `pressure`
  // (N x frames); empty when control.safety is none.
  Eigen::MatrixXd correction;
  // The liveness stage's state at each kept frame: 1 where the robot is in an escape (found deadlocked), 0
  // where free, like `pressure` (N x frames); empty when control.liveness is none.
  Eigen::MatrixXd deadlock;
  // Every step's series; empty when the run's sink took them row by row instead (FrameSink::step_sink),
  // and then `tracked` holds only each tracked robot's id and neighbours.
  StepSeries series;
  std::vector<TrackedSeries> tracked;
  Metrics metrics;
  double seconds = 0;  // wall time of the simulation

  int frames() const { return trajectory.frames(); }
  int robots() const { return trajectory.robots(); }
  // Positions after `step` steps (2 x N view); step must be a multiple of save_every.
  Eigen::Map<const Eigen::Matrix2Xd> positions_at(int step) const {
    return trajectory.frame(step / save_every);
  }
};

// The name a run goes by in folders, tables and captions: its contender's, else its method's.
inline std::string run_name(const RunResult& run) {
  return run.contender.empty() ? std::string(method_name(run.method)) : run.contender;
}

// Whether `contender` names a run of `method` otherwise than the method (a scenario's `contenders`): its
// records, digest and folder say so. Unnamed, or named after its method, it is recorded as the method's.
inline bool renamed(const std::string& contender, Method method) {
  return !contender.empty() && contender != method_name(method);
}
inline bool renamed(const RunResult& run) { return renamed(run.contender, run.method); }

// One of the paper's methods under its own name (not ORCA, not a contender named otherwise).
inline bool paper_method(const RunResult& run) { return run.method != Method::orca && !renamed(run); }

struct NavigationField;

struct RunOptions {
  std::optional<int> steps;  // overrides the scenario's steps
  int save_every = 1;
  // Called now and then from the simulating thread with (steps done, steps total) of this method.
  std::function<void(Method, int, int)> progress;
  // Where each method's saved frames go (called once per method, before its run starts; the sink must
  // outlive the run). Null, or returning null: they are kept in RunResult::trajectory.
  std::function<FrameSink*(Method)> sink;
  // The navigation field of a control.guidance = harmonic scenario, solved before (a store keeps it by
  // the scenario's hash): null, and the run solves it itself (simulate_methods once for all methods).
  std::shared_ptr<const NavigationField> field;
};

// A run that cannot go on: its inputs ran away (gains too large for a stable step). A runtime failure
// (exit 1): the scenario passed every check, the dynamics did not hold. Thrown at the API boundary only,
// once the work has stopped; the stepping never throws.
class SimulationError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

// Simulates one method, its steps split across up to `threads` threads when the swarm is large enough
// (sim/simulation.h, kMinRobotsPerThread). Deterministic: the same scenario and options give the same
// bits, whatever the thread count. Throws SimulationError.
RunResult simulate(const Scenario& scenario, Method method, const RunOptions& options, int threads = 1);

// Simulates several methods side by side, one thread each when `threads` > 1 (0: one per core); threads
// beyond one per method are shared out among the methods and split each one's steps. Results come back
// in the order of `methods` and are identical whatever the thread count. Throws SimulationError (the
// first method's failure) after every thread has stopped.
std::vector<RunResult> simulate_methods(const Scenario& scenario, const std::vector<Method>& methods,
                                        const RunOptions& options, int threads = 0);

// Where a run's frames and per-step series are kept while it runs: in memory (RunResult::trajectory,
// ::series, ::tracked), or streamed to files as they come (store/run_writer.h).
enum class FrameStorage { memory, streamed };

// Memory one method's run would need, in bytes, so callers can refuse a run that will not fit before
// starting it: the working state, and the frames and per-step series when they stay in memory.
double estimate_run_bytes(const Scenario& scenario, int steps, int save_every, FrameStorage frames);

}  // namespace polywall
