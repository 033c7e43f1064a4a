#include <fmt/format.h>

#include <filesystem>

#include "app/cli.h"
#include "app/commands.h"
#include "app/progress.h"
#include "app/run_plan.h"
#include "sim/contenders.h"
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

Simulates each contender of the scenario (its `contenders`, or else each obstacle method it defines),
side by side on parallel threads, and writes under DIR/<contender>/ (DIR/<method>/ without `contenders`):
  trajectory.npy  float64 array (floor(K/S)+1, N, 2): positions after 0, S, 2S, ... steps, robot id-1
  tracked.csv     per step: each tracked robot's distance to its neighbours (d59_19, ...) and its
                  signed distance to the nearest obstacle (d59_wall)
  metrics.json    collisions, minimum distances, detour, formation error, cleared step, parameter count
and DIR/summary.json with every contender's metrics. Frames are written as the run makes them, so memory
does not grow with the run's length; every file appears only when complete.

options:
  --method M       potential, polygon_wall, orca or both (default both: every method the scenario
                   defines); with `contenders`, those that run M
  --contenders A,B run only these contenders, in this order (default: all, in the scenario's order)
  --steps K        simulate K steps instead of the scenario's "steps"
  --save-every S   keep every S-th step in trajectory.npy (default 1); metrics use every step
  --out DIR        output folder (default out/<scenario name>)
  --threads T      threads in all (default: one per core); results do not depend on it. Each method
                   (contender) gets its share, side by side; threads beyond one each split its
                   step, once it has at least 8,000 robots per thread (smaller swarms gain nothing)
  --quiet          no progress bar (shown only on a terminal anyway) and no summary on stdout
  --help           this text

exit codes: 0 ok, 1 runtime failure, 2 bad input or usage
)";

// One row per measure of the metrics table, one column per contender.
void print_side_by_side(const Scenario& sc, const std::vector<RunResult>& runs) {
  fmt::print("  {:<34}", "");
  for (const auto& r : runs) fmt::print(" {:>18}", r.contender);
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
  const auto parsed = cli::Args::parse(
      argc, argv, {"method", "contenders", "steps", "save-every", "out", "threads"}, {"quiet"}, kHelp);
  if (!parsed) return kExitOk;
  const cli::Args& args = *parsed;
  if (args.positionals().size() != 1) throw InputError("expected one SCENARIO file (see --help)");
  const Scenario sc = load_scenario(args.positionals()[0]);
  // The user's own methods (a run folder, a trajectory) are read by render and report, never simulated.
  std::vector<Contender> contenders;
  for (Contender& c : select_contenders(sc, args.value_or("method", "both"), args.value_or("contenders", "")))
    if (c.simulated()) contenders.push_back(std::move(c));
  if (contenders.empty())
    throw InputError(
        fmt::format("{}: every contender chosen is a run or trajectory of its own: nothing to "
                    "simulate (polywall report reads them)",
                    sc.source));
  RunOptions opt;
  opt.steps = static_cast<int>(args.integer("steps", 0, 1'000'000'000).value_or(sc.steps));
  opt.save_every = static_cast<int>(args.integer("save-every", 1, 1'000'000'000).value_or(1));
  const int threads = static_cast<int>(args.integer("threads", 0, 1024).value_or(0));
  const std::string dir = args.value_or("out", path_inside("out", sc.name));

  store::claim_output_folder(dir);
  store::note_scenario(sc);
  store::check_resources(sc, contenders, *opt.steps, opt.save_every, dir, FrameStorage::streamed);

  // Each contender's frames go to its trajectory.npy as they are made, under a temporary name until the end.
  store::RunWriter writer(dir, sc, contenders, *opt.steps, opt.save_every);
  // The navigation field of each contender that steers by one: the one stored here for it, or solved once
  // and kept for the next command.
  const auto fields = store::contender_fields(dir, sc, contenders, true);
  Progress progress(fmt::format("run {}", sc.name), !args.flag("quiet") && Progress::stderr_is_terminal());
  std::vector<RunResult> runs = simulate_contenders(
      sc, contenders,
      [&](const Contender& c) {
        RunOptions o = opt;
        o.field = fields[&c - contenders.data()];
        o.sink = [&writer, name = c.name](Method) { return writer.sink(name); };
        o.progress = [&progress, name = c.name](Method, int done, int total) {
          progress.update(name, done, total);
        };
        return o;
      },
      threads);
  progress.finish();

  writer.commit(runs);
  if (!args.flag("quiet")) {
    fmt::print("{}: {} robots, {} steps", sc.name, sc.swarm.count(), *opt.steps);
    for (const auto& r : runs) fmt::print(", {} {:.2f} s", r.contender, r.seconds);
    fmt::print("\n");
    print_side_by_side(sc, runs);
    fmt::print("wrote {}\n", dir);
  }
  return kExitOk;
}

}  // namespace polywall::app
