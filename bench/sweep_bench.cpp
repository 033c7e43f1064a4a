// The sweep's own cost per run (planning, hashing, claiming, writing and reading back the run's files,
// its results.csv row) against the simulation of one paper-scale run: the issue wants it below 5%. And
// sweeps at cluster scale: a 1,000,000-run plan with its plan.json, a merge of 100,000 runs, and the
// resume scan that finds which of a shard's runs are done.
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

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
    runs = plan.size();
    benchmark::DoNotOptimize(plan.ids.data());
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
  const sweep::PlannedRun run =
      sweep::planned_run(def, plan, 6 * 5 + 2);  // k_w = 0.4, H = 1: the paper's gains
  const nlohmann::json record = sweep::simulate_run(run);
  const fs::path dir = fs::temp_directory_path() / ("polywall-sweep-bench-" + std::to_string(::getpid()));
  const std::string run_dir = sweep::run_dir(dir.string(), run.run_id);
  ensure_directory(run_dir);
  const auto plan_t0 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(
      sweep::make_plan(sweep::load_sweep(POLYWALL_SOURCE_DIR "/sweeps/paper-robustness.json")));
  const double plan_share =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - plan_t0).count() / plan.size();
  const std::vector<std::string> metrics = sweep::metric_columns();
  double files = 0;  // seconds spent on the run's files, over every iteration
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    {
      std::optional<sweep::Claim> claim = sweep::Claim::acquire(sweep::claim_path(dir.string(), run.run_id));
      write_file_atomic(run_dir + "/scenario.json", run.resolved.dump(2) + "\n");
      write_file_atomic(sweep::metrics_path(dir.string(), run.run_id), record.dump(2) + "\n");
    }
    std::optional<nlohmann::json> back = sweep::read_run_metrics(dir.string(), run.run_id);
    std::string row;
    sweep::append_results_row(row, def, plan, run.index, run.values, *back, metrics);
    benchmark::DoNotOptimize(row);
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

// A sweep file of `a` x `b` runs of the tests' 4 x 4 swarm, in a fresh temporary folder.
fs::path scale_sweep(const std::string& name, int a, int b) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("polywall-{}-{}", name, ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.json") << fmt::format(
      R"({{"name": "{}", "base": "{}", "overrides": {{"steps": 60, "tracked": []}},
          "studies": [{{"name": "g", "method": "polygon_wall",
            "axes": {{"methods.polygon_wall.k_w": {{"from": 0.1, "to": 1.6, "num": {}}},
                     "methods.polygon_wall.H": {{"from": 0.5, "to": 2, "num": {}}}}}}}]}})",
      name, POLYWALL_SOURCE_DIR "/tests/sweep/tiny.json", a, b);
  return dir;
}

double peak_rss_mb() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024;  // KB on Linux
}

// User and system CPU seconds of every thread of this process so far: on a machine shared with other
// work, steadier than the wall time.
double process_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

// 1,000,000 runs (two axes of 1000): load, resolve, validate and hash every run, then stream plan.json.
// The plan keeps 8 bytes a run; the peak RSS is the whole benchmark process's so far.
void BM_SweepPlanMillion(benchmark::State& state) {
  const fs::path dir = scale_sweep("plan-million", 1000, 1000);
  size_t runs = 0;
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    const sweep::SweepDef def = sweep::load_sweep((dir / "sweep.json").string());
    const sweep::Plan plan = sweep::make_plan(def);
    sweep::write_plan_json((dir / "plan.json").string(), def, plan);
    runs = plan.size();
  }
  state.counters["runs"] = static_cast<double>(runs);
  state.counters["CPU s (all threads)"] = process_cpu_seconds() - cpu0;
  state.counters["plan.json MB"] = static_cast<double>(fs::file_size(dir / "plan.json")) / 1e6;
  state.counters["peak RSS MB"] = peak_rss_mb();
  fs::remove_all(dir);
}
BENCHMARK(BM_SweepPlanMillion)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// A sweep folder of 100,000 done runs, each with a copy of one real run's metrics.json.
struct DoneSweep {
  fs::path dir;
  sweep::SweepDef def;
  sweep::Plan plan;
};
const DoneSweep& done_sweep() {
  static const DoneSweep done = [] {
    DoneSweep d;
    d.dir = scale_sweep("merge", 1000, 100);
    d.def = sweep::load_sweep((d.dir / "sweep.json").string());
    d.plan = sweep::make_plan(d.def);
    nlohmann::json record = sweep::simulate_run(sweep::planned_run(d.def, d.plan, 0));
    for (size_t i = 0; i < d.plan.size(); ++i) {
      const std::string id = sweep::run_id_text(d.plan.ids[i]);
      record["run_id"] = id;
      ensure_directory(sweep::run_dir(d.dir.string(), id));
      std::ofstream(sweep::metrics_path(d.dir.string(), id)) << record.dump(2) << "\n";
    }
    return d;
  }();
  // The 100,000 run folders go when the benchmark ends.
  static const struct Remove {
    fs::path dir;
    ~Remove() { fs::remove_all(dir); }
  } remove{done.dir};
  return done;
}

// --merge's work past the plan: results.csv and timings.csv streamed from 100,000 metrics.json files.
void BM_SweepMerge100k(benchmark::State& state) {
  const DoneSweep& d = done_sweep();
  for (auto _ : state) {
    const sweep::MissingRuns missing = sweep::write_tables(d.dir.string(), d.def, d.plan, 0);
    if (missing.count) state.SkipWithError("runs missing");
  }
  state.counters["runs"] = static_cast<double>(d.plan.size());
  state.counters["results.csv MB"] = static_cast<double>(fs::file_size(d.dir / "results.csv")) / 1e6;
}
BENCHMARK(BM_SweepMerge100k)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The resume scan of a shard of K/N: one metrics.json read and checked per run of the shard (and no
// listing of runs/), over the 100,000 done runs; N = 1 is the whole sweep.
void BM_SweepResumeScan(benchmark::State& state) {
  const DoneSweep& d = done_sweep();
  const size_t n = static_cast<size_t>(state.range(0));
  size_t done = 0;
  for (auto _ : state) {
    done = 0;
    for (size_t i = 0; i < d.plan.size(); i += n)
      done += sweep::read_run_metrics(d.dir.string(), sweep::run_id_text(d.plan.ids[i])).has_value();
  }
  state.counters["runs scanned"] = static_cast<double>(done);
  state.counters["us/run"] = benchmark::Counter(static_cast<double>(state.iterations() * done),
                                                benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SweepResumeScan)->Arg(1)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
