#include "render/fonts.h"

#include <fontconfig/fontconfig.h>
#include <pango/pangocairo.h>
#include <pango/pangofc-fontmap.h>

#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "render/data_dir.h"
#include "render/render.h"

namespace polywall::render {

namespace {
constexpr const char* kFontDir = "/usr/share/fonts/truetype/dejavu";  // fonts-dejavu-core, as fonts.conf says
}  // namespace

PangoFontMap* make_dejavu_font_map() {
  if (!std::filesystem::exists(std::string(kFontDir) + "/DejaVuSans.ttf"))
    throw RenderError(
        fmt::format("the DejaVu fonts are missing from {} (install fonts-dejavu-core)", kFontDir));
  // A private fontconfig that knows only DejaVu (render/fonts.conf, installed beside the scenarios).
  const std::string file = (data_dir() / "fonts.conf").string();
  FcConfig* config = FcConfigCreate();
  if (!FcConfigParseAndLoad(config, reinterpret_cast<const FcChar8*>(file.c_str()), FcTrue) ||
      !FcConfigBuildFonts(config)) {
    FcConfigDestroy(config);
    throw RenderError(
        fmt::format("fontconfig cannot load the DejaVu fonts of {} through {}", kFontDir, file));
  }
  PangoFontMap* map = pango_cairo_font_map_new_for_font_type(CAIRO_FONT_TYPE_FT);
  pango_fc_font_map_set_config(PANGO_FC_FONT_MAP(map), config);
  FcConfigDestroy(config);
  return map;
}

}  // namespace polywall::render
