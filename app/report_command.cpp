#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "app/cli.h"
#include "app/commands.h"
#include "app/output_folder.h"
#include "app/progress.h"
#include "report/report.h"
#include "sim/scenario.h"

namespace polywall::app {

namespace {

constexpr const char* kHelp = R"(usage: polywall report [SCENARIO ...] [options]

Simulates each scenario with both obstacle methods and writes a comparison report: DIR/index.html with
the parameter and metrics tables, a verdict drawn from the metrics, snapshot strips, trajectory overlays,
relative-distance and comparison plots (PNG at 2x and SVG) under DIR/assets/, and a side-by-side video.
With no SCENARIO it reports scenarios/paper-*.json, found from the current folder.

options:
  --out DIR          output folder (default out/report)
  --self-contained   put the images inside index.html (base64), one file to send; the video stays a
                     file in DIR/assets/ (which still holds every figure)
  --no-video         skip the side-by-side videos (the slowest part)
  --threads T        threads for the simulation (default: one per core); results do not depend on it
  --quiet            no progress bar and no phase times
  --help             this text

exit codes: 0 ok, 1 runtime failure, 2 bad input or usage
)";

// scenarios/paper-*.json under the current folder, in name order.
std::vector<std::string> default_scenarios() {
  namespace fs = std::filesystem;
  std::vector<std::string> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator("scenarios", ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("paper-", 0) == 0 && e.path().extension() == ".json")
      found.push_back(e.path().string());
  }
  if (found.empty())
    throw cli::InputError(
        fmt::format("no SCENARIO given and no scenarios/paper-*.json under {}; run from the "
                    "repository's root or name the scenario files",
                    fs::current_path().string()));
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

int report_command(int argc, char** argv) {
  cli::Args args(argc, argv, {"out", "threads"}, {"self-contained", "no-video", "quiet", "help"});
  if (args.flag("help")) return fmt::print("{}", kHelp), cli::kExitOk;
  std::vector<std::string> files = args.positionals();
  if (files.empty()) files = default_scenarios();
  // Every scenario is checked before any work starts, so a typo in the last one costs nothing.
  std::vector<Scenario> scenarios;
  for (const std::string& f : files) scenarios.push_back(load_scenario(f));

  report::ReportOptions opt;
  opt.out_dir = args.value_or("out", "out/report");
  claim_output_folder(opt.out_dir);
  for (const Scenario& sc : scenarios) note_scenario(sc);
  opt.self_contained = args.flag("self-contained");
  opt.video = !args.flag("no-video");
  opt.threads = static_cast<int>(args.integer("threads", 0, 1024).value_or(0));
  const bool quiet = args.flag("quiet");
  Progress progress("report", !quiet && Progress::stderr_is_terminal());
  opt.progress = [&](const std::string& part, long long done, long long total) {
    progress.update(part, done, total);
  };

  const report::ReportSummary s = report::build_report(scenarios, opt);
  progress.finish();
  for (const std::string& w : s.warnings) fmt::print(stderr, "polywall report: warning: {}\n", w);
  if (!quiet) {
    const report::PhaseTimes& t = s.times;
    fmt::print("phases: simulate {:.2f} s, render {:.2f} s, plot {:.2f} s, encode {:.2f} s, write {:.2f} s\n",
               t.simulate, t.render, t.plot, t.encode, t.write);
  }
  fmt::print("{}\n", s.index_path);
  return cli::kExitOk;
}

}  // namespace polywall::app
