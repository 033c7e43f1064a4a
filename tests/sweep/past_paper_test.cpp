// docs/model.md, "Past the obstacles", on the paper's three obstacles: the potential method's run in a sweep
// (whose scenario keeps only the potential's parameters) and the same run of the whole scenario clear the
// obstacles at the same step, the first at which the trajectory has every robot at or beyond the obstacles'
// largest x plus polygon_wall's H. Two paper-scale runs: slow.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "sim/run.h"
#include "sweep/plan.h"
#include "sweep/run_one.h"
#include "sweep/sweep_file.h"
#include "tests/sweep/sweep_test_files.h"

namespace polywall::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The obstacles' largest x, read from the file itself: each polygon's rightmost vertex, each circle's c_x +
// rho.
double largest_x(const json& scenario) {
  double x = -std::numeric_limits<double>::infinity();
  for (const json& o : scenario["obstacles"]) {
    if (o["type"] == "circle")
      x = std::max(x, o["center"][0].get<double>() + o["radius"].get<double>());
    else
      for (const json& v : o["vertices"]) x = std::max(x, v[0].get<double>());
  }
  return x;
}

// The first step whose every robot has x >= line, or -1.
int first_step_past(const RunResult& run, double line) {
  for (int k = 0; k <= run.steps; ++k)
    if (run.positions_at(k).row(0).minCoeff() >= line) return k;
  return -1;
}

TEST(PastTheObstaclesPaper, ASweepsPotentialRunClearsWhenTheScenarioDoes) {
  const std::string base = std::string(POLYWALL_SOURCE_DIR) + "/scenarios/paper-three-obstacles.json";
  const json file = json::parse(polywall::testing::read_file(base));
  const double edge = largest_x(file), H = file["methods"]["polygon_wall"]["H"].get<double>();

  const RunResult alone = simulate(load_scenario(base), Method::potential, {});
  const int cleared = first_step_past(alone, edge + H);
  ASSERT_GT(cleared, 0);
  ASSERT_TRUE(alone.metrics.cleared_step.has_value());
  EXPECT_EQ(*alone.metrics.cleared_step, cleared);
  EXPECT_EQ(alone.metrics.behind_robots, 0);
  // The bare edge is passed earlier: the margin is what a sweep used to drop.
  EXPECT_LT(first_step_past(alone, edge), cleared);

  const fs::path dir = polywall::testing::fresh_test_dir("polywall-past-paper");
  const std::string sweep = polywall::testing::write_text(
      dir, "s.json",
      json{{"name", "s"},
           {"base", base},
           {"studies",
            {{{"name", "potential"},
              {"method", "potential"},
              {"axes", {{"methods.potential.k_o", {file["methods"]["potential"]["k_o"]}}}}}}}}
          .dump());
  const SweepDef def = load_sweep(sweep);
  const PlannedRun run = planned_run(def, make_plan(def, 1), 0);
  ASSERT_FALSE(run.resolved["methods"].contains("polygon_wall"));
  const json record = simulate_run(run);
  EXPECT_EQ(record["cleared_step"], cleared);
  EXPECT_EQ(record["behind"]["robots"], alone.metrics.behind_robots);
  EXPECT_EQ(record["stuck"]["robots"], alone.metrics.stuck_robots);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polywall::sweep
