// What the safety filter (sim/safety.h) costs a step, 1600 robots, one thread, each method, on the paper's
// diamond (the swarm passes: the filter mostly checks rows that hold) and the suite's u-trap (it stalls
// against the cup: the filter binds for hundreds of robots every step). The target is a filtered step at
// most 1.5x the unfiltered one.
// - BM_SafetyStep: 40 steps of the filtered run from step 1500, where the swarm meets the obstacle: one
//   step's terms, and the filter after them, each timed: the filter's own cost.
// - BM_SafetyFilter: the whole 3000-step run with the filter off and on. The filtered swarm is another
//   swarm: on the u-trap it packs against the cup at pair_margin, where the Gaussian's pair list (6 sigma_c)
//   holds many more pairs, so its run costs more for that reason too.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <vector>

#include "bench/paper_nominal.h"
#include "scenario/formation.h"
#include "scenario/scenario.h"
#include "scenario/scenario_safety.h"
#include "sim/forces.h"
#include "sim/safety.h"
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

// One state of the filtered run, with the pair list and obstacle distances the step keeps for it.
struct StepState {
  Eigen::Matrix2Xd p;
  PairList list;
  ObstacleDistances od;
};

// One step's input terms, as Simulation::step sums them (sim/simulation.cpp), then the filter after them, at
// kStates steps of the filtered run in turn (steps 1500 to 1539, where the swarm meets the obstacle), as a
// run meets them. In turn, because a branch predictor that sees one state over and over learns its branches,
// which flatters whatever branches most; a run never sees a step twice. The filter starts each robot's
// solve from the rows of its answer the step before, as in a run.
// Each iteration times both parts, so the ratio compares them under the same conditions: on a shared
// machine the speed of the whole can drift by half between two benchmarks run one after the other.
// Counters: `unfiltered` and `filter` (seconds per step) and `ratio` = (unfiltered + filter) / unfiltered,
// the filtered step over the unfiltered one; the benchmark's own time is the filtered step.
constexpr int kStates = 40;

void BM_SafetyStep(benchmark::State& state) {
  const Scenario sc = scenario(static_cast<int>(state.range(0)), true);
  const Method method = state.range(1) == 0 ? Method::potential : Method::polygon_wall;
  std::vector<std::unique_ptr<StepState>> states;
  {
    Simulation sim(sc, method, sc.steps, sc.steps, 1);
    while (sim.steps_done() < 1500 && sim.step()) {
    }
    for (int k = 0; k < kStates; ++k) {
      states.push_back(std::make_unique<StepState>());
      states.back()->p = sim.positions();
      sim.step();
    }
  }
  const int n = static_cast<int>(states[0]->p.cols());
  const Lattice lattice = make_lattice(sc.swarm, sc.control);
  const SafetyDef& def = sc.control.safety;
  PairStats stats;
  std::vector<char> collided(n, 0);
  SafetyState safety;
  init_safety_state(n, safety);
  Eigen::Matrix2Xd u(2, n);
  using Clock = std::chrono::steady_clock;
  Clock::duration terms_time{}, filter_time{};
  int next = 0;
  for (auto _ : state) {
    StepState& at = *states[next];
    next = (next + 1) % kStates;
    const Eigen::Matrix2Xd& p = at.p;
    const auto t0 = Clock::now();
    paper_nominal_input(p, sc, lattice, method, at.list, def.wall_range, stats, collided, at.od, u);
    benchmark::DoNotOptimize(u.data());
    const auto t1 = Clock::now();
    apply_safety_filter(
        p, sc.obstacles, at.od, def,
        [&](int i, RowBuffer& rows, int from, int before) {
          return pair_list_rows(at.list, i, def, rows, from, before);
        },
        u, safety, RobotRange{0, n});
    benchmark::DoNotOptimize(u.data());
    const auto t2 = Clock::now();
    terms_time += t1 - t0;
    filter_time += t2 - t1;
  }
  const double steps = static_cast<double>(state.iterations());
  const double terms = std::chrono::duration<double>(terms_time).count() / steps;
  const double filter = std::chrono::duration<double>(filter_time).count() / steps;
  state.counters["unfiltered"] = terms;
  state.counters["filter"] = filter;
  state.counters["ratio"] = (terms + filter) / terms;
  state.SetLabel(std::string(state.range(0) == 0 ? "paper-diamond " : "u-trap ") + method_name(method));
}
BENCHMARK(BM_SafetyStep)
    ->ArgNames({"scenario", "method"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->MinTime(2.0)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
