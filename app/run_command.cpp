#include <filesystem>

#include <fmt/format.h>

#include "app/cli.h"
#include "app/commands.h"
#include "app/output_folder.h"
#include "app/progress.h"
#include "app/run_files.h"
#include "app/run_plan.h"
#include "render/output_file.h"
#include "sim/run.h"

namespace polywall::app {

namespace {

constexpr const char* kHelp = R"(usage: polywall run SCENARIO [options]

Simulates the scenario with each obstacle method, side by side on parallel threads, and writes under
DIR/<method>/:
  trajectory.npy  float64 array (floor(K/S)+1, N, 2): positions after 0, S, 2S, ... steps, robot id-1
  tracked.csv     per step: each tracked robot's distance to its neighbours (d59_19, ...) and its
                  signed distance to the nearest obstacle (d59_wall)
  metrics.json    collisions, minimum distances, detour, formation error, cleared step, parameter count
and DIR/summary.json with both methods' metrics. Every file appears only when complete.

options:
  --method M       potential, polygon_wall or both (default both: every method the scenario defines)
  --steps K        simulate K steps instead of the scenario's "steps"
  --save-every S   keep every S-th step in trajectory.npy (default 1); metrics use every step
  --out DIR        output folder (default out/<scenario name>)
  --threads T      threads for the methods (default: one per core); results do not depend on it
  --quiet          no progress bar (shown only on a terminal anyway) and no summary on stdout
  --help           this text

exit codes: 0 ok, 1 runtime failure, 2 bad input or usage
)";

void print_side_by_side(const std::vector<RunResult>& runs) {
  auto row = [&](const char* label, auto value) {
    fmt::print("  {:<34}", label);
    for (const auto& r : runs) fmt::print(" {:>16}", value(r.metrics));
    fmt::print("\n");
  };
  fmt::print("  {:<34}", "");
  for (const auto& r : runs) fmt::print(" {:>16}", method_name(r.method));
  fmt::print("\n");
  row("min robot-robot distance", [](const Metrics& m) { return fmt::format("{:.4f}", m.min_pair_distance); });
  row("robot-robot collisions (pair-steps)", [](const Metrics& m) { return fmt::format("{}", m.pair_collision_steps); });
  row("min robot-wall distance", [](const Metrics& m) {
    return m.has_obstacles ? fmt::format("{:.4f}", m.min_wall_distance) : std::string("-");
  });
  row("robot-wall collisions (robot-steps)", [](const Metrics& m) { return fmt::format("{}", m.wall_collision_steps); });
  row("detour mean / max", [](const Metrics& m) { return fmt::format("{:.4f}/{:.3f}", m.detour_mean, m.detour_max); });
  row("formation RMS final / max", [](const Metrics& m) {
    return fmt::format("{:.3f}/{:.3f}", m.formation_rms_final, m.formation_rms_max);
  });
  row("cleared at step", [](const Metrics& m) {
    return m.cleared_step ? fmt::format("{}", *m.cleared_step) : std::string("never");
  });
  row("tunable parameters", [](const Metrics& m) { return fmt::format("{}", m.tunable_parameters); });
}

}  // namespace

int run_command(int argc, char** argv) {
  cli::Args args(argc, argv, {"method", "steps", "save-every", "out", "threads"}, {"quiet", "help"});
  if (args.flag("help")) return fmt::print("{}", kHelp), cli::kExitOk;
  if (args.positionals().size() != 1) throw cli::InputError("expected one SCENARIO file (see --help)");
  const Scenario sc = load_scenario(args.positionals()[0]);
  const std::vector<Method> methods = select_methods(sc, args.value_or("method", "both"));
  RunOptions opt;
  opt.steps = static_cast<int>(args.integer("steps", 0, 1'000'000'000).value_or(sc.steps));
  opt.save_every = static_cast<int>(args.integer("save-every", 1, 1'000'000'000).value_or(1));
  const int threads = static_cast<int>(args.integer("threads", 0, 1024).value_or(0));
  const std::string dir = args.value_or("out", (std::filesystem::path("out") / sc.name).string());

  claim_output_folder(dir);
  note_scenario(sc);
  check_resources(sc, *opt.steps, opt.save_every, methods.size(), dir);

  Progress progress(fmt::format("run {}", sc.name), !args.flag("quiet") && Progress::stderr_is_terminal());
  opt.progress = [&](Method m, int done, int total) { progress.update(method_name(m), done, total); };
  std::vector<RunResult> runs = simulate_methods(sc, methods, opt, threads);
  progress.finish();

  write_run_outputs(dir, sc, runs);
  if (!args.flag("quiet")) {
    fmt::print("{}: {} robots, {} steps", sc.name, sc.swarm.count(), *opt.steps);
    for (const auto& r : runs) fmt::print(", {} {:.2f} s", method_name(r.method), r.seconds);
    fmt::print("\n");
    print_side_by_side(runs);
    fmt::print("wrote {}\n", dir);
  }
  return cli::kExitOk;
}

}  // namespace polywall::app
