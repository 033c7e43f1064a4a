// polywall: reproduce and compare the potential and polygon_wall obstacle laws of Shibahara & Sawada.
#include <fmt/format.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <string>

#include "app/cli.h"
#include "app/commands.h"
#include "app/draw_binary.h"
#include "scenario/error.h"
#include "store/output_folder.h"

namespace {

constexpr const char* kHelp =
    R"(polywall: swarm obstacle avoidance, the potential and polygon_wall methods side by side

usage: polywall COMMAND [OPTIONS]

commands:
  run SCENARIO       simulate and write trajectory.npy, tracked.csv, metrics.json per method
  validate FILE...   check scenario files; exit 0 when all are valid, 2 otherwise
  render SCENARIO    draw snapshots, trajectory overlays, frame sequences and video
  report [SCENARIO...]  build the HTML comparison report (default: the paper's scenarios)
  diff EXPECTED ACTUAL  compare two PNG images
  sweep SWEEP.json   run many scenario variants (parameter studies), locally or on Slurm
  generate field ...    write a scenario with random obstacles, deterministic by seed

Run `polywall COMMAND --help` for a command's options.

exit codes: 0 ok, 1 runtime failure, 2 bad input or usage
)";

struct Command {
  const char* name;
  int (*fn)(int, char**);  // null: a drawing command, run by polywall-draw (app/draw_binary.h)
};

// This file is the main of both binaries: polywall-draw (POLYWALL_DRAW) runs every command; polywall runs
// those that need no renderer and hands the others to polywall-draw.
#ifdef POLYWALL_DRAW
#define POLYWALL_DRAWING(fn) fn
#else
#define POLYWALL_DRAWING(fn) nullptr
#endif

constexpr Command kCommands[] = {
    {"run", polywall::app::run_command},
    {"validate", polywall::app::validate_command},
    {"render", POLYWALL_DRAWING(polywall::app::render_command)},
    {"report", POLYWALL_DRAWING(polywall::app::report_command)},
    {"diff", POLYWALL_DRAWING(polywall::app::diff_command)},
    {"sweep", POLYWALL_DRAWING(polywall::app::sweep_command)},
    {"generate", polywall::app::generate_command},
};

}  // namespace

int main(int argc, char** argv) {
  using namespace polywall;
  if (argc < 2 || cli::wants_help(1, argv + 1)) {
    std::fputs(kHelp, argc < 2 ? stderr : stdout);
    return argc < 2 ? kExitInput : kExitOk;
  }
  std::string name = argv[1];
  store::set_command_line(argc, argv);
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which names the file, instead of
  // killing the process with a half-written temporary.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    for (const Command& c : kCommands)
      if (name == c.name) {
        if (!c.fn) polywall::app::exec_draw_binary(argv);
        const int code = c.fn(argc - 2, argv + 2);
        store::write_statuses(code, "");
        return code;
      }
    std::vector<std::string> names;
    for (const Command& c : kCommands) names.push_back(c.name);
    std::string near = cli::nearest(name, names);
    throw InputError(fmt::format("unknown command '{}'{}; see polywall --help", name,
                                 near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
  } catch (const std::exception& e) {
    // The one place an error becomes an exit code (sim/error.h); it goes into status.json too.
    const int code = exit_code(e);
    fmt::print(stderr, "polywall {}: {}{}\n", name, code == kExitInput ? "" : "failed: ", e.what());
    store::write_statuses(code, e.what());
    return code;
  }
}
