#include <fmt/format.h>

#include "app/cli.h"
#include "app/commands.h"
#include "scenario/scenario.h"
#include "scenario/scenario_json.h"
#include "store/imported.h"

namespace polywall::app {

namespace {
constexpr const char* kHelp = R"(usage: polywall validate FILE...
       polywall validate --print FILE

Parses and checks each scenario file. Prints "FILE: ok" (with the file's contenders, if it names any) or
the first error of each file, naming the JSON path and what was expected, e.g.
contenders[2].control.safety.gamma. A contender of your own is checked too: its trajectory file (N, the
frames covering the steps, finite values, the start) or its run folder, the error naming the file and the
row or index. Exit code 0 when every file is valid, 2 otherwise.

  --print   print the resolved scenario of FILE as JSON on stdout instead: obstacle transforms applied,
            every default filled in (centres, sizes R, theta_s, weights, snapshots). It is itself a
            valid scenario file.
)";
}  // namespace

int validate_command(int argc, char** argv) {
  const auto parsed = cli::Args::parse(argc, argv, {}, {"print"}, kHelp);
  if (!parsed) return kExitOk;
  const cli::Args& args = *parsed;
  if (args.positionals().empty()) throw InputError("expected at least one scenario file (see --help)");
  if (args.flag("print")) {
    if (args.positionals().size() != 1) throw InputError("--print takes exactly one scenario file");
    fmt::print("{}", pretty_json(scenario_to_json(load_scenario(args.positionals()[0]))));
    return kExitOk;
  }
  int code = kExitOk;
  for (const auto& file : args.positionals()) {
    try {
      Scenario sc = load_scenario(file);
      for (const Contender& c : sc.contenders) {
        if (c.source == ContenderSource::trajectory) store::read_trajectory_file(sc, c);
        if (c.source == ContenderSource::run) store::read_own_run(sc, c);
      }
      std::string contenders;
      // A file's own contenders, each with its method where the name is not the method's (a method of the
      // user's own has none of polywall's).
      for (const Contender& c : sc.contenders)
        contenders += fmt::format("{}{}{}", contenders.empty() ? "; contenders " : ", ", c.name,
                                  !c.simulated()               ? std::string(" (your own)")
                                  : !renamed(c.name, c.method) ? std::string()
                                                               : fmt::format(" ({})", method_name(c.method)));
      fmt::print("{}: ok ({}, {} robots, {} steps, {} obstacles{})\n", file, sc.name, sc.swarm.count(),
                 sc.steps, sc.obstacles.size(), sc.named_contenders ? contenders : "");
    } catch (const InputError& e) {  // the scenario, or a file of its own method
      fmt::print(stderr, "{}\n", e.what());
      code = kExitInput;
    }
  }
  return code;
}

}  // namespace polywall::app
