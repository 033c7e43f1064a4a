// Obstacle transforms as a user meets them: `polywall validate --print` shows the resolved obstacle, and a
// transformed scenario runs exactly as the same scenario with its vertices written out by hand.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using polywall::testing::read_file;
using polywall::testing::run_polywall;

const fs::path kDir = POLYWALL_TEST_DIR;

TEST(ValidatePrint, ShowsTheTransformAppliedAndTheDefaultsFilledIn) {
  auto r = run_polywall({"validate", "--print", kDir / "transformed.json"});
  ASSERT_EQ(r.code, 0) << r.output();
  const json j = json::parse(r.out);  // stdout is JSON and nothing else
  const json& o = j["obstacles"][0];
  EXPECT_FALSE(o.contains("transform"));
  // Worked by hand in transformed-written-out.json: the 2 x 1 bar about (45, 170), x1.5, a quarter turn, +2
  // in x.
  EXPECT_EQ(o["vertices"], json::parse("[[47.75, 168.5], [47.75, 171.5], [46.25, 171.5], [46.25, 168.5]]"));
  EXPECT_EQ(o["center"], json::parse("[47, 170]"));
  EXPECT_EQ(o["size"], 1.875);
  EXPECT_EQ(j["methods"]["potential"]["theta_s"], 1.5707963267948966);  // a default, now written
  EXPECT_EQ(j["snapshots"], json::parse("[0, 100, 200]"));
}

TEST(ValidatePrint, ItsOutputIsAValidScenario) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-print");
  fs::create_directories(dir);
  auto r = run_polywall({"validate", "--print", kDir / "transformed.json"});
  ASSERT_EQ(r.code, 0) << r.output();
  std::ofstream(dir / "resolved.json") << r.out;
  r = run_polywall({"validate", dir / "resolved.json"});
  EXPECT_EQ(r.code, 0) << r.output();
  fs::remove_all(dir);
}

TEST(ValidatePrint, TakesOneFileAndReportsErrorsLikeValidate) {
  auto r = run_polywall({"validate", "--print", kDir / "transformed.json", kDir / "small.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("exactly one"), std::string::npos) << r.output();
  r = run_polywall({"validate", "--print", "/nonexistent.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("/nonexistent.json: cannot open"), std::string::npos) << r.output();
}

TEST(Transform, RunsExactlyAsTheWrittenOutScenario) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-transform");
  for (const char* name : {"transformed", "transformed-written-out"}) {
    auto r = run_polywall({"run", kDir / (std::string(name) + ".json"), "--quiet", "--out", dir / name});
    ASSERT_EQ(r.code, 0) << r.output();
  }
  for (const char* m : {"potential", "polygon_wall"}) {
    SCOPED_TRACE(m);
    const std::string a = read_file(dir / "transformed" / m / "trajectory.npy");
    const std::string b = read_file(dir / "transformed-written-out" / m / "trajectory.npy");
    ASSERT_GT(a.size(), 1000u);
    // The transform's arithmetic is exact for these numbers, so the runs agree to the bit.
    EXPECT_TRUE(a == b) << "the trajectories differ";
  }
  // The bar is met: polygon_wall's robots come within the wall's reach H = 1, so the obstacle shapes the run.
  const json m = json::parse(read_file(dir / "transformed" / "polygon_wall" / "metrics.json"));
  EXPECT_LT(m["robot_obstacle"]["min_distance"].get<double>(), 1.0);
  fs::remove_all(dir);
}

}  // namespace
