#include "render/layout.h"

#include <algorithm>
#include <cmath>

#include "render/ticks.h"

namespace polywall::render {

namespace {
// Margins in font heights: y tick labels like "180" need about three digits plus the tick.
constexpr double kLeftEm = 3.4, kTopEm = 2.0, kBottomEm = 1.9, kRightEm = 1.0;
}  // namespace

double font_px_for(int width, int height) {
  return std::clamp(std::min(width, height * 16 / 9) / 85.0, 10.0, 28.0);
}

PixelRect plot_area(const PixelRect& p, double font_px) {
  int l = static_cast<int>(std::lround(kLeftEm * font_px)),
      t = static_cast<int>(std::lround(kTopEm * font_px));
  int r = static_cast<int>(std::lround(kRightEm * font_px)),
      b = static_cast<int>(std::lround(kBottomEm * font_px));
  return {p.left + l, p.top + t, std::max(p.width - l - r, 1), std::max(p.height - t - b, 1)};
}

Camera panel_camera(const WorldBox& view, const PixelRect& panel, double font_px) {
  PixelRect a = plot_area(panel, font_px);
  return fit_camera(view, a.left, a.top, a.width, a.height);
}

std::vector<PixelRect> tile_panels(const WorldBox& view, int count, int width, int height, double font_px) {
  // Every grid of `rows` rows and ceil(count / rows) columns, filled row by row; the one showing `view`
  // largest wins, the fewest rows on a tie (two panels: a row, or a column when that is strictly larger).
  std::vector<PixelRect> best;
  double best_scale = -1;
  for (int rows = 1; rows <= std::max(count, 1); ++rows) {
    const int cols = (count + rows - 1) / rows;
    if (rows > 1 && (rows - 1) * cols >= count) continue;  // a row left empty: fewer rows do the same
    std::vector<PixelRect> grid;
    for (int i = 0; i < count; ++i) {
      const int c = i % cols, r = i / cols;
      const int x0 = width * c / cols, x1 = width * (c + 1) / cols;
      const int y0 = height * r / rows, y1 = height * (r + 1) / rows;
      grid.push_back({x0, y0, x1 - x0, y1 - y0});
    }
    const double scale = count > 0 ? panel_camera(view, grid[0], font_px).scale : 0;
    if (scale > best_scale) {
      best_scale = scale;
      best = std::move(grid);
    }
  }
  return best;
}

int panel_height_for(const WorldBox& view, int width, double font_px, int min_height, int max_height) {
  PixelRect probe = plot_area({0, 0, width, max_height}, font_px);
  double plot_h = probe.width * view.height() / std::max(view.width(), 1e-9);
  int h = static_cast<int>(std::ceil(plot_h)) + (max_height - probe.height);
  return std::clamp(h, min_height, max_height);
}

double nice_step(double range, double target) { return nice_number(range / std::max(target, 1.0), true); }

}  // namespace polywall::render
