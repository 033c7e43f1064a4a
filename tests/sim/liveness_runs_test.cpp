// Whole runs with the filter, the field and the liveness stage (docs/liveness.md): the potential method's
// diamond turned 90°, where the filter and the field leave 382 robots behind, is passed with nobody behind
// and the margins kept; on the paper's diamond, where nobody deadlocks, the stage changes no bit. Seconds per
// run: labelled slow.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall {
namespace {

using nlohmann::json;

// Rounding accumulated over a run may take a margin this far below its value (docs/safety.md measured
// 3.7e-11 over whole runs).
constexpr double kMarginRounding = 1e-9;

Scenario guided(const std::string& file, const json& liveness) {
  json j = json::parse(read_scenario_text(POLYWALL_SOURCE_DIR "/scenarios/" + file));
  j["control"]["safety"] = {{"filter", "barrier"}};
  j["control"]["guidance"] = {{"field", "harmonic"}};
  j["control"]["liveness"] = liveness;
  return parse_scenario(j.dump(), file);
}

RunResult run(const Scenario& sc, Method method, int save_every) {
  return simulate(sc, method,
                  {.steps = {}, .save_every = save_every, .progress = {}, .sink = {}, .field = {}}, 2);
}

TEST(LivenessRuns, TheDiamondTurned90IsPassedByThePotentialMethod) {
  const Scenario off = guided("suite/diamond-rotated-90.json", "none");
  EXPECT_GT(run(off, Method::potential, off.steps).metrics.behind_robots, 0);  // a deadlock to get out of
  const Scenario sc = guided("suite/diamond-rotated-90.json", json::object());
  const RunResult r = run(sc, Method::potential, sc.steps);
  EXPECT_EQ(r.metrics.behind_robots, 0);
  EXPECT_GT(r.metrics.liveness_deadlocked_robots, 0);
  EXPECT_EQ(r.metrics.liveness_escaped_robots, r.metrics.liveness_deadlocked_robots);
  EXPECT_EQ(r.metrics.pair_collision_steps, 0);
  EXPECT_EQ(r.metrics.wall_collision_steps, 0);
  EXPECT_GE(r.metrics.min_pair_distance, sc.control.safety.pair_margin - kMarginRounding);
  EXPECT_GE(r.metrics.min_wall_distance, sc.control.safety.wall_margin - kMarginRounding);
}

TEST(LivenessRuns, ThePapersDiamondIsTheSameBitsWhereNobodyDeadlocks) {
  const Scenario off = guided("paper-diamond.json", "none"),
                 on = guided("paper-diamond.json", json::object());
  for (Method m : off.methods()) {  // the scenario's own: potential and polygon_wall
    const RunResult a = run(off, m, 100), b = run(on, m, 100);
    ASSERT_EQ(b.metrics.liveness_deadlocked_robots, 0) << method_name(m);
    ASSERT_EQ(a.frames(), b.frames());
    for (int f = 0; f < a.frames(); ++f)
      EXPECT_EQ(a.trajectory.frame(f), b.trajectory.frame(f)) << method_name(m);
  }
}

}  // namespace
}  // namespace polywall
