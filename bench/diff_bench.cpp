// The golden tests' comparison at the renderer's default size: issue 5 asks for at most 20 ms per
// 1280x720 pair.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "render/image_diff.h"

namespace {

using polywall::render::Image;

// A frame-like picture without depending on a GL context: anti-aliased discs on a light ground, so
// that a sub-pixel shift gives the comparison its real work (edge pixels over tolerance, each sent
// through the anti-alias detector).
Image discs(int width, int height, double shift) {
  constexpr double kPitch = 16, kRadius = 4.5;
  Image im(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double px = x + 0.5 - shift, py = y + 0.5 - shift;
      const double dx = std::fmod(px, kPitch) - kPitch / 2, dy = std::fmod(py, kPitch) - kPitch / 2;
      const double coverage = std::clamp(kRadius + 0.5 - std::hypot(dx, dy), 0.0, 1.0);
      std::uint8_t* p = &im.rgba[(static_cast<size_t>(y) * width + x) * 4];
      p[0] = static_cast<std::uint8_t>(std::lround(250 - coverage * 220));
      p[1] = static_cast<std::uint8_t>(std::lround(250 - coverage * 160));
      p[2] = static_cast<std::uint8_t>(std::lround(250 - coverage * 60));
      p[3] = 255;
    }
  return im;
}

void BM_CompareImages720p(benchmark::State& state) {
  const Image expected = discs(1280, 720, 0), actual = discs(1280, 720, 0.1);
  polywall::render::ImageDiffOptions options;
  options.want_diff_image = state.range(0) != 0;
  for (auto _ : state) {
    auto r = polywall::render::compare_images(expected, actual, options);
    benchmark::DoNotOptimize(r);
  }
  state.counters["antialiased"] =
      static_cast<double>(polywall::render::compare_images(expected, actual).antialiased_pixels);
}
BENCHMARK(BM_CompareImages720p)->Arg(0)->Arg(1)->ArgName("diff_image")->Unit(benchmark::kMillisecond);

void BM_CompareIdentical720p(benchmark::State& state) {
  const Image a = discs(1280, 720, 0);
  for (auto _ : state) {
    auto r = polywall::render::compare_images(a, a);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_CompareIdentical720p)->Unit(benchmark::kMillisecond);

}  // namespace
