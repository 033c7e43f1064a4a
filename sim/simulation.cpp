// The synchronous step of MODEL.md (paper eq. 20-21), and runs made of it.
#include "sim/simulation.h"

#include <algorithm>
#include <chrono>
#include <exception>

#include <fmt/format.h>
#include <thread>

#include "sim/mps.h"

namespace polywall {

namespace {

// How often the progress callback hears from a run: often enough for a smooth bar, rarely enough to cost
// nothing.
constexpr int kProgressEvery = 50;

}  // namespace

Simulation::Simulation(const Scenario& sc, Method method, int steps, int save_every)
    : sc_(sc),
      method_(method),
      steps_(steps),
      save_every_(std::max(1, save_every)),
      lattice_(make_lattice(sc.swarm, sc.control)),
      p_(start_positions(sc.swarm)),
      u_(2, sc.swarm.count()),
      // The wall law reads s below H and the metrics below r: farther distances need not be exact.
      exact_below_(
          std::max(sc.swarm.robot_radius, method == Method::polygon_wall ? sc.polygon_wall->H : 0.0)),
      recorder_(sc, lattice_, steps, p_) {
  out_.method = method;
  out_.steps = steps;
  out_.save_every = save_every_;
  out_.trajectory.resize(p_.size(), steps / save_every_ + 1);
  if (sc.control.collision.law == CollisionLaw::mps) {
    mps_ = std::make_unique<MpsState>();
    init_mps_state(sc.control.collision, sc.swarm.spacing, sc.swarm.count(), *mps_);
    out_.pressure.resize(sc.swarm.count(), out_.trajectory.cols());
  }
}

Simulation::~Simulation() = default;

bool Simulation::step() {
  if (k_ > steps_) return false;
  if (k_ % save_every_ == 0) out_.trajectory.col(k_ / save_every_) = p_.reshaped();
  const double collision = 2 * sc_.swarm.robot_radius;
  u_.setZero();
  add_formation_input(p_, lattice_, sc_.swarm.spacing, sc_.control, u_);
  add_goal_input(p_, lattice_, sc_.control, u_);
  if (!mps_)
    add_repulsion_input(p_, sc_.control, collision, u_, pairs_, recorder_.pair_collided(), pair_list_);
  else  // no u_c; the metrics' pairs are measured on their own
    measure_pairs(p_, std::max(sc_.control.collision.r_e, collision), collision, mps_->metrics_grid, pairs_,
                  recorder_.pair_collided());
  compute_obstacle_distances(p_, sc_.obstacles, od_, exact_below_);
  if (method_ == Method::polygon_wall)
    add_polygon_wall_input(od_, *sc_.polygon_wall, u_);
  else
    add_potential_input(p_, sc_.obstacles, *sc_.potential, sc_.control.alpha, sc_.swarm.robot_radius, u_);
  if (mps_) {  // p* = p + u_f + u_g + u_o, then the pressure correction (sim/mps.h)
    add_mps_pressure_input(p_, sc_.obstacles, sc_.swarm.spacing, u_, *mps_);
    if (k_ % save_every_ == 0) out_.pressure.col(k_ / save_every_) = mps_->P;
  }
  recorder_.record(k_, p_, pairs_, od_);
  if (!(u_.array().abs() < kRunawayDistance).all()) {  // also catches NaN
    runaway_ = find_runaway(sc_, method_, lattice_, p_, k_);
  }
  if (k_ == steps_ || runaway_) {
    k_++;  // the last state is measured, not advanced
    return false;
  }
  p_ += u_;
  recorder_.add_displacement(u_);
  k_++;
  return true;
}

RunResult Simulation::finish() {
  recorder_.finish(p_, method_, out_);
  if (mps_) write_pressure_metrics(*mps_, out_.metrics);
  return std::move(out_);
}

RunResult simulate(const Scenario& sc, Method method, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const int steps = opt.steps.value_or(sc.steps);
  Simulation sim(sc, method, steps, opt.save_every);
  while (sim.step())
    if (opt.progress && sim.steps_done() % kProgressEvery == 0) opt.progress(method, sim.steps_done(), steps);
  if (sim.runaway()) throw SimulationError(describe_runaway(sc, method, *sim.runaway()));
  if (opt.progress) opt.progress(method, steps, steps);
  RunResult out = sim.finish();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<RunResult> simulate_methods(const Scenario& sc, const std::vector<Method>& methods,
                                        const RunOptions& opt, int threads) {
  std::vector<RunResult> results(methods.size());
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (threads == 1 || methods.size() < 2) {
    for (size_t i = 0; i < methods.size(); ++i) results[i] = simulate(sc, methods[i], opt);
    return results;
  }
  // Each method is its own single-threaded simulation, so its bits never depend on the thread count.
  // A failure is carried out of its thread and rethrown here, once every thread has stopped.
  std::vector<std::exception_ptr> failures(methods.size());
  std::vector<std::thread> pool;
  for (size_t i = 0; i < methods.size(); ++i)
    pool.emplace_back([&, i] {
      try {
        results[i] = simulate(sc, methods[i], opt);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    });
  for (auto& t : pool) t.join();
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
  return results;
}

double estimate_run_bytes(const Scenario& sc, int steps, int save_every) {
  const double n = sc.swarm.count();
  const double frames = steps / std::max(1, save_every) + 1.0;
  const double series = (steps + 1.0) * 8 * (3 + 5.0 * static_cast<double>(sc.tracked.size()));
  // Trajectory, per-step series, and the working state: positions, inputs, grid, distances per obstacle,
  // and the pair list (about 20 pairs a robot at 32 bytes each in a lattice swarm).
  // The MPS pressure keeps one more value a robot and frame.
  const double values = sc.control.collision.law == CollisionLaw::mps ? 3 : 2;
  return frames * n * values * 8 + series + n * (800.0 + 24.0 * static_cast<double>(sc.obstacles.size()));
}

}  // namespace polywall
