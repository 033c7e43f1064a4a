// RVO2's three linear programs over the speed disc (docs/model.md, "Extension: ORCA", "Solving").
#include <algorithm>
#include <cmath>

#include "sim/orca.h"

namespace polywall {

namespace {

using V2 = Eigen::Vector2d;

double det(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

// LP1: the point of line n, within the disc and every earlier line, nearest `opt` (or farthest along it,
// when `dir`). False when there is none; then x is untouched.
bool orca_lp1(const std::vector<OrcaLine>& lines, int n, double M, const V2& opt, bool dir, V2& x) {
  const OrcaLine& ln = lines[n];
  const double c = ln.q.dot(ln.d);
  const double disc = c * c + M * M - ln.q.squaredNorm();
  if (disc < 0) return false;  // the line misses the disc
  const double sq = std::sqrt(disc);
  double tl = -c - sq, tr = -c + sq;
  for (int m = 0; m < n; ++m) {
    const OrcaLine& lm = lines[m];
    const double den = det(ln.d, lm.d), num = det(lm.d, ln.q - lm.q);
    if (std::fabs(den) <= kOrcaEps) {  // parallel: all of line n is in or out of line m
      if (num < 0) return false;
      continue;
    }
    const double t = num / den;
    if (den >= 0)
      tr = std::min(tr, t);
    else
      tl = std::max(tl, t);
    if (tl > tr) return false;
  }
  if (dir) {
    x = opt.dot(ln.d) > 0 ? V2(ln.q + tr * ln.d) : V2(ln.q + tl * ln.d);
  } else {
    const double t = ln.d.dot(opt - ln.q);
    x = ln.q + std::clamp(t, tl, tr) * ln.d;
  }
  return true;
}

// LP2: lines in order, each moving x onto it when x breaks it; returns the first line LP1 could not meet
// (x as it was before it), or the count when every line holds.
int orca_lp2(const std::vector<OrcaLine>& lines, double M, const V2& opt, bool dir, V2& x) {
  if (dir)
    x = opt * M;
  else if (opt.squaredNorm() > M * M)
    x = opt * (1.0 / opt.norm()) * M;
  else
    x = opt;
  const int count = static_cast<int>(lines.size());
  for (int n = 0; n < count; ++n)
    if (det(lines[n].d, lines[n].q - x) > 0 && !orca_lp1(lines, n, M, opt, dir, x)) return n;
  return count;
}

// LP3: the obstacle lines (the first n_obst) stay hard; the largest violation of the robot lines from
// n_fail on is minimised, one line at a time, by LP2 over the lines projected onto it.
void orca_lp3(const std::vector<OrcaLine>& lines, int n_obst, int n_fail, double M,
              std::vector<OrcaLine>& proj, V2& x) {
  double dist = 0;
  const int count = static_cast<int>(lines.size());
  for (int n = n_fail; n < count; ++n) {
    const OrcaLine& ln = lines[n];
    if (!(det(ln.d, ln.q - x) > dist)) continue;
    proj.assign(lines.begin(), lines.begin() + n_obst);
    for (int m = n_obst; m < n; ++m) {
      const OrcaLine& lm = lines[m];
      const double D = det(ln.d, lm.d);
      V2 q;
      if (std::fabs(D) <= kOrcaEps) {
        if (ln.d.dot(lm.d) > 0) continue;  // same direction: line m is no tighter
        q = 0.5 * (ln.q + lm.q);
      } else {
        q = ln.q + (det(lm.d, ln.q - lm.q) / D) * ln.d;
      }
      const V2 dm = lm.d - ln.d;
      proj.push_back({q, dm * (1.0 / dm.norm())});
    }
    const V2 before = x;
    if (orca_lp2(proj, M, V2(-ln.d.y(), ln.d.x()), true, x) < static_cast<int>(proj.size())) x = before;
    dist = det(ln.d, ln.q - x);
  }
}

}  // namespace polywall
