#include "sim/safety_solver.h"

#include <cmath>
#include <limits>

namespace polywall {

namespace {

// a d - b c with one rounding error at most a few ulps of the result (Kahan's algorithm): the fused
// multiply-add recovers the rounding of b c exactly.
double det2(double a, double b, double c, double d) {
  const double w = b * c;
  const double e = std::fma(-b, c, w);
  const double f = std::fma(a, d, -w);
  return f + e;
}

// The point on both rows' lines (Cramer's rule); false when they are parallel.
bool vertex(const HalfPlane& r, const HalfPlane& q, double& x, double& y) {
  const double det = det2(r.ax, r.ay, q.ax, q.ay);
  if (!(det != 0) || !std::isfinite(det)) return false;
  x = det2(r.b, r.ay, q.b, q.ay) / det;
  y = det2(r.ax, r.b, q.ax, q.b) / det;
  return std::isfinite(x) && std::isfinite(y);
}

// v's projection onto row r's line.
void project(const HalfPlane& r, double vx, double vy, double& x, double& y) {
  const double n2 = r.ax * r.ax + r.ay * r.ay, s = (r.b - (r.ax * vx + r.ay * vy)) / n2;
  x = vx + s * r.ax;
  y = vy + s * r.ay;
}

}  // namespace

bool solve_two_variable(const HalfPlane* rows, int count, double vx, double vy, double& ux, double& uy) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ux = vx, uy = vy;
  for (int k = 0; k < count; ++k) {
    const HalfPlane& r = rows[k];
    if (r.ax * ux + r.ay * uy >= r.b) continue;
    const double norm = std::sqrt(r.ax * r.ax + r.ay * r.ay);  // rows are of modest size: no hypot needed
    if (!(norm > 0)) return false;  // 0 >= b < 0: no point at all (never a filter row)
    // The line a . x = b as x0 + t d, d a unit vector along it.
    const double x0 = r.ax * r.b / (norm * norm), y0 = r.ay * r.b / (norm * norm);
    const double dx = -r.ay / norm, dy = r.ax / norm;
    double lo = -kInf, hi = kInf;
    int lo_row = -1, hi_row = -1;
    for (int j = 0; j < k; ++j) {
      const HalfPlane& q = rows[j];
      const double qn2 = q.ax * q.ax + q.ay * q.ay;
      const double den = q.ax * dx + q.ay * dy, dot = q.ax * x0 + q.ay * y0, num = q.b - dot;
      if (den * den <= kParallelTolerance * kParallelTolerance * qn2) {  // |den| <= tol |q|, d a unit vector
        if (num > kRoundingSlack * (std::abs(q.b) + std::abs(dot) + std::sqrt(qn2))) return false;
        continue;
      }
      const double t = num / den;
      if (den > 0) {
        if (t > lo) lo = t, lo_row = j;
      } else if (t < hi) {
        hi = t, hi_row = j;
      }
    }
    if (lo > hi + kRoundingSlack * (1 + std::abs(lo) + std::abs(hi))) return false;
    const double t = dx * (vx - x0) + dy * (vy - y0);
    const int fixed_by = t < lo ? lo_row : t > hi ? hi_row : -1;
    if (fixed_by < 0) {
      project(r, vx, vy, ux, uy);
    } else if (!vertex(r, rows[fixed_by], ux, uy)) {
      // Not parallel within the tolerance, yet the determinant rounds to 0: take the clamp on the line.
      const double tc = t < lo ? lo : hi;
      ux = x0 + tc * dx, uy = y0 + tc * dy;
    }
  }
  return true;
}

}  // namespace polywall
