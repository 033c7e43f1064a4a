// polywall: reproduce and compare the potential and polygon_wall obstacle laws of Shibahara & Sawada.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include <fmt/format.h>

#include "app/cli.h"
#include "app/commands.h"
#include "app/output_folder.h"
#include "render/output_file.h"
#include "sim/scenario.h"

namespace {

constexpr const char* kHelp = R"(polywall: swarm obstacle avoidance, the potential and polygon_wall methods side by side

usage: polywall COMMAND [OPTIONS]

commands:
  run SCENARIO       simulate and write trajectory.npy, tracked.csv, metrics.json per method
  validate FILE...   check scenario files; exit 0 when all are valid, 2 otherwise
  render SCENARIO    draw snapshots, trajectory overlays, frame sequences and video
  report [SCENARIO...]  build the HTML comparison report (default: scenarios/paper-*.json)
  diff EXPECTED ACTUAL  compare two PNG images
  sweep SWEEP.json   run many scenario variants (parameter studies), locally or on Slurm

Run `polywall COMMAND --help` for a command's options.

exit codes: 0 ok, 1 runtime failure, 2 bad input or usage
)";

struct Command {
  const char* name;
  int (*fn)(int, char**);
};

constexpr Command kCommands[] = {
    {"run", polywall::app::run_command},       {"validate", polywall::app::validate_command},
    {"render", polywall::app::render_command}, {"report", polywall::app::report_command},
    {"diff", polywall::app::diff_command},     {"sweep", polywall::app::sweep_command},
};

}  // namespace

int main(int argc, char** argv) {
  using namespace polywall;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kHelp, argc < 2 ? stderr : stdout);
    return argc < 2 ? cli::kExitInput : cli::kExitOk;
  }
  std::string name = argv[1];
  app::set_command_line(argc, argv);
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which names the file, instead of
  // killing the process with a half-written temporary.
  std::signal(SIGXFSZ, SIG_IGN);
  // Each handler's exit status goes into status.json of every folder the command claimed, last.
  auto failed = [](int code, const std::exception& e) {
    app::write_statuses(code, e.what());
    return code;
  };
  try {
    for (const Command& c : kCommands)
      if (name == c.name) {
        const int code = c.fn(argc - 2, argv + 2);
        app::write_statuses(code, "");
        return code;
      }
    std::vector<std::string> names;
    for (const Command& c : kCommands) names.push_back(c.name);
    std::string near = cli::nearest(name, names);
    throw cli::InputError(fmt::format("unknown command '{}'{}; see polywall --help", name,
                                      near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
  } catch (const cli::InputError& e) {
    fmt::print(stderr, "polywall {}: {}\n", name, e.what());
    return failed(cli::kExitInput, e);
  } catch (const ScenarioError& e) {
    fmt::print(stderr, "polywall {}: {}\n", name, e.what());
    return failed(cli::kExitInput, e);
  } catch (const OutputError& e) {
    fmt::print(stderr, "polywall {}: {}\n", name, e.what());
    return failed(e.in_the_way() ? cli::kExitInput : cli::kExitRuntime, e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "polywall {}: failed: {}\n", name, e.what());
    return failed(cli::kExitRuntime, e);
  }
}
