// The robustness section's figures as data: a heat map per metric of a two-axis study, a line plot per
// metric of a one-axis study. Compared studies share each metric's colour scale or y range.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "report/plot_heatmap.h"
#include "report/plot_spec.h"
#include "report/sweep_summary.h"

namespace polywall::report {

struct SweepMetric {
  const char* column;  // in results.csv
  const char* file;    // in asset names: <sweep>-<study>-heatmap-<file>.png
  const char* title;   // plain text, for titles
  const char* unit;    // the colour bar's or y axis's title: the quantity and its unit
  // Heat maps colour `value - offset` on a log scale when `log` (and every such value is positive): a
  // detour's excess over a straight line spans decades that a linear scale would crush into one colour.
  double offset = 0;
  bool log = false;
  const char* log_unit = "";  // the colour bar's title then
};

// The metrics the section maps, in the order shown.
inline constexpr SweepMetric kSweepMetrics[] = {
    {kColMinWall, "min_wall", "Closest robot to a wall", "min s_i, signed (length units)"},
    {kColWallSteps, "wall_collision_steps", "Robot-wall collisions", "robot-steps with s_i < r"},
    {kColMinPair, "min_pair", "Closest robot pair", "min ||p_i - p_j|| (length units)"},
    {kColDetourMean, "detour_mean", "Mean detour", "path length / straight distance", 1, true,
     "mean detour - 1 (path over straight, less 1), log scale"},
};

// The axes of a study that take more than one value: the ones a figure can show.
std::vector<size_t> varying_axes(const SweepStudy& study);

// The smallest and largest finite value of `metric` over every run of `studies`; (0, 1) when none.
std::pair<double, double> metric_range(const std::vector<const StudySummary*>& studies,
                                       const SweepMetric& metric);

// The heat map of a study whose varying axes are exactly two (the first across, the second up), with
// the colour scale [lo, hi].
HeatmapSpec study_heatmap(const StudySummary& study, const SweepMetric& metric, double lo, double hi);

// The line plot of a study with one varying axis; the y axis covers [lo, hi] too.
PlotSpec study_line_plot(const StudySummary& study, const SweepMetric& metric, double lo, double hi);

// The axis title: the path, and ", log scale" on a log axis.
std::string axis_title(const SweepAxis& axis);

}  // namespace polywall::report
