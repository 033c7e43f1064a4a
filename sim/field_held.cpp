// Where the straight pull is held, and the field's weight (sim/field_held.h).
#include "sim/field_held.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polywall {

namespace {

enum Answer : char { kUnknown = 0, kOnPath = 1, kPasses = 2, kHeld = 3 };

}  // namespace

std::vector<char> find_held_nodes(const NavigationField& f, const Eigen::VectorXd& nearest_nx,
                                  const Eigen::VectorXd& nearest_ny, double stuck_angle) {
  std::vector<char> answer(f.nodes(), kUnknown);
  const double cos_stuck = std::cos(stuck_angle);
  // The next node of the walk from free node k, or -1 past the obstacles, or -2 held there.
  const auto next = [&](int k) {
    const int i = k % f.nx, j = k / f.nx;
    if (i == f.nx - 1) return -1;
    if (!f.wall[k + 1]) return k + 1;
    const double nx = nearest_nx[k + 1], ny = nearest_ny[k + 1];
    if (-nx > cos_stuck || ny == 0) return -2;
    const int side = j + (ny > 0 ? 1 : -1);
    if (side < 0 || side >= f.ny) return -1;
    const int m = f.index(i, side);
    return f.wall[m] ? -2 : m;
  };
  std::vector<int> path;
  for (int start = 0; start < f.nodes(); ++start) {
    if (f.wall[start] || answer[start] != kUnknown) continue;
    path.clear();
    int k = start;
    char result = kPasses;
    while (true) {
      if (answer[k] == kOnPath) {  // a loop: the walk circles in a cup
        result = kHeld;
        break;
      }
      if (answer[k] != kUnknown) {
        result = answer[k];
        break;
      }
      answer[k] = kOnPath;
      path.push_back(k);
      const int m = next(k);
      if (m == -1 || m == -2) {
        result = m == -1 ? kPasses : kHeld;
        break;
      }
      k = m;
    }
    for (int q : path) answer[q] = result;
  }
  std::vector<char> held(f.nodes(), 0);
  for (int k = 0; k < f.nodes(); ++k) held[k] = answer[k] == kHeld;
  return held;
}

Eigen::VectorXd held_weight(const NavigationField& f, const std::vector<char>& held, double blend) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(f.nodes());
  if (blend <= 0) {
    for (int k = 0; k < f.nodes(); ++k) w[k] = held[k] ? 1.0 : 0.0;
    return w;
  }
  // Two-pass chamfer distance (steps h and h sqrt 2) to the nearest held node.
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd d = Eigen::VectorXd::Constant(f.nodes(), inf);
  for (int k = 0; k < f.nodes(); ++k)
    if (held[k]) d[k] = 0;
  const double a = f.h, b = f.h * std::sqrt(2.0);
  const auto relax = [&](int k, int i, int j, double step) {
    if (i < 0 || i >= f.nx || j < 0 || j >= f.ny) return;
    d[k] = std::min(d[k], d[f.index(i, j)] + step);
  };
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const int k = f.index(i, j);
      relax(k, i - 1, j, a);
      relax(k, i, j - 1, a);
      relax(k, i - 1, j - 1, b);
      relax(k, i + 1, j - 1, b);
    }
  for (int j = f.ny - 1; j >= 0; --j)
    for (int i = f.nx - 1; i >= 0; --i) {
      const int k = f.index(i, j);
      relax(k, i + 1, j, a);
      relax(k, i, j + 1, a);
      relax(k, i + 1, j + 1, b);
      relax(k, i - 1, j + 1, b);
    }
  for (int k = 0; k < f.nodes(); ++k) w[k] = std::max(0.0, 1.0 - d[k] / blend);
  return w;
}

}  // namespace polywall
