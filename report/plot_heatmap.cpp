#include "report/plot_heatmap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "report/colour_map.h"
#include "report/plot_surface.h"
#include "report/plot_text.h"
#include "report/plot_ticks.h"

namespace polywall::report {
namespace {

constexpr Rgb kAxisInk{0.25, 0.25, 0.25};
const TextStyle kTick{kFontSize, false}, kTitle{kTitleFontSize, true};
constexpr double kBarWidth = 14;  // colour bar
constexpr double kSwatch = 14;    // legend samples
constexpr double kGap = 6;        // between text and what it labels

void set_colour(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

struct LegendEntry {
  enum Kind { collision, diverged, ring, missing } kind;
  std::string text;
};

// Collisions and divergence are always listed, so maps shown side by side have the same legend;
// "no value" only when a cell has none.
std::vector<LegendEntry> legend_entries(const HeatmapSpec& s) {
  std::vector<LegendEntry> out = {{LegendEntry::collision, "collision"}, {LegendEntry::diverged, "diverged"}};
  if (!s.base_label.empty()) out.push_back({LegendEntry::ring, s.base_label});
  for (size_t i = 0; i < s.values.size(); ++i)
    if (std::isnan(s.values[i]) && s.marks[i] != CellMark::diverged) {
      out.push_back({LegendEntry::missing, "no value"});
      break;
    }
  return out;
}

// Legend entries laid out in rows that fit `width`: the x of each entry and its row.
struct LegendLayout {
  std::vector<double> x;
  std::vector<int> row;
  int rows = 0;
};

LegendLayout lay_out_legend(cairo_t* cr, const std::vector<LegendEntry>& entries, double x0, double width) {
  LegendLayout L;
  double x = x0;
  int row = 0;
  for (const LegendEntry& e : entries) {
    const double w = kSwatch + kGap + measure(cr, e.text, kTick).w + 18;
    if (x > x0 && x + w > x0 + width) x = x0, ++row;
    L.x.push_back(x);
    L.row.push_back(row);
    x += w;
  }
  L.rows = entries.empty() ? 0 : row + 1;
  return L;
}

// The colour bar's ticks: nice values within [lo, hi].
Ticks bar_ticks(const HeatmapSpec& s) {
  const double lo = s.lo, hi = s.hi;
  Ticks t = s.log ? log_ticks(lo, hi) : linear_ticks(lo, hi, 5), in;
  const double eps = (hi - lo) * 1e-9;
  for (size_t i = 0; i < t.values.size(); ++i)
    if (t.values[i] >= lo - eps && t.values[i] <= hi + eps) {
      in.values.push_back(t.values[i]);
      in.labels.push_back(t.labels[i]);
    }
  return in;
}

struct Layout {
  double cx = 0, cy = 0, cw = 0, ch = 0;  // the cells' area
  double line_h = 0;
  Ticks bar;
  double bar_x = 0;
  std::vector<LegendEntry> legend;
  LegendLayout legend_at;
  double legend_y = 0;
  int x_stride = 1;  // every how many columns an x label is written
};

Layout lay_out(cairo_t* cr, const HeatmapSpec& s) {
  Layout L;
  L.line_h = measure(cr, "0", kTick).h;
  L.bar = bar_ticks(s);
  double ytick_w = 0, bar_tick_w = 0;
  for (const std::string& t : s.y.labels) ytick_w = std::max(ytick_w, measure(cr, t, kTick).w);
  for (const std::string& t : L.bar.labels) bar_tick_w = std::max(bar_tick_w, measure(cr, t, kTick).w);
  const double title_h = s.title.empty() ? 0 : measure(cr, s.title, kTitle).h;
  const double left = 10 + L.line_h + kGap + ytick_w + kGap;
  const double right = 16 + kBarWidth + 4 + bar_tick_w + kGap + L.line_h + 10;
  L.legend = legend_entries(s);
  L.legend_at = lay_out_legend(cr, L.legend, left, s.width - left - 10);
  const double legend_h = L.legend_at.rows * (L.line_h + 4);
  const double top = 10 + title_h + 10;
  const double bottom = 4 + L.line_h + 6 + L.line_h + 10 + legend_h + 6;
  L.cx = left;
  L.cy = top;
  L.cw = s.width - left - right;
  L.ch = s.height - top - bottom;
  L.bar_x = L.cx + L.cw + 16;
  L.legend_y = L.cy + L.ch + 4 + L.line_h + 6 + L.line_h + 10;
  // Every label where they fit, else every second, third...: none may touch its neighbour.
  double xtick_w = 0;
  for (const std::string& t : s.x.labels) xtick_w = std::max(xtick_w, measure(cr, t, kTick).w);
  const double cell_w = L.cw / std::max<size_t>(s.x.labels.size(), 1);
  while (L.x_stride * cell_w < xtick_w + 8 && L.x_stride < static_cast<int>(s.x.labels.size())) ++L.x_stride;
  return L;
}

// A thin white line over a dark outline: visible on every viridis colour and on the grey.
void stroke_twice(cairo_t* cr, double width) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, width + 1.8);
  cairo_stroke_preserve(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void draw_cross(cairo_t* cr, double x, double y, double w, double h) {
  const double inset = 0.22 * std::min(w, h);
  cairo_move_to(cr, x + inset, y + inset);
  cairo_line_to(cr, x + w - inset, y + h - inset);
  cairo_move_to(cr, x + w - inset, y + inset);
  cairo_line_to(cr, x + inset, y + h - inset);
  stroke_twice(cr, 1.4);
}

void draw_ring(cairo_t* cr, double x, double y, double radius) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, radius, 0, 2 * M_PI);
  stroke_twice(cr, 1.6);
}

double ring_radius(double cell_w, double cell_h) {
  return std::clamp(0.36 * std::min(cell_w, cell_h), 4.0, 16.0);
}

Rgb cell_colour(const HeatmapSpec& s, size_t i) {
  if (s.marks[i] == CellMark::diverged) return kDivergedGrey;
  if (std::isnan(s.values[i])) return {1, 1, 1};
  return viridis(colour_fraction(s, s.values[i]));
}

void draw_cells(cairo_t* cr, const HeatmapSpec& s, const Layout& L) {
  const size_t nx = s.x.labels.size(), ny = s.y.labels.size();
  const double w = L.cw / nx, h = L.ch / ny;
  for (size_t iy = 0; iy < ny; ++iy)
    for (size_t ix = 0; ix < nx; ++ix) {
      const size_t i = iy * nx + ix;
      const double x = L.cx + ix * w, y = L.cy + (ny - 1 - iy) * h;
      set_colour(cr, cell_colour(s, i));
      cairo_rectangle(cr, x, y, w, h);
      cairo_fill(cr);
    }
  // White seams between cells keep neighbours of one colour countable.
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 1);
  for (size_t ix = 1; ix < nx; ++ix)
    cairo_move_to(cr, L.cx + ix * w, L.cy), cairo_line_to(cr, L.cx + ix * w, L.cy + L.ch);
  for (size_t iy = 1; iy < ny; ++iy)
    cairo_move_to(cr, L.cx, L.cy + iy * h), cairo_line_to(cr, L.cx + L.cw, L.cy + iy * h);
  cairo_stroke(cr);
  for (size_t iy = 0; iy < ny; ++iy)
    for (size_t ix = 0; ix < nx; ++ix)
      if (s.marks[iy * nx + ix] == CellMark::collision)
        draw_cross(cr, L.cx + ix * w, L.cy + (ny - 1 - iy) * h, w, h);
  if (s.x.base && s.y.base)
    draw_ring(cr, L.cx + (*s.x.base + 0.5) * w, L.cy + L.ch - (*s.y.base + 0.5) * h, ring_radius(w, h));
  set_colour(cr, kAxisInk);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, L.cx, L.cy, L.cw, L.ch);
  cairo_stroke(cr);
}

void draw_axes(cairo_t* cr, const HeatmapSpec& s, const Layout& L) {
  const size_t nx = s.x.labels.size(), ny = s.y.labels.size();
  const double w = L.cw / nx, h = L.ch / ny;
  set_colour(cr, kAxisInk);
  for (size_t iy = 0; iy < ny; ++iy)
    draw_text(cr, s.y.labels[iy], kTick, L.cx - kGap, L.cy + L.ch - (iy + 0.5) * h, 1.0, 0.5);
  for (size_t ix = 0; ix < nx; ix += L.x_stride)
    draw_text(cr, s.x.labels[ix], kTick, L.cx + (ix + 0.5) * w, L.cy + L.ch + 4, 0.5, 0.0);
  draw_text(cr, s.x.title, kTick, L.cx + L.cw / 2, L.cy + L.ch + 4 + L.line_h + 6, 0.5, 0.0);
  draw_text(cr, s.y.title, kTick, 10, L.cy + L.ch / 2, 0.5, 0.0, -M_PI / 2);
  draw_text(cr, s.title, kTitle, L.cx + L.cw / 2, 10, 0.5, 0.0);
}

void draw_colour_bar(cairo_t* cr, const HeatmapSpec& s, const Layout& L) {
  // Drawn as thin bands (a gradient would be resampled differently by every SVG viewer).
  const int bands = 128;
  for (int k = 0; k < bands; ++k) {
    set_colour(cr, viridis((k + 0.5) / bands));
    const double y0 = L.cy + L.ch * (1 - double(k + 1) / bands), y1 = L.cy + L.ch * (1 - double(k) / bands);
    cairo_rectangle(cr, L.bar_x, y0, kBarWidth, y1 - y0 + 0.3);
    cairo_fill(cr);
  }
  set_colour(cr, kAxisInk);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, L.bar_x, L.cy, kBarWidth, L.ch);
  cairo_stroke(cr);
  double label_w = 0;
  for (size_t i = 0; i < L.bar.values.size(); ++i) {
    const double f = colour_fraction(s, L.bar.values[i]);
    const double y = L.cy + L.ch * (1 - f);
    cairo_move_to(cr, L.bar_x + kBarWidth, y);
    cairo_line_to(cr, L.bar_x + kBarWidth + 3, y);
    cairo_stroke(cr);
    draw_text(cr, L.bar.labels[i], kTick, L.bar_x + kBarWidth + 4, y, 0.0, 0.5);
    label_w = std::max(label_w, measure(cr, L.bar.labels[i], kTick).w);
  }
  // Read top to bottom, its foot towards the tick labels.
  draw_text(cr, s.colour_title, kTick, L.bar_x + kBarWidth + 4 + label_w + kGap, L.cy + L.ch / 2, 0.5, 1.0,
            M_PI / 2);
}

void draw_legend(cairo_t* cr, const Layout& L) {
  for (size_t i = 0; i < L.legend.size(); ++i) {
    const double x = L.legend_at.x[i], y = L.legend_y + L.legend_at.row[i] * (L.line_h + 4);
    const double sy = y + (L.line_h - kSwatch) / 2;
    switch (L.legend[i].kind) {
      case LegendEntry::collision:
        set_colour(cr, viridis(0.5));
        cairo_rectangle(cr, x, sy, kSwatch, kSwatch);
        cairo_fill(cr);
        draw_cross(cr, x - 1, sy - 1, kSwatch + 2, kSwatch + 2);
        break;
      case LegendEntry::diverged:
      case LegendEntry::missing:
        set_colour(cr, L.legend[i].kind == LegendEntry::diverged ? kDivergedGrey : Rgb{1, 1, 1});
        cairo_rectangle(cr, x, sy, kSwatch, kSwatch);
        cairo_fill_preserve(cr);
        set_colour(cr, Rgb{0.6, 0.6, 0.6});
        cairo_set_line_width(cr, 1);
        cairo_stroke(cr);
        break;
      case LegendEntry::ring:
        draw_ring(cr, x + kSwatch / 2, sy + kSwatch / 2, kSwatch / 2 - 1);
        break;
    }
    set_colour(cr, kAxisInk);
    draw_text(cr, L.legend[i].text, kTick, x + kSwatch + kGap, y + L.line_h / 2, 0.0, 0.5);
  }
}

void draw_heatmap(cairo_t* cr, const HeatmapSpec& s) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  if (s.x.labels.empty() || s.y.labels.empty() || s.values.size() != s.x.labels.size() * s.y.labels.size() ||
      s.marks.size() != s.values.size())
    throw std::invalid_argument("heat map: values and marks must have one entry per cell");
  const Layout L = lay_out(cr, s);
  draw_cells(cr, s, L);
  draw_axes(cr, s, L);
  draw_colour_bar(cr, s, L);
  draw_legend(cr, L);
}

}  // namespace

double colour_fraction(const HeatmapSpec& s, double v) {
  if (!(s.hi > s.lo)) return 0.5;
  if (s.log && s.lo > 0)
    return std::clamp(std::log(std::max(v, s.lo) / s.lo) / std::log(s.hi / s.lo), 0.0, 1.0);
  return std::clamp((v - s.lo) / (s.hi - s.lo), 0.0, 1.0);
}

render::Image render_heatmap(const HeatmapSpec& spec, double scale) {
  return draw_to_image(spec.width, spec.height, scale, [&](cairo_t* cr) { draw_heatmap(cr, spec); });
}

std::string heatmap_png(const HeatmapSpec& spec, double scale) {
  return draw_to_png(spec.width, spec.height, scale, [&](cairo_t* cr) { draw_heatmap(cr, spec); });
}

std::string heatmap_svg(const HeatmapSpec& spec) {
  return draw_to_svg(spec.width, spec.height, [&](cairo_t* cr) { draw_heatmap(cr, spec); });
}

HeatmapCells heatmap_cells(const HeatmapSpec& spec) {
  HeatmapCells c;
  draw_to_image(1, 1, 1, [&](cairo_t* cr) {
    const Layout L = lay_out(cr, spec);
    c = {L.cx, L.cy, L.cw, L.ch};
  });
  return c;
}

}  // namespace polywall::report
