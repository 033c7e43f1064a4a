// The one font source for every text polywall draws, overlays and plots alike: a Pango font map that
// sees only the DejaVu fonts of fonts-dejavu-core, so no font installed on a machine can change a figure.
#pragma once

#include <pango/pango.h>

namespace polywall::render {

// A new font map; the caller owns it (g_object_unref). Throws RenderError when the fonts are missing.
PangoFontMap* make_dejavu_font_map();

}  // namespace polywall::render
