// Viridis for the plots: the renderer's map (render/colour_map.h, where its reasons are), as a plot colour.
#pragma once

#include "report/plot_style.h"

namespace polywall::report {

// The colour of t in [0, 1] (clamped): render/colour_map.h's viridis, as a plot colour.
Rgb viridis(double t);

}  // namespace polywall::report
