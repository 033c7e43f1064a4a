// Where panels, plot areas and text go in an image. Sizes follow the font, and the font follows the
// image, so a 640x360 frame reads like a 1920x1080 one.
#pragma once

#include "render/camera.h"
#include "render/gl_painter.h"

namespace polywall::render {

// The base font height in pixels for an image of this size.
double font_px_for(int width, int height);

// The panel minus room for the title (top), tick labels (left, bottom) and a little air (right).
PixelRect plot_area(const PixelRect& panel, double font_px);

// The camera showing `view` in the plot area of `panel`.
Camera panel_camera(const WorldBox& view, const PixelRect& panel, double font_px);

// `count` panels tiling width x height in a grid (one row, one column, or rows of equal columns), whichever
// shows `view` largest.
std::vector<PixelRect> tile_panels(const WorldBox& view, int count, int width, int height, double font_px);

// A panel height for `width` that fits `view`'s aspect, clamped to [min_height, max_height].
int panel_height_for(const WorldBox& view, int width, double font_px, int min_height, int max_height);

// A round tick spacing (1, 2 or 5 times a power of ten) giving about `target` intervals over `range`:
// render/ticks.h's nice number nearest range / target.
double nice_step(double range, double target);

}  // namespace polywall::render
