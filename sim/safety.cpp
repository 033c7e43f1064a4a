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

void RowBuffer::grow(int size) {
  rows.resize(static_cast<size_t>(size));
  keys.resize(static_cast<size_t>(size));
}

int wall_rows(const Vector2d& p, int i, const std::vector<Obstacle>& obstacles, const ObstacleDistances& od,
              const SafetyDef& def, RowBuffer& buffer) {
  int count = 0, edge_key = -1;  // -1 - e for edge e of all the obstacles
  for (size_t k = 0; k < obstacles.size(); ++k) {
    const Obstacle& o = obstacles[k];
    const int edges = o.type == ObstacleType::circle ? 1 : static_cast<int>(o.vertices.size());
    const int first_key = edge_key;
    edge_key -= edges;
    const double s = od.s(static_cast<Eigen::Index>(k), i);
    // Inside, no row: the wall law pushes the robot out (a start inside is an input error). Every edge of a
    // polygon is at least s away, so a robot at wall_range or beyond has none within it.
    if (s < 0 || s >= def.wall_range) continue;
    buffer.make_room(count, edges);
    if (o.type == ObstacleType::circle) {
      const Vector2d a = (p - o.center).normalized();
      buffer.rows[count] = {a.x(), a.y(), -def.gamma * std::max(s - def.wall_margin, 0.0)};
      buffer.keys[count++] = first_key;
      continue;
    }
    const auto& v = o.vertices;
    for (int e = 0, n = edges; e < n; ++e) {
      const Vector2d edge = v[e + 1 == n ? 0 : e + 1] - v[e];
      const double t = std::clamp((p - v[e]).dot(edge) / edge.squaredNorm(), 0.0, 1.0);
      const Vector2d away = p - (v[e] + t * edge);
      const double d = away.norm();
      if (!(d > 0 && d < def.wall_range)) continue;
      buffer.rows[count] = {away.x() / d, away.y() / d, -def.gamma * std::max(d - def.wall_margin, 0.0)};
      buffer.keys[count++] = first_key - e;
    }
  }
  return count;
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

double speed_radius(const SafetyDef& def) { return def.max_step * kOctagon.inner; }

void speed_rows(const SafetyDef& def, RowBuffer& buffer, int at) {
  buffer.make_room(at, kSpeedRows);
  const double b = -speed_radius(def);
  for (int q = 0; q < kSpeedRows; ++q) {
    buffer.rows[at + q] = {kOctagon.ax[q], kOctagon.ay[q], b};
    buffer.keys[at + q] = kSpeedKey + q;
  }
}

// A robot whose candidates were mostly beyond pair_range the step before (an open formation: about one in
// twenty on the paper's diamond) rejects them on a branch the predictor gets right; for a packed robot
// (about half within range) the branch is a coin toss and a miss costs more than writing every candidate
// and keeping those within range. Either way, the same rows.
constexpr int kOpenShare = 4;  // within range: fewer than one in this many

int pair_list_rows(const PairList& list, int i, const SafetyDef& def, RowBuffer& buffer, int at,
                   int rows_before) {
  const double r2 = def.pair_range * def.pair_range;
  const double *xs = list.xs.data() + list.pad, *ys = list.ys.data() + list.pad;
  const double xi = xs[i], yi = ys[i];
  const int from = list.near_start[i], to = list.near_start[i + 1];  // in increasing partner order
  buffer.make_room(at, to - from);
  HalfPlane* const rows = buffer.rows.data() + at;
  int* const keys = buffer.keys.data() + at;
  int kept = 0;
  if (kOpenShare * rows_before < to - from) {
    for (int t = from; t < to; ++t) {
      const int j = list.near[t];
      const double dx = xi - xs[j], dy = yi - ys[j];
      if (dx * dx + dy * dy < r2) rows[kept] = pair_row(dx, dy, def), keys[kept++] = j;
    }
    return kept;
  }
  for (int t = from; t < to; ++t) {
    const int j = list.near[t];
    const double dx = xi - xs[j], dy = yi - ys[j];
    rows[kept] = {dx, dy, static_cast<double>(j)};  // the row's place holds j until the row is made
    kept += dx * dx + dy * dy < r2;
  }
  for (int k = 0; k < kept; ++k) {
    keys[k] = static_cast<int>(rows[k].b);
    rows[k] = pair_row(rows[k].ax, rows[k].ay, def);
  }
  return kept;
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

int table_rows(const Matrix2Xd& p, const SafetyPairs& table, int i, const SafetyDef& def, RowBuffer& buffer,
               int at) {
  const int from = table.row_start[i], to = table.row_start[i + 1];
  buffer.make_room(at, to - from);
  for (int t = from; t < to; ++t) {
    const int j = table.partner[t];
    buffer.rows[at + t - from] = pair_row(p(0, i) - p(0, j), p(1, i) - p(1, j), def);
    buffer.keys[at + t - from] = j;
  }
  return to - from;
}

WorkingSet rows_with_keys(const RowBuffer& buffer, int walls_and_speed, int count, const int* keys,
                          int size) {
  WorkingSet set;
  const int* const row_keys = buffer.keys.data();
  for (int w = 0; w < size; ++w) {
    // A pair among the pair rows, in increasing partner order; a wall or speed row among the first rows.
    const int* const from = keys[w] >= 0 ? row_keys + walls_and_speed : row_keys;
    const int* const to = keys[w] >= 0 ? row_keys + count : row_keys + walls_and_speed;
    const int* const found =
        keys[w] >= 0 ? std::lower_bound(from, to, keys[w]) : std::find(from, to, keys[w]);
    if (found != to && *found == keys[w]) set.rows[set.size++] = static_cast<int>(found - row_keys);
  }
  return set;
}

bool nominal_holds_clearly(const Vector2d& u_nom, const SafetyDef& def, const HalfPlane* pairs, int count) {
  // Inside the octagon's inscribed circle, with room to spare for the rows' rounding.
  const double inner = speed_radius(def) * (1 - kClearSlack);
  if (!(u_nom.squaredNorm() < inner * inner)) return false;
  for (int k = 0; k < count; ++k) {
    const double au = pairs[k].ax * u_nom.x() + pairs[k].ay * u_nom.y(), b = pairs[k].b;
    if (!(au - b > kClearSlack * (std::abs(au) + std::abs(b)))) return false;
  }
  return true;
}

void write_safety_metrics(const SafetyTotals& t, Metrics& m) {
  m.has_safety = true;
  m.safety_changed_steps = t.changed_steps;
  m.safety_correction_mean = t.changed_steps > 0 ? t.correction_sum / static_cast<double>(t.changed_steps)
                                                 : std::numeric_limits<double>::quiet_NaN();
  m.safety_correction_max = t.correction_max;
  m.safety_zeroed_steps = t.zeroed_steps;
}

void keep_active_rows(const RowBuffer& buffer, const WorkingSet& set, int i, SafetyState& state) {
  const int kept = std::min(set.size, 2);
  for (int w = 0; w < kept; ++w) {
    const HalfPlane& r = buffer.rows[set.rows[w]];
    const double norm = std::hypot(r.ax, r.ay);
    state.active_normal(2 * w, i) = r.ax / norm;
    state.active_normal(2 * w + 1, i) = r.ay / norm;
    state.active_key[2 * static_cast<size_t>(i) + w] = buffer.keys[set.rows[w]];
  }
  state.active_count[i] = static_cast<unsigned char>(kept);
}

void init_safety_state(int robots, SafetyState& state, bool keep_rows) {
  state.keep_rows = keep_rows;
  if (keep_rows) {
    state.active_normal.setZero(4, robots);
    state.active_key.assign(2 * static_cast<size_t>(robots), 0);
    state.active_count.assign(robots, 0);
  }
  state.u_nom.setZero(2, robots);
  state.on_keys.assign(static_cast<size_t>(robots) * kWorkingRows, 0);
  state.on_count.assign(robots, 0);
  state.pair_rows.assign(robots, 0);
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
