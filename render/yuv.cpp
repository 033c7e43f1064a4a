#include "render/yuv.h"

namespace polywall::render {

// BT.709 in 8-bit limited range: Y in [16, 235], Cb and Cr in [16, 240]. Coefficients are the matrix
// times 219 (Y) or 224 (chroma), in 1/256; each chroma row sums to 0 so grey has no colour.
void rgba_to_yuv420(const Image& image, std::vector<std::uint8_t>& out) {
  const int w = image.width, h = image.height;
  const size_t luma = static_cast<size_t>(w) * h, chroma = luma / 4;
  out.resize(luma + 2 * chroma);
  std::uint8_t* y_plane = out.data();
  std::uint8_t* cb_plane = y_plane + luma;
  std::uint8_t* cr_plane = cb_plane + chroma;
  const std::uint8_t* px = image.rgba.data();
  for (int row = 0; row < h; ++row) {
    const std::uint8_t* p = px + static_cast<size_t>(row) * w * 4;
    std::uint8_t* y = y_plane + static_cast<size_t>(row) * w;
    for (int x = 0; x < w; ++x, p += 4)
      y[x] = static_cast<std::uint8_t>(16 + ((47 * p[0] + 157 * p[1] + 16 * p[2] + 128) >> 8));
  }
  for (int row = 0; row < h / 2; ++row) {
    const std::uint8_t* a = px + static_cast<size_t>(2 * row) * w * 4;
    const std::uint8_t* b = a + static_cast<size_t>(w) * 4;
    std::uint8_t* cb = cb_plane + static_cast<size_t>(row) * (w / 2);
    std::uint8_t* cr = cr_plane + static_cast<size_t>(row) * (w / 2);
    for (int x = 0; x < w / 2; ++x, a += 8, b += 8) {
      const int r = a[0] + a[4] + b[0] + b[4], g = a[1] + a[5] + b[1] + b[5], bl = a[2] + a[6] + b[2] + b[6];
      // Sums of four pixels: shift by 10 rather than 8. Adding 128 << 10 first keeps the shift of a
      // non-negative number, so it rounds the same way for every colour.
      cb[x] = static_cast<std::uint8_t>((-26 * r - 86 * g + 112 * bl + (128 << 10) + 512) >> 10);
      cr[x] = static_cast<std::uint8_t>((112 * r - 102 * g - 10 * bl + (128 << 10) + 512) >> 10);
    }
  }
}

}  // namespace polywall::render
