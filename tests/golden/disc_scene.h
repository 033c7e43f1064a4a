// A swarm-like test scene drawn with Cairo: anti-aliased discs on a grid beside a polygon, the kind of
// picture the renderer makes, for testing the image comparison on real anti-aliasing.
#pragma once

#include "render/image.h"

namespace polywall::test {

struct DiscScene {
  int width = 320, height = 240;
  int rows = 6, cols = 10;          // robots on a grid
  double spacing = 24;              // grid pitch (px)
  double radius = 5;                // robot disc radius (px)
  double shift_x = 0, shift_y = 0;  // the whole scene's offset (px), for sub-pixel shifts
  int moved_robot = -1;             // index (row-major) of a robot drawn displaced, or -1
  double moved_dx = 0, moved_dy = 0;
};

// Centre (px) of robot `i` as the scene draws it, the move included.
void disc_centre(const DiscScene& s, int i, double& cx, double& cy);

// Draws the scene, opaque, as RGBA8.
render::Image draw_disc_scene(const DiscScene& s);

}  // namespace polywall::test
