// atan2_upper against libm's atan2 over the upper half-plane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sim/fast_atan.h"

namespace polywall {
namespace {

// The header promises 2 ulp: Cephes' approximation is within 2 ulp on its interval, and the folds round
// once or twice more.
constexpr double kMaxUlp = 2;

double ulps(double got, double want) {
  const double a = std::abs(want);
  return std::abs(got - want) / (std::nextafter(a, INFINITY) - a);
}

TEST(FastAtan, WithinTwoUlpOfLibmOverTheUpperHalfPlane) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1), scale(-30, 30);
  double worst = 0;
  for (int i = 0; i < 1'000'000; ++i) {
    const double y = std::abs(unit(rng)) * std::exp(scale(rng));
    // Anywhere, and near the folds: the diagonals |x| = y and the seam t = 0.66 of the reduction.
    for (double x :
         {unit(rng) * std::exp(scale(rng)), y * (1 + 1e-3 * unit(rng)), -y * (1 + 1e-3 * unit(rng)),
          0.66 * y * (1 + 1e-6 * unit(rng)), y / 0.66 * (1 + 1e-6 * unit(rng))})
      worst = std::max(worst, ulps(atan2_upper(y, x), std::atan2(y, x)));
  }
  EXPECT_LE(worst, kMaxUlp);
}

TEST(FastAtan, TheAxesAndTheDiagonals) {
  const double pi = std::numbers::pi;
  EXPECT_EQ(atan2_upper(0, 1), 0.0);
  EXPECT_EQ(atan2_upper(0, 0), 0.0);
  EXPECT_EQ(atan2_upper(0, -1), pi);
  EXPECT_EQ(atan2_upper(1, 0), pi / 2);
  EXPECT_EQ(atan2_upper(3, 3), pi / 4);
  EXPECT_EQ(atan2_upper(3, -3), 3 * pi / 4);
  EXPECT_EQ(atan2_upper(1e300, 1e-300), pi / 2);
}

}  // namespace
}  // namespace polywall
