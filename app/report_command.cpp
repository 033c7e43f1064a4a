#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "app/cli.h"
#include "app/commands.h"
#include "app/progress.h"
#include "render/data_dir.h"
#include "report/report.h"
#include "report/sweep_data.h"
#include "scenario/scenario.h"
#include "store/output_folder.h"

namespace polywall::app {

namespace {

constexpr const char* kHelp = R"(usage: polywall report [SCENARIO ...] [--sweep SWEEP_DIR] [options]

Simulates each scenario with both obstacle methods, or reuses the runs `polywall run` left in
RUNS/<scenario name>/ for the very same scenario, and writes a comparison report: DIR/index.html with
the parameter and metrics tables, a verdict drawn from the metrics, the snapshots as a grid (a row per
step, a column per method, zoomed on the obstacles beside) and as strips, trajectory overlays and their
zoom, relative-distance and comparison plots (PNG at 2x and SVG) under DIR/assets/, a side-by-side video,
and a player per scenario in the page (play, scrub, zoom, click a robot; docs/report.md).
With no SCENARIO and no --sweep it reports the paper's two scenarios installed with polywall
(PREFIX/share/polywall/scenarios/paper-*.json), from whatever folder it runs in.

--sweep SWEEP_DIR adds a robustness section from a folder `polywall sweep` wrote (its plan.json and
results.csv; nothing is simulated again): per study a headline table (collision-free share of the grid,
share within 1% of the best mean detour, the best run), heat maps of min wall distance, robot-wall
collision robot-steps, min pair distance and mean detour for two-axis studies (line plots for one axis),
and a sentence comparing the two methods' collision-free shares. With --sweep alone, the report holds only
that section and DIR defaults to SWEEP_DIR/report.

options:
  --runs RUNS        where to look for runs to reuse (default out, where `polywall run` writes them)
  --out DIR          output folder (default out/report, or SWEEP_DIR/report with --sweep alone)
  --sweep SWEEP_DIR  a sweep's folder, as above
  --self-contained   put the images inside index.html (base64), one file to send; the video stays a
                     file in DIR/assets/ (which still holds every figure)
  --no-video         skip the side-by-side videos (the slowest part)
  --contenders A,B   the contenders each section shows, in this order (a scenario shows those it has;
                     one with none of them, its first 6); default: the first 6 of each scenario
  --threads T        threads for the simulation (default: one per core), shared as in `polywall run
                     --help`; results do not depend on it
  --quiet            print nothing but errors and warnings: no progress bar, no reuse lines, no phase
                     times, no path
  --help             this text

exit codes: 0 ok, 1 runtime failure, 2 bad input or usage
)";

// The paper scenarios shipped with polywall (share/polywall/scenarios/paper-*.json), in name order.
std::vector<std::string> default_scenarios() {
  namespace fs = std::filesystem;
  const fs::path dir = render::data_dir() / "scenarios";
  std::vector<std::string> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("paper-", 0) == 0 && e.path().extension() == ".json")
      found.push_back(e.path().string());
  }
  if (found.empty())
    throw InputError(
        fmt::format("no SCENARIO given and no paper-*.json in {}, where polywall installs them; "
                    "name the scenario files",
                    dir.string()));
  std::sort(found.begin(), found.end());
  return found;
}

// How the report names a shipped scenario: "paper-diamond.json (shipped with polywall)".
std::string shipped_scenario_label(const std::string& path) {
  return std::filesystem::path(path).filename().string() + " (shipped with polywall)";
}

}  // namespace

int report_command(int argc, char** argv) {
  const auto parsed = cli::Args::parse(argc, argv, {"out", "runs", "threads", "sweep", "contenders"},
                                       {"self-contained", "no-video", "quiet"}, kHelp);
  if (!parsed) return kExitOk;
  const cli::Args& args = *parsed;
  std::vector<std::string> files = args.positionals();
  const std::optional<std::string> sweep = args.value("sweep");
  const bool shipped = files.empty() && !sweep;
  if (shipped) files = default_scenarios();
  // Every scenario is checked before any work starts, so a typo in the last one costs nothing.
  std::vector<Scenario> scenarios;
  for (const std::string& f : files) {
    scenarios.push_back(load_scenario(f));
    // The report names a file as the user gave it; a shipped one by its name, not by the absolute path of
    // wherever polywall happens to be installed or built (a temporary clone's build folder, say).
    if (shipped) scenarios.back().source = shipped_scenario_label(f);
  }

  report::ReportOptions opt;
  opt.runs_dir = args.value_or("runs", "out");
  opt.out_dir = args.value_or("out", files.empty() ? *sweep + "/report" : "out/report");
  if (sweep) opt.sweep_dirs = {*sweep};
  // A sweep folder that can't be read is bad input: say so before anything is written.
  if (sweep) report::load_sweep(*sweep);
  // The report writes no run files: a failure in a run folder leaves the runs' status as it was.
  store::claim_output_folder(opt.out_dir, store::Sharing::exclusive, store::RunFiles::untouched);
  for (const Scenario& sc : scenarios) store::note_scenario(sc);
  opt.self_contained = args.flag("self-contained");
  opt.video = !args.flag("no-video");
  opt.threads = static_cast<int>(args.integer("threads", 0, 1024).value_or(0));
  if (const auto names = args.value("contenders")) {
    // Every name must belong to some scenario given, or it is a typo.
    for (size_t start = 0; start <= names->size();) {
      const size_t end = std::min(names->find(',', start), names->size());
      const std::string name = names->substr(start, end - start);
      start = end + 1;
      if (std::none_of(scenarios.begin(), scenarios.end(),
                       [&](const Scenario& sc) { return find_contender(sc, name) != nullptr; }))
        throw InputError(
            fmt::format("--contenders {}: no scenario given has a contender \"{}\"", *names, name));
      opt.contenders.push_back(name);
    }
  }
  const bool quiet = args.flag("quiet");
  Progress progress("report", !quiet && Progress::stderr_is_terminal());
  opt.progress = [&](const std::string& part, long long done, long long total) {
    progress.update(part, done, total);
  };

  const report::ReportSummary s = report::build_report(scenarios, opt);
  progress.finish();
  for (const std::string& w : s.warnings) fmt::print(stderr, "polywall report: warning: {}\n", w);
  if (!quiet) {
    for (const std::string& r : s.reused) fmt::print("{}\n", r);
    const report::PhaseTimes& t = s.times;
    fmt::print("phases: simulate {:.2f} s, render {:.2f} s, plot {:.2f} s, encode {:.2f} s, write {:.2f} s\n",
               t.simulate, t.render, t.plot, t.encode, t.write);
    fmt::print("{}\n", s.index_path);
  }
  return kExitOk;
}

}  // namespace polywall::app
