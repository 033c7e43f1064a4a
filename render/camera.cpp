#include "render/camera.h"

#include <algorithm>

namespace polywall::render {

Camera fit_camera(const WorldBox& box, int left, int top, int width, int height) {
  Camera c;
  c.left = left;
  c.top = top;
  c.width = std::max(width, 1);
  c.height = std::max(height, 1);
  // Equal aspect: the tighter of the two directions sets the scale, the other gets centred slack.
  double w = std::max(box.width(), 1e-9), h = std::max(box.height(), 1e-9);
  c.scale = std::min(c.width / w, c.height / h);
  double cx = 0.5 * (box.x0 + box.x1), cy = 0.5 * (box.y0 + box.y1);
  c.x0 = cx - 0.5 * c.width / c.scale;
  c.y1 = cy + 0.5 * c.height / c.scale;
  return c;
}

}  // namespace polywall::render
