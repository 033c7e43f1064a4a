// polywall's off-screen renderer: snapshots of the swarm (Fig. 6), trajectory overlays (upper Figs. 7, 9,
// 10), side-by-side frames of both methods, as RGBA images with a sidecar describing their transform.
//
//   std::vector<const RunResult*> runs = {&potential_run, &polygon_wall_run};
//   render::Scene scene = render::make_scene(scenario, runs);
//   render::Renderer renderer(render::Backend::osmesa, 1280, 720);
//   render::write_frame("out/snapshot-600.png", renderer.snapshot(scene, 0, 600));
//
// A Renderer owns a GL context and must stay on the thread that created it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/png.h"
#include "scenario/error.h"
#include "scenario/scenario.h"
#include "sim/navigation_field.h"
#include "sim/run.h"

namespace polywall::render {

// How the GL 3.3 core context is made; both draw into the same framebuffer object and read back alike.
enum class Backend { osmesa, egl };
inline constexpr Backend kDefaultBackend = Backend::osmesa;  // Debian 12; Mesa >= 25.1 has only egl
const char* backend_name(Backend b);                         // "osmesa" or "egl"
std::optional<Backend> parse_backend(const std::string& s);

// The GL context or a draw failed (no driver, context refused, shader rejected). A runtime failure.
class RenderError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

// How robots are coloured: all alike, by their MPS pressure P_i, or by the safety filter's correction
// |u_i - u_nom_i| (both viridis, with a colour bar).
enum class RobotColour { plain, pressure, safety, deadlock };

// What every image of one scenario is drawn from. Built once, so all frames share one view.
struct Scene {
  const Scenario* scenario = nullptr;
  std::vector<const RunResult*> runs;  // the methods to draw, in the order panels show them
  WorldBox view;                       // what each panel shows (before fitting its aspect)
  std::optional<WorldBox> zoom;        // the zoom panels' view: obstacle_region(), none without obstacles
  RobotColour colour = RobotColour::plain;
  double colour_max = 0;  // the colour bar's top: the largest value of any kept frame of any run
  // The navigation field drawn under the swarm (--field), or null: a light arrow grid of the goal term's
  // direction, blue where it bends, grey where it is the paper's +x, over the field's grid.
  const NavigationField* field = nullptr;
};

// scenario.view when set, else the box around every saved position of every run and every obstacle,
// widened by a margin so no robot sits on the frame.
WorldBox default_view(const Scenario& scenario, const std::vector<const RunResult*>& runs);
Scene make_scene(const Scenario& scenario, std::vector<const RunResult*> runs);
// Where the methods differ: the obstacles' bounding box widened on every side by H (the polygon-wall
// influence distance, when the scenario has that method) and 2 d*. None without obstacles.
std::optional<WorldBox> obstacle_region(const Scenario& scenario);
// Colours the scene's robots by pressure, on one scale for all its frames. Every run must hold its
// pressure (RunResult::pressure, an mps scenario's); RenderError otherwise.
void colour_by_pressure(Scene& scene);
// Colours them by the safety filter's correction |u_i - u_nom_i| of the step from each frame, on one
// scale. Every run must hold it (RunResult::correction, a scenario with control.safety); RenderError
// otherwise.
void colour_by_correction(Scene& scene);
// Colours robots by the liveness stage's deadlock frames: 1 where a robot is found deadlocked.
void colour_by_deadlock(Scene& scene);

// One panel of an image, as its sidecar records it.
struct PanelInfo {
  std::string method;  // "potential" or "polygon_wall"
  int step = 0;        // the positions drawn are after this many steps (trajectories: the last step)
  Camera camera;       // world <-> pixel for this panel
};

struct Frame {
  Image image;
  std::string scenario;  // Scenario::name
  std::string kind;      // "snapshot", "strip", "side_by_side", "trajectories", "grid" or "trajectories_zoom"
  std::vector<PanelInfo> panels;  // top to bottom, left to right
};

// The sidecar of a PNG: the same path with ".json" for ".png" (or ".json" appended).
std::string sidecar_path(const std::string& png_path);
// {"scenario", "kind", "width", "height", "method", "step", "transform", "panels": [{"method", "step",
// "transform"}]}; the top-level method/step/transform are those of the first panel. A transform holds
// scale, x0, y1, left, top, width, height of render::Camera, whose comment gives the formulas.
std::string sidecar_json(const Frame& frame);
// Writes the PNG and its sidecar, each atomically (store/output_file.h).
void write_frame(const std::string& png_path, const Frame& frame, int compression = kPngSmall);

class Renderer {
 public:
  // A context of `backend` drawing `width` x `height` images. Throws RenderError.
  Renderer(Backend backend, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const;
  int height() const;
  Backend backend() const;
  // Multiplies text, and the margins that hold it, for images shown at a fraction of their pixel size
  // (the report shows trajectory overlays at half width: 2 keeps their labels as large as a plot's).
  void set_text_scale(double scale);

  // scene.runs[run]'s swarm after `step` steps (a multiple of its save_every, at most its steps):
  // robots, tracked robots highlighted and labelled, obstacles, title, axes and a scale bar.
  Frame snapshot(const Scene& scene, size_t run, int step);
  // Every run of the scene at `step`, in panels left to right, each labelled with its method.
  Frame side_by_side(const Scene& scene, int step);
  // Fig. 6: snapshots of scene.runs[run] at `steps`, stacked top to bottom. The image is the renderer's
  // width wide; each panel's height follows the view's aspect.
  Frame strip(const Scene& scene, size_t run, const std::vector<int>& steps);
  // Upper Figs. 7, 9, 10: every robot's whole path thin and light, tracked paths thick and coloured and
  // labelled at their ends, obstacles on top. The panel's step is the last saved step.
  Frame trajectories(const Scene& scene, size_t run);

  // Fig. 6 as a grid, to compare across a row: one row per step of `steps`, one column per run on the
  // scene's view and, when the scene has a zoom, one zoom panel per run after them. Zoom panels draw
  // robots at their true radius and the tracked robots' paths up to the row's step, solid and coloured,
  // with a plot point every few kept steps (as the paper's Figs. 9 and 10).
  Frame grid(const Scene& scene, const std::vector<int>& steps);
  // The trajectory overlays' zoom: one panel per run on scene.zoom (every path thin, the tracked ones as
  // in grid()), then one panel with every run's tracked paths, coloured by method (tracked_colour).
  // RenderError when the scene has no zoom.
  Frame trajectories_zoom(const Scene& scene);

  struct Impl;  // render/renderer_impl.h: internal to render/, named here for its drawing files

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace polywall::render
