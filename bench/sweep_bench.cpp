// The sweep's own cost per run (planning, hashing, claiming, writing and reading back the run's files,
// its results.csv row) against the simulation of one paper-scale run: the issue wants it below 5%.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "store/output_file.h"
#include "sweep/claims.h"
#include "sweep/plan.h"
#include "sweep/results.h"
#include "sweep/run_one.h"
#include "sweep/sweep_file.h"

namespace {

using namespace polywall;
namespace fs = std::filesystem;

const sweep::SweepDef& shipped() {
  static const sweep::SweepDef def = sweep::load_sweep(POLYWALL_SOURCE_DIR "/sweeps/paper-robustness.json");
  return def;
}

// Seconds one planned run of the shipped sweep takes to simulate (the paper's own gains, three obstacles).
double paper_run_seconds(const sweep::PlannedRun& run) {
  static const double seconds = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(sweep::simulate_run(run));
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }();
  return seconds;
}

// Planning: parse the sweep file and its scenarios, resolve and validate every run, hash it.
void BM_SweepPlanPerRun(benchmark::State& state) {
  size_t runs = 0;
  for (auto _ : state) {
    const sweep::Plan plan =
        sweep::make_plan(sweep::load_sweep(POLYWALL_SOURCE_DIR "/sweeps/paper-robustness.json"));
    runs = plan.runs.size();
    benchmark::DoNotOptimize(plan.runs.data());
  }
  state.counters["runs"] = static_cast<double>(runs);
  state.counters["us/run"] = benchmark::Counter(static_cast<double>(state.iterations() * runs),
                                                benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SweepPlanPerRun)->Unit(benchmark::kMillisecond);

// Everything a run costs besides its simulation: claim, scenario.json and metrics.json written atomically,
// the claim released, the record read back and its results.csv row; plus its share of the planning.
void BM_SweepOverheadPerRun(benchmark::State& state) {
  const sweep::SweepDef& def = shipped();
  const sweep::Plan plan = sweep::make_plan(def);
  const sweep::PlannedRun& run = plan.runs[6 * 5 + 2];  // k_w = 0.4, H = 1: the paper's gains
  const nlohmann::json record = sweep::simulate_run(run);
  const fs::path dir = fs::temp_directory_path() / ("polywall-sweep-bench-" + std::to_string(::getpid()));
  const std::string run_dir = sweep::run_dir(dir.string(), run.run_id);
  ensure_directory(run_dir);
  const auto plan_t0 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(
      sweep::make_plan(sweep::load_sweep(POLYWALL_SOURCE_DIR "/sweeps/paper-robustness.json")));
  const double plan_share =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - plan_t0).count() / plan.runs.size();
  sweep::Plan one;
  one.axis_columns = plan.axis_columns;
  one.runs.push_back(run);
  one.runs.back().index = 0;
  double files = 0;  // seconds spent on the run's files, over every iteration
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    {
      std::optional<sweep::Claim> claim = sweep::Claim::acquire(sweep::claim_path(dir.string(), run.run_id));
      write_file_atomic(run_dir + "/scenario.json", run.resolved.dump(2) + "\n");
      write_file_atomic(sweep::metrics_path(dir.string(), run.run_id), record.dump(2) + "\n");
    }
    std::optional<nlohmann::json> back = sweep::read_run_metrics(dir.string(), run.run_id);
    benchmark::DoNotOptimize(sweep::results_csv(def, one, {*back}));
    files += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  fs::remove_all(dir);
  const double per_run =
      files / static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations())) + plan_share;
  state.counters["plan us/run"] = plan_share * 1e6;
  state.counters["overhead us/run"] = per_run * 1e6;
  state.counters["paper run s"] = paper_run_seconds(run);
  state.counters["overhead %"] = 100 * per_run / paper_run_seconds(run);
}
BENCHMARK(BM_SweepOverheadPerRun)->Unit(benchmark::kMicrosecond);

}  // namespace
