#include "render/image_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace polywall::render {
namespace {

// One image as the comparison reads it. Brightness is computed where it is needed rather than
// stored: a luma plane per image would cost more in allocation and page faults than the comparison.
struct Plane {
  const std::uint8_t* rgba;
  int stride;  // pixels per row of `rgba` (the image's own width)
  const std::uint8_t* at(int x, int y) const { return rgba + (static_cast<size_t>(y) * stride + x) * 4; }
};

// The weights of pixelmatch's rgb2y: YIQ luma from RGB.
constexpr float kLumaR = 0.29889531f, kLumaG = 0.58662247f, kLumaB = 0.11448223f;

// Transparent pixels are composited over white first, as pixelmatch does, so that a fully
// transparent pixel reads as background whatever its colour channels hold.
inline float luma_over_white(const std::uint8_t* p) {
  // Opaque pixels, nearly all of them, skip the blend; it would give back the same values exactly.
  if (p[3] == 255) return p[0] * kLumaR + p[1] * kLumaG + p[2] * kLumaB;
  const float a = p[3] / 255.0f;
  const float r = 255.0f + (p[0] - 255.0f) * a;
  const float g = 255.0f + (p[1] - 255.0f) * a;
  const float b = 255.0f + (p[2] - 255.0f) * a;
  return r * kLumaR + g * kLumaG + b * kLumaB;
}

std::uint32_t pixel_word(const Plane& p, int x, int y) {
  std::uint32_t w;
  std::memcpy(&w, p.at(x, y), 4);
  return w;
}

// pixelmatch's hasManySiblings: 3 or more of the 8 neighbours (the border counting as one) have
// exactly this pixel's RGBA, i.e. it lies in a flat region rather than on an edge.
bool has_many_siblings(const Plane& p, int x1, int y1, int w, int h) {
  const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, w - 1), y2 = std::min(y1 + 1, h - 1);
  int equal = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  const std::uint32_t centre = pixel_word(p, x1, y1);
  for (int y = y0; y <= y2; ++y)
    for (int x = x0; x <= x2; ++x) {
      if (x == x1 && y == y1) continue;
      if (pixel_word(p, x, y) == centre && ++equal > 2) return true;
    }
  return false;
}

// pixelmatch's antialiased, for pixel (x1, y1) of `img` with `other` the second image; the method is
// described in the header. `w` x `h` is the overlap, where both images have pixels.
bool antialiased(const Plane& img, const Plane& other, int x1, int y1, int w, int h) {
  const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, w - 1), y2 = std::min(y1 + 1, h - 1);
  int equal = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  const float centre = luma_over_white(img.at(x1, y1));
  float darkest = 0, brightest = 0;
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  // Columns outer, as pixelmatch walks them, so ties pick the same darkest and brightest neighbour.
  for (int x = x0; x <= x2; ++x)
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      const float delta = luma_over_white(img.at(x, y)) - centre;
      if (delta == 0) {
        if (++equal > 2) return false;  // part of a flat region, not a slope
      } else if (delta < darkest) {
        darkest = delta, min_x = x, min_y = y;
      } else if (delta > brightest) {
        brightest = delta, max_x = x, max_y = y;
      }
    }
  if (darkest == 0 || brightest == 0) return false;  // not between a darker and a brighter side
  return (has_many_siblings(img, min_x, min_y, w, h) && has_many_siblings(other, min_x, min_y, w, h)) ||
         (has_many_siblings(img, max_x, max_y, w, h) && has_many_siblings(other, max_x, max_y, w, h));
}

// SSIM's stabilising constants for 8-bit data (Wang et al. 2004: K1 = 0.01, K2 = 0.03, L = 255).
constexpr double kSsimC1 = (0.01 * 255) * (0.01 * 255);
constexpr double kSsimC2 = (0.03 * 255) * (0.03 * 255);
constexpr int kSsimWindow = 8;

// Mean SSIM over every window position. Running column sums make each window O(1), so the cost is a
// few passes over the image whatever the window size.
double mean_ssim(const Plane& a, const Plane& b, int w, int h) {
  const int win = std::min({kSsimWindow, w, h});
  if (win <= 0) return 0;
  const double inv_n = 1.0 / (static_cast<double>(win) * win);  // exact: 8 x 8 is a power of two
  // The luma of the band's rows, kept so each pixel's luma is computed once: row y sits at y % win.
  std::vector<float> la(static_cast<size_t>(win) * w), lb(la.size());
  // Column sums over the current band of `win` rows: x, y, x^2, y^2, xy.
  std::vector<double> sx(w, 0), sy(w, 0), sxx(w, 0), syy(w, 0), sxy(w, 0);
  auto add_row = [&](int row) {
    float* ra = &la[static_cast<size_t>(row % win) * w];
    float* rb = &lb[static_cast<size_t>(row % win) * w];
    for (int x = 0; x < w; ++x) {
      ra[x] = luma_over_white(a.at(x, row)), rb[x] = luma_over_white(b.at(x, row));
      const double va = ra[x], vb = rb[x];
      sx[x] += va, sy[x] += vb, sxx[x] += va * va, syy[x] += vb * vb, sxy[x] += va * vb;
    }
  };
  // Moves the band down a row: `out` leaves it and `in` (its luma stored where out's was) enters.
  auto slide_row = [&](int out, int in) {
    float* ra = &la[static_cast<size_t>(out % win) * w];
    float* rb = &lb[static_cast<size_t>(out % win) * w];
    for (int x = 0; x < w; ++x) {
      const double oa = ra[x], ob = rb[x];
      ra[x] = luma_over_white(a.at(x, in)), rb[x] = luma_over_white(b.at(x, in));
      const double va = ra[x], vb = rb[x];
      sx[x] += va - oa, sy[x] += vb - ob;
      sxx[x] += va * va - oa * oa, syy[x] += vb * vb - ob * ob, sxy[x] += va * vb - oa * ob;
    }
  };
  // Per band: the window sums slid along the row, then each window's SSIM, then their sum, as separate
  // passes so that independent work overlaps (five sums per step, neighbouring windows' divisions,
  // four partial totals) instead of queueing behind one long chain of additions.
  const int windows = w - win + 1;
  std::vector<double> wx(windows), wy(windows), wxx(windows), wyy(windows), wxy(windows);
  std::vector<float> ssim(windows);
  for (int row = 0; row < win; ++row) add_row(row);
  double total = 0;
  for (int top = 0;; ++top) {
    double hx = 0, hy = 0, hxx = 0, hyy = 0, hxy = 0;
    for (int x = 0; x < win; ++x) hx += sx[x], hy += sy[x], hxx += sxx[x], hyy += syy[x], hxy += sxy[x];
    for (int left = 0;; ++left) {
      wx[left] = hx, wy[left] = hy, wxx[left] = hxx, wyy[left] = hyy, wxy[left] = hxy;
      if (left + 1 == windows) break;
      const int out = left, in = left + win;
      hx += sx[in] - sx[out], hy += sy[in] - sy[out];
      hxx += sxx[in] - sxx[out], hyy += syy[in] - syy[out], hxy += sxy[in] - sxy[out];
    }
    for (int i = 0; i < windows; ++i) {
      const double mx = wx[i] * inv_n, my = wy[i] * inv_n;
      const double vx = wxx[i] * inv_n - mx * mx, vy = wyy[i] * inv_n - my * my;
      const double cov = wxy[i] * inv_n - mx * my;
      // The moments need double (variance is a difference of large sums); their ratio does not, and
      // in float the divisions go four at a time.
      const auto fx = static_cast<float>(mx), fy = static_cast<float>(my);
      const auto c1 = static_cast<float>(kSsimC1), c2 = static_cast<float>(kSsimC2);
      ssim[i] = ((2 * fx * fy + c1) * (2 * static_cast<float>(cov) + c2)) /
                ((fx * fx + fy * fy + c1) * (static_cast<float>(vx + vy) + c2));
    }
    double part[4] = {0, 0, 0, 0};
    int i = 0;
    for (; i + 4 <= windows; i += 4)
      part[0] += ssim[i], part[1] += ssim[i + 1], part[2] += ssim[i + 2], part[3] += ssim[i + 3];
    for (; i < windows; ++i) part[0] += ssim[i];
    total += (part[0] + part[1]) + (part[2] + part[3]);
    if (top + win >= h) break;
    slide_row(top, top + win);
  }
  return total / (static_cast<double>(w - win + 1) * (h - win + 1));
}

void put(std::uint8_t* out, Rgba c) { out[0] = c.r, out[1] = c.g, out[2] = c.b, out[3] = c.a; }

// An unchanged pixel of the diff image: the expected pixel's luma, faded towards white.
void put_faded(std::uint8_t* out, float luma) {
  const auto v = static_cast<std::uint8_t>(255.0f + (luma - 255.0f) * static_cast<float>(kDiffFade) + 0.5f);
  out[0] = out[1] = out[2] = v;
  out[3] = 255;
}

}  // namespace

ImageDiffResult compare_images(const Image& expected, const Image& actual, const ImageDiffOptions& options) {
  ImageDiffResult r;
  r.expected_width = expected.width, r.expected_height = expected.height;
  r.actual_width = actual.width, r.actual_height = actual.height;
  r.size_mismatch = expected.width != actual.width || expected.height != actual.height;
  const int bw = std::max(expected.width, actual.width), bh = std::max(expected.height, actual.height);
  const int ow = std::min(expected.width, actual.width), oh = std::min(expected.height, actual.height);
  r.total_pixels = static_cast<long long>(bw) * bh;
  // Everything of the enclosing box outside the overlap is a difference.
  r.differing_pixels = r.total_pixels - static_cast<long long>(ow) * oh;

  if (options.want_diff_image) {
    r.diff_image = Image(bw, bh);
    // Outside the overlap is all difference; the overlap is painted pixel by pixel below.
    for (int y = 0; y < bh; ++y)
      for (int x = (y < oh ? ow : 0); x < bw; ++x)
        put(&r.diff_image.rgba[(static_cast<size_t>(y) * bw + x) * 4], kDiffRed);
  }

  const Plane e{expected.rgba.data(), expected.width}, a{actual.rgba.data(), actual.width};
  const int tolerance = options.channel_tolerance;
  double squared = 0;
  for (int y = 0; y < oh; ++y) {
    const std::uint8_t* pe = expected.rgba.data() + static_cast<size_t>(y) * expected.width * 4;
    const std::uint8_t* pa = actual.rgba.data() + static_cast<size_t>(y) * actual.width * 4;
    std::uint8_t* out =
        options.want_diff_image ? r.diff_image.rgba.data() + static_cast<size_t>(y) * bw * 4 : nullptr;
    long long row_squared = 0;  // exact within a row, so the sum does not depend on float order
    for (int x = 0; x < ow; ++x, pe += 4, pa += 4) {
      if (std::memcmp(pe, pa, 4) == 0) {  // most pixels of a regression test: skip the arithmetic
        if (out) put_faded(out + 4 * x, luma_over_white(pe));
        continue;
      }
      int delta = 0;
      for (int c = 0; c < 4; ++c) {
        const int d = std::abs(pe[c] - pa[c]);
        delta = std::max(delta, d);
        row_squared += d * d;
      }
      r.max_channel_delta = std::max(r.max_channel_delta, delta);
      if (delta <= tolerance) {
        if (out) put_faded(out + 4 * x, luma_over_white(pe));
      } else if (options.ignore_antialiasing &&
                 (antialiased(e, a, x, y, ow, oh) || antialiased(a, e, x, y, ow, oh))) {
        ++r.antialiased_pixels;
        if (out) put(out + 4 * x, kDiffYellow);
      } else {
        ++r.differing_pixels;
        if (out) put(out + 4 * x, kDiffRed);
      }
    }
    squared += static_cast<double>(row_squared);
  }
  const double channels = 4.0 * ow * oh;
  r.rms_error = channels > 0 ? std::sqrt(squared / channels) : 0;
  r.differing_ratio = r.total_pixels > 0 ? static_cast<double>(r.differing_pixels) / r.total_pixels : 0;
  const bool same_bytes = !r.size_mismatch && r.max_channel_delta == 0;
  r.ssim = same_bytes ? 1.0 : mean_ssim(e, a, ow, oh);
  return r;
}

bool diff_passes(const ImageDiffResult& result, double max_differing_ratio) {
  return !result.size_mismatch && result.differing_ratio <= max_differing_ratio;
}

}  // namespace polywall::render
