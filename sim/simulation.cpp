// The synchronous step of docs/model.md (paper eq. 20-21), and runs made of it.
#include "sim/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#include <fmt/format.h>
#include <thread>

#include "scenario/field_box.h"
#include "scenario/geometry.h"
#include "sim/mps.h"
#include "sim/navigation_field.h"
#include "sim/safety.h"
#include "sim/side_by_side.h"

namespace polywall {

namespace {

// How often the progress callback hears from a run: often enough for a smooth bar, rarely enough to cost
// nothing.
constexpr int kProgressEvery = 50;

}  // namespace

int threads_for_robots(int robots, int threads) {
  return std::max(1, std::min(threads, robots / kMinRobotsPerThread));
}

double custom_exact_below(const Scenario& sc) {
  return std::max({sc.swarm.robot_radius, sc.polygon_wall ? sc.polygon_wall->H : 0.0,
                   sc.control.safety.filter == SafetyFilter::barrier ? sc.control.safety.wall_range : 0.0});
}

Simulation::Simulation(const Scenario& sc, Method method, int steps, int save_every, int threads,
                       FrameSink* sink, std::shared_ptr<const NavigationField> field)
    : Simulation(sc, method,
                 make_nominal_input(sc, method, sc.control.safety.filter == SafetyFilter::barrier), false,
                 steps, save_every, threads, sink, std::move(field)) {}

Simulation::Simulation(const Scenario& sc, std::unique_ptr<NominalInput> nominal, int steps, int save_every,
                       FrameSink* sink, std::shared_ptr<const NavigationField> field)
    : Simulation(sc, Method::polygon_wall, std::move(nominal), true, steps, save_every, 1, sink,
                 std::move(field)) {}

Simulation::Simulation(const Scenario& sc, Method method, std::unique_ptr<NominalInput> nominal, bool custom,
                       int steps, int save_every, int threads, FrameSink* sink,
                       std::shared_ptr<const NavigationField> field)
    : sc_(sc),
      method_(method),
      custom_(custom),
      steps_(steps),
      save_every_(std::max(1, save_every)),
      lattice_(make_lattice(sc.swarm, sc.control)),
      p_(start_positions(sc.swarm)),
      u_(2, sc.swarm.count()),
      moved_(2, sc.swarm.count()),
      pool_(std::max(1, threads)),
      recorder_(sc, lattice_, steps, p_, sink ? sink->step_sink() : nullptr),
      kept_(sink ? nullptr : std::make_unique<MemoryFrames>(steps / save_every_ + 1, sc.swarm.count())),
      sink_(sink ? sink : kept_.get()),
      field_(sc.control.guidance.field == Guidance::harmonic && !sc.obstacles.empty()
                 ? (field ? std::move(field)
                          : std::make_shared<const NavigationField>(solve_navigation_field(sc)))
                 : nullptr),
      // The wall law reads s below H, the metrics below r and the safety filter below wall_range: farther
      // distances need not be exact.
      ctx_{sc,
           lattice_,
           field_.get(),
           pool_,
           recorder_,
           custom
               ? custom_exact_below(sc)
               : std::max({sc.swarm.robot_radius, method == Method::polygon_wall ? sc.polygon_wall->H : 0.0,
                           sc.control.safety.filter == SafetyFilter::barrier ? sc.control.safety.wall_range
                                                                             : 0.0}),
           {},
           {},
           {}},
      nominal_(std::move(nominal)) {
  if (custom) u_.setZero();  // the caller's method reads the last step's input, none before step 0
  out_.method = method;
  out_.steps = steps;
  out_.save_every = save_every_;
  if (nominal_->mps()) out_.pressure.resize(sc.swarm.count(), steps / save_every_ + 1);
  const bool liveness = sc.control.liveness.rule != LivenessRule::none;
  if (sc.control.safety.filter == SafetyFilter::barrier) {
    safety_ = std::make_unique<SafetyState>();
    init_safety_state(sc.swarm.count(), *safety_, liveness);
    out_.correction.setZero(sc.swarm.count(), steps / save_every_ + 1);
  }
  if (liveness) {
    // Without the filter the stage reads a filter state with no active row, whose u_nom it fills itself:
    // only its window's tests can then find a deadlock.
    if (!safety_) init_safety_state(sc.swarm.count(), unfiltered_, true);
    liveness_ = std::make_unique<LivenessState>();
    init_liveness_state(p_, *liveness_);
    out_.deadlock.setZero(sc.swarm.count(), steps / save_every_ + 1);
    liveness_context_ = {&sc.control, &lattice_.x_goal, field_.get(), clear_line_x(sc), &ctx_.od};
  }
}

Simulation::~Simulation() = default;

// docs/model.md, "One step": the preferred input and the method's nominal input, then the filter, all read
// from p[k]; then p[k] is measured and, before the last step, advanced by their sum.
bool Simulation::step() {
  if (k_ > steps_) return false;
  save_frame();
  const bool nominal_ran_away = nominal_input();
  if (liveness_ && !nominal_ran_away) liveness_inputs();
  const bool filter_ran_away = safety_ && !nominal_ran_away && filter_inputs();
  recorder_.record(k_, p_, ctx_.pairs, ctx_.od, &pool_);
  if (nominal_ran_away || filter_ran_away) {
    Eigen::Matrix2Xd filter_term;
    if (filter_ran_away) filter_term = u_ - safety_->u_nom;
    runaway_ = custom_ ? largest_input(filter_ran_away ? "the safety filter's correction"
                                                       : "the controller's nominal input")
                       : find_runaway(sc_, method_, lattice_, p_, k_, nominal_->mps(),
                                      filter_ran_away ? &filter_term : nullptr, field_.get());
  }
  if (k_ == steps_ || runaway_) {
    k_++;  // the last state is measured, not advanced
    return false;
  }
  advance();
  k_++;
  return true;
}

Runaway Simulation::largest_input(const char* input) const {
  // A term that is not finite first, then the largest; the lowest robot on a tie.
  Runaway out{k_, 0, input, -1.0, Eigen::Vector2d::Zero()};
  bool found_nan = false;
  for (int i = 0; i < u_.cols(); ++i) {
    const double size = u_.col(i).norm();
    const bool nan = !std::isfinite(size);
    if (found_nan || (!nan && size <= out.size)) continue;
    found_nan = nan;
    out.robot = i + 1;
    out.size = size;
    out.position = p_.col(i);
  }
  return out;
}

void Simulation::save_frame() {
  if (k_ % save_every_ == 0) sink_->save({k_ / save_every_, k_, &p_});
}

bool Simulation::nominal_input() {
  const bool ran_away = nominal_->compute(p_, ctx_, u_);
  if (const MpsState* mps = nominal_->mps(); mps && k_ % save_every_ == 0)
    out_.pressure.col(k_ / save_every_) = mps->P;
  return ran_away;
}

void Simulation::liveness_inputs() {
  for_ranges(&pool_, static_cast<int>(p_.cols()), [&](int, RobotRange r) {
    apply_liveness(liveness_context_, p_, k_, safety_ ? *safety_ : unfiltered_, u_, *liveness_, r);
  });
  if (!safety_) unfiltered_.u_nom = u_;  // what the filter would have been handed
  if (k_ % save_every_ == 0) {
    Eigen::MatrixXd& d = out_.deadlock;
    for (Eigen::Index i = 0; i < d.rows(); ++i) d(i, k_ / save_every_) = liveness_->side[i] != 0;
  }
  if (k_ < steps_) count_liveness_step(*liveness_);  // the last state is measured, not advanced
}

bool Simulation::filter_inputs() {
  const int n = static_cast<int>(p_.cols());
  std::vector<char> ran_away(pool_.size(), 0);
  for_ranges(&pool_, n, [&](int q, RobotRange r) {
    nominal_->filter(p_, ctx_, *safety_, u_, r);
    ran_away[q] = !(u_.middleCols(r.lo, r.size()).array().abs() < kRunawayDistance).all();
  });
  if (k_ % save_every_ == 0) out_.correction.col(k_ / save_every_) = safety_->correction;
  if (k_ < steps_) count_safety_step(*safety_);  // the last state is measured, not advanced
  return std::count(ran_away.begin(), ran_away.end(), 1) > 0;
}

// The path lengths add p[k+1] - p[k], not u: what a trajectory alone says, so that a run's own
// trajectory read back gives the same metrics to the bit (sim/replay.h).
void Simulation::advance() {
  nominal_->applied(u_);
  for_ranges(&pool_, static_cast<int>(p_.cols()), [&](int, RobotRange r) {
    for (int i = r.lo; i < r.hi; ++i) {
      const Eigen::Vector2d next = p_.col(i) + u_.col(i);
      moved_.col(i) = next - p_.col(i);
      p_.col(i) = next;
    }
  });
  recorder_.add_displacement(moved_, &pool_);
}

RunResult Simulation::finish() {
  recorder_.finish(p_, method_, out_);
  if (custom_) out_.metrics.tunable_parameters = 0;  // the caller's own law: polywall cannot count them
  if (kept_) out_.trajectory = kept_->take();
  if (const MpsState* mps = nominal_->mps()) write_pressure_metrics(*mps, out_.metrics);
  if (field_) {
    out_.metrics.has_field = true;
    out_.metrics.field_nodes = field_->nodes();
    out_.metrics.field_unknowns = field_->unknowns;
    out_.metrics.field_solve_seconds = field_->solve_seconds;
  }
  if (safety_) write_safety_metrics(safety_->totals, out_.metrics);
  if (liveness_) write_liveness_metrics(*liveness_, p_, liveness_context_.clear_x, out_.metrics);
  nominal_->write_metrics(out_.metrics);
  return std::move(out_);
}

RunResult simulate(const Scenario& sc, Method method, const RunOptions& opt, int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  const int steps = opt.steps.value_or(sc.steps);
  Simulation sim(sc, method, steps, opt.save_every, threads_for_robots(sc.swarm.count(), threads),
                 opt.sink ? opt.sink(method) : nullptr, opt.field);
  while (sim.step())
    if (opt.progress && sim.steps_done() % kProgressEvery == 0) opt.progress(method, sim.steps_done(), steps);
  if (sim.runaway()) throw SimulationError(describe_runaway(sc, method, *sim.runaway()));
  if (opt.progress) opt.progress(method, steps, steps);
  RunResult out = sim.finish();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<RunResult> simulate_methods(const Scenario& sc, const std::vector<Method>& methods,
                                        const RunOptions& options, int threads) {
  // One field for every method: it depends on the scenario only.
  RunOptions opt = options;
  if (!opt.field && sc.control.guidance.field == Guidance::harmonic && !sc.obstacles.empty() &&
      methods.size() > 1)
    opt.field = std::make_shared<const NavigationField>(solve_navigation_field(sc));
  std::vector<RunResult> results(methods.size());
  run_side_by_side(static_cast<int>(methods.size()), threads,
                   [&](int i, int t) { results[i] = simulate(sc, methods[i], opt, t); });
  return results;
}

namespace {
// The field keeps 34 bytes a node (four doubles, two flags); its sparse system's triplets, matrix and
// factor take more while it is solved. 300 bytes a node is an estimate, not a measurement, that errs
// towards refusing.
constexpr double kFieldBytesPerNode = 300.0;
}  // namespace

double estimate_run_bytes(const Scenario& sc, int steps, int save_every, FrameStorage storage) {
  const double n = sc.swarm.count();
  const double frames = steps / std::max(1, save_every) + 1.0;
  // Frames in memory, the per-step series, and the working state: positions, inputs, grid, distances per
  // obstacle, and the pair list and its scratch; 940 bytes a
  // robot was the peak measured with one obstacle before the faster step (1.93 GB for two methods of 1M
  // robots), which now peaks at 0.86 GB (docs/outputs.md): the estimate errs towards refusing. A
  // streamed run holds no frame or series row of its own: the sink writes each one as it comes. The MPS
  // pressure of every kept frame stays in memory (one value a robot and frame).
  const bool memory = storage == FrameStorage::memory;
  const double series = memory ? (steps + 1.0) * 8 * (3 + 5.0 * static_cast<double>(sc.tracked.size())) : 0.0;
  const double kept = memory ? frames * n * 2 * 8 : 0.0;
  const double pressure = sc.control.collision.law == CollisionLaw::mps ? frames * n * 8 : 0.0;
  // The filter keeps one correction a robot and frame, and its state (u_nom, the correction, a flag and
  // the MPS law's table of pairs) a step.
  const bool filtered = sc.control.safety.filter == SafetyFilter::barrier;
  const double correction = filtered ? frames * n * 8 + n * 80.0 : 0.0;
  // The liveness stage keeps its flag a robot and frame, like the pressure.
  const double deadlock = sc.control.liveness.rule != LivenessRule::none ? frames * n * 8 : 0.0;
  // The navigation field, solved once per run (sim/field_grid.h).
  double field = 0;
  if (sc.control.guidance.field == Guidance::harmonic && !sc.obstacles.empty()) {
    const FieldBox box = field_box(sc);
    field = box.nx * box.ny * kFieldBytesPerNode;
  }
  return kept + pressure + correction + deadlock + field + series +
         n * (940.0 + 24.0 * static_cast<double>(sc.obstacles.size()));
}

}  // namespace polywall
