#include "render/overlay.h"

#include <cairo.h>
#include <pango/pangocairo.h>

#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "render/colour_map.h"
#include "render/fonts.h"
#include "render/layout.h"
#include "render/render.h"
#include "render/style.h"
#include "scenario/text.h"

namespace polywall::render {

namespace {

void set_rgb(cairo_t* cr, Rgba c) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

std::string tick_label(double v, double step) {
  int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::string s = fmt::format("{:.{}f}", v, decimals);
  return s == "-0" ? "0" : s;
}

}  // namespace

struct Overlay::Impl {
  PangoFontMap* font_map = nullptr;
  PangoContext* context = nullptr;
  PangoFontDescription* regular = nullptr;
  PangoFontDescription* bold = nullptr;
  cairo_t* cr = nullptr;  // valid during draw()
  static constexpr size_t kMaxLayouts = 4096;
  std::map<std::tuple<std::string, int, bool>, PangoLayout*> layouts;

  Impl() {
    font_map = make_dejavu_font_map();
    context = pango_font_map_create_context(font_map);
    cairo_font_options_t* options = cairo_font_options_create();
    // Unhinted greyscale glyphs: identical on any machine whatever its hinting defaults.
    cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
    pango_cairo_context_set_font_options(context, options);
    cairo_font_options_destroy(options);
    regular = pango_font_description_from_string("DejaVu Sans");
    bold = pango_font_description_from_string("DejaVu Sans Bold");
  }

  ~Impl() {
    clear_layouts();
    pango_font_description_free(regular);
    pango_font_description_free(bold);
    g_object_unref(context);
    g_object_unref(font_map);
  }

  // Lays out `text`; (ax, ay) in [0, 1] picks the anchor: 0, 0 puts the top-left corner at (x, y).
  // Shaping text is most of the overlay's cost, and frames of a video repeat the same tick labels:
  // layouts are kept per (text, size, weight) for the Overlay's life.
  PangoLayout* layout_for(const std::string& s, double size_px, bool is_bold) {
    auto key = std::make_tuple(s, static_cast<int>(std::lround(size_px * PANGO_SCALE)), is_bold);
    auto it = layouts.find(key);
    if (it != layouts.end()) return it->second;
    if (layouts.size() > kMaxLayouts) clear_layouts();
    PangoLayout* layout = pango_layout_new(context);
    PangoFontDescription* d = is_bold ? bold : regular;
    pango_font_description_set_absolute_size(d, std::get<1>(key));
    pango_layout_set_font_description(layout, d);
    pango_layout_set_text(layout, s.c_str(), -1);
    return layouts[key] = layout;
  }

  void clear_layouts() {
    for (auto& [key, layout] : layouts) g_object_unref(layout);
    layouts.clear();
  }

  void text(const std::string& s, double x, double y, double size_px, bool is_bold, double ax, double ay,
            Rgba colour, bool halo = false) {
    PangoLayout* layout = layout_for(s, size_px, is_bold);
    int w = 0, h = 0;
    pango_layout_get_pixel_size(layout, &w, &h);
    cairo_move_to(cr, std::round(x - ax * w), std::round(y - ay * h));
    if (halo) {
      // A white rim keeps a label legible over a dense swarm.
      pango_cairo_layout_path(cr, layout);
      set_rgb(cr, kBackground);
      cairo_set_line_width(cr, std::max(2.0, size_px / 5));
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      cairo_stroke_preserve(cr);
      set_rgb(cr, colour);
      cairo_fill(cr);
    } else {
      set_rgb(cr, colour);
      pango_cairo_show_layout(cr, layout);
    }
  }

  void line(double x0, double y0, double x1, double y1, double width, Rgba colour) {
    set_rgb(cr, colour);
    cairo_set_line_width(cr, width);
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
  }

  void axes(const Camera& c, double f) {
    const double left = c.left, top = c.top, bottom = c.top + c.height;
    set_rgb(cr, kFrame);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, left - 0.5, top - 0.5, c.width + 1, c.height + 1);
    cairo_stroke(cr);
    WorldBox v = c.visible();
    const double tick = 0.4 * f, small = 0.8 * f;
    // Labels about six font heights apart along x, three along y: they never touch.
    double sx = nice_step(v.width(), c.width / (6.0 * f));
    for (double x = std::ceil(v.x0 / sx) * sx; x <= v.x1 + 1e-9 * sx; x += sx) {
      double px = std::round(c.to_pixel({x, 0}).x()) + 0.5;
      line(px, bottom + 0.5, px, bottom + tick, 1, kFrame);
      text(tick_label(x, sx), px, bottom + tick + 1, small, false, 0.5, 0, kText);
    }
    double sy = nice_step(v.height(), c.height / (3.0 * f));
    for (double y = std::ceil(v.y0 / sy) * sy; y <= v.y1 + 1e-9 * sy; y += sy) {
      double py = std::round(c.to_pixel({0, y}).y()) + 0.5;
      line(left - 0.5, py, left - tick, py, 1, kFrame);
      text(tick_label(y, sy), left - tick - 2, py, small, false, 1, 0.5, kText);
    }
  }

  // Above and right of its robot; on the other side where that would leave the plot area (a robot at
  // its right or top edge, e.g. the front of a swarm at the end of its path), so it is never cut off.
  void point_label(const PointLabel& l, const Camera& c, double f) {
    const double off = l.radius_px * 0.8 + 2, size = 0.9 * f;
    int w = 0, h = 0;
    pango_layout_get_pixel_size(layout_for(l.text, size, true), &w, &h);
    const bool left = l.x + off + w > c.left + c.width, below = l.y - off - h < c.top;
    text(l.text, left ? l.x - off : l.x + off, below ? l.y + off : l.y - off, size, true, left ? 1 : 0,
         below ? 0 : 1, l.colour, true);
  }

  // The scale bar's round length in world units, and its label.
  static double bar_length(const Camera& c) { return nice_step(c.width / c.scale, 8); }
  static std::string bar_label(double length) {
    return fmt::format("{} unit{}", tick_label(length, length), length == 1 ? "" : "s");
  }
  int width_of(const std::string& s, double size_px, bool is_bold) {
    int w = 0, h = 0;
    pango_layout_get_pixel_size(layout_for(s, size_px, is_bold), &w, &h);
    return w;
  }

  // A bar of round length at the top right, above the plot, so it never hides a robot.
  void scale_bar(const Camera& c, double f) {
    double length = bar_length(c);
    double px = length * c.scale;
    double right = c.left + c.width, y = c.top - 0.8 * f;
    line(right - px, y, right, y, 2, kText);
    line(right - px, y - 0.25 * f, right - px, y + 0.25 * f, 1, kText);
    line(right, y - 0.25 * f, right, y + 0.25 * f, 1, kText);
    text(bar_label(length), right - px - 0.5 * f, y, 0.8 * f, false, 1, 0.5, kText);
  }

  // The bar as a stack of thin bands (each its viridis colour), framed, with ticks at 0, 1/2 and 1.
  void colour_bar(const ColourBar& b, double f) {
    const int bands = std::max(1, b.bar.height);
    for (int k = 0; k < bands; ++k) {
      const std::array<double, 3> c = viridis_rgb((k + 0.5) / bands);
      cairo_set_source_rgb(cr, c[0], c[1], c[2]);
      cairo_rectangle(cr, b.bar.left, b.bar.top + b.bar.height - (k + 1), b.bar.width, 1);
      cairo_fill(cr);
    }
    set_rgb(cr, kFrame);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, b.bar.left - 0.5, b.bar.top - 0.5, b.bar.width + 1, b.bar.height + 1);
    cairo_stroke(cr);
    const double right = b.bar.left + b.bar.width;
    for (double t : {0.0, 0.5, 1.0}) {
      const double y = std::round(b.bar.top + (1 - t) * b.bar.height) + 0.5;
      line(right, y, right + 0.4 * f, y, 1, kFrame);
      text(format_number(b.lo + t * (b.hi - b.lo), 3), right + 0.5 * f, y, 0.8 * f, false, 0, 0.5, kText);
    }
    // Below the bar: above it the scale bar's end is too near.
    text(b.label, b.bar.left, b.bar.top + b.bar.height + 0.4 * f, 0.8 * f, false, 0, 0, kText);
  }
};

Overlay::Overlay() : impl_(std::make_unique<Impl>()) {}
Overlay::~Overlay() = default;

void Overlay::draw(std::uint8_t* bgra, int width, int height, const std::vector<PanelText>& panels,
                   double f) {
  cairo_surface_t* surface =
      cairo_image_surface_create_for_data(bgra, CAIRO_FORMAT_ARGB32, width, height, width * 4);
  cairo_t* cr = cairo_create(surface);
  impl_->cr = cr;
  pango_cairo_update_context(cr, impl_->context);
  for (const PanelText& p : panels) {
    impl_->axes(p.camera, f);
    if (p.scale_bar) impl_->scale_bar(p.camera, f);
    impl_->text(p.title, p.camera.left, p.panel.top + 0.35 * f, f * p.title_size, true, 0, 0, kText);
    if (p.colour_bar) impl_->colour_bar(*p.colour_bar, f);
    // Labels stay inside the plot area, like the robots they name.
    cairo_save(cr);
    cairo_rectangle(cr, p.camera.left, p.camera.top, p.camera.width, p.camera.height);
    cairo_clip(cr);
    for (const PointLabel& l : p.labels) impl_->point_label(l, p.camera, f);
    cairo_restore(cr);
  }
  impl_->cr = nullptr;
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_destroy(surface);
}

double Overlay::title_width(const std::string& title, double size_px) {
  return impl_->width_of(title, size_px, true);
}

double Overlay::scale_bar_width(const Camera& c, double f) {
  const double length = Impl::bar_length(c);
  return length * c.scale + 0.5 * f + impl_->width_of(Impl::bar_label(length), 0.8 * f, false);
}

}  // namespace polywall::render
