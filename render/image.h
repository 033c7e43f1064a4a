// An RGBA8 image in memory: what the renderer produces and what PNG files hold.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace polywall::render {

// One colour, 8 bits per channel, straight (not premultiplied) alpha.
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

// Row-major, top row first, 4 bytes (R, G, B, A) per pixel, no padding between rows.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 0) {}
  // The pixel at column x, row y (0, 0 is the top-left corner); no bounds check.
  Rgba at(int x, int y) const {
    const std::uint8_t* p = &rgba[(static_cast<size_t>(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
};

}  // namespace polywall::render
