// exp_nonpositive against libm's exp over its whole domain.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/fast_exp.h"

namespace polywall {
namespace {

// The header promises 2 ulp; the Cody-Waite split and the degree-13 polynomial give about 1.
constexpr double kMaxUlp = 2;

double ulps(double got, double want) {
  return std::abs(got - want) / (std::nextafter(want, INFINITY) - want);
}

TEST(FastExp, WithinTwoUlpOfLibmOnItsDomain) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wide(-700, 0), kernel(-36, 0);  // kernel: the repulsion's range
  double worst = 0;
  for (int i = 0; i < 1'000'000; ++i)
    for (double x : {wide(rng), kernel(rng)}) worst = std::max(worst, ulps(exp_nonpositive(x), std::exp(x)));
  EXPECT_LE(worst, kMaxUlp);
}

TEST(FastExp, WithinTwoUlpUpTo700Too) {
  // Eq. 25's exponent k_theta delta - ... can be slightly positive (sim/forces.cpp clamps it to 700).
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> wide(0, 700), small(0, 0.01);
  double worst = 0;
  for (int i = 0; i < 200'000; ++i)
    for (double x : {wide(rng), small(rng)}) worst = std::max(worst, ulps(exp_nonpositive(x), std::exp(x)));
  EXPECT_LE(worst, kMaxUlp);
}

TEST(FastExp, ExactAtZeroAndRightAtTheReductionSeams) {
  EXPECT_EQ(exp_nonpositive(0.0), 1.0);
  EXPECT_EQ(exp_nonpositive(-0.0), 1.0);
  // Near k ln2 and (k + 1/2) ln2 the reduction switches k; the error must not jump there.
  for (int k = 1; k < 1000; k += 37)
    for (double x : {-k * std::log(2.0), -(k + 0.5) * std::log(2.0)})
      for (double e : {-1e-12, 0.0, 1e-12}) {
        if (x + e < -700) continue;
        EXPECT_LE(ulps(exp_nonpositive(x + e), std::exp(x + e)), kMaxUlp) << x + e;
      }
}

}  // namespace
}  // namespace polywall
