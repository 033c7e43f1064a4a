// ORCA's lines for one robot (docs/model.md, "Extension: ORCA", "One robot's new velocity"): polygon edges
// first, then circles, then robots (orca.cpp). RVO2's Agent::computeNewVelocity in double precision, with
// every vector divided by a scalar multiplied by the reciprocal, as RVO2 does.
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/orca.h"

namespace polywall {

namespace {

using V2 = Eigen::Vector2d;

V2 perp(const V2& d) { return V2(-d.y(), d.x()); }
// orca_det(a - c, b - a): > 0 when c is left of the line a -> b.
double left_of(const V2& a, const V2& b, const V2& c) { return orca_det(a - c, b - a); }

// The legs of the cone from the robot past a disc of radius r round the point at a (relative): the left one
// L(a) and the right one Rt(a).
V2 left_leg(const V2& a, double a2, double r) {
  const double leg = std::sqrt(a2 - r * r);
  return V2(a.x() * leg - a.y() * r, a.x() * r + a.y() * leg) * (1.0 / a2);
}
V2 right_leg(const V2& a, double a2, double r) {
  const double leg = std::sqrt(a2 - r * r);
  return V2(a.x() * leg + a.y() * r, -a.x() * r + a.y() * leg) * (1.0 / a2);
}

// "Edges that count": squared distance from p to edge g (its vertex past an end), the edge strictly seen
// from outside.
double edge_distance_squared(const V2& p, const V2& a, const V2& b) {
  const V2 e = b - a;
  const double t = (p - a).dot(e) / e.squaredNorm();
  if (t < 0) return (p - a).squaredNorm();
  if (t > 1) return (p - b).squaredNorm();
  return (p - (a + t * e)).squaredNorm();
}

// "Edge lines", step 1: both ends of the edge (scaled by 1/tau_o) lie on the far side of a line built
// before, by at least the robot's scaled radius.
bool already_covered(const std::vector<OrcaLine>& lines, const V2& a1, const V2& a2, double ir, double r) {
  for (const OrcaLine& l : lines)
    if (orca_det(ir * a1 - l.q, l.d) - ir * r >= -kOrcaEps &&
        orca_det(ir * a2 - l.q, l.d) - ir * r >= -kOrcaEps)
      return true;
  return false;
}

// Steps 2-8 for one edge: appends its line, if it gives one.
void add_edge_line(const V2& p, const V2& v, const OrcaObstacles& o, int g, double ir, double r,
                   std::vector<OrcaLine>& lines) {
  int o1 = g, o2 = o.next[g];
  const V2 a1 = o.point[o1] - p, a2 = o.point[o2] - p;
  if (already_covered(lines, a1, a2, ir, r)) return;
  const double d1 = a1.squaredNorm(), d2 = a2.squaredNorm(), r2 = r * r;
  const V2 e = o.point[o2] - o.point[o1];
  const double s = (-a1).dot(e) / e.squaredNorm();
  const double dline = (-a1 - s * e).squaredNorm();
  // Step 3, collision now: the cut-off of one step, no horizon.
  if (s < 0 && d1 <= r2) {
    if (o.convex[o1]) lines.push_back({V2::Zero(), orca_normalized(perp(a1))});
    return;
  }
  if (s > 1 && d2 <= r2) {
    if (o.convex[o2] && orca_det(a2, o.dir[o2]) >= 0)
      lines.push_back({V2::Zero(), orca_normalized(perp(a2))});
    return;
  }
  if (s >= 0 && s <= 1 && dline <= r2) {
    lines.push_back({V2::Zero(), -o.dir[o1]});
    return;
  }
  // Step 4, the legs.
  V2 left, right;
  if (s < 0 && dline <= r2) {  // seen obliquely, from the left: both legs from vertex o1
    if (!o.convex[o1]) return;
    o2 = o1;
    left = left_leg(a1, d1, r);
    right = right_leg(a1, d1, r);
  } else if (s > 1 && dline <= r2) {  // from the right: both from o2
    if (!o.convex[o2]) return;
    o1 = o2;
    left = left_leg(a2, d2, r);
    right = right_leg(a2, d2, r);
  } else {
    left = o.convex[o1] ? left_leg(a1, d1, r) : V2(-o.dir[o1]);
    right = o.convex[o2] ? right_leg(a2, d2, r) : V2(o.dir[o1]);
  }
  // Step 5, a leg at a convex vertex must not point into the neighbouring edge: it becomes that edge's.
  bool left_foreign = false, right_foreign = false;
  const V2 back = -o.dir[o.prev[o1]];
  if (o.convex[o1] && orca_det(left, back) >= 0) {
    left = back;
    left_foreign = true;
  }
  if (o.convex[o2] && orca_det(right, o.dir[o2]) <= 0) {
    right = o.dir[o2];
    right_foreign = true;
  }
  // Steps 6-8, the cut-off segment between the scaled vertices and the legs from them.
  const V2 lc = ir * (o.point[o1] - p), rc = ir * (o.point[o2] - p), w = rc - lc;
  const bool same = o1 == o2;
  const double t = same ? 0.5 : (v - lc).dot(w) / w.squaredNorm();
  const double tl = (v - lc).dot(left), tr = (v - rc).dot(right);
  const double rir = r * ir;
  if ((t < 0 && tl < 0) || (same && tl < 0 && tr < 0)) {
    const V2 u = orca_normalized(v - lc);
    lines.push_back({lc + rir * u, V2(u.y(), -u.x())});
    return;
  }
  if (t > 1 && tr < 0) {
    const V2 u = orca_normalized(v - rc);
    lines.push_back({rc + rir * u, V2(u.y(), -u.x())});
    return;
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double dc = (t < 0 || t > 1 || same) ? inf : (v - (lc + t * w)).squaredNorm();
  const double dl = tl < 0 ? inf : (v - (lc + tl * left)).squaredNorm();
  const double dr = tr < 0 ? inf : (v - (rc + tr * right)).squaredNorm();
  if (dc <= dl && dc <= dr) {
    const V2 d = -o.dir[o1];
    lines.push_back({lc + rir * perp(d), d});
  } else if (dl <= dr) {
    if (left_foreign) return;
    lines.push_back({lc + rir * perp(left), left});
  } else {
    if (right_foreign) return;
    const V2 d = -right;
    lines.push_back({rc + rir * perp(d), d});
  }
}

// Orders (key, index) pairs by key, then index: the lists are a handful long.
void insertion_sort(std::vector<std::pair<double, int>>& a) {
  for (size_t i = 1; i < a.size(); ++i)
    for (size_t j = i; j > 0 && a[j] < a[j - 1]; --j) std::swap(a[j], a[j - 1]);
}

}  // namespace

void add_orca_edge_lines(const V2& p, const V2& v, const OrcaObstacles& o, const OrcaDef& def,
                         OrcaScratch& scratch) {
  const double r = def.radius;
  const double range = def.time_horizon_obst * def.max_speed + r, range2 = range * range;
  scratch.edges.clear();
  for (size_t k = 0; k < o.poly_first.size(); ++k) {
    // No edge is nearer than its polygon's box: a robot out of reach of the box skips them all.
    const V2 out = (o.box_lo[k] - p).cwiseMax(p - o.box_hi[k]).cwiseMax(0.0);
    if (out.squaredNorm() >= range2) continue;
    for (int g = o.poly_first[k]; g < o.poly_first[k] + o.poly_count[k]; ++g) {
      const V2& a = o.point[g];
      const V2& b = o.point[o.next[g]];
      if (!(left_of(a, b, p) < 0)) continue;  // on the inner side, or on the edge's line
      const double d2 = edge_distance_squared(p, a, b);
      if (d2 < range2) scratch.edges.push_back({d2, g});
    }
  }
  insertion_sort(scratch.edges);
  const double ir = 1.0 / def.time_horizon_obst;
  for (const auto& [d2, g] : scratch.edges) add_edge_line(p, v, o, g, ir, r, scratch.lines);
}

void add_orca_circle_lines(const V2& p, const V2& v, const OrcaObstacles& o, const OrcaDef& def,
                           OrcaScratch& scratch) {
  const double range = def.time_horizon_obst * def.max_speed + def.radius;
  scratch.circles.clear();
  for (size_t c = 0; c < o.circle_center.size(); ++c) {
    // Far beyond reach by the squared distance (with a margin far above rounding), no square root needed;
    // nearer, the rule's own test decides.
    const double d2 = (o.circle_center[c] - p).squaredNorm(), far = range + o.circle_radius[c];
    if (d2 > 1.0000001 * far * far) continue;
    const double s = std::sqrt(d2) - o.circle_radius[c];
    if (s < range) scratch.circles.push_back({s, static_cast<int>(c)});
  }
  insertion_sort(scratch.circles);  // circles are in file order, so c orders as the obstacle index does
  const double ir = 1.0 / def.time_horizon_obst;
  for (const auto& [s, c] : scratch.circles)
    scratch.lines.push_back(
        orca_pair_line(v, o.circle_center[c] - p, v, o.circle_radius[c] + def.radius, ir, 1.0));
}

}  // namespace polywall
