// One method's simulation, stepped by the caller (simulate() in sim/run.h loops it to the end).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "scenario/formation.h"
#include "sim/forces.h"
#include "sim/liveness.h"
#include "sim/metrics.h"
#include "sim/neighbour_grid.h"
#include "sim/nominal_input.h"
#include "sim/run.h"
#include "sim/runaway.h"
#include "sim/safety.h"
#include "sim/step_pool.h"

namespace polywall {

// A step of fewer robots than this per thread is split no further: below it, waking the threads costs
// more than they gain. Measured with bench/sim_bench.cpp (docs/benchmarks.md, "Threads inside one method").
inline constexpr int kMinRobotsPerThread = 8'000;

// How many of `threads` one method of `robots` robots uses: at least 1, at most one per
// kMinRobotsPerThread robots.
int threads_for_robots(int robots, int threads);

struct LivenessState;

// Below this the obstacle distances a caller's own method reads (ObstacleDistances) are exact: any
// method's reach, the collision radius r, polygon_wall's H and the filter's wall_range.
double custom_exact_below(const Scenario& scenario);

class Simulation {
 public:
  // `scenario` must outlive the simulation. Runs `steps` steps, handing every `save_every`-th state to
  // `sink` (which must outlive it), or, without one, keeping them for RunResult::trajectory. Its steps are
  // split across `threads` threads (simulate() picks them with threads_for_robots); the results do not
  // depend on how many.
  // A control.guidance = harmonic scenario steers by `field` (which must outlive the simulation), or, when
  // null, by one it solves itself.
  Simulation(const Scenario& scenario, Method method, int steps, int save_every, int threads = 1,
             FrameSink* sink = nullptr, std::shared_ptr<const NavigationField> field = nullptr);
  // A method of the caller's own (a Python controller: python/controller.cpp): `nominal` gives the
  // nominal input and filters it, every other stage is the same. It runs on one thread; RunResult::method
  // is polygon_wall only as a label, with no tunable parameters counted. The obstacle distances it reads
  // are exact below custom_exact_below(scenario).
  Simulation(const Scenario& scenario, std::unique_ptr<NominalInput> nominal, int steps, int save_every,
             FrameSink* sink = nullptr, std::shared_ptr<const NavigationField> field = nullptr);
  ~Simulation();
  int threads() const { return pool_.size(); }

  // Measures the state of step k and, before the last step, advances it to k+1 (docs/model.md, "One step":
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
  Simulation(const Scenario& scenario, Method method, std::unique_ptr<NominalInput> nominal, bool custom,
             int steps, int save_every, int threads, FrameSink* sink,
             std::shared_ptr<const NavigationField> field);
  // The stages of one step, in order (docs/model.md, "One step"); each is one call of step().
  void save_frame();
  // A caller's own method ran away: the robot whose input `input` is largest (a non-finite one first).
  Runaway largest_input(const char* input) const;
  // The preferred input and the method's nominal input into u_; true when one ran away.
  bool nominal_input();
  // The liveness stage over u_ (sim/liveness.h): deadlocked robots turn their nominal inputs.
  void liveness_inputs();
  // The safety filter over u_ (sim/safety.h), split across the pool; true when a filtered input ran away.
  bool filter_inputs();
  // p[k+1] = p[k] + u, and the path lengths.
  void advance();

  const Scenario& sc_;
  Method method_;
  bool custom_;  // the nominal input is the caller's, not method_'s
  int steps_, save_every_;
  int k_ = 0;
  std::optional<Runaway> runaway_;
  Lattice lattice_;
  Eigen::Matrix2Xd p_;      // position of robot (2 x N)
  Eigen::Matrix2Xd u_;      // this step's input, all terms summed (2 x N)
  Eigen::Matrix2Xd moved_;  // p[k+1] - p[k], for the path lengths (2 x N)
  StepPool pool_;
  MetricsRecorder recorder_;
  RunResult out_;
  std::unique_ptr<MemoryFrames> kept_;  // the frames, when no sink was given
  FrameSink* sink_;                     // kept_, or the sink given
  // The navigation field when control.guidance is harmonic and the scenario has obstacles, else null.
  std::shared_ptr<const NavigationField> field_;
  StepContext ctx_;  // what every stage reads and writes besides p_ and u_
  // The method's nominal input with its collision law (sim/nominal_input.h).
  std::unique_ptr<NominalInput> nominal_;
  // The safety filter's state (sim/safety.h) when control.safety is on, else null.
  std::unique_ptr<SafetyState> safety_;
  // The liveness stage's state (sim/liveness.h) when control.liveness is on, else null; what it reads of
  // the run.
  std::unique_ptr<LivenessState> liveness_;
  LivenessContext liveness_context_;
  SafetyState unfiltered_;  // the liveness stage without the filter: no active row, u_nom the stage's own
};

}  // namespace polywall
