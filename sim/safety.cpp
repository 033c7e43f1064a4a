#include "sim/safety.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/mps.h"

namespace polywall {

using Eigen::Matrix2Xd;
using Eigen::Vector2d;

void add_wall_rows(const Vector2d& p, int i, const std::vector<Obstacle>& obstacles,
                   const ObstacleDistances& od, const SafetyDef& def, std::vector<HalfPlane>& rows) {
  for (size_t k = 0; k < obstacles.size(); ++k) {
    const Obstacle& o = obstacles[k];
    const double s = od.s(static_cast<Eigen::Index>(k), i);
    // Inside, no row: the wall law pushes the robot out (a start inside is an input error). Every edge of a
    // polygon is at least s away, so a robot at wall_range or beyond has none within it.
    if (s < 0 || s >= def.wall_range) continue;
    if (o.type == ObstacleType::circle) {
      const Vector2d a = (p - o.center).normalized();
      rows.push_back({a.x(), a.y(), -def.gamma * std::max(s - def.wall_margin, 0.0)});
      continue;
    }
    const auto& v = o.vertices;
    for (size_t e = 0, n = v.size(); e < n; ++e) {
      const Vector2d edge = v[(e + 1) % n] - v[e];
      const double t = std::clamp((p - v[e]).dot(edge) / edge.squaredNorm(), 0.0, 1.0);
      const Vector2d away = p - (v[e] + t * edge);
      const double d = away.norm();
      if (!(d > 0 && d < def.wall_range)) continue;
      rows.push_back({away.x() / d, away.y() / d, -def.gamma * std::max(d - def.wall_margin, 0.0)});
    }
  }
}

namespace {

// -(cos(q pi/4), sin(q pi/4)) for q = 0..7, and cos(pi/8): computed once, not for every robot and step.
struct Octagon {
  std::array<double, 8> ax, ay;
  double inner = std::cos(std::numbers::pi / 8);  // the octagon's inner radius over its outer one
  Octagon() {
    for (int q = 0; q < 8; ++q) {
      const double angle = q * std::numbers::pi / 4;
      ax[q] = -std::cos(angle);
      ay[q] = -std::sin(angle);
    }
  }
};
const Octagon kOctagon;

}  // namespace

void add_speed_rows(const SafetyDef& def, std::vector<HalfPlane>& rows) {
  const double b = -def.max_step * kOctagon.inner;
  for (int q = 0; q < 8; ++q) rows.push_back({kOctagon.ax[q], kOctagon.ay[q], b});
}

void add_pair_rows(const std::vector<SafetyNeighbour>& near, const SafetyDef& def,
                   std::vector<HalfPlane>& rows) {
  const double m2 = def.pair_margin * def.pair_margin;
  for (const SafetyNeighbour& q : near) {
    const double d2 = q.dx * q.dx + q.dy * q.dy;
    rows.push_back({2 * q.dx, 2 * q.dy, -(def.gamma / 2) * std::max(d2 - m2, 0.0)});
  }
}

void pair_list_neighbours(const PairList& list, int i, double range, std::vector<SafetyNeighbour>& near) {
  near.clear();
  const double r2 = range * range;
  const double *xs = list.xs.data() + list.pad, *ys = list.ys.data() + list.pad;
  const double xi = xs[i], yi = ys[i];
  // Already in increasing partner order.
  for (int t = list.near_start[i]; t < list.near_start[i + 1]; ++t) {
    const int j = list.near[t];
    const double dx = xi - xs[j], dy = yi - ys[j];
    if (dx * dx + dy * dy < r2) near.push_back({j, dx, dy});
  }
}

void build_safety_pairs(const Matrix2Xd& p, const MpsCandidates& c, double range, SafetyPairs& out) {
  const int n = static_cast<int>(p.cols());
  const double r2 = range * range;
  const auto near = [&](int i, int j) {
    const double dx = p(0, i) - p(0, j), dy = p(1, i) - p(1, j);
    return dx * dx + dy * dy < r2;
  };
  out.row_start.assign(n + 1, 0);
  for (int i = 0; i < n; ++i)
    for (int t = c.row_start[i]; t < c.row_start[i + 1]; ++t)
      if (near(i, c.partner[t])) out.row_start[i + 1]++, out.row_start[c.partner[t] + 1]++;
  for (int i = 0; i < n; ++i) out.row_start[i + 1] += out.row_start[i];
  out.partner.resize(out.row_start[n]);
  // Row i gets its partners below i from the earlier rows, in increasing order, then its own above i.
  out.count.assign(out.row_start.begin(), out.row_start.end() - 1);
  for (int i = 0; i < n; ++i)
    for (int t = c.row_start[i]; t < c.row_start[i + 1]; ++t)
      if (const int j = c.partner[t]; near(i, j))
        out.partner[out.count[i]++] = j, out.partner[out.count[j]++] = i;
}

void table_neighbours(const Matrix2Xd& p, const SafetyPairs& table, int i,
                      std::vector<SafetyNeighbour>& near) {
  near.clear();
  for (int t = table.row_start[i]; t < table.row_start[i + 1]; ++t) {
    const int j = table.partner[t];
    near.push_back({j, p(0, i) - p(0, j), p(1, i) - p(1, j)});
  }
}

bool nominal_holds_clearly(int i, const Vector2d& u_nom, const std::vector<Obstacle>& obstacles,
                           const ObstacleDistances& od, const SafetyDef& def,
                           const std::vector<SafetyNeighbour>& near) {
  for (size_t k = 0; k < obstacles.size(); ++k) {
    const double s = od.s(static_cast<Eigen::Index>(k), i);
    if (s >= 0 && s < def.wall_range) return false;  // wall rows: left to the solver
  }
  // Inside the octagon's inscribed circle, with room to spare for the rows' rounding.
  const double inner = def.max_step * kOctagon.inner * (1 - kClearSlack);
  if (!(u_nom.squaredNorm() < inner * inner)) return false;
  const double m2 = def.pair_margin * def.pair_margin;
  for (const SafetyNeighbour& q : near) {
    const double d2 = q.dx * q.dx + q.dy * q.dy;
    const double au = 2 * q.dx * u_nom.x() + 2 * q.dy * u_nom.y();
    const double b = -(def.gamma / 2) * std::max(d2 - m2, 0.0);
    if (!(au - b > kClearSlack * (std::abs(au) + std::abs(b)))) return false;
  }
  return true;
}

bool filter_robot(const Vector2d& p, int i, const Vector2d& u_nom, const std::vector<Obstacle>& obstacles,
                  const ObstacleDistances& od, const SafetyDef& def, const std::vector<SafetyNeighbour>& near,
                  std::vector<HalfPlane>& rows, Vector2d& u) {
  if (nominal_holds_clearly(i, u_nom, obstacles, od, def, near)) {
    u = u_nom;  // the solver would keep it too: it moves the point only for a row it breaks
    return true;
  }
  rows.clear();
  add_wall_rows(p, i, obstacles, od, def, rows);
  add_speed_rows(def, rows);
  add_pair_rows(near, def, rows);
  if (solve_two_variable(rows.data(), static_cast<int>(rows.size()), u_nom.x(), u_nom.y(), u.x(), u.y()))
    return true;
  u.setZero();  // every row holds u = 0 (each b <= 0)
  return false;
}

void write_safety_metrics(const SafetyTotals& t, Metrics& m) {
  m.has_safety = true;
  m.safety_changed_steps = t.changed_steps;
  m.safety_correction_mean = t.changed_steps > 0 ? t.correction_sum / static_cast<double>(t.changed_steps)
                                                 : std::numeric_limits<double>::quiet_NaN();
  m.safety_correction_max = t.correction_max;
  m.safety_zeroed_steps = t.zeroed_steps;
}

void init_safety_state(int robots, SafetyState& state) {
  state.u_nom.setZero(2, robots);
  state.correction.setZero(robots);
  state.zeroed.assign(robots, 0);
}

void count_safety_step(SafetyState& state) {
  SafetyTotals& t = state.totals;
  for (Eigen::Index i = 0; i < state.correction.size(); ++i) {
    const double c = state.correction[i];
    if (c > 0) t.changed_steps++, t.correction_sum += c;
    t.correction_max = std::max(t.correction_max, c);
    t.zeroed_steps += state.zeroed[i];
  }
}

}  // namespace polywall
