// docs/model.md, "Past the obstacles": a sweep's study keeps one method's parameters, yet its runs count
// `behind` and the cleared step against the base scenario's line, as `polywall run` does.
#include <gtest/gtest.h>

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

// The one run of a sweep whose one study runs `method` of the scenario in `base`, planned as `polywall
// sweep` plans it; its k_o set to the scenario's own value, so the run is the scenario's.
PlannedRun sweep_run(const fs::path& dir, const std::string& base, const char* method) {
  const std::string file = polywall::testing::write_text(
      dir, "s.json",
      json{{"name", "s"},
           {"base", base},
           {"studies",
            {{{"name", "one"}, {"method", method}, {"axes", {{"methods.potential.k_o", {800.0}}}}}}}}
          .dump());
  const SweepDef def = load_sweep(file);
  return planned_run(def, make_plan(def, 1), 0);
}

TEST(PastTheObstacles, APotentialStudyCountsBehindAsItsScenarioDoes) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-past");
  // Four columns at x 41, 42, 43, 44 that never move (no goal), and a square far below them whose largest x
  // is 42.5; polygon_wall's H = 1 puts the line at 43.5: three columns (12 robots) behind, where the bare
  // edge would leave two (8).
  json sc = json::parse(polywall::testing::read_file(std::string(POLYWALL_SWEEP_TEST_DIR) + "/tiny.json"));
  sc["steps"] = 10;
  sc["control"]["k_g"] = 0;
  sc["obstacles"] = {{{"name", "square"},
                      {"type", "polygon"},
                      {"vertices", {{41.5, 100}, {42.5, 100}, {42.5, 101}, {41.5, 101}}}}};
  const std::string base = polywall::testing::write_text(dir, "base.json", sc.dump());
  constexpr int kBehind = 12;

  const RunResult alone = simulate(load_scenario(base), Method::potential, {});
  EXPECT_EQ(alone.metrics.behind_robots, kBehind);

  const PlannedRun run = sweep_run(dir, "base.json", "potential");
  ASSERT_FALSE(run.resolved["methods"].contains("polygon_wall"));
  EXPECT_EQ(run.resolved["clear_margin"], 1.0);  // so the run's scenario.json says it too
  const json record = simulate_run(run);
  EXPECT_EQ(record["behind"]["robots"], kBehind);
  EXPECT_EQ(record["stuck"]["robots"], alone.metrics.stuck_robots);
  EXPECT_EQ(record["cleared_step"], nullptr);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polywall::sweep
