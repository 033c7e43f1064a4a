// exp(x) for x in [-700, 0] as plain arithmetic, so a loop of them vectorises (SSE2 is enough) where a
// call to libm's exp does not. The repulsion kernel spends most of a step here.
#pragma once

#include <bit>
#include <cstdint>

namespace polywall {

// Cody-Waite reduction x = k ln2 + r with |r| <= ln2 / 2, then a degree-13 Taylor polynomial (its
// truncation error, r^14 / 14!, is below 2e-17), then scaling by 2^k through the exponent bits.
// Within 2 ulp of std::exp on [-700, 0] (tests/sim/fast_exp_test.cpp), and on (0, 700] as well, where eq.
// 25's exponent may reach; no branches, no libm.
inline double exp_nonpositive(double x) {
  constexpr double kInvLn2 = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer in the low bits
  const double kr = x * kInvLn2 + kRound;
  const double k = kr - kRound;
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  // Estrin's scheme: the same polynomial as a tree of depth 4 instead of a chain of 13 multiply-adds,
  // so that a vector loop is not held up by their latency.
  const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const double q0 = 1.0 + r, q1 = 0.5 + r * (1.0 / 6.0), q2 = 1.0 / 24.0 + r * (1.0 / 120.0),
               q3 = 1.0 / 720.0 + r * (1.0 / 5040.0), q4 = 1.0 / 40320.0 + r * (1.0 / 362880.0),
               q5 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0),
               q6 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
  const double p = (q0 + q1 * r2) + (q2 + q3 * r2) * r4 + ((q4 + q5 * r2) + q6 * r4) * r8;
  // The low bits of kr hold k (two's complement); shift it into the exponent field of 2^k.
  const std::int64_t ki =
      static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(kr) - std::bit_cast<std::uint64_t>(kRound));
  const double scale = std::bit_cast<double>(static_cast<std::uint64_t>(ki + 1023) << 52);
  return p * scale;
}

}  // namespace polywall
