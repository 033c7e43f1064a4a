// The safety filter's two-variable QP (sim/safety_solver.h) against brute force: every vertex of every pair
// of rows, every projection onto one row and the unconstrained point, the best feasible kept, all in
// 113-bit __float128 so that the reference's own rounding is far below the tolerances. docs/model.md:
// feasible within 1e-12, the same objective within 1e-12, and the same point wherever no two active rows are
// within 1e-6 of parallel (between two nearly parallel active rows the optimum is ill-conditioned).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "sim/safety_solver.h"

namespace {

using polywall::HalfPlane;
using polywall::solve_two_variable;
using polywall::WorkingSet;
using Q = __float128;

// a . u >= b - tol |a| max(1, |u|): relative to the size of a . u's terms, as rounding is. A row treated
// as parallel (sim/safety_solver.h, within 1e-12) is held to that, relatively, along the whole line.
constexpr double kFeasibleTol = 1e-12;
constexpr double kExactTol = 1e-28;      // float128's own rounding of a candidate, far below any double's
constexpr double kObjectiveTol = 1e-12;  // relative to max(1, objective): the instances' scale is 1
constexpr double kPointTol = 1e-9;       // where the active rows are at least 1e-6 from parallel
constexpr double kNearParallel = 1e-6;   // relative cross product of two rows
constexpr double kActiveTol = 1e-9;      // a row is active at the optimum when its slack is below this
constexpr int kInstances = 100'000;

Q slack(const HalfPlane& r, Q x, Q y) { return Q(r.ax) * x + Q(r.ay) * y - Q(r.b); }
Q norm(const HalfPlane& r) {
  return Q(std::hypot(r.ax, r.ay));  // double is plenty for a tolerance's scale
}
bool feasible(const std::vector<HalfPlane>& rows, Q x, Q y, double tol) {
  const Q scale = std::max(1.0, std::hypot(static_cast<double>(x), static_cast<double>(y)));
  for (const auto& r : rows)
    if (slack(r, x, y) < -Q(tol) * norm(r) * scale) return false;
  return true;
}

struct Best {
  Q x = 0, y = 0, f = -1;
};

// The reference: every candidate the optimum can be, the best one feasible within `tol`.
Best brute_force(const std::vector<HalfPlane>& rows, double vx, double vy, double tol) {
  Best best;
  const auto consider = [&](Q x, Q y) {
    if (!feasible(rows, x, y, tol)) return;
    const Q f = (x - vx) * (x - vx) + (y - vy) * (y - vy);
    if (best.f < 0 || f < best.f) best = {x, y, f};
  };
  consider(vx, vy);
  for (const auto& r : rows) {
    const Q n2 = Q(r.ax) * r.ax + Q(r.ay) * r.ay, s = -slack(r, vx, vy) / n2;
    consider(vx + s * r.ax, vy + s * r.ay);
  }
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = i + 1; j < rows.size(); ++j) {
      const HalfPlane &p = rows[i], &q = rows[j];
      const Q det = Q(p.ax) * q.ay - Q(p.ay) * q.ax;
      if (det == 0) continue;
      consider((Q(p.b) * q.ay - Q(p.ay) * q.b) / det, (Q(p.ax) * q.b - Q(p.b) * q.ax) / det);
    }
  return best;
}

double relative_cross(const HalfPlane& p, const HalfPlane& q) {
  return std::abs(p.ax * q.ay - p.ay * q.ax) / (std::hypot(p.ax, p.ay) * std::hypot(q.ax, q.ay));
}

// Rows as the filter makes them (b <= 0: u = 0 is always feasible), with the hard cases mixed in.
struct Instance {
  std::vector<HalfPlane> rows;
  double vx = 0, vy = 0;
};

Instance random_instance(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1), angle(0, 2 * M_PI);
  Instance in;
  const int n = 1 + static_cast<int>(unit(rng) * 12);
  in.vx = 4 * unit(rng) - 2, in.vy = 4 * unit(rng) - 2;
  for (int k = 0; k < n; ++k) {
    const double kind = unit(rng), scale = 0.25 + 2 * unit(rng);
    double b = unit(rng) < 0.2 ? 0.0 : -unit(rng);  // a fifth of the rows pass through the origin
    HalfPlane r;
    if (k > 0 && kind < 0.45) {
      const HalfPlane& o = in.rows[static_cast<size_t>(unit(rng) * k)];
      const double th = std::atan2(o.ay, o.ax);
      if (kind < 0.12) {  // parallel, the same direction
        r = {scale * std::cos(th), scale * std::sin(th), b};
        if (unit(rng) < 0.3) r = o;  // the very same row twice
      } else if (kind < 0.24) {      // exactly antiparallel
        r = {-o.ax * scale, -o.ay * scale, b};
      } else {  // nearly parallel or antiparallel: 1e-15 .. 1e-3 rad off
        const double off = std::pow(10.0, -15 + 12 * unit(rng)) * (unit(rng) < 0.5 ? -1 : 1);
        const double flip = unit(rng) < 0.5 ? 0 : M_PI;
        r = {scale * std::cos(th + flip + off), scale * std::sin(th + flip + off), b};
        if (unit(rng) < 0.5)
          r.b = o.b * (flip == 0 ? scale / std::hypot(o.ax, o.ay) : 0.0);  // through one point
      }
    } else {
      const double th = angle(rng);
      r = {scale * std::cos(th), scale * std::sin(th), b};
    }
    in.rows.push_back(r);
  }
  return in;
}

// A start for the working set (sim/safety_solver.h): up to three rows at random, ascending, active at the
// optimum or not. Whatever it starts from, the solve must end at the same optimum.
WorkingSet random_start(std::mt19937_64& rng, int rows) {
  std::uniform_int_distribution<int> size(0, std::min(3, rows)), row(0, rows - 1);
  WorkingSet set;
  for (int w = size(rng); w > 0; --w) {
    const int k = row(rng);
    if (std::find(set.rows, set.rows + set.size, k) == set.rows + set.size) set.rows[set.size++] = k;
  }
  std::sort(set.rows, set.rows + set.size);
  return set;
}

// Each instance solved from an empty working set and again from a random one.
TEST(SafetySolver, MatchesBruteForceOnRandomInstances) {
  std::mt19937_64 rng(20261222);
  int compared_points = 0, ill_conditioned = 0, unsolved = 0, ill_posed = 0, warm_starts = 0;
  for (int t = 0; t < kInstances; ++t) {
    const Instance in = random_instance(rng);
    const int count = static_cast<int>(in.rows.size());
    // Strictly feasible (float128 rounding aside), and feasible within the tolerance the solver is held to.
    const Best ref = brute_force(in.rows, in.vx, in.vy, kExactTol);
    ASSERT_GE(ref.f, 0) << "instance " << t << ": u = 0 is feasible, the reference must find a point";
    std::vector<const HalfPlane*> active;
    for (const auto& r : in.rows)
      if (static_cast<double>(slack(r, ref.x, ref.y)) < kActiveTol * static_cast<double>(norm(r)))
        active.push_back(&r);
    bool near_parallel = false;
    for (size_t i = 0; i < active.size(); ++i)
      for (size_t j = i + 1; j < active.size(); ++j)
        near_parallel = near_parallel || relative_cross(*active[i], *active[j]) < kNearParallel;
    WorkingSet start = random_start(rng, count);
    warm_starts += start.size > 0;
    for (const bool warm : {false, true}) {
      double ux = 0, uy = 0;
      WorkingSet set = warm ? start : WorkingSet{};
      const bool ok = solve_two_variable(in.rows.data(), count, in.vx, in.vy, ux, uy, set);
      if (!ok) {  // rounding only: the caller uses u = 0, which must then be no worse than feasible
        unsolved += !warm;
        ux = uy = 0;
      }
      const auto shown = [&] {
        std::string text = "instance " + std::to_string(t) + (warm ? " from a working set:" : ":");
        char line[200];
        for (const auto& r : in.rows)
          std::snprintf(line, sizeof line, "\n  row %.17g %.17g %.17g", r.ax, r.ay, r.b), text += line;
        for (int w = 0; warm && w < start.size; ++w) text.append(" ").append(std::to_string(start.rows[w]));
        std::snprintf(line, sizeof line, "\n  v %.17g %.17g u %.17g %.17g exact %.17g %.17g", in.vx, in.vy,
                      ux, uy, static_cast<double>(ref.x), static_cast<double>(ref.y));
        return text + line;
      };
      ASSERT_TRUE(feasible(in.rows, ux, uy, kFeasibleTol)) << shown();
      if (!ok) continue;
      const double f = (ux - in.vx) * (ux - in.vx) + (uy - in.vy) * (uy - in.vy);
      const double fref = static_cast<double>(ref.f), tol = kObjectiveTol * std::max(1.0, fref);
      // No worse than the exact optimum; better only by what the tolerance allows, that is no better than
      // the best point feasible within it. Rows within 1e-12 of parallel through one point (a thin wedge)
      // are the instances where the two differ.
      ASSERT_LE(f, fref + tol) << shown();
      if (f < fref - tol) {
        ill_posed += !warm;
        ASSERT_GE(f, static_cast<double>(brute_force(in.rows, in.vx, in.vy, kFeasibleTol).f) - tol)
            << shown();
      }
      // The rows the answer says it lies on do pass through it.
      for (int w = 0; w < set.size; ++w)
        ASSERT_LT(std::abs(static_cast<double>(slack(in.rows[set.rows[w]], ux, uy))),
                  1e-8 * static_cast<double>(norm(in.rows[set.rows[w]])) * std::max(1.0, std::hypot(ux, uy)))
            << shown();
      if (near_parallel) {
        ill_conditioned += !warm;
        continue;
      }
      compared_points += !warm;
      ASSERT_NEAR(ux, static_cast<double>(ref.x), kPointTol) << shown();
      ASSERT_NEAR(uy, static_cast<double>(ref.y), kPointTol) << shown();
    }
  }
  // The hard cases did come up, and most instances were compared point for point.
  EXPECT_GT(ill_conditioned, kInstances / 100);
  EXPECT_GT(compared_points, kInstances / 2);
  EXPECT_GT(warm_starts, kInstances / 2);
  EXPECT_LT(unsolved, kInstances / 1000) << "rounding left no point this often";
  RecordProperty("ill_conditioned", ill_conditioned);
  RecordProperty("unsolved", unsolved);
  RecordProperty("ill_posed", ill_posed);
  EXPECT_LT(ill_posed, kInstances / 20);
  printf(
      "instances %d: points compared %d, near-parallel active rows %d, tolerance-sensitive %d, no point %d\n",
      kInstances, compared_points, ill_conditioned, ill_posed, unsolved);
}

// Two copies of one row, and a row whose line is its antiparallel twin (a strip of zero width through the
// origin): a tolerance-free solver divides by a cross product of rounding noise here.
TEST(SafetySolver, RepeatedAndAntiparallelRows) {
  const HalfPlane same[] = {{0.3, 0.4, -0.1}, {0.3, 0.4, -0.1}, {0.6, 0.8, -0.2}};
  double ux, uy;
  ASSERT_TRUE(solve_two_variable(same, 3, -1, -1, ux, uy));
  // The projection of (-1, -1) onto 0.3 x + 0.4 y = -0.1: (-1, -1) + (0.6 / 0.25) (0.3, 0.4).
  EXPECT_NEAR(ux, -1 + 2.4 * 0.3, 1e-15);
  EXPECT_NEAR(uy, -1 + 2.4 * 0.4, 1e-15);
  const HalfPlane strip[] = {{1, 1, 0}, {-1, -1, 0}, {0, 1, -5}};
  ASSERT_TRUE(solve_two_variable(strip, 3, 2, 0, ux, uy));
  // On the line x + y = 0, nearest to (2, 0): (1, -1).
  EXPECT_NEAR(ux, 1, 1e-15);
  EXPECT_NEAR(uy, -1, 1e-15);
}

}  // namespace
