// The baseline of a Python controller's overhead (bench/controller_overhead.py, docs/python.md, "Your own
// controller"): a step of a run whose law is a C++ one that returns a preallocated input, with everything
// a step does besides the law: the metrics' pairs and obstacle distances (the same passes as the
// controller's, sim/replay.h), the recorder, the frame, the advance. A controller step less this one is
// what calling Python costs polywall, besides the controller's own time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <limits>
#include <memory>

#include "sim/nominal_input.h"
#include "sim/replay.h"
#include "sim/simulation.h"
#include "store/store.h"

namespace polywall {
namespace {

// The input the benchmark's controllers return every step (N x 2 of it, made once): a small drift along
// x, so the pair lists are rebuilt now and then as in a run.
constexpr double kDrift = 0.005;

class FixedInput final : public NominalInput {
 public:
  explicit FixedInput(const Scenario& sc) : passes_(replay_passes(sc)), u_(2, sc.swarm.count()) {
    u_.row(0).setConstant(kDrift);
    u_.row(1).setZero();
  }
  bool compute(const Eigen::Matrix2Xd& p, StepContext& ctx, Eigen::Matrix2Xd& u) override {
    passes_.exact_below = ctx.exact_below;
    measure_for_metrics(p, ctx.sc, passes_, ctx.pairs, ctx.recorder.pair_collided(), ctx.od, &ctx.pool);
    u = u_;
    return false;
  }
  void filter(const Eigen::Matrix2Xd&, StepContext&, SafetyState&, Eigen::Matrix2Xd&, RobotRange) override {}

 private:
  MetricPasses passes_;
  Eigen::Matrix2Xd u_;
};

// CPU microseconds per step over `steps` steps of the paper's diamond (N = 1600), construction left out.
void BM_BookkeepingStep(benchmark::State& s) {
  static const Scenario sc = load_scenario(POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json");
  const int steps = static_cast<int>(s.range(0));
  // The least CPU time of the iterations: the machine's other work adds to a step, never takes away.
  double least = std::numeric_limits<double>::infinity();
  for (auto _ : s) {
    s.PauseTiming();
    Simulation sim(sc, std::make_unique<FixedInput>(sc), steps, steps);
    s.ResumeTiming();
    const std::clock_t t0 = std::clock();
    while (sim.step()) {
    }
    least = std::min(least, static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC);
  }
  s.counters["us_per_step"] = 1e6 * least / (steps + 1);
}

BENCHMARK(BM_BookkeepingStep)->Arg(300)->Unit(benchmark::kMillisecond)->Iterations(9);

}  // namespace
}  // namespace polywall
