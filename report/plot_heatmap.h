// A heat map of one metric over a study's two axes, described as data and drawn with Cairo + Pango like
// the line plots: a cell per run, coloured by viridis on a given scale (shared by the maps compared),
// collisions crossed, diverged runs grey, the base scenario's values ringed, a colour bar with the unit
// and a legend below the map, never over it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/image.h"
#include "report/plot_style.h"

namespace polywall::report {

struct HeatmapAxis {
  std::string title;                // the parameter, with ", log scale" on a log axis
  std::vector<std::string> labels;  // one per cell along the axis, in axis order
  // Where the base scenario's value lies, in cells from the first cell's centre (2.5 is halfway between
  // the third and fourth); none when it lies outside the axis or there is none.
  std::optional<double> base;
};

enum class CellMark { none, collision, diverged };

struct HeatmapSpec {
  std::string title;
  HeatmapAxis x;                // columns, left to right
  HeatmapAxis y;                // rows, bottom to top
  std::vector<double> values;   // x.labels.size() * y.labels.size(), at iy * nx + ix; NaN: no value
  std::vector<CellMark> marks;  // the same shape
  double lo = 0, hi = 1;        // the colour scale's ends
  bool log = false;             // a log colour scale (lo > 0), for values spread over decades
  std::string colour_title;     // the quantity, with its unit
  std::string base_label;       // the ring's legend text, e.g. "base scenario: k_w = 0.4, H = 1"
  double width = kPlotWidth;
  double height = 420;
};

// The grey of a diverged run: no viridis colour is this close to neutral.
inline constexpr Rgb kDivergedGrey{0.62, 0.62, 0.62};

// Where `v` falls on the spec's colour scale, 0 at lo and 1 at hi (clamped).
double colour_fraction(const HeatmapSpec& spec, double v);

render::Image render_heatmap(const HeatmapSpec& spec, double scale = 2);
std::string heatmap_png(const HeatmapSpec& spec, double scale = 2);
std::string heatmap_svg(const HeatmapSpec& spec);

// The part of the figure that holds the cells, in CSS px (for tests that read cell colours).
struct HeatmapCells {
  double x = 0, y = 0, w = 0, h = 0;  // top-left corner and size
};
HeatmapCells heatmap_cells(const HeatmapSpec& spec);

}  // namespace polywall::report
