// Text on plots through Pango, measured and placed by an anchor, the same on every surface.
#pragma once

#include <cairo.h>

#include <string>

namespace polywall::report {

struct TextStyle {
  double size = 12;  // CSS px
  bool bold = false;
};

struct Size {
  double w = 0, h = 0;
};

// The ink-independent (logical) size of `text` in `style`.
Size measure(cairo_t* cr, const std::string& text, const TextStyle& style);

// Draws `text` so that the point (ax, ay) of its box, in fractions of its width and height, lands on
// (x, y); `angle` in radians rotates it about that point. Uses the current source colour.
void draw_text(cairo_t* cr, const std::string& text, const TextStyle& style, double x, double y, double ax,
               double ay, double angle = 0);

}  // namespace polywall::report
