#include "report/plot_text.h"

#include <pango/pangocairo.h>

#include <memory>

#include "render/fonts.h"
#include "report/plot_style.h"

namespace polywall::report {
namespace {

// The renderer's DejaVu-only font map (render/fonts.h), one per thread: Pango font maps are not to be
// shared across threads, and building one costs a fontconfig pass.
PangoFontMap* font_map() {
  thread_local const std::unique_ptr<PangoFontMap, void (*)(void*)> map(render::make_dejavu_font_map(),
                                                                        g_object_unref);
  return map.get();
}

// A layout with hinting off: glyph positions then do not depend on the surface (image or SVG) or on
// the scale, which keeps PNG and SVG alike and the bytes reproducible.
PangoLayout* make_layout(cairo_t* cr, const std::string& text, const TextStyle& style) {
  PangoContext* ctx = pango_font_map_create_context(font_map());
  pango_cairo_update_context(cr, ctx);
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
  pango_cairo_context_set_font_options(ctx, fo);
  pango_context_set_round_glyph_positions(ctx, FALSE);
  cairo_font_options_destroy(fo);
  PangoLayout* layout = pango_layout_new(ctx);  // holds its own reference to ctx
  g_object_unref(ctx);

  PangoFontDescription* fd = pango_font_description_new();
  pango_font_description_set_family(fd, kFontFamily);
  pango_font_description_set_absolute_size(fd, style.size * PANGO_SCALE);
  pango_font_description_set_weight(fd, style.bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  pango_layout_set_font_description(layout, fd);
  pango_font_description_free(fd);
  pango_layout_set_text(layout, text.c_str(), static_cast<int>(text.size()));
  return layout;
}

}  // namespace

Size measure(cairo_t* cr, const std::string& text, const TextStyle& style) {
  PangoLayout* layout = make_layout(cr, text, style);
  int w = 0, h = 0;
  pango_layout_get_size(layout, &w, &h);
  g_object_unref(layout);
  return {static_cast<double>(w) / PANGO_SCALE, static_cast<double>(h) / PANGO_SCALE};
}

void draw_text(cairo_t* cr, const std::string& text, const TextStyle& style, double x, double y, double ax,
               double ay, double angle) {
  if (text.empty()) return;
  cairo_save(cr);
  cairo_translate(cr, x, y);
  if (angle != 0) cairo_rotate(cr, angle);
  PangoLayout* layout = make_layout(cr, text, style);
  int w = 0, h = 0;
  pango_layout_get_size(layout, &w, &h);
  cairo_move_to(cr, -ax * w / PANGO_SCALE, -ay * h / PANGO_SCALE);
  pango_cairo_show_layout(cr, layout);
  g_object_unref(layout);
  cairo_restore(cr);
}

}  // namespace polywall::report
