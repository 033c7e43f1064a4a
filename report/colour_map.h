// Viridis (van der Walt & Smith, matplotlib's default since 2.0), computed rather than tabulated: a
// perceptually uniform map whose lightness rises steadily from dark blue-violet to yellow, so equal steps
// of a value look like equal steps of colour, in colour-blind eyes and grey print alike.
#pragma once

#include "report/plot_style.h"

namespace polywall::report {

// The colour of t in [0, 1] (clamped): a degree-6 polynomial fit per channel to matplotlib's 256-entry
// table (Zucconi's fit, within about 0.015 of it everywhere).
Rgb viridis(double t);

}  // namespace polywall::report
