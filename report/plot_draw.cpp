#include "report/plot_draw.h"

#include <cairo-svg.h>
#include <cairo.h>
#include <pango/pangocairo.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string_view>

#include "render/output_file.h"
#include "report/plot_layout.h"
#include "report/plot_text.h"
#include "sim/error.h"

namespace polywall::report {
namespace {

void set_colour(cairo_t* cr, Rgb c, double alpha = 1) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void set_dash(cairo_t* cr, Dash d) {
  static const double dashed[] = {6, 4};
  static const double dotted[] = {1.5, 3};
  if (d == Dash::dashed)
    cairo_set_dash(cr, dashed, 2, 0);
  else if (d == Dash::dotted)
    cairo_set_dash(cr, dotted, 2, 0);
  else
    cairo_set_dash(cr, nullptr, 0, 0);
}

constexpr Rgb kGrid{0.88, 0.88, 0.88};
constexpr Rgb kAxisInk{0.25, 0.25, 0.25};
constexpr double kSwatch = 26;  // legend line sample length

const TextStyle kTick{kFontSize, false}, kTitle{kTitleFontSize, true}, kAxisTitle{kFontSize, false};
constexpr double kInset = 8;  // legend distance from the plot frame

struct Layout {
  Frame frame;
  LegendPlacement legend;
  std::vector<Rect> ref_labels;  // one per spec.refs
  double line_h = 0;
};

// Axes, margins and the legend's place for a y axis with `headroom` kept free above the data.
Layout lay_out(cairo_t* cr, const PlotSpec& spec, double headroom) {
  Layout out;
  Frame& f = out.frame;
  f.x = make_x_axis(spec);
  f.y = make_y_axis(spec, headroom);

  // Margins follow the text they hold.
  double ytick_w = 0;
  for (const std::string& s : f.y.ticks.labels) ytick_w = std::max(ytick_w, measure(cr, s, kTick).w);
  const double line_h = out.line_h = measure(cr, "0", kTick).h;
  const double title_h = spec.title.empty() ? 0 : measure(cr, spec.title, kTitle).h;
  const double left = 10 + line_h + 8 + ytick_w + 6;
  const double top = 10 + title_h + 10;
  const double bottom = 6 + line_h + 4 + line_h + 10;
  f.plot = {left, top, spec.width - left - 18, spec.height - top - bottom};

  double legend_w = 0;
  for (const Series& s : spec.series) legend_w = std::max(legend_w, measure(cr, s.label, kTick).w);
  legend_w += kSwatch + 6 + 2 * 7;
  const double legend_h = static_cast<double>(spec.series.size()) * (line_h + 3) + 2 * 5;
  // Reference-line labels go where they hide the least data; then they are data too, for the next label
  // and for the legend.
  std::vector<Point> pts = plotted_points(spec, f);
  auto lay_labels = [&](std::vector<Point>& obstacles) {
    out.ref_labels.clear();
    for (const RefLine& r : spec.refs) {
      const Size sz = measure(cr, r.label, kTick);
      const Rect box = place_line_label(f.plot, f.to_px(f.x.lo, r.y).y, sz.w, sz.h, obstacles);
      out.ref_labels.push_back(box);
      for (double px = box.x; px <= box.right() + 1; px += 2)
        for (double py = box.y; py <= box.bottom() + 1; py += 2) obstacles.push_back({px, py});
    }
  };
  std::vector<Point> with_labels = pts;
  lay_labels(with_labels);
  out.legend = place_legend(f.plot, legend_w, legend_h, with_labels, kInset);
  if (out.legend.spot == LegendSpot::outside_right) {
    // The plot narrowed: its lines moved, so the labels are placed again.
    f.plot = out.legend.plot;
    std::vector<Point> moved = plotted_points(spec, f);
    lay_labels(moved);
  }
  return out;
}

void draw_plot(cairo_t* cr, const PlotSpec& spec) {
  const TextStyle &tick = kTick, &title = kTitle, &axis_title = kAxisTitle;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // The legend goes inside where no data is; failing that, the y axis grows a band of free space above
  // the data for it; failing that too (data crowding the top), the legend moves out to the right.
  Layout lay = lay_out(cr, spec, 0);
  if (lay.legend.spot == LegendSpot::outside_right && !spec.series.empty()) {
    const double band = (lay.legend.legend.h + 2 * kInset + 4) / lay.frame.plot.h;
    if (band < 0.45) {
      Layout roomy = lay_out(cr, spec, band);
      if (roomy.legend.spot != LegendSpot::outside_right) lay = roomy;
    }
  }
  const Frame& f = lay.frame;
  const LegendPlacement& lp = lay.legend;
  const double line_h = lay.line_h;

  // Grid and ticks.
  cairo_set_line_width(cr, 1);
  set_colour(cr, kGrid);
  for (double v : f.y.ticks.values) {
    const double y = std::round(f.to_px(f.x.lo, v).y) + 0.5;
    cairo_move_to(cr, f.plot.x, y);
    cairo_line_to(cr, f.plot.right(), y);
  }
  for (double v : f.x.ticks.values) {
    const double x = std::round(f.to_px(v, f.y.lo).x) + 0.5;
    cairo_move_to(cr, x, f.plot.y);
    cairo_line_to(cr, x, f.plot.bottom());
  }
  cairo_stroke(cr);
  set_colour(cr, kAxisInk);
  for (size_t i = 0; i < f.y.ticks.values.size(); ++i) {
    const double y = f.to_px(f.x.lo, f.y.ticks.values[i]).y;
    draw_text(cr, f.y.ticks.labels[i], tick, f.plot.x - 6, y, 1.0, 0.5);
  }
  for (size_t i = 0; i < f.x.ticks.values.size(); ++i) {
    const double x = f.to_px(f.x.ticks.values[i], f.y.lo).x;
    draw_text(cr, f.x.ticks.labels[i], tick, x, f.plot.bottom() + 4, 0.5, 0.0);
  }
  draw_text(cr, spec.x_label, axis_title, f.plot.x + f.plot.w / 2, spec.height - 6, 0.5, 1.0);
  // A log axis says so in its title: its ticks alone are easy to misread as linear.
  const std::string y_label = f.y.log && !spec.y_label.empty() ? spec.y_label + ", log scale" : spec.y_label;
  draw_text(cr, y_label, axis_title, 10, f.plot.y + f.plot.h / 2, 0.5, 0.0, -M_PI / 2);
  draw_text(cr, spec.title, title, f.plot.x + f.plot.w / 2, 10, 0.5, 0.0);

  // Data, clipped to the plot area.
  cairo_save(cr);
  cairo_rectangle(cr, f.plot.x, f.plot.y, f.plot.w, f.plot.h);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const RefLine& r : spec.refs) {
    const double y = f.to_px(f.x.lo, r.y).y;
    set_colour(cr, r.colour);
    set_dash(cr, r.dash);
    cairo_set_line_width(cr, 1.2);
    cairo_move_to(cr, f.plot.x, y);
    cairo_line_to(cr, f.plot.right(), y);
    cairo_stroke(cr);
  }
  for (const Series& s : spec.series) {
    set_colour(cr, s.colour);
    set_dash(cr, s.dash);
    cairo_set_line_width(cr, s.width);
    bool pen_down = false;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        pen_down = false;
        continue;
      }
      const Point p = f.to_px(s.x[i], s.y[i]);
      if (pen_down)
        cairo_line_to(cr, p.x, p.y);
      else
        cairo_move_to(cr, p.x, p.y);
      pen_down = true;
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  set_dash(cr, Dash::solid);
  // Labels over the lines: where one must cover data, the text at least stays readable.
  for (size_t i = 0; i < spec.refs.size(); ++i) {
    set_colour(cr, spec.refs[i].colour);
    draw_text(cr, spec.refs[i].label, tick, lay.ref_labels[i].x, lay.ref_labels[i].y, 0, 0);
  }

  // Frame over the data's ends.
  set_colour(cr, kAxisInk);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, std::round(f.plot.x) + 0.5, std::round(f.plot.y) + 0.5, std::round(f.plot.w),
                  std::round(f.plot.h));
  cairo_stroke(cr);

  // Legend.
  if (!spec.series.empty()) {
    const Rect& L = lp.legend;
    cairo_rectangle(cr, L.x, L.y, L.w, L.h);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    set_colour(cr, Rgb{0.7, 0.7, 0.7});
    cairo_stroke(cr);
    double y = L.y + 5 + (line_h + 3) / 2;
    for (const Series& s : spec.series) {
      set_colour(cr, s.colour);
      set_dash(cr, s.dash);
      cairo_set_line_width(cr, std::max(s.width, 2.0));
      cairo_move_to(cr, L.x + 7, y);
      cairo_line_to(cr, L.x + 7 + kSwatch, y);
      cairo_stroke(cr);
      set_dash(cr, Dash::solid);
      set_colour(cr, kAxisInk);
      draw_text(cr, s.label, tick, L.x + 7 + kSwatch + 6, y, 0.0, 0.5);
      y += line_h + 3;
    }
  }
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// An image surface holding the drawn plot; the caller destroys it.
cairo_surface_t* draw_image(const PlotSpec& spec, double scale) {
  const int w = static_cast<int>(std::lround(spec.width * scale));
  const int h = static_cast<int>(std::lround(spec.height * scale));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  draw_plot(cr, spec);
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    throw RuntimeError(std::string("cairo: ") + cairo_status_to_string(st));
  }
  return surface;
}

// Cairo names SVG groups "surfaceN" from a process-wide counter; numbering them by first appearance
// makes the document depend on the spec alone.
std::string renumber_surfaces(const std::string& svg) {
  static constexpr std::string_view kWord = "surface";
  std::map<std::string, int> ids;
  std::string out;
  size_t last = 0;
  for (size_t at = svg.find(kWord); at != std::string::npos; at = svg.find(kWord, at + 1)) {
    size_t end = at + kWord.size();
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    if (end == at + kWord.size()) continue;  // "surface" without a number is text, not an id
    out.append(svg, last, at - last);
    auto [pos, added] = ids.emplace(svg.substr(at, end - at), static_cast<int>(ids.size()) + 1);
    out += "surface" + std::to_string(pos->second);
    last = end;
    at = end - 1;
  }
  out.append(svg, last, std::string::npos);
  return out;
}

}  // namespace

render::Image render_plot(const PlotSpec& spec, double scale) {
  cairo_surface_t* s = draw_image(spec, scale);
  render::Image img(cairo_image_surface_get_width(s), cairo_image_surface_get_height(s));
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      // ARGB32 is a native-endian uint32; the background is opaque, so premultiplication is moot.
      std::uint32_t px;
      std::memcpy(&px, data + static_cast<size_t>(y) * stride + static_cast<size_t>(x) * 4, 4);
      std::uint8_t* o = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
      o[0] = (px >> 16) & 0xff;
      o[1] = (px >> 8) & 0xff;
      o[2] = px & 0xff;
      o[3] = (px >> 24) & 0xff;
    }
  cairo_surface_destroy(s);
  return img;
}

std::string plot_png(const PlotSpec& spec, double scale) {
  cairo_surface_t* s = draw_image(spec, scale);
  std::string bytes;
  const cairo_status_t st = cairo_surface_write_to_png_stream(s, append_to_string, &bytes);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw RuntimeError(std::string("cairo png: ") + cairo_status_to_string(st));
  return bytes;
}

std::string plot_svg(const PlotSpec& spec) {
  std::string text;
  cairo_surface_t* s = cairo_svg_surface_create_for_stream(append_to_string, &text, spec.width, spec.height);
  // Pixels, not points, so the SVG shows at the same size as the PNG's CSS size.
  cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PX);
  cairo_t* cr = cairo_create(s);
  draw_plot(cr, spec);
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw RuntimeError(std::string("cairo svg: ") + cairo_status_to_string(st));
  return renumber_surfaces(text);
}

}  // namespace polywall::report
