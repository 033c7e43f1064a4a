// Axis ticks that a reader can use: round numbers at round steps (Heckbert, "Nice numbers for graph
// labels", Graphics Gems, 1990), and 1-2-5 ticks per decade for log axes.
#pragma once

#include <string>
#include <vector>

#include "render/ticks.h"

namespace polywall::report {

struct Ticks {
  double lo = 0, hi = 1;            // the axis range, widened to whole ticks ("loose" labelling)
  double step = 0;                  // spacing of linear ticks; 0 for a log axis
  std::vector<double> values;       // tick positions, ascending, lo and hi included
  std::vector<std::string> labels;  // one per value, with just enough decimals to tell them apart
};

// Steps are Heckbert's nice numbers, render/ticks.h: the renderer's axes use the same rounding.
using render::nice_number;

// About `target` ticks covering [lo, hi]. A range of zero width is widened around its value first, so a
// constant series still gets an axis.
Ticks linear_ticks(double lo, double hi, int target = 5);

// Ticks for a log axis over [lo, hi] (0 < lo < hi), which keeps its range unless fewer than two ticks fit.
// Short ranges label 1, 2 and 5 in each decade; long ones label decades only, so labels never crowd.
Ticks log_ticks(double lo, double hi);

// "0.2", "15", "1e+03"-free formatting: `decimals` digits after the point, "-0" shown as "0".
std::string format_tick(double v, int decimals);

}  // namespace polywall::report
