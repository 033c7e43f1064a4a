// The navigation field (sim/navigation_field.h): the maximum principle on random obstacle sets, its
// gradient against the interpolated phi, where it bends the goal term and where it leaves it alone, and
// control.guidance's validation.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "scenario/formation.h"
#include "sim/navigation_field.h"
#include "sim/run.h"
#include "tests/common/test_scenario.h"
#include "tests/scenario/scenario_errors.h"

namespace polywall {
namespace {

using nlohmann::json;

// phi is the solve's answer to 1e-15 or so; a descent must beat that to count.
constexpr double kPhiRounding = 1e-13;

json harmonic(const json& more = json::object()) {
  json g = {{"field", "harmonic"}};
  g.merge_patch(more);
  return g;
}

// `count` random circles and quadrilaterals round (60, 170), from `seed`, as scenario obstacles.
json random_obstacles(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(52, 75), y(152, 188), r(0.5, 3), a(0, 6.283185307179586);
  json out = json::array();
  for (int k = 0; k < count; ++k) {
    const double cx = x(rng), cy = y(rng), rad = r(rng);
    if (k % 2 == 0) {
      out.push_back(
          {{"name", fmt::format("c{}", k)}, {"type", "circle"}, {"center", {cx, cy}}, {"radius", rad}});
    } else {
      json v = json::array();
      const double a0 = a(rng);
      for (int q = 0; q < 4; ++q) {
        const double ang = a0 + q * 1.5707963267948966, rr = rad * (q % 2 ? 1.0 : 0.4);
        v.push_back({cx + rr * std::cos(ang), cy + rr * std::sin(ang)});
      }
      out.push_back({{"name", fmt::format("p{}", k)}, {"type", "polygon"}, {"vertices", v}});
    }
  }
  return out;
}

Scenario scenario_with(const json& obstacles, const json& guidance) {
  json j = {{"obstacles", obstacles}, {"control", {{"guidance", guidance}}}};
  return testing::test_scenario(j.dump());
}

// A cup open towards the swarm (the suite's u-trap).
const json kCup = json::array({{{"name", "cup"},
                                {"type", "polygon"},
                                {"vertices",
                                 {{58, 163.5},
                                  {66, 163.5},
                                  {66, 176.5},
                                  {58, 176.5},
                                  {58, 175},
                                  {64.5, 175},
                                  {64.5, 165},
                                  {58, 165}}}}});

// The neighbours of free node (i, j) in its stencil: inside the grid and, with no-flux walls, not walls.
std::vector<int> stencil(const NavigationField& f, int i, int j, bool no_flux) {
  std::vector<int> out;
  const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
  for (const auto& q : nb) {
    if (q[0] < 0 || q[0] >= f.nx || q[1] < 0 || q[1] >= f.ny) continue;
    if (no_flux && f.wall[f.index(q[0], q[1])]) continue;
    out.push_back(f.index(q[0], q[1]));
  }
  return out;
}

TEST(NavigationField, NoFreeNodeIsALocalMinimumOnRandomObstacleSets) {
  for (const char* walls : {"dirichlet", "no_flux"})
    for (unsigned seed = 1; seed <= 6; ++seed) {
      const bool no_flux = std::string(walls) == "no_flux";
      const Scenario sc =
          scenario_with(random_obstacles(seed, 8), harmonic({{"walls", walls}, {"spacing", 0.5}}));
      const NavigationField f = solve_navigation_field(sc);
      ASSERT_GT(f.unknowns, 1000);
      int descents = 0;
      for (int j = 0; j < f.ny; ++j)
        for (int i = 1; i < f.nx - 1; ++i) {
          if (f.wall[f.index(i, j)]) continue;
          // The discrete maximum principle: phi is the mean of its stencil, so it is never below all of it.
          double lowest = 2;
          for (int m : stencil(f, i, j, no_flux)) lowest = std::min(lowest, f.phi[m]);
          EXPECT_LE(lowest, f.phi[f.index(i, j)] + kPhiRounding) << walls << " seed " << seed;
          // And the steepest descent over grid neighbours, from here, reaches the downstream edge: no trap.
          int k = f.index(i, j), hops = 0;
          while (k % f.nx != f.nx - 1 && hops < f.nodes()) {
            int next = k;
            for (int m : stencil(f, k % f.nx, k / f.nx, no_flux))
              if (!f.wall[m] && f.phi[m] < f.phi[next]) next = m;
            if (next == k) break;  // a free node with no lower free neighbour: a trap
            k = next;
            ++hops;
          }
          // With no-flux walls a dead end holds still water (phi constant to rounding: no flow enters it),
          // so only the Dirichlet field promises a descent from everywhere; a pocket walled off from the
          // edges holds phi = 1.
          if (!no_flux && f.phi[f.index(i, j)] < 1 - 1e-9) {
            EXPECT_EQ(k % f.nx, f.nx - 1) << walls << " seed " << seed << " from " << i << "," << j;
            ++descents;
          }
        }
      if (!no_flux) {
        EXPECT_GT(descents, 1000);
      }
    }
}

TEST(NavigationField, GradientMatchesFiniteDifferencesOfTheInterpolatedPhi) {
  const Scenario sc = scenario_with(kCup, harmonic({{"blend", 1e6}}));  // w = 1 everywhere: pure -grad phi
  const NavigationField f = solve_navigation_field(sc);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(f.x0 + 1, f.x0 + (f.nx - 2) * f.h),
      y(f.y0 + 1, f.y0 + (f.ny - 2) * f.h);
  int checked = 0;
  for (int q = 0; q < 4000 && checked < 300; ++q) {
    const double px = x(rng), py = y(rng);
    // Away from the walls (2 h), where the central differences of the nodes and the interpolant agree.
    bool near_wall = false;
    for (int dj = -3; dj <= 3; ++dj)
      for (int di = -3; di <= 3; ++di) {
        const int i = static_cast<int>((px - f.x0) / f.h) + di, j = static_cast<int>((py - f.y0) / f.h) + dj;
        if (i < 0 || j < 0 || i >= f.nx || j >= f.ny || f.wall[f.index(i, j)]) near_wall = true;
      }
    if (near_wall) continue;
    const double e = f.h;  // finite differences over one cell
    const double gx = -(field_phi(f, px + e, py) - field_phi(f, px - e, py)) / (2 * e);
    const double gy = -(field_phi(f, px, py + e) - field_phi(f, px, py - e)) / (2 * e);
    if (std::hypot(gx, gy) < 1e-4) continue;  // no direction to compare
    double dx, dy;
    ASSERT_TRUE(field_direction(f, px, py, dx, dy));
    const double cosine = (dx * gx + dy * gy) / std::hypot(gx, gy);
    EXPECT_GT(cosine, std::cos(0.1)) << "at " << px << ", " << py;  // within ~6 degrees
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(NavigationField, BendsOnlyWhereTheStraightPullIsHeld) {
  const Scenario sc = scenario_with(kCup, harmonic({{"blend", 0}}));
  const NavigationField f = solve_navigation_field(sc);
  const auto held_at = [&](double x, double y) {
    return f.held[f.index(static_cast<int>(std::lround((x - f.x0) / f.h)),
                          static_cast<int>(std::lround((y - f.y0) / f.h)))];
  };
  EXPECT_TRUE(held_at(62, 170));     // inside the cup, facing its back wall
  EXPECT_TRUE(held_at(50, 170));     // before it, on the same line
  EXPECT_TRUE(held_at(50, 175.75));  // facing the end of an arm, a wall square to the pull
  EXPECT_FALSE(held_at(50, 180));    // clear of it
  EXPECT_FALSE(held_at(50, 160));
  EXPECT_FALSE(held_at(70, 170));  // past it
  double dx, dy;
  EXPECT_FALSE(field_direction(f, 50, 180.1, dx, dy));  // the paper's term there
  ASSERT_TRUE(field_direction(f, 62, 170.6, dx, dy));   // led out of the cup, back towards its mouth
  EXPECT_LT(dx, 0);
}

TEST(NavigationField, ThePapersTipFirstDiamondIsPassedStraight) {
  // Its faces meet the pull at 60 degrees: the wall push slides a robot off, so nothing is held but the
  // line straight at its tip.
  json j = diamond_json();
  j["control"]["guidance"] = harmonic();
  const Scenario sc = parse_scenario(j.dump(), "test.json");
  const NavigationField f = solve_navigation_field(sc);
  ASSERT_GT(f.nodes(), 1000);
  int held = 0;
  for (char h : f.held) held += h;
  EXPECT_LT(held, f.nx);  // at most one grid row
}

TEST(NavigationField, TheGoalTermKeepsItsMagnitude) {
  const Scenario sc = scenario_with(kCup, harmonic());
  const NavigationField f = solve_navigation_field(sc);
  const Lattice lattice = make_lattice(sc.swarm, sc.control);
  Eigen::Matrix2Xd p(2, 2), u = Eigen::Matrix2Xd::Zero(2, 2), straight = Eigen::Matrix2Xd::Zero(2, 2);
  p << 62, 50, 170.6, 190;  // in the cup; far off to the side, outside the grid's weight
  Eigen::VectorXd x_goal = lattice.x_goal.head(2);
  add_guided_goal_input(p, x_goal, sc.control, f, u, {0, 2});
  for (int i = 0; i < 2; ++i) straight(0, i) = -sc.control.alpha * 2 * sc.control.k_g * (p(0, i) - x_goal[i]);
  EXPECT_NEAR(u.col(0).norm(), straight.col(0).norm(), 1e-15);
  EXPECT_GT(std::abs(u(1, 0)), 0);
  EXPECT_EQ(u(0, 1), straight(0, 1));  // bit for bit
  EXPECT_EQ(u(1, 1), 0.0);
}

TEST(NavigationField, StraightAndAMissingKeyGiveTheSameRun) {
  const std::string base = R"({"steps": 60, "swarm": {"rows": 4, "cols": 4}})";
  json with = json::parse(base);
  with["control"]["guidance"] = "straight";
  const Scenario a = testing::test_scenario(base), b = testing::test_scenario(with.dump());
  json object = json::parse(base);
  object["control"]["guidance"] = {{"field", "straight"}};
  const Scenario c = testing::test_scenario(object.dump());
  for (Method m : a.methods()) {
    const RunResult ra = simulate(a, m, {}), rb = simulate(b, m, {}), rc = simulate(c, m, {});
    ASSERT_EQ(ra.frames(), rb.frames());
    for (int k = 0; k < ra.frames(); ++k) {
      EXPECT_EQ(ra.trajectory.frame(k), rb.trajectory.frame(k));
      EXPECT_EQ(ra.trajectory.frame(k), rc.trajectory.frame(k));
    }
    EXPECT_FALSE(rb.metrics.has_field);
  }
}

TEST(NavigationField, ReportsItsSizeAndSolveTime) {
  json j = {{"steps", 2},
            {"swarm", {{"rows", 3}, {"cols", 3}}},
            {"obstacles", kCup},
            {"control", {{"guidance", harmonic()}}}};
  const RunResult r = simulate(testing::test_scenario(j.dump()), Method::polygon_wall, {});
  EXPECT_TRUE(r.metrics.has_field);
  EXPECT_GT(r.metrics.field_nodes, r.metrics.field_unknowns);
  EXPECT_GT(r.metrics.field_unknowns, 1000);
  EXPECT_GT(r.metrics.field_solve_seconds, 0);
}

TEST(NavigationField, BadValuesNameTheirPath) {
  const auto with = [](const json& g) {
    json j = diamond_json();
    j["control"]["guidance"] = g;
    return error_of(j);
  };
  EXPECT_NE(with("curved").find("control.guidance: expected \"straight\" or an object"), std::string::npos);
  EXPECT_NE(with("harmonic").find("control.guidance: expected an object for the field"), std::string::npos);
  EXPECT_NE(with(42).find("control.guidance: expected"), std::string::npos);
  EXPECT_NE(with({{"spacing", 0.5}}).find("control.guidance.field: missing required key"), std::string::npos);
  EXPECT_NE(
      with({{"field", "potential"}}).find("control.guidance.field: expected \"straight\" or \"harmonic\""),
      std::string::npos);
  EXPECT_NE(
      with({{"field", "straight"}, {"spacing", 1}}).find("control.guidance: the straight goal term takes no"),
      std::string::npos);
  EXPECT_NE(with(harmonic({{"walls", "neumann"}})).find("control.guidance.walls: expected \"dirichlet\" or"),
            std::string::npos);
  EXPECT_NE(with(harmonic({{"spacing", 0}})).find("control.guidance.spacing: expected a positive number"),
            std::string::npos);
  EXPECT_NE(with(harmonic({{"inflation", -1}})).find("control.guidance.inflation: expected a number >= 0"),
            std::string::npos);
  for (const char* key : {"upstream", "downstream", "side"})
    EXPECT_NE(
        with(harmonic({{key, -2}})).find(std::string("control.guidance.") + key + ": expected a positive"),
        std::string::npos);
  EXPECT_NE(with(harmonic({{"stuck_angle", 2}})).find("control.guidance.stuck_angle: expected an angle"),
            std::string::npos);
  EXPECT_NE(with(harmonic({{"blend", "wide"}})).find("control.guidance.blend: expected a number"),
            std::string::npos);
  EXPECT_NE(with(harmonic({{"spacing", 1e-4}})).find("control.guidance.spacing: the field's grid would have"),
            std::string::npos);
  EXPECT_NE(with(harmonic({{"spacng", 1}})).find("control.guidance.spacng: unknown key"), std::string::npos);
  EXPECT_EQ(with(harmonic()), "");
}

}  // namespace
}  // namespace polywall
