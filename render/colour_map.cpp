#include "render/colour_map.h"

#include <algorithm>
#include <cmath>

namespace polywall::render {

std::array<double, 3> viridis_rgb(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  // Coefficients c0..c6 of r, g and b as polynomials in t.
  static constexpr double c[7][3] = {
      {0.2777273272234177, 0.005407344544966578, 0.3340998053353061},
      {0.1050930431085774, 1.404613529898575, 1.384590162594685},
      {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},
      {-4.634230498983486, -5.799100973351585, -19.33244095627987},
      {6.228269936347081, 14.17993336680509, 56.69055260068105},
      {4.776384997670288, -13.74514537774601, -65.35303263337234},
      {-5.435455855934631, 4.645852612178535, 26.3124352495832},
  };
  double ch[3];
  for (int k = 0; k < 3; ++k) {
    double v = c[6][k];
    for (int i = 5; i >= 0; --i) v = v * t + c[i][k];
    ch[k] = std::clamp(v, 0.0, 1.0);
  }
  return {ch[0], ch[1], ch[2]};
}

Rgba viridis_rgba(double t) {
  const std::array<double, 3> c = viridis_rgb(t);
  const auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(255 * v)); };
  return {byte(c[0]), byte(c[1]), byte(c[2]), 255};
}

}  // namespace polywall::render
