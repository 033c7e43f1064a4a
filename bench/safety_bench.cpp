// What the safety filter (sim/safety.h) costs a step, 1600 robots, one thread, each method, on the paper's
// diamond (the swarm passes: the filter mostly checks rows that hold) and the suite's u-trap (it stalls
// against the cup: the filter binds for hundreds of robots every step). The target is a filtered step at
// most 1.5x the unfiltered one.
// - BM_SafetyStep: the same state (step 1500 of the filtered run, where the swarm meets the obstacle), one
//   step's terms without and with the filter after them: the filter's own cost.
// - BM_SafetyFilter: the whole 3000-step run with the filter off and on. The filtered swarm is another
//   swarm: on the u-trap it packs against the cup at pair_margin, where the Gaussian's pair list (6 sigma_c)
//   holds many more pairs, so its run costs more for that reason too.
#include <benchmark/benchmark.h>

#include "sim/forces.h"
#include "sim/formation.h"
#include "sim/safety.h"
#include "sim/scenario.h"
#include "sim/scenario_safety.h"
#include "sim/simulation.h"

namespace {

using namespace polywall;

Scenario scenario(int which, bool filtered) {
  Scenario sc = load_scenario(which == 0 ? POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json"
                                         : POLYWALL_SOURCE_DIR "/scenarios/suite/u-trap.json");
  sc.control.safety = default_safety(sc.swarm.robot_radius, sc.swarm.spacing);
  sc.control.safety.filter = filtered ? SafetyFilter::barrier : SafetyFilter::none;
  return sc;
}

void BM_SafetyFilter(benchmark::State& state) {
  const Scenario sc = scenario(static_cast<int>(state.range(0)), state.range(2) != 0);
  const Method method = state.range(1) == 0 ? Method::potential : Method::polygon_wall;
  long long steps = 0;
  for (auto _ : state) {
    Simulation sim(sc, method, sc.steps, sc.steps, 1);
    while (sim.step()) {
    }
    steps += sc.steps;
  }
  state.SetLabel(std::string(state.range(0) == 0 ? "paper-diamond " : "u-trap ") + method_name(method) +
                 (state.range(2) ? " filtered" : " unfiltered"));
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["time/step"] = benchmark::Counter(static_cast<double>(steps),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SafetyFilter)
    ->ArgNames({"scenario", "method", "filter"})
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// One step's input terms at a fixed state, as Simulation::step sums them (sim/simulation.cpp), then the
// filter when range(2) is 1.
void BM_SafetyStep(benchmark::State& state) {
  const Scenario sc = scenario(static_cast<int>(state.range(0)), true);
  const Method method = state.range(1) == 0 ? Method::potential : Method::polygon_wall;
  const bool filtered = state.range(2) != 0;
  Eigen::Matrix2Xd p;
  {
    Simulation sim(sc, method, sc.steps, sc.steps, 1);
    while (sim.steps_done() < 1500 && sim.step()) {
    }
    p = sim.positions();
  }
  const int n = static_cast<int>(p.cols());
  const Lattice lattice = make_lattice(sc.swarm, sc.control);
  const double collision = 2 * sc.swarm.robot_radius;
  PairList list;
  PairStats stats;
  std::vector<char> collided(n, 0);
  ObstacleDistances od;
  SafetyState safety;
  init_safety_state(n, safety);
  Eigen::Matrix2Xd u(2, n);
  const double exact_below = sc.control.safety.wall_range;
  for (auto _ : state) {
    u.setZero();
    add_formation_input(p, lattice, sc.swarm.spacing, sc.control, u);
    add_goal_input(p, lattice, sc.control, u);
    add_repulsion_input(p, sc.control, collision, u, stats, collided, list);
    compute_obstacle_distances(p, sc.obstacles, od, exact_below);
    if (method == Method::polygon_wall)
      add_polygon_wall_input(od, *sc.polygon_wall, u);
    else
      add_potential_input(p, sc.obstacles, *sc.potential, sc.control.alpha, sc.swarm.robot_radius, u);
    if (filtered)
      apply_safety_filter(
          p, sc.obstacles, od, sc.control.safety,
          [&](int i, std::vector<SafetyNeighbour>& near) {
            pair_list_neighbours(list, i, sc.control.safety.pair_range, near);
          },
          u, safety, RobotRange{0, n});
    benchmark::DoNotOptimize(u.data());
  }
  state.SetLabel(std::string(state.range(0) == 0 ? "paper-diamond " : "u-trap ") + method_name(method) +
                 (filtered ? " filtered" : " unfiltered"));
}
BENCHMARK(BM_SafetyStep)
    ->ArgNames({"scenario", "method", "filter"})
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->MinTime(1.0)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
