#include "sim/safety_solver.h"

#include <algorithm>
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

// The rows added one by one, in order.
bool solve_incremental(const HalfPlane* rows, int count, double vx, double vy, double& ux, double& uy) {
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

// The row that (ux, uy) breaks by the largest distance (b - a . u) / |a|, compared squared and without a
// division, leaving out the working set's rows (broken, if at all, by rounding); -1 when it breaks none.
int most_broken(const HalfPlane* rows, int count, double ux, double uy, const WorkingSet& set) {
  int worst = -1;
  double worst_short = 0, worst_n2 = 1;
  for (int k = 0; k < count; ++k) {
    const HalfPlane& r = rows[k];
    const double shortfall = r.b - (r.ax * ux + r.ay * uy);  // > 0 exactly when a . u >= b fails
    if (!(shortfall > 0)) continue;
    const double n2 = r.ax * r.ax + r.ay * r.ay;
    if (shortfall * shortfall * worst_n2 > worst_short * worst_short * n2 &&
        std::find(set.rows, set.rows + set.size, k) == set.rows + set.size)
      worst = k, worst_short = shortfall, worst_n2 = n2;
  }
  return worst;
}

// The exact answer over the set's rows, in their order.
bool solve_set(const HalfPlane* rows, const WorkingSet& set, double vx, double vy, double& ux, double& uy) {
  HalfPlane subset[kWorkingRows];
  for (int w = 0; w < set.size; ++w) subset[w] = rows[set.rows[w]];
  return solve_incremental(subset, set.size, vx, vy, ux, uy);
}

// A row the answer lies on: a . u - b is rounding, relative to the terms.
constexpr double kOnRowSlack = 1e-9;

// Keeps the set's rows that (ux, uy) lies on.
void keep_rows_on(const HalfPlane* rows, double ux, double uy, WorkingSet& set) {
  int kept = 0;
  for (int w = 0; w < set.size; ++w) {
    const HalfPlane& r = rows[set.rows[w]];
    const double slack = r.ax * ux + r.ay * uy - r.b;
    if (slack <= kOnRowSlack * (std::abs(r.b) + std::abs(r.ax * ux) + std::abs(r.ay * uy)))
      set.rows[kept++] = set.rows[w];
  }
  set.size = kept;
}

}  // namespace

// The answer over a subset of the rows that holds every row is the answer over all of them: the subset's
// feasible set contains the whole's, and the objective has one minimiser. Each round adds a row, so it
// ends. From an empty set most robots need one or two rounds, where adding every row in turn looks back
// over all the earlier rows at each row the point breaks; from the rows of the step before, most need none.
bool solve_two_variable(const HalfPlane* rows, int count, double vx, double vy, double& ux, double& uy,
                        WorkingSet& set) {
  ux = vx, uy = vy;
  if (set.size > 0 && !solve_set(rows, set, vx, vy, ux, uy)) {
    set.size = 0;  // rounding found no point on the rows of the step before: start from none instead
    ux = vx, uy = vy;
  }
  for (;;) {
    const int worst = most_broken(rows, count, ux, uy, set);
    if (worst < 0) break;
    if (set.size == kWorkingRows) {
      set.size = 0;
      return solve_incremental(rows, count, vx, vy, ux, uy);
    }
    int at = set.size++;
    for (; at > 0 && set.rows[at - 1] > worst; --at) set.rows[at] = set.rows[at - 1];
    set.rows[at] = worst;
    if (!solve_set(rows, set, vx, vy, ux, uy)) {
      set.size = 0;
      return false;
    }
  }
  keep_rows_on(rows, ux, uy, set);
  return true;
}

bool solve_two_variable(const HalfPlane* rows, int count, double vx, double vy, double& ux, double& uy) {
  WorkingSet set;
  return solve_two_variable(rows, count, vx, vy, ux, uy, set);
}

}  // namespace polywall
