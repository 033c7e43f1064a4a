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
  std::vector<PixelRect> row, column;
  for (int i = 0; i < count; ++i) {
    int x0 = width * i / count, x1 = width * (i + 1) / count;
    int y0 = height * i / count, y1 = height * (i + 1) / count;
    row.push_back({x0, 0, x1 - x0, height});
    column.push_back({0, y0, width, y1 - y0});
  }
  if (count <= 1) return row;
  double row_scale = panel_camera(view, row[0], font_px).scale;
  double column_scale = panel_camera(view, column[0], font_px).scale;
  return column_scale > row_scale ? column : row;
}

int panel_height_for(const WorldBox& view, int width, double font_px, int min_height, int max_height) {
  PixelRect probe = plot_area({0, 0, width, max_height}, font_px);
  double plot_h = probe.width * view.height() / std::max(view.width(), 1e-9);
  int h = static_cast<int>(std::ceil(plot_h)) + (max_height - probe.height);
  return std::clamp(h, min_height, max_height);
}

double nice_step(double range, double target) { return nice_number(range / std::max(target, 1.0), true); }

}  // namespace polywall::render
