// The GL half of drawing: a framebuffer object and three programs (instanced discs, anti-aliased wide
// lines, stencil-filled polygons). Coordinates are pixels of the image (0, 0 top-left), already
// transformed on the CPU in double precision, so shaders need no world transform.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "render/gl_api.h"
#include "render/image.h"

namespace polywall::render {

struct PixelRect {
  int left = 0, top = 0, width = 0, height = 0;
};

class GlPainter {
 public:
  explicit GlPainter(const GlApi& gl);
  ~GlPainter();
  GlPainter(const GlPainter&) = delete;
  GlPainter& operator=(const GlPainter&) = delete;

  // Sizes the framebuffer (reallocating only on change) and clears it to `background`.
  void begin(int width, int height, Rgba background);
  // Later draws are clipped to `clip`.
  void clip(const PixelRect& clip);

  // One disc per centre (x, y pairs), one instanced draw call. outline_px 0: no outline.
  void discs(const std::vector<float>& centres, float radius_px, Rgba fill, Rgba outline = {},
             float outline_px = 0);
  // Polylines: vertices as x, y pairs; polyline k is `counts[k]` vertices starting at `firsts[k]`.
  void polylines(const std::vector<float>& vertices, const std::vector<int>& firsts,
                 const std::vector<int>& counts, float width_px, Rgba colour, bool closed = false);
  // A simple polygon (any winding, convex or not), filled.
  void fill_polygon(const std::vector<float>& vertices, Rgba fill);

  // Reads the whole framebuffer as B, G, R, A bytes, top row first (Cairo's ARGB32 on little-endian).
  void read_bgra(std::uint8_t* out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace polywall::render
