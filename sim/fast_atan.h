// atan2(y, x) for y >= 0 as plain arithmetic, so that a loop over robots vectorises (SSE2 is enough) where
// a call to libm's atan2 does not. The potential method (eq. 25) needs one angle per robot and obstacle.
#pragma once

#include <cmath>

namespace polywall {

// (y, x) is folded into the first octant, t = min / max in [0, 1]; past t = 0.66, atan t = pi/4 +
// atan((t - 1) / (t + 1)); on [0, 0.66], Cephes' rational approximation atan z = z + z^3 P(z^2) / Q(z^2)
// (within 2 ulp there). Then unfolded. Within 2 ulp of std::atan2 (tests/sim/fast_atan_test.cpp), with
// its values on the axes but for x = -0; every step is a select, not a branch, so a vector loop can take it.
inline double atan2_upper(double y, double x) {
  constexpr double kPi = 3.14159265358979323846, kPiHalf = 1.57079632679489661923,
                   kPiQuarter = 0.78539816339744830962;
  constexpr double kPiHalfLo = 6.123233995736765886130e-17;  // pi/2 - kPiHalf
  constexpr double P0 = -8.750608600031904122785e-1, P1 = -1.615753718733365076637e1,
                   P2 = -7.500855792314704667340e1, P3 = -1.228866684490136173410e2,
                   P4 = -6.485021904942025371773e1;
  constexpr double Q0 = 2.485846490142306297962e1, Q1 = 1.650270098316988542046e2,
                   Q2 = 4.328810604912902668951e2, Q3 = 4.853903996359136964868e2,
                   Q4 = 1.945506571482613964425e2;
  const double ax = std::abs(x);
  const bool steep = y > ax;  // past 45 degrees: pi/2 - atan(ax / y)
  const double num = steep ? ax : y, den = steep ? y : ax;
  // Both quotients are taken and one is selected, so that nothing depends on a branch.
  const double ratio = num / den, t = den > 0 ? ratio : 0.0;  // atan2(0, 0) = 0, as std::atan2(+0, +0)
  const bool past = t > 0.66;
  const double folded = (t - 1) / (t + 1), z = past ? folded : t;
  const double zz = z * z;
  const double p = (((P0 * zz + P1) * zz + P2) * zz + P3) * zz + P4;
  const double q = ((((zz + Q0) * zz + Q1) * zz + Q2) * zz + Q3) * zz + Q4;
  const double w = z + z * zz * (p / q);
  const double octant = past ? kPiQuarter + (w + 0.5 * kPiHalfLo) : w;  // atan t, in [0, pi/4]
  const double quadrant = steep ? (kPiHalf - octant) + kPiHalfLo : octant;
  return x < 0 ? (kPi - quadrant) + 2 * kPiHalfLo
               : quadrant;  // x = -0 counts as +0 (std::signbit does not vectorise)
}

}  // namespace polywall
