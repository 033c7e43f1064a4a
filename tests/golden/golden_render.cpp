// Draws one golden image from a small scenario, through the same library calls the polywall commands
// make, so a golden test sees what users see without depending on any command's file layout.
//
//   polywall_golden_render SCENARIO.json KIND OUT.png
//   polywall_golden_render SWEEP_DIR heatmap_min_wall OUT.png
//
// KIND is one of the kinds listed in kKinds; heatmap_min_wall draws the robustness section's heat map of
// the sweep's first study, on the colour scale it shares with its partner study. Exit 0 on success, 2 on
// bad usage or input, 1 otherwise.
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "render/png.h"
#include "render/render.h"
#include "report/plot_compare.h"
#include "report/plot_distance.h"
#include "report/plot_draw.h"
#include "report/plot_heatmap.h"
#include "report/sweep_figures.h"
#include "scenario/scenario.h"
#include "sim/run.h"

namespace {

using namespace polywall;

// Small enough to keep every golden well under 100 kB, large enough that a robot is several pixels wide.
constexpr int kFrameWidth = 960;
constexpr int kFrameHeight = 540;
// Plots are drawn at the report's own scale, so the golden is the report's figure.
constexpr double kPlotScale = 2;

const char* const kKinds[] = {
    "snapshot_potential",    "snapshot_polygon_wall", "trajectories_polygon_wall", "side_by_side",
    "distance_polygon_wall", "compare_min_wall",      "heatmap_min_wall",          "grid",
    "trajectories_zoom"};

const RunResult& run_of(const std::vector<RunResult>& runs, Method m) {
  for (const RunResult& r : runs)
    if (r.method == m) return r;
  throw std::runtime_error(fmt::format("the scenario has no {} method", method_name(m)));
}

render::Image draw(const Scenario& scenario, const std::vector<RunResult>& runs, const std::string& kind) {
  std::vector<const RunResult*> all;
  for (const RunResult& r : runs) all.push_back(&r);
  if (kind == "distance_polygon_wall") {
    const RunResult& wall = run_of(runs, Method::polygon_wall);
    std::vector<const TrackedSeries*> share;
    for (const RunResult& r : runs)
      if (&r != &wall) share.push_back(&r.tracked.at(0));
    return report::render_plot(report::distance_plot(scenario, "polygon_wall", wall.tracked.at(0), share),
                               kPlotScale);
  }
  if (kind == "compare_min_wall")
    return report::render_plot(report::min_wall_plot(scenario, all), kPlotScale);

  const render::Scene scene = render::make_scene(scenario, all);
  render::Renderer renderer(render::kDefaultBackend, kFrameWidth, kFrameHeight);
  const int last = scenario.steps;
  auto index_of = [&](Method m) { return static_cast<size_t>(&run_of(runs, m) - runs.data()); };
  if (kind == "snapshot_potential") return renderer.snapshot(scene, index_of(Method::potential), last).image;
  if (kind == "snapshot_polygon_wall")
    return renderer.snapshot(scene, index_of(Method::polygon_wall), last).image;
  if (kind == "trajectories_polygon_wall")
    return renderer.trajectories(scene, index_of(Method::polygon_wall)).image;
  if (kind == "side_by_side") return renderer.side_by_side(scene, last).image;
  if (kind == "grid") {
    // Four panels a row: a narrower renderer keeps the golden as small as the others.
    render::Renderer narrow(render::kDefaultBackend, kFrameWidth * 2 / 3, kFrameHeight * 2 / 3);
    return narrow.grid(scene, scenario.snapshots).image;
  }
  if (kind == "trajectories_zoom") return renderer.trajectories_zoom(scene).image;
  throw std::invalid_argument(kind);
}

// The first study's min-wall heat map, on the scale shared with the study it is compared with.
render::Image draw_heatmap(const std::string& sweep_dir) {
  const report::SweepData sweep = report::load_sweep(sweep_dir);
  const auto [first, partner] = report::pair_studies(sweep.studies).at(0);
  std::vector<report::StudySummary> group = {report::summarise(sweep, sweep.studies[first])};
  if (partner != report::kNoStudy) group.push_back(report::summarise(sweep, sweep.studies[partner]));
  const report::SweepMetric& metric = report::kSweepMetrics[0];
  const auto [lo, hi] = report::metric_range({&group[0], &group.back()}, metric);
  return report::render_heatmap(report::study_heatmap(group[0], metric, lo, hi), kPlotScale);
}

}  // namespace

int main(int argc, char** argv) {
  std::string kinds;
  for (const char* k : kKinds) kinds += fmt::format(" {}", k);
  if (argc != 4) {
    fmt::print(stderr, "usage: polywall_golden_render SCENARIO.json KIND OUT.png\nkinds:{}\n", kinds);
    return 2;
  }
  const std::string kind = argv[2];
  bool known = false;
  for (const char* k : kKinds) known |= kind == k;
  if (!known) {
    fmt::print(stderr, "polywall_golden_render: unknown kind '{}'; kinds:{}\n", kind, kinds);
    return 2;
  }
  try {
    if (kind == "heatmap_min_wall") {
      render::write_png(argv[3], draw_heatmap(argv[1]));
      return 0;
    }
    const Scenario scenario = load_scenario(argv[1]);
    const std::vector<Method> methods = scenario.methods();
    // One thread: the results are the same bits whatever the count (run.h), and a test stays light.
    const std::vector<RunResult> runs = simulate_methods(scenario, methods, RunOptions{}, 1);
    render::write_png(argv[3], draw(scenario, runs, kind));
    return 0;
  } catch (const ScenarioError& e) {
    fmt::print(stderr, "polywall_golden_render: {}\n", e.what());
    return 2;
  } catch (const report::SweepDataError& e) {
    fmt::print(stderr, "polywall_golden_render: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "polywall_golden_render: {}: {}\n", kind, e.what());
    return 1;
  }
}
