// The world-to-pixel transform of one panel: equal aspect, y up in the world, y down in the image.
// It is written into every image's sidecar JSON, so annotations and tests can find world points.
#pragma once

#include <Eigen/Core>

namespace polywall::render {

// An axis-aligned box in world units.
struct WorldBox {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

// Pixel coordinates are continuous: pixel (i, j) covers [i, i+1) x [j, j+1), its centre is (i+0.5, j+0.5),
// and (0, 0) is the image's top-left corner.
//   px = left + (x - x0) * scale
//   py = top  + (y1 - y) * scale
struct Camera {
  double scale = 1;           // pixels per world unit, the same along x and y
  double x0 = 0, y1 = 1;      // world x at the viewport's left edge, world y at its top edge
  int left = 0, top = 0;      // the viewport's offset in the image (px)
  int width = 1, height = 1;  // the viewport's size (px); drawing is clipped to it

  Eigen::Vector2d to_pixel(const Eigen::Vector2d& world) const {
    return {left + (world.x() - x0) * scale, top + (y1 - world.y()) * scale};
  }
  Eigen::Vector2d to_world(const Eigen::Vector2d& pixel) const {
    return {x0 + (pixel.x() - left) / scale, y1 - (pixel.y() - top) / scale};
  }
  // The world box the viewport shows.
  WorldBox visible() const { return {x0, x0 + width / scale, y1 - height / scale, y1}; }
};

// The camera that shows all of `box` in the viewport (left, top, width, height), centred, equal aspect.
Camera fit_camera(const WorldBox& box, int left, int top, int width, int height);

}  // namespace polywall::render
