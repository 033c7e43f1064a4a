// The liveness stage (docs/model.md, "Extension: liveness"): hand-made deadlocks that the safety filter
// alone holds for ever, and that the stage gets out of with the filter's margins kept; the same bits on 1, 2
// or 3 threads.
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "scenario/names.h"
#include "scenario/scenario.h"
#include "sim/liveness.h"
#include "sim/run.h"
#include "sim/safety.h"

namespace polywall {
namespace {

using Eigen::Matrix2Xd;
using nlohmann::json;

// Rounding accumulated over a run may take a margin this far below its value (docs/safety.md measured
// 3.7e-11 over whole runs); far from the collision distances.
constexpr double kMarginRounding = 1e-9;

// Two robots on one line, each asking for 0.05 a step straight at the other, through the filter alone:
// nothing but the pair and the speed rows, the rows of docs/model.md's filter.
struct HeadOn {
  Matrix2Xd p{2, 2};
  double closest = std::numeric_limits<double>::infinity();
};

HeadOn run_head_on(LivenessRule rule, int steps) {
  ControlDef control;
  control.safety.filter = SafetyFilter::barrier;
  control.liveness.rule = rule;
  const SafetyDef& def = control.safety;
  HeadOn h;
  h.p << 0.0, 2.0, 0.0, 0.0;
  // Robot 0 aims at +x far away, robot 1 at -x: their goal pulls face each other.
  const Eigen::VectorXd x_goal = (Eigen::VectorXd(2) << 1000.0, -1000.0).finished();
  const LivenessContext ctx{&control, &x_goal, nullptr, std::numeric_limits<double>::infinity()};
  SafetyState filter;
  init_safety_state(2, filter, rule != LivenessRule::none);
  SafetyPairs table;
  table.row_start = {0, 1, 2};
  table.partner = {1, 0};
  LivenessState live;
  init_liveness_state(h.p, live);
  const ObstacleDistances od;
  for (int k = 0; k < steps; ++k) {
    Matrix2Xd u(2, 2);
    u << 0.05, -0.05, 0.0, 0.0;
    if (rule != LivenessRule::none) apply_liveness(ctx, h.p, k, filter, u, live, {0, 2});
    apply_safety_filter(
        h.p, {}, od, def,
        [&](int i, RowBuffer& rows, int at, int) { return table_rows(h.p, table, i, def, rows, at); }, u,
        filter, {0, 2});
    h.p += u;
    h.closest = std::min(h.closest, (h.p.col(0) - h.p.col(1)).norm());
  }
  return h;
}

TEST(Liveness, TheFilterAloneHoldsAHeadOnPairForEver) {
  const HeadOn h = run_head_on(LivenessRule::none, 2000);
  EXPECT_LT(h.p(0, 0), h.p(0, 1));  // never passed
  EXPECT_NEAR((h.p.col(0) - h.p.col(1)).norm(), ControlDef().safety.pair_margin, 1e-6);
}

TEST(Liveness, AHeadOnPairGetsOutAndKeepsItsMargin) {
  for (LivenessRule rule : {LivenessRule::tangent, LivenessRule::noise}) {
    SCOPED_TRACE(liveness_rule_name(rule));
    const HeadOn h = run_head_on(rule, 2000);
    EXPECT_GT(h.p(0, 0), h.p(0, 1) + 1);  // they passed each other
    EXPECT_GE(h.closest, ControlDef().safety.pair_margin - kMarginRounding);
  }
}

// Three robots in a column a quarter apart, pressed by the goal term against a face square to their path:
// each held at wall_margin, the middle one between its neighbours (polygon_wall with a wall law too weak to
// hold them off the face, as wall_contact.json's, so that the filter holds them: its deadlock, not the
// method's balance in front of the wall, which no filter row sees).
Scenario pinned_at_a_face(const json& liveness) {
  json j = {{"name", "pinned-at-a-face"},
            {"description", "three robots against a face square to the goal pull"},
            {"steps", 1500},
            {"swarm",
             {{"rows", 3},
              {"cols", 1},
              {"spacing", 0.25},
              {"front_x", 40.0},
              {"bottom_y", 100.0},
              {"robot_radius", 0.1}}},
            {"control",
             {{"alpha", 0.005},
              {"epsilon", 0.2},
              {"sensor_range", 50.0},
              {"weights", "exponential"},
              {"x_goal", 500.0},
              {"k_g", 0.01},
              {"k_c", 1.0},
              {"sigma_c", 0.5},
              {"safety", {{"filter", "barrier"}, {"pair_range", 1.0}, {"wall_range", 1.0}}},
              {"liveness", liveness}}},
            {"methods", {{"polygon_wall", {{"k_w", 0.005}, {"H", 0.5}}}}},
            {"obstacles",
             {{{"name", "face"},
               {"type", "polygon"},
               {"vertices", {{41.0, 98.0}, {42.0, 98.0}, {42.0, 102.6}, {41.0, 102.6}}}}}},
            {"tracked", json::array()},
            {"snapshots", json::array()}};
  return parse_scenario(j.dump(), "pinned.json");
}

RunResult run_all(const Scenario& sc, int threads = 1) {
  return simulate(sc, Method::polygon_wall,
                  {.steps = {}, .save_every = 10, .progress = {}, .sink = {}, .field = {}}, threads);
}

TEST(Liveness, TheFilterAloneHoldsRobotsPinnedAtAFace) {
  const RunResult r = run_all(pinned_at_a_face("none"));
  EXPECT_EQ(r.metrics.behind_robots, 3);
  EXPECT_EQ(r.metrics.behind_stalled, 3);
}

TEST(Liveness, RobotsPinnedAtAFaceGetOutWithTheMarginsKept) {
  const Scenario sc = pinned_at_a_face(json::object());  // {}: the recommended rule
  const RunResult r = run_all(sc);
  EXPECT_EQ(r.metrics.behind_robots, 0);
  EXPECT_GT(r.metrics.liveness_deadlocked_robots, 0);
  EXPECT_EQ(r.metrics.liveness_escaped_robots, r.metrics.liveness_deadlocked_robots);
  EXPECT_GE(r.metrics.min_pair_distance, sc.control.safety.pair_margin - kMarginRounding);
  EXPECT_GE(r.metrics.min_wall_distance, sc.control.safety.wall_margin - kMarginRounding);
  EXPECT_EQ(r.metrics.pair_collision_steps, 0);
  EXPECT_EQ(r.metrics.wall_collision_steps, 0);
}

TEST(Liveness, EveryRuleKeepsTheMargins) {
  for (const char* rule : {"tangent", "yield", "noise"}) {
    SCOPED_TRACE(rule);
    const Scenario sc = pinned_at_a_face({{"rule", rule}, {"window", 20}, {"hold", 40}});
    const RunResult r = run_all(sc);
    EXPECT_GE(r.metrics.min_pair_distance, sc.control.safety.pair_margin - kMarginRounding);
    EXPECT_GE(r.metrics.min_wall_distance, sc.control.safety.wall_margin - kMarginRounding);
  }
}

// One robot at the origin under the tangent rule, its goal 460 ahead, no field, never past the obstacles.
struct OneRobot {
  ControlDef control;
  Matrix2Xd p = Matrix2Xd::Zero(2, 1);
  Eigen::VectorXd x_goal = Eigen::VectorXd::Constant(1, 460.0);
  LivenessState live;
  OneRobot() {
    control.liveness.rule = LivenessRule::tangent;
    init_liveness_state(p, live);
  }
  LivenessContext ctx() const {
    return {&control, &x_goal, nullptr, std::numeric_limits<double>::infinity()};
  }
  double pull() const { return control.alpha * 2 * control.k_g * 460.0; }  // alpha 2 k_g |x - xg|
};

// A robot its own terms hold: its nominal input is zero (the goal pull balanced by the rest, as at a saddle
// of the field), no filter row is active, no wall is near: only the window's lag sees it. Without the filter
// (a filter state with no active row, its u_nom the stage's own, as sim/simulation.cpp keeps it) it is
// found after `lag` windows without progress and escapes down the goal direction at the pull's size.
TEST(Liveness, ARobotItsOwnTermsHoldIsFoundByItsWindowsAndGetsOut) {
  for (const int lag : {5, 2}) {  // the default, and the `lag` key
    SCOPED_TRACE(lag);
    OneRobot r;
    r.control.liveness.lag = lag;
    SafetyState rowless;
    init_safety_state(1, rowless, true);
    const int until = lag * r.control.liveness.window;
    int found = -1;
    for (int k = 0; k < until + 20; ++k) {
      Matrix2Xd u = Matrix2Xd::Zero(2, 1);
      apply_liveness(r.ctx(), r.p, k, rowless, u, r.live, {0, 1});
      rowless.u_nom = u;
      if (found < 0 && r.live.side[0] != 0) found = k;
      r.p += u;
    }
    EXPECT_EQ(found, until);  // the step its lag-th window without progress ended
    EXPECT_TRUE(r.live.ever[0]);
    // Twenty steps of escape at the pull's size, along +x.
    EXPECT_NEAR(r.p(0, 0), 20 * r.pull(), 20 * r.pull() * 1e-3);
    EXPECT_NEAR(r.p(1, 0), 0.0, 1e-12);
  }
}

// A robot the filter holds at a face square to its pull (one wall row, its normal -x, active every step),
// whose nominal input is a tenth of the goal pull (its terms nearly cancel, as in a cup's corner): after
// 10 steps in the cone it escapes along the face at the goal pull's size, not at its input's tenth.
TEST(Liveness, AWallEscapeMovesAtLeastAtTheGoalPullsSize) {
  OneRobot r;
  SafetyState held;
  init_safety_state(1, held, true);
  held.active_count[0] = 1;
  held.active_key[0] = -1;  // the first edge of the first obstacle
  held.active_normal.col(0) << -1.0, 0.0, 0.0, 0.0;
  Matrix2Xd u(2, 1);
  for (int k = 0; k <= 10; ++k) {
    u << 0.1 * r.pull(), 0.0;
    held.u_nom = u;
    apply_liveness(r.ctx(), r.p, k, held, u, r.live, {0, 1});  // the filter holds it: p never changes
  }
  ASSERT_NE(r.live.side[0], 0);      // found at step 10, its tenth step in the cone
  EXPECT_NEAR(u(0, 0), 0.0, 1e-15);  // along the face: the tangent of the normal -x
  EXPECT_NEAR(std::abs(u(1, 0)), r.pull(), 1e-15);
}

TEST(Liveness, ThreadsGiveTheSameBits) {
  // 25,600 robots, so that the step splits into parts (sim/simulation.h, kMinRobotsPerThread), the front
  // column against a wall square to their path from the first steps, with a short window so that the stage
  // acts within the run.
  json j = json::parse(read_scenario_text(POLYWALL_SOURCE_DIR "/scenarios/suite/u-trap.json"));
  j["swarm"]["rows"] = 160;
  j["swarm"]["cols"] = 160;
  j["swarm"]["bottom_y"] = 90.5;
  j["swarm"]["front_x"] = 56.5;
  j["steps"] = 60;
  j["snapshots"] = {0, 60};
  j["control"]["safety"] = {{"filter", "barrier"}};
  j["control"]["liveness"] = {{"rule", "tangent"}, {"window", 5}, {"hold", 10}};
  j["methods"]["polygon_wall"] = {{"k_w", 0.005}, {"H", 0.5}};  // the filter, not the wall law, holds them
  const Scenario sc = parse_scenario(j.dump(), "threads.json");
  const RunResult one = simulate(sc, Method::polygon_wall, {}, 1);
  ASSERT_GT(one.frames(), 1);
  EXPECT_GT(one.metrics.liveness_deadlock_steps, 0);  // the stage acted
  for (int threads : {2, 3}) {
    const RunResult other = simulate(sc, Method::polygon_wall, {}, threads);
    EXPECT_EQ(other.metrics.liveness_deadlock_steps, one.metrics.liveness_deadlock_steps);
    for (int f = 0; f < one.frames(); ++f)
      EXPECT_EQ(one.trajectory.frame(f), other.trajectory.frame(f)) << threads;
  }
}

}  // namespace
}  // namespace polywall
