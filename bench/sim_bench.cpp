// Steps per second of the simulation core: the paper's diamond scenario per method, and square swarms
// of 4k to 1M robots with the paper's gains and no obstacle (cost per step should grow linearly in N),
// on one thread and split across two (sim/step_pool.h). Wall-clock rates: a split step's work is on
// two threads, so the CPU time of one says nothing.
#include <benchmark/benchmark.h>

#include <cmath>

#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace {

using namespace polywall;

const Scenario& diamond() {
  static const Scenario sc = load_scenario(POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json");
  return sc;
}

// The paper's whole run (3000 steps, two frames kept) per iteration, so that every figure covers the same
// stretch: the approach, the pass around the obstacle and the regrouping cost different amounts a step.
void step_loop(benchmark::State& state, const Scenario& sc, Method method) {
  long long steps = 0;
  for (auto _ : state) {
    Simulation sim(sc, method, sc.steps, sc.steps, static_cast<int>(state.range(0)));
    while (sim.step()) {
    }
    steps += sc.steps;
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["N"] = sc.swarm.count();
}

void BM_DiamondPotential(benchmark::State& s) { step_loop(s, diamond(), Method::potential); }
void BM_DiamondPolygonWall(benchmark::State& s) { step_loop(s, diamond(), Method::polygon_wall); }
// Both methods on one thread and split across two, wall clock.
void diamond_args(benchmark::internal::Benchmark* b) {
  b->ArgName("threads")->MinTime(2.0)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_DiamondPotential)->Apply(diamond_args);
BENCHMARK(BM_DiamondPolygonWall)->Apply(diamond_args);

// A square swarm of range(0) robots stepped on range(1) threads, whatever kMinRobotsPerThread says: this
// is the measurement that sets it.
void BM_SquareSwarm(benchmark::State& state) {
  Scenario sc = diamond();
  sc.obstacles.clear();
  sc.tracked.clear();
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(state.range(0)))));
  sc.swarm.rows = sc.swarm.cols = side;
  // Fewer kept steps for big swarms so the series stay small; a run this long is never reached.
  Simulation sim(sc, Method::polygon_wall, 100'000, 100'000, static_cast<int>(state.range(1)));
  // A few steps first, so the timed ones include pair-list rebuilds at their usual rate, not the first
  // build's allocations.
  for (int k = 0; k < 3; ++k) sim.step();
  for (auto _ : state) benchmark::DoNotOptimize(sim.step());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["ns/robot/step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * side * side,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["N"] = side * side;
}
BENCHMARK(BM_SquareSwarm)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{2'000, 4'000, 8'000, 16'000, 32'000, 100'000, 1'000'000}, {1, 2}})
    ->MinTime(2.0)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
