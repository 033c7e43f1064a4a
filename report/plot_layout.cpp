#include "report/plot_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polywall::report {

double Axis::fraction(double v) const {
  if (log) {
    if (!(v > 0)) return 0;
    return std::clamp((std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)), 0.0, 1.0);
  }
  return (v - lo) / (hi - lo);
}

Axis make_x_axis(const PlotSpec& spec) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : spec.series)
    for (double v : s.x)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  Axis a;
  a.log = spec.x_log && lo > 0 && hi > lo;
  // On a log axis a little air at both ends, so the end points do not sit on the frame.
  a.ticks = a.log ? log_ticks(lo / 1.08, hi * 1.08) : linear_ticks(lo, hi, 7);
  a.lo = a.ticks.lo;
  a.hi = a.ticks.hi;
  return a;
}

Axis make_y_axis(const PlotSpec& spec, double headroom) {
  const double inf = std::numeric_limits<double>::infinity();
  double lo = inf, hi = -inf, pos_lo = inf;
  auto take = [&](double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    if (v > 0) pos_lo = std::min(pos_lo, v);
  };
  for (const Series& s : spec.series)
    for (double v : s.y) take(v);
  for (const RefLine& r : spec.refs) take(r.y);
  for (double v : spec.y_include) take(v);
  if (!std::isfinite(lo)) lo = 0, hi = 1, pos_lo = 1;

  bool log = spec.y_scale == YScale::log;
  // Automatic scale: log for wide positive ranges; linear as soon as a value is <= 0 (a robot inside an
  // obstacle has a negative signed distance), which a log axis could only pin to its bottom edge.
  if (spec.y_scale == YScale::automatic) log = lo > 0 && hi / pos_lo > kLogRatio;
  Axis a;
  a.log = log && std::isfinite(pos_lo) && hi > pos_lo;
  if (a.log) {
    // A little air above and below, a fifth of a decade at most, so lines do not run along the frame.
    const double lo_px = pos_lo / 1.25, hi_px = hi * 1.25;
    a.ticks = log_ticks(lo_px, hi_px * std::pow(hi_px / lo_px, headroom / (1 - headroom)));
  } else {
    if (spec.y_from_zero) lo = std::min(lo, 0.0);
    const double pad = (hi - lo) * 0.04;
    const double l = lo == 0 ? lo : lo - pad, h = hi + pad;
    a.ticks = linear_ticks(l, h + (h - l) * headroom / (1 - headroom), 6);
  }
  a.lo = a.ticks.lo;
  a.hi = a.ticks.hi;
  return a;
}

std::vector<Point> plotted_points(const PlotSpec& spec, const Frame& frame, double spacing) {
  std::vector<Point> pts;
  auto line = [&](Point a, Point b) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    for (int k = 1; k <= n; ++k) pts.push_back({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n});
  };
  for (const Series& s : spec.series) {
    bool have_prev = false;
    Point prev;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i]) || !std::isfinite(s.x[i])) {
        have_prev = false;
        continue;
      }
      Point p = frame.to_px(s.x[i], s.y[i]);
      if (have_prev)
        line(prev, p);
      else
        pts.push_back(p);
      prev = p;
      have_prev = true;
    }
  }
  for (const RefLine& r : spec.refs) {
    const double y = frame.to_px(frame.x.lo, r.y).y;
    pts.push_back({frame.plot.x, y});
    line({frame.plot.x, y}, {frame.plot.right(), y});
  }
  return pts;
}

namespace {

// Distance from p to the rectangle (0 inside).
double distance_to(const Rect& r, Point p) {
  const double dx = std::max({r.x - p.x, 0.0, p.x - r.right()});
  const double dy = std::max({r.y - p.y, 0.0, p.y - r.bottom()});
  return std::hypot(dx, dy);
}

}  // namespace

LegendPlacement place_legend(const Rect& plot, double w, double h, const std::vector<Point>& points,
                             double inset, double clearance) {
  const double l = plot.x + inset, r = plot.right() - inset - w;
  const double t = plot.y + inset, b = plot.bottom() - inset - h;
  // The usual places first; a later spot wins only with clearly more room around it.
  std::vector<std::pair<LegendSpot, Point>> spots = {
      {LegendSpot::top_right, {r, t}},
      {LegendSpot::top_left, {l, t}},
      {LegendSpot::bottom_right, {r, b}},
      {LegendSpot::bottom_left, {l, b}},
      {LegendSpot::top_centre, {(l + r) / 2, t}},
      {LegendSpot::bottom_centre, {(l + r) / 2, b}},
  };
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i)
      spots.push_back({LegendSpot::inside, {l + (r - l) * i / 4, t + (b - t) * j / 4}});
  constexpr double kEnoughRoom = 24;  // px of empty space beyond which more room does not matter
  LegendPlacement best;
  double best_room = -1;
  if (w + 2 * inset <= plot.w && h + 2 * inset <= plot.h) {
    for (const auto& [spot, corner] : spots) {
      const Rect box{corner.x, corner.y, w, h};
      double room = std::numeric_limits<double>::infinity();
      for (const Point& p : points) {
        room = std::min(room, distance_to(box, p));
        if (room <= clearance) break;
      }
      if (room <= clearance) continue;
      room = std::min(room, kEnoughRoom);
      if (room > best_room) best_room = room, best = {spot, box, plot};
    }
  }
  if (best_room >= 0) return best;
  // No empty spot: the legend leaves the plot area, which gives up its width.
  constexpr double kGap = 12;
  Rect narrowed = plot;
  narrowed.w = std::max(plot.w - w - kGap, plot.w * 0.4);
  return {LegendSpot::outside_right, Rect{narrowed.right() + kGap, plot.y, w, h}, narrowed};
}

Rect place_line_label(const Rect& plot, double y, double w, double h, const std::vector<Point>& points) {
  constexpr double kPad = 4;
  const double xs[] = {plot.right() - kPad - w, plot.x + kPad, plot.x + (plot.w - w) / 2};
  const double ys[] = {y - 2 - h, y + 2};
  Rect best;
  long best_hits = -1;
  for (double ly : ys)
    for (double lx : xs) {
      const Rect r{lx, ly, w, h};
      if (r.y < plot.y || r.bottom() > plot.bottom()) continue;  // a label must stay inside the frame
      const Rect grown{r.x - 1, r.y - 1, r.w + 2, r.h + 2};      // 1 px: not yet touching its own line
      long hits = 0;
      for (const Point& p : points) hits += grown.contains(p);
      if (best_hits < 0 || hits < best_hits) best_hits = hits, best = r;
      if (hits == 0) return best;
    }
  if (best_hits < 0) best = {xs[0], ys[0], w, h};
  return best;
}

}  // namespace polywall::report
