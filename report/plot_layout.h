// The geometry of a plot, without any drawing: axis ranges and scales, data-to-pixel mapping, and
// where the legend goes. Kept apart from Cairo so the rules can be tested on plain numbers.
#pragma once

#include <string>
#include <vector>

#include "report/plot_spec.h"
#include "report/plot_ticks.h"

namespace polywall::report {

struct Point {
  double x = 0, y = 0;
};

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;  // top-left corner and size, in CSS px (y grows downwards)
  double right() const { return x + w; }
  double bottom() const { return y + h; }
  bool contains(Point p) const { return p.x >= x && p.x <= right() && p.y >= y && p.y <= bottom(); }
};

// One axis: its ticks and how a value maps to [0, 1] along it.
struct Axis {
  Ticks ticks;
  bool log = false;
  double lo = 0, hi = 1;  // the range shown (data range, loosely rounded on linear axes)
  // Fraction along the axis, 0 at lo and 1 at hi. On a log axis values at or below 0 map to 0, so a
  // (rare) non-positive distance sits on the bottom edge instead of vanishing.
  double fraction(double v) const;
};

// The x axis: nice linear ticks over the union of every series' x.
Axis make_x_axis(const PlotSpec& spec);
// The y axis over every series' finite y and every reference line, linear or log per spec.y_scale.
// `headroom` in [0, 1) is the share of the axis height kept free above the data (room for a legend).
Axis make_y_axis(const PlotSpec& spec, double headroom = 0);

// Maps data to the pixels of `plot`.
struct Frame {
  Rect plot;
  Axis x, y;
  Point to_px(double xv, double yv) const {
    return {plot.x + x.fraction(xv) * plot.w, plot.bottom() - y.fraction(yv) * plot.h};
  }
};

// Everything plotted, as pixel points at most `spacing` px apart along each line (so a legend box
// that misses every point also misses every line between them).
std::vector<Point> plotted_points(const PlotSpec& spec, const Frame& frame, double spacing = 2.0);

enum class LegendSpot {
  top_right,
  top_left,
  bottom_right,
  bottom_left,
  top_centre,
  bottom_centre,  // the usual places, preferred
  inside,         // elsewhere inside the plot area, on a 5 x 5 grid of positions
  outside_right,  // no room inside
};

struct LegendPlacement {
  LegendSpot spot = LegendSpot::top_right;
  Rect legend;  // where the legend box goes
  Rect plot;    // the plot area, narrowed when the legend had to move outside
};

// Puts a `w` x `h` legend box where no point falls within `clearance` px of it: a corner or an edge's
// middle when one is free, else any free spot of a 5 x 5 grid over the plot; among free spots the one
// with the most room wins (up to a point, beyond which the preferred order decides). When no spot is
// free, the plot area narrows and the legend goes to its right.
LegendPlacement place_legend(const Rect& plot, double w, double h, const std::vector<Point>& points,
                             double inset = 8, double clearance = 4);

// Where the label of a reference line at pixel height `y` goes: just above or below the line, at the
// right, left or middle of the plot, wherever it covers the fewest of `points`.
Rect place_line_label(const Rect& plot, double y, double w, double h, const std::vector<Point>& points);

}  // namespace polywall::report
