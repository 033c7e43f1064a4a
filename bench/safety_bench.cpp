// What the safety filter (sim/safety.h) costs a step: the whole 3000-step run of 1600 robots with the
// filter off and on, each method, on the paper's diamond (the swarm passes: the filter mostly checks rows
// that hold) and the suite's u-trap (it stalls against the cup: the filter binds for hundreds of robots
// every step). One thread, wall clock; the target is a filtered step at most 1.5x the unfiltered one.
#include <benchmark/benchmark.h>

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
  state.counters["us/step"] = benchmark::Counter(static_cast<double>(steps) * 1e-6,
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SafetyFilter)
    ->ArgNames({"scenario", "method", "filter"})
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Iterations(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
