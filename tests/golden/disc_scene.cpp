#include "tests/golden/disc_scene.h"

#include <cairo.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace polywall::test {

void disc_centre(const DiscScene& s, int i, double& cx, double& cy) {
  cx = 40 + (i % s.cols) * s.spacing + s.shift_x;
  cy = 40 + (i / s.cols) * s.spacing + s.shift_y;
  if (i == s.moved_robot) cx += s.moved_dx, cy += s.moved_dy;
}

render::Image draw_disc_scene(const DiscScene& s) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, s.width, s.height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  // A diamond obstacle, as in the paper's first scenario.
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.6);
  const double ox = 285 + s.shift_x, oy = 120 + s.shift_y;
  cairo_move_to(cr, ox - 25, oy);
  cairo_line_to(cr, ox, oy - 18);
  cairo_line_to(cr, ox + 25, oy);
  cairo_line_to(cr, ox, oy + 18);
  cairo_close_path(cr);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.12, 0.35, 0.75);
  for (int i = 0; i < s.rows * s.cols; ++i) {
    double cx, cy;
    disc_centre(s, i, cx, cy);
    cairo_new_sub_path(cr);
    cairo_arc(cr, cx, cy, s.radius, 0, 6.283185307179586);
  }
  cairo_fill(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);

  // Cairo stores native-endian premultiplied ARGB words; the scene is opaque, so no un-premultiplying.
  render::Image image(s.width, s.height);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      std::uint32_t argb;
      std::memcpy(&argb, data + y * stride + 4 * x, 4);
      std::uint8_t* p = &image.rgba[(static_cast<size_t>(y) * s.width + x) * 4];
      p[0] = (argb >> 16) & 0xff, p[1] = (argb >> 8) & 0xff, p[2] = argb & 0xff, p[3] = argb >> 24;
    }
  cairo_surface_destroy(surface);
  return image;
}

}  // namespace polywall::test
