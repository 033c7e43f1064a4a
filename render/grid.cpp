// The snapshot grid and the zoom panels (issue 25): where the methods differ is a few pixels around the
// obstacles in a whole-track view, so these panels frame the obstacles' region and draw robots at their
// true size.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "render/layout.h"
#include "render/renderer_impl.h"

namespace polywall::render {

namespace {

Rgba tracked_colour(size_t k) { return kTrackedPalette[k % std::size(kTrackedPalette)]; }

// Plot points along a path: every this many steps, a multiple of the run's save_every.
int plot_point_steps(const RunResult& run) {
  const int every = std::max(1, run.steps / kPlotPointsPerRun);
  return std::max(run.save_every, (every + run.save_every - 1) / run.save_every * run.save_every);
}

// Robot `id`'s path from step 0 to `last` (kept frames only) in `colour`, with its plot points; its label
// goes where the path last shows in the panel.
void tracked_path(Renderer::Impl& r, const RunResult& run, int id, int last, const Camera& c, Rgba colour,
                  std::string label, Rgba label_colour, PanelText& text) {
  if (!valid_id(run, id)) return;
  const WorldBox box = c.visible();
  std::vector<float> v, points;
  const int every = plot_point_steps(run);
  std::optional<Eigen::Vector2d> label_at;
  for (int f = 0; f <= last / run.save_every && f < run.frames(); ++f) {
    const Eigen::Vector2d p = run.trajectory.frame(f, id - 1, 1).col(0);
    const Eigen::Vector2d px = c.to_pixel(p);
    v.push_back(float(px.x()));
    v.push_back(float(px.y()));
    if ((f * run.save_every) % every == 0) {
      points.push_back(float(px.x()));
      points.push_back(float(px.y()));
    }
    if (p.x() >= box.x0 && p.x() <= box.x1 && p.y() >= box.y0 && p.y() <= box.y1) label_at = px;
  }
  r.painter->clip({c.left, c.top, c.width, c.height});
  r.painter->polylines(v, {0}, {int(v.size() / 2)}, float(kZoomPathWidthPx), colour);
  r.painter->discs(points, float(kPlotPointPx), colour);
  if (label_at && !label.empty())
    text.labels.push_back({std::move(label), label_at->x(), label_at->y(), kPlotPointPx, label_colour});
}

// Robots of `run` after `step` at their true radius, the tracked ones in their colours on top.
void true_size_swarm(Renderer::Impl& r, const Scene& scene, const RunResult& run, int step, const Camera& c) {
  r.painter->clip({c.left, c.top, c.width, c.height});
  // Half a pixel keeps a robot of a far-zoomed-out panel visible; at the obstacles' scale it never binds.
  const float radius = float(std::max(scene.scenario->swarm.robot_radius * c.scale, 0.5));
  r.painter->discs(robot_pixels(run, step, c), radius, kRobot);
  auto p = run.positions_at(step);
  for (size_t k = 0; k < scene.scenario->tracked.size(); ++k) {
    const int id = scene.scenario->tracked[k];
    if (!valid_id(run, id)) continue;
    const Eigen::Vector2d px = c.to_pixel(p.col(id - 1));
    r.painter->discs({float(px.x()), float(px.y())}, radius, tracked_colour(k));
  }
}

void zoom_swarm_panel(Renderer::Impl& r, Frame& f, const Scene& scene, const RunResult& run, int step,
                      const PixelRect& panel, const std::string& title) {
  check_step(run, step);
  const Camera c = panel_camera(*scene.zoom, panel, r.font());
  PanelText text{panel, c, title, {}, std::nullopt};
  r.fit_title(text);
  r.obstacles(scene, c);
  for (size_t k = 0; k < scene.scenario->tracked.size(); ++k)
    tracked_path(r, run, scene.scenario->tracked[k], step, c, tracked_colour(k),
                 std::to_string(scene.scenario->tracked[k]), tracked_colour(k), text);
  true_size_swarm(r, scene, run, step, c);
  r.texts.push_back(std::move(text));
  f.panels.push_back({run_name(run), step, c});
}

// A zoom panel's width for a row `height` px tall: the zoom's aspect, clamped to [5/8 of at_most, at_most]
// (no narrower, so its title and scale bar fit side by side; its camera centres the zoom in the room).
int zoom_width(const WorldBox& zoom, int height, double font, int at_most) {
  const PixelRect probe = plot_area({0, 0, 4096, height}, font);
  const int margins = 4096 - probe.width;
  const int w =
      static_cast<int>(std::ceil(probe.height * zoom.width() / std::max(zoom.height(), 1e-9))) + margins;
  return std::clamp(w, at_most * 5 / 8, at_most);
}

}  // namespace

Frame Renderer::grid(const Scene& scene, const std::vector<int>& steps) {
  if (scene.runs.empty()) throw RenderError("a grid needs at least one run");
  if (steps.empty()) throw RenderError("a grid needs at least one step");
  Impl& r = *impl_;
  const double font = r.font();
  const int n = int(scene.runs.size());
  const int full_w = width() / std::max(n, 2);
  const int max_row = std::min(height(), kMaxStripHeight / int(steps.size()));
  if (max_row < kMinStripPanel)
    throw RenderError(fmt::format("{} snapshots do not fit one grid (at most {})", steps.size(),
                                  kMaxStripHeight / kMinStripPanel));
  const int h = panel_height_for(scene.view, full_w, font, std::min(int(8 * font), max_row), max_row);
  // Past kMaxGridBesideZoom runs the zoom panels go in a second block under the first, one column a run
  // again, each as wide as a full panel and as tall as the zoom's aspect asks: the grid stays as wide as
  // the page.
  const bool below = scene.zoom && n > kMaxGridBesideZoom;
  const int zoom_w = !scene.zoom ? 0 : below ? full_w : zoom_width(*scene.zoom, h, font, full_w);
  const int zoom_h =
      below ? panel_height_for(*scene.zoom, full_w, font, std::min(int(8 * font), max_row), max_row) : h;
  const int rows = int(steps.size());
  const int w = below ? n * full_w : n * (full_w + zoom_w);
  const int total_h = h * rows + (below ? zoom_h * rows : 0);
  if (w > kMaxStripHeight) throw RenderError(fmt::format("{} runs do not fit one grid's width", n));
  if (total_h > kMaxStripHeight)
    throw RenderError(fmt::format("{} snapshots of {} runs do not fit one grid", rows, n));
  Frame f = r.begin(scene, "grid", w, total_h);
  for (int row = 0; row < rows; ++row) {
    const int top = row * h;
    for (int i = 0; i < n; ++i) {
      const RunResult& run = *scene.runs[size_t(i)];
      // Narrow panels (the zoom below) have room for a short title only: the name heads its column in
      // the first row, the step each row after it (the caption lists the steps).
      const std::string title = !below     ? fmt::format("{} · step {}", run_name(run), steps[size_t(row)])
                                : row == 0 ? run_name(run)
                                           : fmt::format("step {}", steps[size_t(row)]);
      r.swarm_panel(f, scene, run, steps[size_t(row)], {i * full_w, top, full_w, h}, title);
      r.fit_title(r.texts.back());
    }
    if (!scene.zoom) continue;
    for (int i = 0; i < n; ++i) {
      const PixelRect zoom = below ? PixelRect{i * full_w, rows * h + row * zoom_h, zoom_w, zoom_h}
                                   : PixelRect{n * full_w + i * zoom_w, top, zoom_w, h};
      // Beside the full panels, the run alone: the row gives the step, the axes say it is zoomed, and a
      // longer title would run into the scale bar of a panel this narrow. In a block of its own (past
      // kMaxGridBesideZoom runs) the same short titles as the full panels above it.
      const RunResult& run = *scene.runs[size_t(i)];
      const std::string title = below && row > 0 ? fmt::format("step {}", steps[size_t(row)]) : run_name(run);
      zoom_swarm_panel(r, f, scene, run, steps[size_t(row)], zoom, title);
    }
  }
  r.finish(f);
  return f;
}

Frame Renderer::trajectories_zoom(const Scene& scene) {
  if (scene.runs.empty()) throw RenderError("a zoomed overlay needs at least one run");
  if (!scene.zoom) throw RenderError(scene.scenario->name + " has no obstacles to zoom on");
  Impl& r = *impl_;
  const int count = int(scene.runs.size()) + 1;
  // Past kMaxGridBesideZoom runs the panels wrap into two rows, each at least a quarter of the width.
  const bool wrap = int(scene.runs.size()) > kMaxGridBesideZoom;
  const int cols = wrap ? (count + 1) / 2 : count;
  const int panel_w = width() / cols;
  const int h = panel_height_for(*scene.zoom, panel_w, r.font(), int(8 * r.font()), height());
  const auto place = [&](int k) { return PixelRect{panel_w * (k % cols), h * (k / cols), panel_w, h}; };
  Frame f = r.begin(scene, "trajectories_zoom", panel_w * cols, h * ((count + cols - 1) / cols));
  std::string all;
  PixelRect both = place(count - 1);
  const Camera cb = panel_camera(*scene.zoom, both, r.font());
  PanelText both_text{both, cb, "", {}, std::nullopt};
  for (size_t i = 0; i < scene.runs.size(); ++i) {
    const RunResult& run = *scene.runs[i];
    const int last = (run.frames() - 1) * run.save_every;
    const PixelRect panel = place(int(i));
    const Camera c = panel_camera(*scene.zoom, panel, r.font());
    PanelText text{
        panel, c, wrap ? run_name(run) : fmt::format("{} · paths", run_name(run)), {}, std::nullopt};
    r.fit_title(text);
    r.paths(scene, run, c, text, false);
    r.obstacles(scene, c);
    for (size_t k = 0; k < scene.scenario->tracked.size(); ++k)
      tracked_path(r, run, scene.scenario->tracked[k], last, c, tracked_colour(k),
                   std::to_string(scene.scenario->tracked[k]), tracked_colour(k), text);
    r.texts.push_back(std::move(text));
    f.panels.push_back({run_name(run), last, c});
    all += (all.empty() ? "" : "+") + std::string(run_name(run));
  }
  // The tracked paths of every run in one panel, each run in its method's colour. Each robot's id once, in
  // the text's colour, by the first run's path: the runs' paths end close together, and one id each
  // would print over the other.
  r.obstacles(scene, cb);
  int last = 0;
  for (size_t i = 0; i < scene.runs.size(); ++i) {
    const RunResult& run = *scene.runs[i];
    last = std::max(last, (run.frames() - 1) * run.save_every);
    for (int id : scene.scenario->tracked)
      tracked_path(r, run, id, (run.frames() - 1) * run.save_every, cb,
                   run_colour(scene.scenario->named_contenders, run.method, i),
                   i == 0 ? std::to_string(id) : "", kText, both_text);
  }
  both_text.title = wrap                               ? "tracked · all"
                    : scene.scenario->named_contenders ? "tracked · every contender"
                    : scene.runs.size() == 2           ? "tracked · both"
                                                       : "tracked · every run";
  r.texts.push_back(std::move(both_text));
  f.panels.push_back({all, last, cb});
  r.finish(f);
  return f;
}

}  // namespace polywall::render
