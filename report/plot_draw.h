// Turning a PlotSpec into pixels or vectors with Cairo + Pango. The same spec always gives the same
// bytes: fonts are unhinted and sized in absolute pixels, so PNG and SVG lay out identically.
#pragma once

#include <string>

#include "render/image.h"
#include "report/plot_spec.h"

namespace polywall::report {

// Draws at `scale` device pixels per CSS pixel (2 for sharp images in HTML), in memory (for tests and
// the golden-image diff).
render::Image render_plot(const PlotSpec& spec, double scale = 2);
// The PNG file's bytes, and the SVG document's text.
std::string plot_png(const PlotSpec& spec, double scale = 2);
std::string plot_svg(const PlotSpec& spec);

}  // namespace polywall::report
