// What ORCA's step costs (sim/orca.h; docs/model.md, "Extension: ORCA"), with docs/model.md's defaults.
// - BM_OrcaRun: the paper diamond's and the three obstacles' whole 3000-step runs of 1600 robots, one
//   thread: the time a step, everything the step does (preferred input, lines, programs, the pairs and
//   walls measured for the metrics). RVO2 2.0.3 takes 1.09 and 1.27 ms a step there (`make bench-rvo2`
//   measures it beside polywall on this machine); the target is a quarter of that.
// - BM_OrcaLarge: 30 steps of 100,000 robots (a 250 x 400 block at the paper's diamond), on 1 and 2
//   threads: the split's gain, whose target is 1.6x.
#include <benchmark/benchmark.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace {

using namespace polywall;

// A shipped scenario with methods.orca at its defaults (and no other method), `rows` x `cols` robots
// centred on y = 170 when given.
Scenario orca_scenario(const std::string& file, int rows = 0, int cols = 0) {
  nlohmann::json j = nlohmann::json::parse(read_scenario_text(POLYWALL_SOURCE_DIR "/scenarios/" + file));
  j["methods"] = {{"orca", nlohmann::json::object()}};
  if (rows > 0) {
    j["swarm"]["rows"] = rows;
    j["swarm"]["cols"] = cols;
    j["swarm"]["bottom_y"] = 170.0 - (rows - 1) * 0.5;
  }
  return parse_scenario(j.dump(), file);
}

void BM_OrcaRun(benchmark::State& state) {
  const char* file = state.range(0) == 0 ? "paper-diamond.json" : "paper-three-obstacles.json";
  const Scenario sc = orca_scenario(file);
  long long steps = 0;
  for (auto _ : state) {
    Simulation sim(sc, Method::orca, sc.steps, sc.steps, 1);
    while (sim.step()) {
    }
    steps += sc.steps;
  }
  state.SetLabel(std::string(file) + " orca, 1 thread");
  state.counters["time/step"] = benchmark::Counter(static_cast<double>(steps),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OrcaRun)->ArgName("scenario")->DenseRange(0, 1)->Iterations(1)->Unit(benchmark::kMillisecond);

constexpr int kLargeSteps = 30;

void BM_OrcaLarge(benchmark::State& state) {
  static const Scenario sc = orca_scenario("paper-diamond.json", 250, 400);
  const int threads = static_cast<int>(state.range(0));
  long long steps = 0;
  for (auto _ : state) {
    // The steps only: building the simulation (the lattice, the recorder) is not the step's cost.
    Simulation sim(sc, Method::orca, kLargeSteps, kLargeSteps, threads);
    const auto t0 = std::chrono::steady_clock::now();
    while (sim.step()) {
    }
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    steps += kLargeSteps;
  }
  state.SetLabel("100,000 robots, orca, " + std::to_string(threads) + " thread" + (threads > 1 ? "s" : ""));
  state.counters["time/step"] = benchmark::Counter(static_cast<double>(steps),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OrcaLarge)
    ->ArgName("threads")
    ->DenseRange(1, 2)
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();

}  // namespace
