// PNG files of RGBA8 images (libpng), written atomically through store/output_file.h.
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

// Larger than any image polywall makes (the renderer stops at 8192).
inline constexpr unsigned kMaxPngSide = 16384;

// Reads any PNG (palette, grey, 16-bit, with or without alpha) as RGBA8.
// Throws InputError naming the path when it is missing or not a PNG, or when its header claims a side
// over kMaxPngSide or more than `max_bytes` of RGBA pixels: that is refused before they are allocated.
Image read_png(const std::string& path, size_t max_bytes = size_t{4} * kMaxPngSide * kMaxPngSide);

}  // namespace polywall::render
