// Whole runs of the suite's u-trap and star (scenarios/suite/) with the safety filter on, both methods:
// no robot-robot and no robot-wall collision step, and the closest pair and wall at their margins
// (docs/model.md, "Why it holds"). The figures of each run are printed, stalls included.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scenario/scenario_safety.h"
#include "sim/run.h"

namespace polywall {
namespace {

// How far below a margin rounding alone takes a pair or a robot over 3000 steps. A pair held at its
// margin has b = 0 and can only open in exact arithmetic, but p + u rounds to an ulp of the positions
// (2.8e-14 at x = 200) every step and nothing pulls it back up: measured 3.7e-11 on the u-trap.
constexpr double kRoundingDrift = 1e-9;

void check(const char* name, Method method) {
  Scenario sc = load_scenario(std::string(POLYWALL_SOURCE_DIR "/scenarios/suite/") + name + ".json");
  sc.control.safety = default_safety(sc.swarm.robot_radius, sc.swarm.spacing);
  sc.control.safety.filter = SafetyFilter::barrier;
  const RunResult run = simulate(sc, method, {}, 2);
  const Metrics& m = run.metrics;
  fmt::print(
      "{} {}: closest pair {:.12f}, closest wall {:.12f}, collision steps {} / {}, behind {}, filter "
      "changed {} robot-steps (mean {:.4f}, max {:.4f}), zeroed {}, {:.1f} s\n",
      name, method_name(method), m.min_pair_distance, m.min_wall_distance, m.pair_collision_steps,
      m.wall_collision_steps, m.behind_robots, m.safety_changed_steps, m.safety_correction_mean,
      m.safety_correction_max, m.safety_zeroed_steps, run.seconds);
  EXPECT_EQ(m.pair_collision_steps, 0);
  EXPECT_EQ(m.wall_collision_steps, 0);
  EXPECT_GE(m.min_pair_distance, sc.control.safety.pair_margin - kRoundingDrift);
  EXPECT_GE(m.min_wall_distance, sc.control.safety.wall_margin - kRoundingDrift);
  EXPECT_GT(m.safety_changed_steps, 0);
}

TEST(SafetySuite, UTrapPolygonWall) { check("u-trap", Method::polygon_wall); }
TEST(SafetySuite, UTrapPotential) { check("u-trap", Method::potential); }
TEST(SafetySuite, StarPolygonWall) { check("star", Method::polygon_wall); }
TEST(SafetySuite, StarPotential) { check("star", Method::potential); }

}  // namespace
}  // namespace polywall
