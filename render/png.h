// PNG files of RGBA8 images (libpng), written atomically through render/output_file.h.
#pragma once

#include <string>

#include "render/image.h"

namespace polywall::render {

// zlib levels: frames of a sequence favour speed, single figures favour size.
inline constexpr int kPngFast = 1;
inline constexpr int kPngSmall = 6;

// Writes `image` as an 8-bit RGBA PNG. Throws InputError (cannot open it) or RuntimeError (the write failed
// midway) naming the path.
void write_png(const std::string& path, const Image& image, int compression = kPngSmall);

// Reads any PNG (palette, grey, 16-bit, with or without alpha) as RGBA8.
// Throws InputError naming the path when it is missing, truncated or not a PNG.
Image read_png(const std::string& path);

}  // namespace polywall::render
