// Renderer's private state, shared by the files that draw its kinds of image (renderer.cpp: snapshots,
// strips, side-by-side frames, overlays; grid.cpp: the snapshot grid and the zoom panels).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "render/colour_map.h"
#include "render/gl_context.h"
#include "render/gl_painter.h"
#include "render/layout.h"
#include "render/overlay.h"
#include "render/render.h"
#include "render/style.h"

namespace polywall::render {

// Internal to render/: helpers of the drawing code.
constexpr int kMaxStripHeight = 8192;
constexpr int kMinStripPanel = 64;  // below this a panel holds no readable swarm

inline void check_step(const RunResult& run, int step) {
  if (step < 0 || step > run.steps || step % run.save_every != 0 || step / run.save_every >= run.frames())
    throw RenderError(fmt::format("{} has no saved positions at step {} (steps 0..{} every {})",
                                  run_name(run), step, run.steps, run.save_every));
}

inline const RunResult& run_of(const Scene& scene, size_t run) {
  if (run >= scene.runs.size())
    throw RenderError(fmt::format("the scene has {} runs, not {}", scene.runs.size(), run + 1));
  return *scene.runs[run];
}

// Pixel centres of every robot after `step` steps, as float x, y pairs for the GPU.
inline std::vector<float> robot_pixels(const RunResult& run, int step, const Camera& c) {
  auto p = run.positions_at(step);
  std::vector<float> out(static_cast<size_t>(p.cols()) * 2);
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    Eigen::Vector2d px = c.to_pixel(p.col(i));
    out[2 * i] = static_cast<float>(px.x());
    out[2 * i + 1] = static_cast<float>(px.y());
  }
  return out;
}

inline bool valid_id(const RunResult& run, int id) { return id >= 1 && id <= run.robots(); }

// Colours by value are drawn as this many bands of the colour map, one instanced draw call each: finer
// than the eye tells apart on a disc a few pixels wide.
constexpr int kColourBands = 64;
// Room right of the plot for the colour bar and its tick labels, and the bar's width, in font heights.
constexpr double kColourBarRoomEm = 5.5, kColourBarWidthEm = 0.9;

// What the scene colours robots by: P_i or |u_i - u_nom_i|, N x frames.
inline const Eigen::MatrixXd& colour_values(const Scene& scene, const RunResult& run) {
  return scene.colour == RobotColour::pressure   ? run.pressure
         : scene.colour == RobotColour::deadlock ? run.deadlock
                                                 : run.correction;
}

// Robot i's band of the colour map at `step`: its value on the scene's scale 0 .. colour_max.
inline int colour_band(const Scene& scene, const RunResult& run, int step, Eigen::Index i) {
  const double p = colour_values(scene, run)(i, step / run.save_every);
  const double t = scene.colour_max > 0 ? p / scene.colour_max : 0.0;
  return std::clamp(static_cast<int>(t * kColourBands), 0, kColourBands - 1);
}

struct Renderer::Impl {
  Backend backend;
  int width, height;
  std::unique_ptr<GlContext> context;
  GlApi gl;
  std::unique_ptr<GlPainter> painter;
  Overlay overlay;
  std::vector<PanelText> texts;

  Impl(Backend b, int w, int h) : backend(b), width(w), height(h) {
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
      throw RenderError(fmt::format("image size {}x{} is outside 16x16..8192x8192", w, h));
    context = make_gl_context(b);
    gl = load_gl_api(*context);
    painter = std::make_unique<GlPainter>(gl);
  }

  ~Impl() {
    // The painter's GL objects belong to this context, which another renderer may have replaced.
    try {
      context->make_current();
      painter.reset();
    } catch (const RenderError&) {
      painter.release();  // the context is gone; so are its objects
    }
  }

  double text_scale = 1.0;
  double font() const { return font_px_for(width, height) * text_scale; }

  Frame begin(const Scene& scene, const char* kind, int w, int h) {
    context->make_current();
    painter->begin(w, h, kBackground);
    texts.clear();
    Frame f;
    f.image = Image(w, h);
    f.scenario = scene.scenario->name;
    f.kind = kind;
    return f;
  }

  void obstacles(const Scene& scene, const Camera& c) {
    painter->clip({c.left, c.top, c.width, c.height});
    for (const Obstacle& o : scene.scenario->obstacles) {
      if (o.type == ObstacleType::circle) {
        Eigen::Vector2d px = c.to_pixel(o.center);
        painter->discs({float(px.x()), float(px.y())}, float(o.radius * c.scale), kObstacleFill,
                       kObstacleOutline, float(kOutlineWidthPx));
        continue;
      }
      std::vector<float> v;
      for (const auto& w : o.vertices) {
        Eigen::Vector2d px = c.to_pixel(w);
        v.push_back(float(px.x()));
        v.push_back(float(px.y()));
      }
      painter->fill_polygon(v, kObstacleFill);
      painter->polylines(v, {0}, {int(v.size() / 2)}, float(kOutlineWidthPx), kObstacleOutline, true);
    }
  }

  // The field under everything: where the straight pull is held, a light tint; then an arrow every
  // kFieldArrowSpacingPx pixels over the grid, along the goal term's direction there.
  void field(const Scene& scene, const Camera& c) {
    if (!scene.field || scene.field->nodes() == 0) return;
    const NavigationField& f = *scene.field;
    painter->clip({c.left, c.top, c.width, c.height});
    std::vector<float> held;
    for (int k = 0; k < f.nodes(); ++k)
      if (f.held[k]) {
        const Eigen::Vector2d px = c.to_pixel(Eigen::Vector2d(f.node_x(k % f.nx), f.node_y(k / f.nx)));
        held.push_back(float(px.x()));
        held.push_back(float(px.y()));
      }
    painter->discs(held, float(std::max(1.0, 0.6 * f.h * c.scale)), kFieldHeld);
    const double step = kFieldArrowSpacingPx / c.scale, len = 0.7 * step;
    std::vector<float> bent, straight;
    std::vector<int> bent_first, bent_count, straight_first, straight_count;
    const double x1 = f.node_x(f.nx - 1), y1 = f.node_y(f.ny - 1);
    for (double y = f.y0 + 0.5 * step; y < y1; y += step)
      for (double x = f.x0 + 0.5 * step; x < x1; x += step) {
        double dx = 1, dy = 0;
        const bool bends = field_direction(f, x, y, dx, dy);
        std::vector<float>& v = bends ? bent : straight;
        (bends ? bent_first : straight_first).push_back(int(v.size() / 2));
        (bends ? bent_count : straight_count).push_back(3);
        // A shaft from tail to tip, and one barb back from the tip.
        const Eigen::Vector2d tail(x - 0.5 * len * dx, y - 0.5 * len * dy),
            tip(x + 0.5 * len * dx, y + 0.5 * len * dy);
        const Eigen::Vector2d barb = tip - 0.35 * len * Eigen::Vector2d(dx + 0.6 * dy, dy - 0.6 * dx);
        for (const Eigen::Vector2d& w : {tail, tip, barb}) {
          const Eigen::Vector2d px = c.to_pixel(w);
          v.push_back(float(px.x()));
          v.push_back(float(px.y()));
        }
      }
    painter->polylines(straight, straight_first, straight_count, float(kFieldArrowWidthPx), kFieldStraight);
    painter->polylines(bent, bent_first, bent_count, float(kFieldArrowWidthPx), kFieldBent);
  }

  void swarm(const Scene& scene, const RunResult& run, int step, const Camera& c, PanelText& text) {
    painter->clip({c.left, c.top, c.width, c.height});
    const double r = scene.scenario->swarm.robot_radius * c.scale;
    const float radius = float(std::max(r, kMinRobotRadiusPx));
    if (scene.colour != RobotColour::plain) {
      const std::vector<float> px = robot_pixels(run, step, c);
      std::vector<std::vector<float>> bands(kColourBands);
      for (Eigen::Index i = 0; i < run.robots(); ++i) {
        std::vector<float>& band = bands[colour_band(scene, run, step, i)];
        band.push_back(px[2 * i]);
        band.push_back(px[2 * i + 1]);
      }
      for (int k = 0; k < kColourBands; ++k)
        if (!bands[k].empty()) painter->discs(bands[k], radius, viridis_rgba((k + 0.5) / kColourBands));
    } else {
      painter->discs(robot_pixels(run, step, c), radius, kRobot);
    }
    std::vector<float> tracked;
    const double tr = std::max(r, kMinTrackedRadiusPx);
    auto p = run.positions_at(step);
    for (int id : scene.scenario->tracked) {
      if (!valid_id(run, id)) continue;
      Eigen::Vector2d px = c.to_pixel(p.col(id - 1));
      tracked.push_back(float(px.x()));
      tracked.push_back(float(px.y()));
      text.labels.push_back({std::to_string(id), px.x(), px.y(), tr});
    }
    painter->discs(tracked, float(tr), kTracked);
  }

  // Every robot's path, decimated in pixel space; tracked ones again, thick, on top (unless the caller
  // draws those itself: tracked_too false).
  void paths(const Scene& scene, const RunResult& run, const Camera& c, PanelText& text,
             bool tracked_too = true) {
    painter->clip({c.left, c.top, c.width, c.height});
    std::vector<float> v;
    std::vector<int> firsts, counts;
    // The paths of robots [first, first + n), in id order. Read frame by frame for a block of robots at a
    // time, so a trajectory mapped from its file is read in order, a block's share of each frame at once.
    std::vector<std::vector<float>> block;
    std::vector<Eigen::Vector2d> last_kept;
    auto add_paths = [&](int first, int n) {
      block.assign(static_cast<size_t>(n), {});
      last_kept.assign(static_cast<size_t>(n), Eigen::Vector2d::Zero());
      const int frames = run.frames();
      for (int f = 0; f < frames; ++f) {
        auto p = run.trajectory.frame(f, first, n);
        for (int i = 0; i < n; ++i) {
          Eigen::Vector2d px = c.to_pixel(p.col(i));
          Eigen::Vector2d& l = last_kept[static_cast<size_t>(i)];
          bool keep =
              f == 0 || f == frames - 1 || std::hypot(px.x() - l.x(), px.y() - l.y()) >= kPathDecimatePx;
          if (!keep) continue;
          block[static_cast<size_t>(i)].push_back(float(px.x()));
          block[static_cast<size_t>(i)].push_back(float(px.y()));
          l = px;
        }
      }
      for (const std::vector<float>& path : block) {
        firsts.push_back(int(v.size() / 2));
        counts.push_back(int(path.size() / 2));
        v.insert(v.end(), path.begin(), path.end());
      }
    };
    constexpr int kBlock = 4096;  // robots: 64 KiB of each frame
    for (int first = 0; first < run.robots(); first += kBlock)
      add_paths(first, std::min(kBlock, run.robots() - first));
    painter->polylines(v, firsts, counts, float(kPathWidthPx), kPath);
    if (!tracked_too) return;
    v.clear();
    firsts.clear();
    counts.clear();
    auto last = run.positions_at((run.frames() - 1) * run.save_every);
    for (int id : scene.scenario->tracked) {
      if (!valid_id(run, id)) continue;
      add_paths(id - 1, 1);
      Eigen::Vector2d px = c.to_pixel(last.col(id - 1));
      text.labels.push_back({std::to_string(id), px.x(), px.y(), kTrackedPathWidthPx});
    }
    painter->polylines(v, firsts, counts, float(kTrackedPathWidthPx), kTracked);
  }

  void finish(Frame& f) {
    painter->read_bgra(f.image.rgba.data());
    overlay.draw(f.image.rgba.data(), f.image.width, f.image.height, texts, font());
    // Cairo wants B, G, R, A; PNG and ffmpeg get R, G, B, A. Swap bytes 0 and 2 of each pixel.
    // Whole pixels as 32-bit words (little-endian) let the compiler vectorise the swap.
    std::uint8_t* p = f.image.rgba.data();
    const size_t n = f.image.rgba.size() / 4;
    for (size_t i = 0; i < n; ++i) {
      std::uint32_t v;
      std::memcpy(&v, p + 4 * i, 4);
      v = (v & 0xff00ff00u) | ((v >> 16) & 0xffu) | ((v & 0xffu) << 16);
      std::memcpy(p + 4 * i, &v, 4);
    }
  }

  // Sets a long title smaller, or leaves the panel's scale bar out, so it fits its panel (renderer.cpp).
  void fit_title(PanelText& text);

  void swarm_panel(Frame& f, const Scene& scene, const RunResult& run, int step, const PixelRect& panel,
                   std::string title) {
    check_step(run, step);
    const bool bar = scene.colour != RobotColour::plain;
    PixelRect plot = panel;
    if (bar) plot.width = std::max(1, plot.width - static_cast<int>(std::lround(kColourBarRoomEm * font())));
    Camera c = panel_camera(scene.view, plot, font());
    PanelText text{panel, c, std::move(title), {}, std::nullopt};
    if (bar) {
      const int left = c.left + c.width + static_cast<int>(std::lround(0.8 * font()));
      text.colour_bar =
          ColourBar{{left, c.top, static_cast<int>(std::lround(kColourBarWidthEm * font())), c.height},
                    0.0,
                    scene.colour_max > 0 ? scene.colour_max : 1.0,
                    scene.colour == RobotColour::pressure   ? "pressure P"
                    : scene.colour == RobotColour::deadlock ? "deadlocked"
                                                            : "|u - u_nom|"};
    }
    field(scene, c);
    obstacles(scene, c);
    swarm(scene, run, step, c, text);
    texts.push_back(std::move(text));
    f.panels.push_back({run_name(run), step, c});
  }
};

}  // namespace polywall::render
