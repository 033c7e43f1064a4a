// A line plot described as data: what plot_draw.h turns into pixels or SVG. Builders for the report's
// figures (plot_distance.h, plot_compare.h) fill one of these; tests can build their own.
#pragma once

#include <string>
#include <vector>

#include "report/plot_style.h"

namespace polywall::report {

enum class Dash { solid, dashed, dotted };
enum class Marker { none, dot, cross, ring };  // drawn at every finite point of a series

struct Series {
  std::string label;  // legend text
  Rgb colour;
  Dash dash = Dash::solid;
  double width = 1.6;  // line width in CSS px; 0 draws the markers alone
  Marker marker = Marker::none;
  std::vector<double> x;  // same length as y
  std::vector<double> y;  // non-finite values break the line
};

// A horizontal reference line, labelled at its right end inside the plot (e.g. "2r = 0.2").
struct RefLine {
  std::string label;
  double y = 0;
  Rgb colour;
  Dash dash = Dash::dashed;
};

enum class YScale {
  automatic,  // log when all data is positive and spans more than kLogRatio, else linear
  linear,
  log,
};
inline constexpr double kLogRatio = 30;

struct PlotSpec {
  std::string title;    // names the quantity and the subject
  std::string x_label;  // with units
  std::string y_label;  // with units
  std::vector<Series> series;
  std::vector<RefLine> refs;
  YScale y_scale = YScale::automatic;
  bool x_log = false;  // a log x axis, for x that are all positive (a log-spaced sweep axis)
  bool y_from_zero = false;
  std::vector<double> y_include;  // values the y range must cover though nothing is drawn there, so plots
                                  // shown side by side can share one axis  // linear axes: include 0, for
                                  // quantities where 0 is the meaningful floor
  double width = kPlotWidth;
  double height = kPlotHeight;
};

}  // namespace polywall::report
