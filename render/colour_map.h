// Viridis (van der Walt & Smith, matplotlib's default since 2.0), computed rather than tabulated: a
// perceptually uniform map whose lightness rises steadily from dark blue-violet to yellow, so equal steps
// of a value look like equal steps of colour, in colour-blind eyes and grey print alike. The renderer
// colours robots by pressure with it; the report's heat maps use it through report/colour_map.h.
#pragma once

#include <array>

#include "render/image.h"

namespace polywall::render {

// The colour of t in [0, 1] (clamped; NaN is 0) as r, g, b in [0, 1]: a degree-6 polynomial fit per channel
// to matplotlib's 256-entry table (Zucconi's fit, within about 0.015 of it everywhere).
std::array<double, 3> viridis_rgb(double t);
// The same, as 8-bit RGBA, opaque.
Rgba viridis_rgba(double t);

}  // namespace polywall::render
