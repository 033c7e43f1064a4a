#include "sim/liveness.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "sim/forces.h"
#include "sim/navigation_field.h"
#include "sim/safety.h"

namespace polywall {

using Eigen::Matrix2Xd;
using Eigen::Vector2d;

namespace {

// A tangent whose share along the goal direction is below this does not say which side is down the
// field: the robot takes the fixed hand (+1, left of the row's normal), the same for every robot, so that a
// jam turns into a circulation rather than two streams that meet.
constexpr double kSideSlack = 0.05;
// A single row's cone is a ray: the nominal input lies in it when its sideways part is rounding.
constexpr double kRaySlack = 1e-9;
// The cone test holds for this many steps running before it counts: one step in the cone is what a robot
// in a moving queue sees whenever its front neighbour's half of a pair row stops it for that step.
constexpr int kConeSteps = 10;

// Section 3.2's pull along +x for robot i at p, signed.
double goal_pull(const LivenessContext& ctx, const Vector2d& p, int i) {
  return goal_pull(*ctx.control, p.x(), (*ctx.x_goal)[i]);
}

// The unit direction the robot's goal term pulls along: the field's (blended) direction where it bends the
// goal term, else +x; flipped when the robot is past its goal.
Vector2d goal_direction(const LivenessContext& ctx, const Vector2d& p, int i) {
  Vector2d d(1, 0);
  if (ctx.field) field_direction(*ctx.field, p.x(), p.y(), d.x(), d.y());
  return goal_pull(ctx, p, i) < 0 ? Vector2d(-d) : d;
}

// Whether -v lies in the cone of the unit normals n[0..count) (the filter's answer is then u = 0 at the
// margins): for two rows, -v = l1 n1 + l2 n2 with l1, l2 >= 0 (two cross products); for one, -v along n1.
bool nominal_in_cone(const Vector2d& v, const double* n, int count) {
  const auto cross = [](double ax, double ay, double bx, double by) { return ax * by - ay * bx; };
  if (count == 1)
    return v.x() * n[0] + v.y() * n[1] < 0 &&
           std::abs(cross(n[0], n[1], v.x(), v.y())) <= kRaySlack * v.norm();
  if (count < 2) return false;
  const double c = cross(n[0], n[1], n[2], n[3]);
  if (!(std::abs(c) > kRaySlack)) return false;  // parallel rows: a one-row cone, read by the window test
  const double l1 = cross(-v.x(), -v.y(), n[2], n[3]) / c, l2 = cross(n[0], n[1], -v.x(), -v.y()) / c;
  return l1 >= 0 && l2 >= 0;
}

// What an active row is for, from its key (sim/safety.h): a neighbour's pair row, a wall's, or the speed
// octagon's (which no escape turns along).
enum class RowKind { pair, wall, speed };
RowKind row_kind(int key) {
  return key >= 0 ? RowKind::pair : key >= kSpeedKey + kSpeedRows ? RowKind::wall : RowKind::speed;
}

// Of the rows the robot's answer lay on, the most binding: the wall row if one is active (a wall is what
// holds a robot that its neighbours could slide past), else the pair row the filter's correction leaned on
// most (the largest component along its normal). -1 when neither.
int binding_row(const SafetyState& f, int i, const Vector2d& correction) {
  int best = -1;
  double most = -1;
  bool wall = false;
  for (int w = 0; w < f.active_count[i]; ++w) {
    const RowKind kind = row_kind(f.active_key[2 * static_cast<size_t>(i) + w]);
    if (kind == RowKind::speed || (wall && kind == RowKind::pair)) continue;
    const double lean =
        correction.x() * f.active_normal(2 * w, i) + correction.y() * f.active_normal(2 * w + 1, i);
    if ((kind == RowKind::wall && !wall) || lean > most) most = lean, best = w, wall = kind == RowKind::wall;
  }
  return best;
}

// The rules, one function each (docs/model.md, "Extension: liveness": the rules).

// (a) field: the goal term follows the field's descent with weight 1 instead of its blend.
Vector2d field_rule(const LivenessContext& ctx, const Vector2d& p, int i, const Vector2d& u_nom) {
  Vector2d descent;
  if (!ctx.field || !field_descent(*ctx.field, p.x(), p.y(), descent.x(), descent.y())) return u_nom;
  const double pull = goal_pull(ctx, p, i);
  Vector2d used(1, 0);  // the direction the method's goal term took (add_guided_goal_input)
  field_direction(*ctx.field, p.x(), p.y(), used.x(), used.y());
  return u_nom + std::abs(pull) * descent - pull * used;
}

// (b) tangent: along the held escape heading, at the nominal input's size or the goal pull's if that is
// larger: a robot pinned at a wall, or in a cup's corner, is often pinned because its terms nearly cancel,
// and at that small size it crawls along the wall and is pushed back at the hold's end.
Vector2d tangent_rule(const Vector2d& u_nom, double pull, const Vector2d& heading) {
  return std::max(u_nom.norm(), std::abs(pull)) * heading;
}

// (c) yield: where the binding row is a pair whose partner lies ahead (downstream), the forward part of
// the nominal input scaled by `keep`, its sideways part kept.
Vector2d yield_rule(const Vector2d& u_nom, const Vector2d& normal, bool pair, const Vector2d& d,
                    double keep) {
  const double forward = u_nom.dot(d);
  if (!pair || normal.dot(d) >= 0 || forward <= 0) return u_nom;
  return u_nom - (1 - keep) * forward * d;
}

// splitmix64: a robot's own random number for a step, the same whatever thread draws it.
double unit_random(uint64_t robot, uint64_t step) {
  uint64_t z = robot * 0x9E3779B97F4A7C15ull + step * 0xBF58476D1CE4E5B9ull + 0x94D049BB133111EBull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// (d) noise: a random direction of size `share` |u_nom| added, as RVO2's examples add to the preferred
// velocity.
Vector2d noise_rule(const Vector2d& u_nom, int i, int step, double share) {
  const double angle =
      2 * 3.14159265358979323846 * unit_random(static_cast<uint64_t>(i), static_cast<uint64_t>(step));
  return u_nom + share * u_nom.norm() * Vector2d(std::cos(angle), std::sin(angle));
}

// Whether the robot's own nominal input would pass every wall within wall_range unchanged (the filter's wall
// rows, docs/model.md): a wall escape is over when the wall no longer holds what the method asks for.
bool walls_let_pass(const LivenessContext& ctx, int i, const Vector2d& u_nom) {
  if (!ctx.obstacles) return true;
  const ObstacleDistances& od = *ctx.obstacles;
  const SafetyDef& def = ctx.control->safety;
  for (Eigen::Index k = 0; k < od.s.rows(); ++k) {
    const double s = od.s(k, i);
    if (s < 0 || s >= def.wall_range) continue;
    if (od.n[k].col(i).dot(u_nom) < -def.gamma * std::max(s - def.wall_margin, 0.0)) return false;
  }
  return true;
}

// Whether an obstacle lies within the filter's wall_range of robot i.
bool near_wall(const LivenessContext& ctx, int i) {
  if (!ctx.obstacles) return false;
  const ObstacleDistances& od = *ctx.obstacles;
  for (Eigen::Index k = 0; k < od.s.rows(); ++k)
    if (od.s(k, i) < ctx.control->safety.wall_range) return true;
  return false;
}

// The outward normal of the nearest obstacle whose distance is exact (sim/forces.h), else -d.
Vector2d nearest_wall_normal(const LivenessContext& ctx, int i, const Vector2d& d) {
  Vector2d n = -d;
  if (!ctx.obstacles) return n;
  const ObstacleDistances& od = *ctx.obstacles;
  double least = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < od.s.rows(); ++k)
    if (od.s(k, i) < least && od.n[k].col(i).squaredNorm() > 0) least = od.s(k, i), n = od.n[k].col(i);
  return n;
}

void open_window(const Vector2d& p, int i, LivenessState& s) {
  s.anchor.col(i) = p;
  s.since[i] = 0;
}

// The escape's heading from the binding row's normal n: its tangent on the robot's side.
Vector2d tangent_of(const Vector2d& n, int side) { return side * Vector2d(-n.y(), n.x()); }

// (b') tangent, for a robot its own terms hold: its nominal input is small (that is the balance), so the
// escape takes the goal pull's size (or the input's, if larger): along the nearest wall's tangent on its
// side where a wall lies within wall_range, else down the field (its descent with weight 1), else along d.
Vector2d balanced_escape(const LivenessContext& ctx, const Vector2d& p, int i, const Vector2d& u_nom,
                         const Vector2d& normal, int side) {
  const double pull = goal_pull(ctx, p, i);
  if (near_wall(ctx, i)) return tangent_rule(u_nom, pull, tangent_of(normal, side));
  Vector2d down = goal_direction(ctx, p, i);
  if (ctx.field) field_descent(*ctx.field, p.x(), p.y(), down.x(), down.y());
  return tangent_rule(u_nom, pull, down);
}

// Detection and judgement for robot i at p, from the step before.
void update_robot(const LivenessContext& ctx, const LivenessDef& def, const Vector2d& p, int i,
                  const Vector2d& own_nominal, const SafetyState& f, LivenessState& s) {
  const Vector2d move = p - s.previous.col(i);
  s.previous.col(i) = p;
  const int since = ++s.since[i];
  const bool window_done = since >= def.window;
  // Most robots, most steps: free, no row active, the window still open. Nothing to measure.
  if (s.side[i] == 0 && f.active_count[i] == 0 && !window_done) {
    s.held[i] = 0;
    return;
  }
  const Vector2d u_nom = f.u_nom.col(i);
  const int w = binding_row(f, i, move - u_nom);
  // In an escape only a wall row turns the heading (it follows the wall round, on its hand): a neighbour
  // met on the way would turn it back along the column it came from.
  const bool pair_row = w >= 0 && f.active_key[2 * static_cast<size_t>(i) + w] >= 0;
  if (w >= 0 && (s.side[i] == 0 || !pair_row)) {
    s.normal.col(i) = Vector2d(f.active_normal(2 * w, i), f.active_normal(2 * w + 1, i));
    if (s.side[i] == 0) s.cause[i] = pair_row ? kHeldByPair : kHeldByWall;
  }
  const bool past = p.x() >= ctx.clear_x;  // docs/model.md, "Past the obstacles"
  // The window's judgement, measured only where it is read (at the end of a window or a hold, or on
  // detection): most steps of a robot in an escape or with an active row read none of it.
  struct Judgement {
    Vector2d d;  // the goal direction
    bool progressed, still;
  };
  const auto judge = [&] {
    const Vector2d d = goal_direction(ctx, p, i);
    // What the goal pull alone would carry it over the window, unobstructed (the pull changes slowly).
    const double pulled = since * std::abs(goal_pull(ctx, p, i));
    const Vector2d travel = p - s.anchor.col(i);
    // Still: it moved, in any direction, less than the progress asked of it; a robot that slides along a
    // wall or moves in a queue is on its way and is left alone.
    return Judgement{d, travel.dot(d) >= def.progress * pulled, travel.norm() < def.progress * pulled};
  };
  if (s.side[i] != 0) {  // in an escape: judge it at the end of its hold
    if (past || (s.cause[i] == kHeldByWall && walls_let_pass(ctx, i, own_nominal))) {
      s.side[i] = 0;
      open_window(p, i, s);
      return;
    }
    if (--s.timer[i] > 0) return;
    const auto [d, progressed, still] = judge();
    if (progressed || s.flips[i] >= def.flips) {
      s.side[i] = 0;  // out, or given up: the detection may find it again
    } else {
      s.flips[i]++;
      s.timer[i] = def.hold;
      if (still) s.side[i] = static_cast<signed char>(-s.side[i]);  // that side is shut too: the other hand
    }
    open_window(p, i, s);
    return;
  }
  // The filter removed most of its nominal input at this step.
  const bool removed = move.squaredNorm() < (1 - def.removed) * (1 - def.removed) * u_nom.squaredNorm();
  // In the cone, and held there: a robot whose nominal input lies in the cone but that still moves (ORCA's
  // robots, whose input already gives way to the neighbour ahead, follow it at the filter's margin) is in a
  // moving column, not a deadlock.
  s.held[i] = f.active_count[i] > 0 && removed &&
                      nominal_in_cone(u_nom, f.active_normal.col(i).data(), f.active_count[i])
                  ? s.held[i] + 1
                  : 0;
  // A robot held by its neighbours alone is in a queue, which moves once its front does: only a wall row
  // makes it a deadlock, or a single neighbour met head-on (its one row's cone is the line between them).
  const bool wall = w >= 0 && !pair_row;
  const bool head_on = pair_row && f.active_count[i] == 1;
  const Judgement j = window_done ? judge() : Judgement{};
  const bool held =
      (wall || head_on) && (s.held[i] >= kConeSteps || (wall && window_done && j.still && removed));
  // Lagging: its windows ended without progress down the field `lag` times running, whatever holds it (its
  // own terms balance it, and no filter row sees that: field-12's saddles, eq. 25's push from a centre).
  // Five windows by default, because a robot that waits one window at a vertex of the paper's obstacles
  // then goes on round it, and an escape there widens its detour by up to 1.3% (docs/liveness.md).
  if (window_done) s.lag[i] = j.progressed ? 0 : s.lag[i] + 1;
  const bool balanced = window_done && s.lag[i] >= def.lag;
  const bool deadlocked = !past && (held || balanced);
  if (window_done || deadlocked) open_window(p, i, s);
  if (!deadlocked) return;
  const Vector2d d = window_done ? j.d : goal_direction(ctx, p, i);
  if (!held) {  // the escape's tangent along the nearest wall, or across the goal direction
    s.cause[i] = kBalanced;
    s.normal.col(i) = nearest_wall_normal(ctx, i, d);
  }
  const double down = tangent_of(s.normal.col(i), 1).dot(d);
  s.side[i] = static_cast<signed char>(std::abs(down) > kSideSlack && down < 0 ? -1 : 1);
  s.timer[i] = def.hold;
  s.flips[i] = 0;
  s.held[i] = 0;
  s.lag[i] = 0;
  s.ever[i] = 1;
}

}  // namespace

void init_liveness_state(const Matrix2Xd& p, LivenessState& s) {
  const Eigen::Index n = p.cols();
  s.anchor = p;
  s.previous = p;
  s.since.assign(n, 0);
  s.held.assign(n, 0);
  s.lag.assign(n, 0);
  s.side.assign(n, 0);
  s.timer.assign(n, 0);
  s.flips.assign(n, 0);
  s.normal.setZero(2, n);
  s.cause.assign(n, kHeldByWall);
  s.ever.assign(n, 0);
  s.deadlock_steps = 0;
}

void apply_liveness(const LivenessContext& ctx, const Matrix2Xd& p, int step, const SafetyState& filter,
                    Matrix2Xd& u, LivenessState& s, RobotRange r) {
  const LivenessDef& def = ctx.control->liveness;
  for (int i = r.lo; i < r.hi; ++i) {
    const Vector2d pi = p.col(i);
    const Vector2d u_nom = u.col(i);
    if (step > 0) update_robot(ctx, def, pi, i, u_nom, filter, s);
    if (s.side[i] == 0) continue;
    switch (def.rule) {
      case LivenessRule::field:
        u.col(i) = field_rule(ctx, pi, i, u_nom);
        break;
      case LivenessRule::tangent:
        u.col(i) = s.cause[i] == kBalanced
                       ? balanced_escape(ctx, pi, i, u_nom, s.normal.col(i), s.side[i])
                       : tangent_rule(u_nom, goal_pull(ctx, pi, i), tangent_of(s.normal.col(i), s.side[i]));
        break;
      case LivenessRule::yield:
        u.col(i) = yield_rule(u_nom, s.normal.col(i), s.cause[i] == kHeldByPair, goal_direction(ctx, pi, i),
                              def.yield);
        break;
      case LivenessRule::noise:
        u.col(i) = noise_rule(u_nom, i, step, def.noise);
        break;
      case LivenessRule::none:
        break;
    }
  }
}

void count_liveness_step(LivenessState& s) {
  for (const signed char side : s.side) s.deadlock_steps += side != 0;
}

void write_liveness_metrics(const LivenessState& s, const Matrix2Xd& final_positions, double clear_x,
                            Metrics& m) {
  m.has_liveness = true;
  m.liveness_deadlock_steps = s.deadlock_steps;
  m.liveness_deadlocked_robots = m.liveness_escaped_robots = 0;
  for (Eigen::Index i = 0; i < final_positions.cols(); ++i) {
    if (!s.ever[i]) continue;
    m.liveness_deadlocked_robots++;
    m.liveness_escaped_robots += final_positions(0, i) >= clear_x;
  }
}

}  // namespace polywall
