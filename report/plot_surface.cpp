#include "report/plot_surface.h"

#include <cairo-svg.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string_view>

#include "scenario/error.h"

namespace polywall::report {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// An image surface holding the drawing; the caller destroys it.
cairo_surface_t* draw_image(double width, double height, double scale, const DrawFn& draw) {
  const int w = static_cast<int>(std::lround(width * scale));
  const int h = static_cast<int>(std::lround(height * scale));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  draw(cr);
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    throw RuntimeError(std::string("cairo: ") + cairo_status_to_string(st));
  }
  return surface;
}

// Cairo names SVG groups "surfaceN" from a process-wide counter; numbering them by first appearance
// makes the document depend on the drawing alone.
std::string renumber_surfaces(const std::string& svg) {
  static constexpr std::string_view kWord = "surface";
  std::map<std::string, int> ids;
  std::string out;
  size_t last = 0;
  for (size_t at = svg.find(kWord); at != std::string::npos; at = svg.find(kWord, at + 1)) {
    size_t end = at + kWord.size();
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    if (end == at + kWord.size()) continue;  // "surface" without a number is text, not an id
    out.append(svg, last, at - last);
    auto [pos, added] = ids.emplace(svg.substr(at, end - at), static_cast<int>(ids.size()) + 1);
    out += "surface" + std::to_string(pos->second);
    last = end;
    at = end - 1;
  }
  out.append(svg, last, std::string::npos);
  return out;
}

}  // namespace

render::Image draw_to_image(double width, double height, double scale, const DrawFn& draw) {
  cairo_surface_t* s = draw_image(width, height, scale, draw);
  render::Image img(cairo_image_surface_get_width(s), cairo_image_surface_get_height(s));
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      // ARGB32 is a native-endian uint32; the background is opaque, so premultiplication is moot.
      std::uint32_t px;
      std::memcpy(&px, data + static_cast<size_t>(y) * stride + static_cast<size_t>(x) * 4, 4);
      std::uint8_t* o = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
      o[0] = (px >> 16) & 0xff;
      o[1] = (px >> 8) & 0xff;
      o[2] = px & 0xff;
      o[3] = (px >> 24) & 0xff;
    }
  cairo_surface_destroy(s);
  return img;
}

std::string draw_to_png(double width, double height, double scale, const DrawFn& draw) {
  cairo_surface_t* s = draw_image(width, height, scale, draw);
  std::string bytes;
  const cairo_status_t st = cairo_surface_write_to_png_stream(s, append_to_string, &bytes);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw RuntimeError(std::string("cairo png: ") + cairo_status_to_string(st));
  return bytes;
}

std::string draw_to_svg(double width, double height, const DrawFn& draw) {
  std::string text;
  cairo_surface_t* s = cairo_svg_surface_create_for_stream(append_to_string, &text, width, height);
  // Pixels, not points, so the SVG shows at the same size as the PNG's CSS size.
  cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PX);
  cairo_t* cr = cairo_create(s);
  draw(cr);
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw RuntimeError(std::string("cairo svg: ") + cairo_status_to_string(st));
  return renumber_surfaces(text);
}

}  // namespace polywall::report
