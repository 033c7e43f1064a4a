#include <fmt/format.h>

#include <filesystem>

#include "app/cli.h"
#include "app/commands.h"
#include "app/progress.h"
#include "app/run_plan.h"
#include "sim/metrics_table.h"
#include "sim/run.h"
#include "store/field_file.h"
#include "store/output_file.h"
#include "store/output_folder.h"
#include "store/output_path.h"
#include "store/run_writer.h"
#include "store/store.h"

namespace polywall::app {

namespace {

constexpr const char* kHelp = R"(usage: polywall run SCENARIO [options]

Simulates the scenario with each obstacle method, side by side on parallel threads, and writes under
DIR/<method>/:
  trajectory.npy  float64 array (floor(K/S)+1, N, 2): positions after 0, S, 2S, ... steps, robot id-1
  tracked.csv     per step: each tracked robot's distance to its neighbours (d59_19, ...) and its
                  signed distance to the nearest obstacle (d59_wall)
  metrics.json    collisions, minimum distances, detour, formation error, cleared step, parameter count
and DIR/summary.json with both methods' metrics. Frames are written as the run makes them, so memory
does not grow with the run's length; every file appears only when complete.

options:
  --method M       potential, polygon_wall, orca or both (default both: every method the scenario defines)
  --steps K        simulate K steps instead of the scenario's "steps"
  --save-every S   keep every S-th step in trajectory.npy (default 1); metrics use every step
  --out DIR        output folder (default out/<scenario name>)
  --threads T      threads in all (default: one per core); results do not depend on it. Each method
                   gets its share, side by side; threads beyond one per method split each method's
                   step, once it has at least 8,000 robots per thread (smaller swarms gain nothing)
  --quiet          no progress bar (shown only on a terminal anyway) and no summary on stdout
  --help           this text

exit codes: 0 ok, 1 runtime failure, 2 bad input or usage
)";

// One row per measure of the metrics table, one column per method.
void print_side_by_side(const Scenario& sc, const std::vector<RunResult>& runs) {
  fmt::print("  {:<34}", "");
  for (const auto& r : runs) fmt::print(" {:>18}", method_name(r.method));
  fmt::print("\n");
  for (const MetricDef& def : metric_defs()) {
    if (def.role == MetricRole::detail || !metric_applies(def, sc)) continue;
    fmt::print("  {:<34}", def.text);
    for (const auto& r : runs) fmt::print(" {:>18}", format_metric(def, metric_value(def, r.metrics)));
    fmt::print("\n");
  }
}

}  // namespace

int run_command(int argc, char** argv) {
  const auto parsed =
      cli::Args::parse(argc, argv, {"method", "steps", "save-every", "out", "threads"}, {"quiet"}, kHelp);
  if (!parsed) return kExitOk;
  const cli::Args& args = *parsed;
  if (args.positionals().size() != 1) throw InputError("expected one SCENARIO file (see --help)");
  const Scenario sc = load_scenario(args.positionals()[0]);
  const std::vector<Method> methods = select_methods(sc, args.value_or("method", "both"));
  RunOptions opt;
  opt.steps = static_cast<int>(args.integer("steps", 0, 1'000'000'000).value_or(sc.steps));
  opt.save_every = static_cast<int>(args.integer("save-every", 1, 1'000'000'000).value_or(1));
  const int threads = static_cast<int>(args.integer("threads", 0, 1024).value_or(0));
  const std::string dir = args.value_or("out", path_inside("out", sc.name));

  store::claim_output_folder(dir);
  store::note_scenario(sc);
  store::check_resources(sc, *opt.steps, opt.save_every, methods.size(), dir, FrameStorage::streamed);

  // Each method's frames go to its trajectory.npy as they are made, under a temporary name until the end.
  store::RunWriter writer(dir, sc, methods, *opt.steps, opt.save_every);
  // The navigation field, if the scenario steers by one: the one stored here for this scenario, or solved
  // once and kept for the next command.
  opt.field = store::obtain_field(dir, sc, true);
  opt.sink = [&](Method m) { return writer.sink(m); };
  Progress progress(fmt::format("run {}", sc.name), !args.flag("quiet") && Progress::stderr_is_terminal());
  opt.progress = [&](Method m, int done, int total) { progress.update(method_name(m), done, total); };
  std::vector<RunResult> runs = simulate_methods(sc, methods, opt, threads);
  progress.finish();

  writer.commit(runs);
  if (!args.flag("quiet")) {
    fmt::print("{}: {} robots, {} steps", sc.name, sc.swarm.count(), *opt.steps);
    for (const auto& r : runs) fmt::print(", {} {:.2f} s", method_name(r.method), r.seconds);
    fmt::print("\n");
    print_side_by_side(sc, runs);
    fmt::print("wrote {}\n", dir);
  }
  return kExitOk;
}

}  // namespace polywall::app
