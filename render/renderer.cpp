// Renderer: turns a Scene into images, panel by panel: GL draws the world, Cairo + Pango the text.
#include <fmt/format.h>

#include <algorithm>

#include "render/layout.h"
#include "render/renderer_impl.h"

namespace polywall::render {

Renderer::Renderer(Backend backend, int width, int height)
    : impl_(std::make_unique<Impl>(backend, width, height)) {}
Renderer::~Renderer() = default;
int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }
Backend Renderer::backend() const { return impl_->backend; }
void Renderer::set_text_scale(double scale) { impl_->text_scale = std::clamp(scale, 0.25, 4.0); }

Frame Renderer::snapshot(const Scene& scene, size_t run, int step) {
  const RunResult& r = run_of(scene, run);
  Frame f = impl_->begin(scene, "snapshot", width(), height());
  impl_->swarm_panel(f, scene, r, step, {0, 0, width(), height()},
                     fmt::format("{} · step {}", run_name(r), step));
  impl_->finish(f);
  return f;
}

// The smallest share of the font a title beside the scale bar may shrink to.
constexpr double kMinTitleSize = 0.8;

// A title in its panel's top band shares it with the scale bar: where a long one (a contender's name in a
// grid's panel a fifth of the page wide, or in one of six side-by-side panels) would reach the bar's
// label, it is set smaller, so the two keep a gap of half a font height; where even that is too small to
// read, the panel leaves its scale bar out and the title takes the band (a grid's panels, and a frame's,
// are at one scale: another panel's bar, and the axes' ticks, show it). A title that fits keeps its size,
// and so every image it already fitted. The grid and the side-by-side frames both call this one.
void Renderer::Impl::fit_title(PanelText& text) {
  const double f = font();
  const double gap = 0.5 * f;
  const double wide = overlay.title_width(text.title, f);
  const double beside = text.camera.width - overlay.scale_bar_width(text.camera, f) - gap;
  if (wide <= beside || wide <= 0) return;
  if (wide * kMinTitleSize <= beside) {
    text.title_size = std::floor(beside / wide * 100) / 100;
    return;
  }
  text.scale_bar = false;
  const double alone = text.panel.left + text.panel.width - text.camera.left - gap;
  text.title_size = std::min(1.0, std::floor(alone / wide * 100) / 100);
}

Frame Renderer::side_by_side(const Scene& scene, int step) {
  if (scene.runs.empty()) throw RenderError("a side-by-side frame needs at least one run");
  Frame f = impl_->begin(scene, "side_by_side", width(), height());
  auto panels = tile_panels(scene.view, int(scene.runs.size()), width(), height(), impl_->font());
  for (size_t i = 0; i < scene.runs.size(); ++i) {
    const RunResult& r = *scene.runs[i];
    impl_->swarm_panel(f, scene, r, step, panels[i], fmt::format("{} · step {}", run_name(r), step));
    impl_->fit_title(impl_->texts.back());
  }
  impl_->finish(f);
  return f;
}

Frame Renderer::strip(const Scene& scene, size_t run, const std::vector<int>& steps) {
  const RunResult& r = run_of(scene, run);
  if (steps.empty()) throw RenderError("a strip needs at least one step");
  const double font = impl_->font();
  // Panels shrink rather than outgrow what a framebuffer can hold.
  const int max_panel = std::min(height(), kMaxStripHeight / int(steps.size()));
  if (max_panel < kMinStripPanel)
    throw RenderError(fmt::format("{} snapshots do not fit one strip (at most {})", steps.size(),
                                  kMaxStripHeight / kMinStripPanel));
  int ph = panel_height_for(scene.view, width(), font, std::min(int(8 * font), max_panel), max_panel);
  Frame f = impl_->begin(scene, "strip", width(), ph * int(steps.size()));
  for (size_t i = 0; i < steps.size(); ++i)
    impl_->swarm_panel(f, scene, r, steps[i], {0, int(i) * ph, width(), ph},
                       fmt::format("{} · step {}", run_name(r), steps[i]));
  impl_->finish(f);
  return f;
}

Frame Renderer::trajectories(const Scene& scene, size_t run) {
  const RunResult& r = run_of(scene, run);
  Frame f = impl_->begin(scene, "trajectories", width(), height());
  PixelRect panel{0, 0, width(), height()};
  Camera c = panel_camera(scene.view, panel, impl_->font());
  int last = (r.frames() - 1) * r.save_every;
  PanelText text{panel, c, fmt::format("{} · paths, steps 0–{}", run_name(r), last), {}, std::nullopt};
  impl_->field(scene, c);
  impl_->paths(scene, r, c, text);
  impl_->obstacles(scene, c);
  impl_->texts.push_back(std::move(text));
  f.panels.push_back({run_name(r), last, c});
  impl_->finish(f);
  return f;
}

}  // namespace polywall::render
