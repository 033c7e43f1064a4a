#include "report/render_figures.h"

#include <fmt/format.h>

#include <chrono>
#include <optional>

#include "render/video.h"
#include "report/zoom_figures.h"
#include "scenario/text.h"

namespace polywall::report {
namespace {

// Renderer images side by side show at half their pixel size, as sharp as the 2x plots beside them;
// a strip spans the page at its pixel size, or its small print would be unreadable.
Figure frame_figure(AssetStore& store, const std::string& name, const render::Frame& frame, std::string alt,
                    std::string caption, int shrink = 2) {
  Figure f;
  f.src = store.src_of_written(name, "image/png");
  f.alt = std::move(alt);
  f.caption = std::move(caption);
  f.width = frame.image.width / shrink;
  f.height = frame.image.height / shrink;
  return f;
}

// A run's snapshot steps within its steps.
std::vector<int> strip_steps(const Scenario& sc, const RunResult& run) {
  std::vector<int> steps;
  for (int s : sc.snapshots)
    if (s <= run.steps) steps.push_back(s);
  return steps;
}

// One run's strip with robots coloured by a value (`colour` sets the scene's scale), written into the
// store as `name`; `colour_max` gets the top of its scale.
render::Frame coloured_strip(render::Renderer& renderer, const Scenario& sc, const RunResult& run,
                             void (*colour)(render::Scene&), AssetStore& store, const std::string& name,
                             PhaseTimes& times, double& colour_max) {
  auto t0 = Clock::now();
  render::Scene scene = render::make_scene(sc, {&run});
  colour(scene);
  colour_max = scene.colour_max;
  render::Frame strip = renderer.strip(scene, 0, strip_steps(sc, run));
  times.render += since(t0);
  t0 = Clock::now();
  render::write_frame(store.path(name), strip);
  times.write += since(t0);
  return strip;
}

// docs/model.md's extension: one strip of the polygon_wall run (else the first) with robots coloured by their
// pressure P_i, on one scale for the run.
void add_pressure_strip(render::Renderer& renderer, ScenarioSection& section, AssetStore& store,
                        const std::string& stem, PhaseTimes& times) {
  const Scenario& sc = *section.scenario;
  // A contender's own control says whether it ran the pressure; without contenders, the scenario's.
  std::optional<size_t> k;
  for (size_t i = 0; i < section.runs.size(); ++i)
    if (section.runs[i]->pressure.size() && (!k || section.runs[i]->method == Method::polygon_wall)) k = i;
  if (!k || (!sc.named_contenders && sc.control.collision.law != CollisionLaw::mps)) return;
  const RunResult& run = *section.runs[*k];
  if (strip_steps(sc, run).empty()) return;
  const std::string method = run_name(run);
  const Contender* contender = find_contender(sc, run.contender);
  const CollisionDef& law = contender ? contender->control.collision : sc.control.collision;
  const std::string name = fmt::format("{}-pressure-strip-{}.png", stem, method);
  double top = 0;
  const render::Frame strip =
      coloured_strip(renderer, sc, run, render::colour_by_pressure, store, name, times, top);
  section.pressure_strips.push_back(frame_figure(
      store, name, strip, fmt::format("{} snapshots coloured by pressure", method),
      fmt::format(
          "{} ({}): each robot coloured by its pressure P_i, 0 up to the run's largest, {}; free-surface "
          "robots hold 0.",
          method, collision_label(law), format_number(top, 3)),
      1));
}

// docs/model.md's safety filter: a strip per run with robots coloured by the correction |u - u_nom| the
// filter made, where a stall or a squeeze shows as the bright robots.
void add_correction_strips(render::Renderer& renderer, ScenarioSection& section, AssetStore& store,
                           const std::string& stem, PhaseTimes& times) {
  const Scenario& sc = *section.scenario;
  if (!sc.named_contenders && sc.control.safety.filter == SafetyFilter::none) return;
  for (const RunResult* run : section.runs) {
    if (strip_steps(sc, *run).empty() || !run->correction.size()) continue;
    const std::string method = run_name(*run);
    const std::string name = fmt::format("{}-correction-strip-{}.png", stem, method);
    double top = 0;
    const render::Frame strip =
        coloured_strip(renderer, sc, *run, render::colour_by_correction, store, name, times, top);
    section.correction_strips.push_back(frame_figure(
        store, name, strip, fmt::format("{} snapshots coloured by the safety filter's correction", method),
        fmt::format("{}: each robot coloured by |u - u_nom|, how far the filter moved its input in the step "
                    "from that frame, 0 (untouched) up to the run's largest, {}.",
                    method, format_number(top, 3)),
        1));
  }
}

}  // namespace

void add_rendered_figures(render::Renderer& renderer, ScenarioSection& section, AssetStore& store,
                          const std::string& stem, const VideoPlan& video, PhaseTimes& times) {
  const Scenario& sc = *section.scenario;
  auto t0 = Clock::now();
  const render::Scene scene = render::make_scene(sc, section.runs);
  times.render += since(t0);

  for (size_t i = 0; i < section.runs.size(); ++i) {
    const std::string method = run_name(*section.runs[i]);
    const std::vector<int> steps = strip_steps(sc, *section.runs[i]);
    if (!steps.empty()) {
      t0 = Clock::now();
      const render::Frame strip = renderer.strip(scene, i, steps);
      times.render += since(t0);
      const std::string name = fmt::format("{}-strip-{}.png", stem, method);
      t0 = Clock::now();
      render::write_frame(store.path(name), strip);
      times.write += since(t0);
      std::string list;
      for (int s : steps) list += (list.empty() ? "" : ", ") + std::to_string(s);
      section.strips.push_back(frame_figure(store, name, strip, fmt::format("{} snapshots", method),
                                            fmt::format("{}: the swarm after steps {}.", method, list), 1));
    }
    t0 = Clock::now();
    const render::Frame paths = [&] {
      // Shown at half size beside its twin; the scale goes back even when drawing throws.
      struct Restore {
        render::Renderer& r;
        ~Restore() { r.set_text_scale(1.0); }
      } restore{renderer};
      renderer.set_text_scale(2.0);
      return renderer.trajectories(scene, i);
    }();
    times.render += since(t0);
    const std::string name = fmt::format("{}-trajectories-{}.png", stem, method);
    t0 = Clock::now();
    render::write_frame(store.path(name), paths);
    times.write += since(t0);
    section.overlays.push_back(
        frame_figure(store, name, paths, fmt::format("{} trajectories", method),
                     fmt::format("{}: every robot's path, tracked robots highlighted.", method)));
  }

  add_grid_and_zooms(renderer, scene, section, store, stem, times);
  add_pressure_strip(renderer, section, store, stem, times);
  add_correction_strips(renderer, section, store, stem, times);

  if (!video.enabled || section.runs.empty()) return;
  const std::string name = stem + "-side_by_side.mp4";
  render::VideoSpec spec{store.path(name), renderer.width(), renderer.height(), {}, video.every_steps, {}};
  spec.options.fps = video.fps;
  for (int step = 0; step <= section.runs.front()->steps; step += video.every_steps)
    spec.steps.push_back(step);
  const long long total = static_cast<long long>(spec.steps.size());
  long long done = 0;
  double drawing = 0;
  t0 = Clock::now();
  render::write_video(
      spec,
      [&](int step) {
        const auto t1 = Clock::now();
        render::Frame frame = renderer.side_by_side(scene, step);
        drawing += since(t1);
        return frame;
      },
      [&](const render::Frame&, int) {
        if (video.progress) video.progress(++done, total);
      });
  times.render += drawing;
  times.encode += since(t0) - drawing;
  section.video_href = AssetStore::href(name);
  section.video_width = renderer.width();
  section.video_height = renderer.height();
}

}  // namespace polywall::report
