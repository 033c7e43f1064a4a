// The safety filter's rows and step (sim/safety.h): a case worked out by hand, and the guarantee of
// docs/model.md ("Why it holds") as a property over random crowds and walls.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "scenario/geometry.h"
#include "sim/forces.h"
#include "sim/safety.h"

namespace {

using namespace polywall;
using Eigen::Matrix2Xd;
using Eigen::Vector2d;

constexpr double kTol = 1e-12;  // docs/model.md: margins hold up to rounding

SafetyDef barrier() {
  SafetyDef d;  // docs/model.md's defaults for r = 0.1, d* = 1
  d.filter = SafetyFilter::barrier;
  return d;
}

Obstacle box(Vector2d lo, Vector2d hi) {
  Obstacle o;
  o.vertices = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  return o;
}

// Robot i's pair rows, by looking at every robot, in increasing partner order.
int all_pair_rows(const Matrix2Xd& p, int i, const SafetyDef& def, RowBuffer& buffer, int at) {
  int count = 0;
  for (int j = 0; j < p.cols(); ++j) {
    if (j == i || !((p.col(i) - p.col(j)).norm() < def.pair_range)) continue;
    buffer.make_room(at + count, 1);
    buffer.rows[at + count] = pair_row(p(0, i) - p(0, j), p(1, i) - p(1, j), def);
    buffer.keys[at + count++] = j;
  }
  return count;
}

// Every robot's filtered input; `memory` carries what the filter keeps from one step to the next (a fresh
// one when null).
Matrix2Xd filter_all(const Matrix2Xd& p, const Matrix2Xd& u_nom, const std::vector<Obstacle>& obstacles,
                     const SafetyDef& def, int* zeroed = nullptr, SafetyState* memory = nullptr) {
  ObstacleDistances od;
  compute_obstacle_distances(p, obstacles, od);
  Matrix2Xd u(2, p.cols());
  RowBuffer buffer;
  SafetyState fresh;
  if (!memory) init_safety_state(static_cast<int>(p.cols()), fresh);
  SafetyState& state = memory ? *memory : fresh;
  const auto pairs = [&](int i, RowBuffer& rows, int at, int) { return all_pair_rows(p, i, def, rows, at); };
  for (int i = 0; i < p.cols(); ++i) {
    Vector2d out;
    const bool ok = filter_robot(p.col(i), i, u_nom.col(i), obstacles, od, def, pairs, buffer, state, out);
    if (!ok && zeroed) ++*zeroed;
    u.col(i) = out;
  }
  return u;
}

// Three robots at the pair margin's edge of one another and of a wall, worked out by hand with
// docs/model.md's defaults (gamma 0.3, pair_margin 0.22, wall_margin 0.12, ranges 1, max_step 0.39). The wall
// is the top edge y = 0 of a box; A sits at the wall margin, C at the pair margin above A, B 0.5 to A's
// right.
//
// A (0, 0.12), u_nom (0.1, 0.2). Wall: a = (0, 1), b = -0.3 max(0.12 - 0.12, 0) = 0, so u_y >= 0.
//   B: a = 2 (-0.5, 0), b = -0.15 (0.25 - 0.0484) = -0.03024, so u_x <= 0.03024.
//   C: a = 2 (0, -0.22), b = -0.15 max(0.0484 - 0.0484, 0) = 0, so u_y <= 0.
//   Hence u_A = (0.03024, 0): pinned against the wall and C, and slowed towards B.
// C (0, 0.34), u_nom (0.2, -0.3). Wall: u_y >= -0.3 (0.34 - 0.12) = -0.066. A: u_y >= 0.
//   B: a = 2 (-0.5, 0.22), b = -0.15 (0.2984 - 0.0484) = -0.0375: u_x - 0.44 u_y <= 0.0375.
//   The projection of u_nom onto B's line has u_y < 0, so the optimum is the vertex with A's line:
//   u_C = (0.0375, 0).
// B (0.5, 0.12), u_nom (-0.05, 0), worked out below.
TEST(SafetyFilter, ThreeRobotsAtTheMarginAndOneWall) {
  const std::vector<Obstacle> wall = {box({-10, -10}, {10, 0})};
  Matrix2Xd p(2, 3), u_nom(2, 3);
  p << 0, 0.5, 0, 0.12, 0.12, 0.34;
  u_nom << 0.1, -0.05, 0.2, 0.2, 0.0, -0.3;
  const Matrix2Xd u = filter_all(p, u_nom, wall, barrier());
  EXPECT_NEAR(u(0, 0), 0.03024, 1e-15);
  EXPECT_NEAR(u(1, 0), 0.0, 1e-15);
  // B (0.5, 0.12): wall u_y >= -0.3 (0.12 - 0.12) = 0; A: a = 2 (0.5, 0), b = -0.03024: u_x >= -0.03024;
  //   C: a = 2 (0.5, -0.22), b = -0.0375: u_x - 0.44 u_y >= -0.0375. u_nom (-0.05, 0) breaks A's row:
  //   on u_x = -0.03024 the nearest point to u_nom is (-0.03024, 0), which holds the wall's and C's rows.
  EXPECT_NEAR(u(0, 1), -0.03024, 1e-15);
  EXPECT_NEAR(u(1, 1), 0.0, 1e-15);
  EXPECT_NEAR(u(0, 2), 0.0375, 1e-15);
  EXPECT_NEAR(u(1, 2), 0.0, 1e-15);
}

// The rows docs/model.md lists, in its order: walls, the speed octagon, pairs.
TEST(SafetyFilter, RowsInModelOrder) {
  const std::vector<Obstacle> wall = {box({-10, -10}, {10, 0})};
  Matrix2Xd p(2, 1);
  p << 0, 0.5;
  ObstacleDistances od;
  compute_obstacle_distances(p, wall, od);
  RowBuffer buffer;
  const SafetyDef def = barrier();
  ASSERT_EQ(wall_rows(p.col(0), 0, wall, od, def, buffer), 1);  // the top edge only: the others are 10 away
  EXPECT_DOUBLE_EQ(buffer.rows[0].ay, 1.0);
  EXPECT_DOUBLE_EQ(buffer.rows[0].b, -0.3 * (0.5 - 0.12));
  EXPECT_EQ(buffer.keys[0], -1 - 2);  // the box's third edge, from (10, 0) to (-10, 0)
  speed_rows(def, buffer, 1);
  // The octagon's corners lie on the circle |u| = max_step.
  for (int q = 1; q < 9; ++q) EXPECT_NEAR(-buffer.rows[q].b, 0.39 * std::cos(M_PI / 8), 1e-15);
  const HalfPlane pair = pair_row(0.3, -0.4, def);
  EXPECT_DOUBLE_EQ(pair.ax, 0.6);
  EXPECT_DOUBLE_EQ(pair.b, -0.15 * (0.25 - 0.22 * 0.22));
}

// A random state that holds every margin: robots scattered round a few polygons and circles, rejected
// while closer than a margin.
struct State {
  Matrix2Xd p;
  std::vector<Obstacle> obstacles;
};

State random_state(std::mt19937_64& rng, const SafetyDef& def) {
  std::uniform_real_distribution<double> unit(0, 1);
  State st;
  const int shapes = 1 + static_cast<int>(unit(rng) * 3);
  for (int k = 0; k < shapes; ++k) {
    const Vector2d c(6 * unit(rng) - 3, 6 * unit(rng) - 3);
    Obstacle o;
    if (unit(rng) < 0.3) {
      o.type = ObstacleType::circle;
      o.center = c;
      o.radius = 0.3 + unit(rng);
    } else {  // a star-shaped polygon, concave or convex
      const int n = 3 + static_cast<int>(unit(rng) * 6);
      for (int v = 0; v < n; ++v) {
        const double th = 2 * M_PI * (v + 0.3 * unit(rng)) / n, rad = 0.3 + 1.2 * unit(rng);
        o.vertices.push_back(c + rad * Vector2d(std::cos(th), std::sin(th)));
      }
      o.center = c;
    }
    st.obstacles.push_back(o);
  }
  std::vector<Vector2d> robots;
  const int want = 5 + static_cast<int>(unit(rng) * 30);
  for (int tries = 0; tries < 2000 && static_cast<int>(robots.size()) < want; ++tries) {
    // Mostly just outside the margins, where the filter has work to do.
    const Vector2d q(8 * unit(rng) - 4, 8 * unit(rng) - 4);
    bool ok = true;
    for (const auto& o : st.obstacles) ok = ok && signed_distance(o, q).s >= def.wall_margin;
    for (const auto& r : robots) ok = ok && (r - q).norm() >= def.pair_margin;
    if (ok) robots.push_back(q);
  }
  st.p.resize(2, static_cast<int>(robots.size()));
  for (size_t i = 0; i < robots.size(); ++i) st.p.col(static_cast<int>(i)) = robots[i];
  return st;
}

// One filtered step from a state that holds every margin holds them too, whatever the nominal input: the
// method's own obstacle term, made far too strong, plus a random push up to 1 (beyond max_step).
void check_guarantee(Method method) {
  std::mt19937_64 rng(method == Method::potential ? 7 : 11);
  std::uniform_real_distribution<double> unit(0, 1);
  const SafetyDef def = barrier();
  int states = 0, corrected = 0, zeroed = 0;
  for (; states < 10'000; ++states) {
    const State st = random_state(rng, def);
    const int n = static_cast<int>(st.p.cols());
    Matrix2Xd u_nom = Matrix2Xd::Zero(2, n);
    if (method == Method::polygon_wall) {
      ObstacleDistances od;
      compute_obstacle_distances(st.p, st.obstacles, od);
      add_polygon_wall_input(od, PolygonWallDef{-2.0, 1.0}, u_nom);  // k_w < 0: pulled into the walls
    } else {
      add_potential_input(st.p, st.obstacles, PotentialDef{}, -0.05, 0.1, u_nom);  // drawn to the centres
    }
    for (int i = 0; i < n; ++i) {
      const double th = 2 * M_PI * unit(rng), len = unit(rng);
      u_nom.col(i) += len * Vector2d(std::cos(th), std::sin(th));
    }
    const Matrix2Xd u = filter_all(st.p, u_nom, st.obstacles, def, &zeroed);
    corrected += (u - u_nom).colwise().norm().maxCoeff() > 0;
    const Matrix2Xd next = st.p + u;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j)
        ASSERT_GE((next.col(i) - next.col(j)).norm(), def.pair_margin - kTol) << "state " << states;
      for (size_t k = 0; k < st.obstacles.size(); ++k)
        ASSERT_GE(signed_distance(st.obstacles[k], next.col(i)).s, def.wall_margin - kTol)
            << "state " << states << ", robot " << i << ", obstacle " << k;
      ASSERT_LE(u.col(i).norm(), def.max_step + kTol);
    }
  }
  EXPECT_GT(corrected, states / 2);  // the filter did have work to do
  EXPECT_EQ(zeroed, 0);
}

TEST(SafetyFilter, OneStepKeepsEveryMarginPolygonWall) { check_guarantee(Method::polygon_wall); }

// Each robot's solve starts from the rows its answer lay on the step before (sim/safety.h). That changes
// where the search starts, never the answer: a step from a remembered start gives the answer of a fresh
// one, for the same state and for the state a step on, where some remembered rows are gone.
TEST(SafetyFilter, TheRememberedRowsChangeNoAnswer) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(0, 1);
  const SafetyDef def = barrier();
  int remembered = 0;
  for (int states = 0; states < 2000; ++states) {
    const State st = random_state(rng, def);
    const int n = static_cast<int>(st.p.cols());
    Matrix2Xd u_nom(2, n);
    for (int i = 0; i < n; ++i) {
      const double th = 2 * M_PI * unit(rng), len = 0.4 * unit(rng);
      u_nom.col(i) = len * Vector2d(std::cos(th), std::sin(th));
    }
    SafetyState memory;
    init_safety_state(n, memory);
    const Matrix2Xd first = filter_all(st.p, u_nom, st.obstacles, def, nullptr, &memory);
    for (int i = 0; i < n; ++i) remembered += memory.on_count[i] > 0;
    const Matrix2Xd again = filter_all(st.p, u_nom, st.obstacles, def, nullptr, &memory);
    ASSERT_LT((again - first).cwiseAbs().maxCoeff(), 1e-12) << "state " << states;
    const Matrix2Xd next = st.p + first;  // a step on, the same nominal inputs
    const Matrix2Xd from_memory = filter_all(next, u_nom, st.obstacles, def, nullptr, &memory);
    const Matrix2Xd fresh = filter_all(next, u_nom, st.obstacles, def);
    ASSERT_LT((from_memory - fresh).cwiseAbs().maxCoeff(), 1e-12) << "state " << states;
  }
  EXPECT_GT(remembered, 2000);  // robots did remember rows
}
TEST(SafetyFilter, OneStepKeepsEveryMarginPotential) { check_guarantee(Method::potential); }

}  // namespace
