#include "report/sweep_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "report/axis_names.h"
#include "report/html_text.h"
#include "sim/metrics_table.h"

namespace polywall::report {
namespace {

// Within this relative distance the base value is taken to sit on a grid value (the grid's values went
// through decimal text, the base's too).
constexpr double kSameValue = 1e-9;

bool same(double a, double b) { return std::abs(a - b) <= kSameValue * std::max(std::abs(a), std::abs(b)); }

// The base value's place along the axis in cells (fractional between two), interpolated in log space on a
// log axis; none outside the grid, and none between the values of an unsorted list.
std::optional<double> base_position(const SweepAxis& a) {
  if (!a.base_value) return std::nullopt;
  const double b = *a.base_value;
  for (size_t i = 0; i < a.values.size(); ++i)
    if (same(a.values[i], b)) return static_cast<double>(i);
  const bool log = a.scale == AxisScale::log && b > 0;
  for (size_t i = 0; i + 1 < a.values.size(); ++i) {
    double lo = a.values[i], hi = a.values[i + 1], v = b;
    if (!(lo < v && v < hi)) continue;
    if (log) lo = std::log(lo), hi = std::log(hi), v = std::log(v);
    return static_cast<double>(i) + (v - lo) / (hi - lo);
  }
  return std::nullopt;
}

std::vector<std::string> value_labels(const SweepAxis& a) {
  std::vector<std::string> out;
  for (size_t i = 0; i < a.values.size(); ++i) out.push_back(axis_value_text(a, i, 3));
  return out;
}

std::string base_label(const SweepStudy& s, const std::vector<size_t>& axes) {
  std::string values;
  bool inside = true;
  for (size_t k : axes) {
    const SweepAxis& a = s.axes[k];
    if (!a.base_value) return "";
    values += fmt::format("{}{} = {}", values.empty() ? "" : ", ", axis_symbol(a.path),
                          format_number(*a.base_value, 4));
    inside = inside && base_position(a).has_value();
  }
  return inside ? "base scenario (" + values + ")" : "base scenario (" + values + ") outside the grid";
}

}  // namespace

std::string metric_text(const SweepMetric& metric) {
  const MetricDef* def = find_metric(metric.column);
  return def ? std::string(def->text) : metric.column;
}

std::string metric_axis_title(const SweepMetric& metric) {
  const MetricDef* def = find_metric(metric.column);
  const std::string unit = def ? std::string(def->unit) : "";
  return metric_text(metric) + (unit.empty() ? "" : unit == "length" ? " (length units)" : " (" + unit + ")");
}

std::vector<size_t> varying_axes(const SweepStudy& study) {
  std::vector<size_t> out;
  for (size_t k = 0; k < study.axes.size(); ++k)
    if (study.axes[k].values.size() > 1) out.push_back(k);
  return out;
}

std::pair<double, double> metric_range(const std::vector<const StudySummary*>& studies,
                                       const SweepMetric& metric) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const StudySummary* s : studies)
    for (const SweepRow* r : s->rows)
      if (const double v = r->get(metric.column); !r->diverged && std::isfinite(v))
        lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) return {0, 1};
  return {lo, hi};
}

// The symbol and unit on the axis; the path is in the caption (sweep_section.cpp).
std::string axis_title(const SweepAxis& axis) {
  const std::string label = axis_label(axis.path);
  return axis.scale == AxisScale::log ? label + ", log scale" : label;
}

HeatmapSpec study_heatmap(const StudySummary& study, const SweepMetric& metric, double lo, double hi) {
  const SweepStudy& s = *study.study;
  const std::vector<size_t> axes = varying_axes(s);
  const SweepAxis &ax = s.axes.at(axes.at(0)), &ay = s.axes.at(axes.at(1));
  HeatmapSpec h;
  h.title = fmt::format("{}: {} ({})", metric_text(metric), s.name, s.label());
  h.x = {axis_title(ax), value_labels(ax), base_position(ax)};
  h.y = {axis_title(ay), value_labels(ay), base_position(ay)};
  const size_t nx = ax.values.size();
  h.values.assign(nx * ay.values.size(), std::numeric_limits<double>::quiet_NaN());
  h.marks.assign(h.values.size(), CellMark::none);
  for (const SweepRow* r : study.rows) {
    const size_t i = r->cell[axes[1]] * nx + r->cell[axes[0]];
    h.values[i] = r->diverged ? std::numeric_limits<double>::quiet_NaN() : r->get(metric.column);
    h.marks[i] = r->diverged ? CellMark::diverged : collided(*r) ? CellMark::collision : CellMark::none;
  }
  h.colour_title = metric_axis_title(metric);
  if (metric.log && lo - metric.offset > 0) {
    for (double& v : h.values) v -= metric.offset;
    lo -= metric.offset, hi -= metric.offset;
    h.log = hi > lo;
    h.colour_title = fmt::format("{} - {}, log scale", metric_text(metric), metric.offset);
  }
  // A scale of one value still needs two ends.
  if (!(hi > lo)) lo -= 0.5 * std::max(std::abs(lo), 1.0), hi = lo + std::max(std::abs(lo), 1.0);
  h.lo = lo;
  h.hi = hi;
  h.base_label = base_label(s, axes);
  return h;
}

std::vector<RefLine> reference_lines(const StudySummary& study, const std::vector<StudySummary>& all,
                                     const SweepMetric& metric) {
  std::vector<RefLine> out;
  for (const StudySummary& o : all) {
    if (o.study == study.study || o.study->base != study.study->base || o.rows.size() != 1) continue;
    const SweepRow& r = *o.rows.front();
    const double y = r.diverged ? std::numeric_limits<double>::quiet_NaN() : r.get(metric.column);
    if (!std::isfinite(y)) continue;
    // The study's name says what it is (the headline table gives its values): a short label keeps clear
    // of the line.
    out.push_back({fmt::format("{} = {}", o.study->name, format_number(y, 3)), y, okabe_ito::bluish_green,
                   Dash::dashed});
  }
  return out;
}

PlotSpec study_line_plot(const StudySummary& study, const SweepMetric& metric, double lo, double hi,
                         const std::vector<RefLine>& refs) {
  const SweepStudy& s = *study.study;
  const size_t k = varying_axes(s).at(0);
  const SweepAxis& a = s.axes[k];
  PlotSpec p;
  p.title = fmt::format("{}: {} ({})", metric_text(metric), s.name, s.label());
  p.x_label = axis_title(a);
  p.y_label = metric_axis_title(metric);
  p.x_log = a.scale == AxisScale::log;
  p.y_scale = YScale::linear;
  p.y_include = {lo, hi};
  p.refs = refs;
  for (const RefLine& r : refs) p.y_include.push_back(r.y);
  Series line, crossed;
  line.label = s.label();
  line.colour = method_colour(s.method);
  line.marker = Marker::dot;
  crossed.label = "collision";
  crossed.colour = okabe_ito::vermillion;
  crossed.width = 0;
  crossed.marker = Marker::cross;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Along the axis, whatever order a list gave its values in.
  std::vector<const SweepRow*> rows = study.rows;
  std::stable_sort(rows.begin(), rows.end(), [&](const SweepRow* p, const SweepRow* q) {
    return a.values[p->cell[k]] < a.values[q->cell[k]];
  });
  for (const SweepRow* r : rows) {
    // A diverged run leaves a gap, whatever its metrics held when it stopped.
    const double x = a.values[r->cell[k]], y = r->diverged ? nan : r->get(metric.column);
    line.x.push_back(x);
    line.y.push_back(y);
    crossed.x.push_back(x);
    crossed.y.push_back(collided(*r) ? y : nan);
  }
  // The base scenario's run, ringed, when the base value is one of the axis's.
  Series base;
  base.label = base_label(s, {k});
  base.colour = okabe_ito::black;
  base.width = 0;
  base.marker = Marker::ring;
  const std::optional<double> at = base_position(a);
  for (size_t i = 0; at && i < line.x.size(); ++i)
    if (line.x[i] == a.values[static_cast<size_t>(*at)] && *at == std::floor(*at)) {
      base.x.push_back(line.x[i]);
      base.y.push_back(line.y[i]);
    }
  p.series.push_back(std::move(line));
  if (!base.x.empty()) p.series.push_back(std::move(base));
  if (std::any_of(crossed.y.begin(), crossed.y.end(), [](double v) { return std::isfinite(v); }))
    p.series.push_back(std::move(crossed));
  return p;
}

}  // namespace polywall::report
