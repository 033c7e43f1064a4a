// A trajectory of the user's own method as a contender (store/imported.h): reading a 3000-step,
// 1600-robot .npy and measuring its metrics (the checks, the pairs, the walls and the recorder:
// sim/replay.h), against the metrics pass of a built-in run of the same size (the recorder alone, fed what
// the step measured anyway). docs/scenarios.md, "Your own method", asks at most 2x. Wall time and the
// process's CPU time (both threads of the replay) are reported.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "scenario/formation.h"
#include "sim/metrics.h"
#include "sim/mps.h"
#include "store/imported.h"
#include "store/store.h"

namespace polywall {
namespace {

struct Imported {
  Scenario sc;
  RunResult run;
  std::string dir;
};

// The paper's diamond simulated once (polygon_wall, every step kept) and written as a run folder.
const Imported& imported() {
  static const Imported once = [] {
    Imported out;
    out.sc = load_scenario(POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json");
    RunOptions opt;
    opt.save_every = 1;
    out.run = simulate(out.sc, Method::polygon_wall, opt, 1);
    out.dir = (std::filesystem::temp_directory_path() / "polywall-import-bench").string();
    store::write_runs(out.dir, out.sc, {out.run});
    return out;
  }();
  return once;
}

void BM_ImportTrajectoryMetrics(benchmark::State& s) {
  const Imported& in = imported();
  Contender c{"mine", Method::polygon_wall, in.sc.control, in.sc.hash};
  c.source = ContenderSource::trajectory;
  c.path = in.dir + "/polygon_wall/trajectory.npy";
  for (auto _ : s) benchmark::DoNotOptimize(store::read_own_run(in.sc, c).metrics.detour_mean);
}

// What a built-in run spends on its metrics: the recorder's record and path lengths each step, the pairs
// and obstacle distances handed to it by the step (measured here once, at the start).
void BM_BuiltInMetricsPass(benchmark::State& s) {
  const Imported& in = imported();
  const Scenario& sc = in.sc;
  const Lattice lattice = make_lattice(sc.swarm, sc.control);
  StepPool pool(1);
  Eigen::Matrix2Xd p = in.run.trajectory.frame(0), moved(2, p.cols());
  MpsCandidates candidates;
  PairStats pairs;
  ObstacleDistances od;
  ObstacleParts parts;
  std::vector<char> collided(p.cols(), 0);
  measure_pairs(p, 3.0, 0.2, candidates, pairs, collided);
  compute_obstacle_distances(p, sc.obstacles, od, sc.swarm.robot_radius);
  for (auto _ : s) {
    MetricsRecorder recorder(sc, lattice, in.run.steps, p);
    for (int k = 0; k <= in.run.steps; ++k) {
      const auto at = in.run.trajectory.frame(k);
      recorder.record(k, at, pairs, od, &pool);
      if (k < in.run.steps) {
        moved = in.run.trajectory.frame(k + 1) - at;
        recorder.add_displacement(moved, &pool);
      }
    }
    RunResult out;
    recorder.finish(in.run.trajectory.frame(in.run.steps), Method::polygon_wall, out);
    benchmark::DoNotOptimize(out.metrics.detour_mean);
  }
}

BENCHMARK(BM_ImportTrajectoryMetrics)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_BuiltInMetricsPass)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace polywall
