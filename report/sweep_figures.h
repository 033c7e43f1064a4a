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
  const char* column;  // in results.csv, a key of sim/metrics_table.h (which gives its text and unit)
  const char* file;    // in asset names: <sweep>-<study>-heatmap-<file>.png
  // Heat maps colour `value - offset` on a log scale when `log` (and every such value is positive): a
  // detour's excess over a straight line spans decades that a linear scale would crush into one colour.
  double offset = 0;
  bool log = false;
};

// The metrics the section maps, in the order shown.
inline constexpr SweepMetric kSweepMetrics[] = {
    {kColMinWall, "min_wall"},
    {kColWallSteps, "wall_collision_steps"},
    {kColMinPair, "min_pair"},
    {kColDetourMean, "detour_mean", 1, true},
};

// The metric's plain text ("min robot-wall distance"), and with its unit, for an axis or colour bar.
std::string metric_text(const SweepMetric& metric);
std::string metric_axis_title(const SweepMetric& metric);

// The axes of a study that take more than one value: the ones a figure can show.
std::vector<size_t> varying_axes(const SweepStudy& study);

// The smallest and largest finite value of `metric` over every run of `studies`; (0, 1) when none.
std::pair<double, double> metric_range(const std::vector<const StudySummary*>& studies,
                                       const SweepMetric& metric);

// The heat map of a study whose varying axes are exactly two (the first across, the second up), with
// the colour scale [lo, hi].
HeatmapSpec study_heatmap(const StudySummary& study, const SweepMetric& metric, double lo, double hi);

// The line plot of a study with one varying axis; the y axis covers [lo, hi] too, and `refs` (drawn as
// dashed horizontal lines: single-run studies to compare with, see reference_lines).
PlotSpec study_line_plot(const StudySummary& study, const SweepMetric& metric, double lo, double hi,
                         const std::vector<RefLine>& refs = {});

// The single-run studies of `all` on the same base scenario as `study` (not itself), as reference lines of
// `metric` labelled with the study's name: the MPS central solve beside the distributed solve's rounds, say.
std::vector<RefLine> reference_lines(const StudySummary& study, const std::vector<StudySummary>& all,
                                     const SweepMetric& metric);

// The axis title: the path, and ", log scale" on a log axis.
std::string axis_title(const SweepAxis& axis);

}  // namespace polywall::report
