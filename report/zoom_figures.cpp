#include "report/zoom_figures.h"

#include <fmt/format.h>

#include "report/contender_style.h"
#include "scenario/text.h"

namespace polywall::report {
namespace {

constexpr double kGridTextScale = 1.4;

// The grid and the zoomed overlay are shown at their pixel size: their panels are already small.
Figure written_figure(AssetStore& store, const std::string& name, const render::Frame& frame, std::string alt,
                      std::string caption) {
  Figure f;
  f.src = store.src_of_written(name, "image/png");
  f.alt = std::move(alt);
  f.caption = std::move(caption);
  f.width = frame.image.width;
  f.height = frame.image.height;
  return f;
}

std::string zoom_words(const Scenario& sc) {
  return fmt::format("the obstacles' bounding box widened by {}2 d* = {}", sc.polygon_wall ? "H + " : "",
                     format_number((sc.polygon_wall ? sc.polygon_wall->H : 0.0) + 2 * sc.swarm.spacing, 3));
}

}  // namespace

void add_grid_and_zooms(render::Renderer& renderer, const render::Scene& scene, ScenarioSection& section,
                        AssetStore& store, const std::string& stem, PhaseTimes& times) {
  const Scenario& sc = *section.scenario;
  if (section.runs.empty()) return;
  int last = section.runs.front()->steps;
  for (const RunResult* r : section.runs) last = std::min(last, r->steps);
  std::vector<int> steps;
  for (int s : sc.snapshots)
    if (s <= last) steps.push_back(s);
  std::string methods;
  for (const RunResult* r : section.runs) methods += (methods.empty() ? "" : ", ") + run_name(*r);
  const bool named = sc.named_contenders;
  const char* each = named ? "contender" : "method";
  if (!steps.empty()) {
    auto t0 = Clock::now();
    const render::Frame grid = [&] {
      // A grid of four panels a row is wider than the page, which shows it at about 2/3 of its pixels:
      // larger print keeps its labels as large as a plot's. The scale goes back even when drawing throws.
      struct Restore {
        render::Renderer& r;
        ~Restore() { r.set_text_scale(1.0); }
      } restore{renderer};
      // Past three runs a row the panels are narrow: the renderer's own print keeps their titles apart.
      renderer.set_text_scale(section.runs.size() > render::kMaxGridBesideZoom ? 1.0 : kGridTextScale);
      return renderer.grid(scene, steps);
    }();
    times.render += since(t0);
    const std::string name = stem + "-grid.png";
    t0 = Clock::now();
    render::write_frame(store.path(name), grid);
    times.write += since(t0);
    std::string list;
    for (int st : steps) list += (list.empty() ? "" : ", ") + std::to_string(st);
    std::string caption =
        section.runs.size() > render::kMaxGridBesideZoom
            ? fmt::format("One row per step (steps {} from the top), one column per {} ({}), one camera.",
                          list, each, methods)
            : fmt::format("One row per step, one column per {} ({}), one camera.", each, methods);
    if (scene.zoom)
      caption += fmt::format(
          " {}: each {} zoomed on {}, robots at their true radius {}, the tracked "
          "robots' paths so far with a point every few steps.",
          section.runs.size() > render::kMaxGridBesideZoom ? "Below" : "Right", each, zoom_words(sc),
          format_number(sc.swarm.robot_radius, 3));
    section.grid.push_back(written_figure(store, name, grid, "snapshot grid", caption));
  }
  if (!scene.zoom) return;
  auto t0 = Clock::now();
  const render::Frame zoom = renderer.trajectories_zoom(scene);
  times.render += since(t0);
  const std::string name = stem + "-trajectories-zoom.png";
  t0 = Clock::now();
  render::write_frame(store.path(name), zoom);
  times.write += since(t0);
  section.overlay_zoom.push_back(written_figure(
      store, name, zoom, "trajectories zoomed on the obstacles",
      fmt::format("Zoomed on {}: each {}'s paths, then {} tracked paths in one panel ({}).", zoom_words(sc),
                  each, paper_pair(section.runs) ? "both methods'" : fmt::format("every {}'s", each),
                  run_colour_words(sc, section.runs))));
}

}  // namespace polywall::report
