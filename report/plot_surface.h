// Cairo surfaces for any figure drawn with a cairo_t: in memory, as PNG bytes, or as an SVG document.
// The same drawing always gives the same bytes (see plot_text.h for the fonts' part of that).
#pragma once

#include <cairo.h>

#include <functional>
#include <string>

#include "render/image.h"

namespace polywall::report {

// Draws on a canvas of `width` x `height` CSS px, given in CSS px whatever the surface's resolution.
using DrawFn = std::function<void(cairo_t*)>;

// At `scale` device pixels per CSS px (2 for sharp images in HTML).
render::Image draw_to_image(double width, double height, double scale, const DrawFn& draw);
std::string draw_to_png(double width, double height, double scale, const DrawFn& draw);
std::string draw_to_svg(double width, double height, const DrawFn& draw);

}  // namespace polywall::report
