// One step at N = 1600 (the paper's three obstacles, polygon_wall, one thread): the Gaussian repulsion
// against the MPS pressure with the central solve and with 5 Jacobi rounds (docs/implementation.md "MPS
// pressure between robots" gives the figures). Timing starts at step 1000, among the obstacles: at the start
// the lattice is perfect, the PPE's right-hand side is zero and a solve costs nothing, which would flatter
// the pressure. Every variant times the same 500 steps: with a time budget instead, each would time a
// different stretch of the run (the faster, the farther past the obstacles), and the ratios would follow the
// machine's load.
#include <benchmark/benchmark.h>

#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace {

using namespace polywall;

constexpr int kWarmUp = 1000;
constexpr int kTimed = 500;

Scenario three_obstacles(int solver) {  // -1 Gaussian, 0 central, else Jacobi rounds
  Scenario sc = load_scenario(POLYWALL_SOURCE_DIR "/scenarios/paper-three-obstacles.json");
  if (solver >= 0) {
    sc.control.collision.law = CollisionLaw::mps;
    sc.control.collision.solver = solver == 0 ? PressureSolver::central : PressureSolver::distributed;
    sc.control.collision.rounds = solver == 0 ? 5 : solver;
  }
  return sc;
}

void BM_ThreeObstaclesStep(benchmark::State& state) {
  const Scenario sc = three_obstacles(static_cast<int>(state.range(0)));
  Simulation sim(sc, Method::polygon_wall, 1'000'000, 1'000'000);
  for (int k = 0; k < kWarmUp; ++k) sim.step();
  for (auto _ : state) benchmark::DoNotOptimize(sim.step());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(collision_label(sc.control.collision));
}
// -1: the Gaussian (the paper); 0: mps central; 5: mps distributed, 5 rounds.
BENCHMARK(BM_ThreeObstaclesStep)->Arg(-1)->Arg(0)->Arg(5)->Unit(benchmark::kMicrosecond)->Iterations(kTimed);

}  // namespace
