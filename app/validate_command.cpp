#include <fmt/format.h>

#include "app/cli.h"
#include "app/commands.h"
#include "sim/scenario.h"

namespace polywall::app {

namespace {
constexpr const char* kHelp = R"(usage: polywall validate FILE...

Parses and checks each scenario file. Prints "FILE: ok" or the first error of each file, naming the JSON
path and what was expected. Exit code 0 when every file is valid, 2 otherwise.
)";
}  // namespace

int validate_command(int argc, char** argv) {
  const auto parsed = cli::Args::parse(argc, argv, {}, {}, kHelp);
  if (!parsed) return kExitOk;
  const cli::Args& args = *parsed;
  if (args.positionals().empty()) throw InputError("expected at least one scenario file (see --help)");
  int code = kExitOk;
  for (const auto& file : args.positionals()) {
    try {
      Scenario sc = load_scenario(file);
      fmt::print("{}: ok ({}, {} robots, {} steps, {} obstacles)\n", file, sc.name, sc.swarm.count(),
                 sc.steps, sc.obstacles.size());
    } catch (const ScenarioError& e) {
      fmt::print(stderr, "{}\n", e.what());
      code = kExitInput;
    }
  }
  return code;
}

}  // namespace polywall::app
