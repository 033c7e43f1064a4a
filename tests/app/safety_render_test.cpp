// `polywall render --colour safety` and `--colour deadlock` through the real binary: robots coloured by the
// filter's correction from the run's correction.npy, or by the liveness stage's deadlock.npy, and a clear
// input error without the filter or the stage.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;
using polywall::testing::read_file;
using polywall::testing::run_polywall;

// small.json (36 robots, one obstacle, 200 steps, snapshots 0, 100, 200) with the barrier filter.
std::string filtered(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(read_file(std::string(POLYWALL_TEST_DIR) + "/small.json"));
  j["name"] = "small-safety";
  j["control"]["safety"] = {{"filter", "barrier"}};
  fs::create_directories(dir);
  std::ofstream(dir / "safety.json") << j.dump(2);
  return (dir / "safety.json").string();
}

TEST(SafetyRender, ColoursByCorrectionFromTheRunsFiles) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-safety-render");
  const std::string sc = filtered(dir);
  auto r = run_polywall({"run", sc, "--out", dir, "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  ASSERT_TRUE(fs::exists(dir / "polygon_wall" / "correction.npy"));
  r = run_polywall({"render", sc, "--out", dir, "--snapshots", "--colour", "safety", "--size", "640x360",
                    "--method", "polygon_wall"});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(r.output().find("using the trajectories in"), std::string::npos) << r.output();
  for (const char* f : {"snapshot-0-safety.png", "snapshot-100-safety.png", "snapshots-safety.png"})
    EXPECT_TRUE(fs::exists(dir / "polygon_wall" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "polygon_wall" / "snapshot-0.png"));  // plain snapshots keep their names
  // The plain snapshot of the same step differs: the robots' colours and the colour bar.
  r = run_polywall({"render", sc, "--out", dir, "--snapshots", "--size", "640x360", "--method",
                    "polygon_wall", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(read_file(dir / "polygon_wall" / "snapshot-100.png"),
            read_file(dir / "polygon_wall" / "snapshot-100-safety.png"));
  fs::remove_all(dir);
}

TEST(SafetyRender, WithoutTheFilterIsABadInputNamed) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-safety-render-bad");
  auto r = run_polywall({"render", std::string(POLYWALL_TEST_DIR) + "/small.json", "--out", dir,
                         "--snapshots", "--colour", "safety", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("--colour safety"), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("control.safety"), std::string::npos) << r.output();
  r = run_polywall({"render", filtered(dir), "--out", dir, "--trajectories", "--colour", "safety"});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("--snapshots, --frames and --video"), std::string::npos) << r.output();
  fs::remove_all(dir);
}

// `--colour deadlock`: deadlock.npy beside correction.npy with the liveness stage on, drawn from the run's
// files; a clear input error without the stage.
TEST(SafetyRender, ColoursByDeadlockWithTheLivenessStage) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-deadlock-render");
  nlohmann::json j = nlohmann::json::parse(read_file(filtered(dir)));
  j["control"]["liveness"] = nlohmann::json::object();
  std::ofstream(dir / "live.json") << j.dump(2);
  const std::string sc = (dir / "live.json").string();
  auto r = run_polywall({"run", sc, "--out", dir, "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  ASSERT_TRUE(fs::exists(dir / "polygon_wall" / "deadlock.npy"));
  const nlohmann::json m = nlohmann::json::parse(read_file(dir / "polygon_wall" / "metrics.json"));
  EXPECT_TRUE(m["liveness"].is_object()) << m.dump(2);
  r = run_polywall({"render", sc, "--out", dir, "--snapshots", "--colour", "deadlock", "--size", "640x360",
                    "--method", "polygon_wall"});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(r.output().find("using the trajectories in"), std::string::npos) << r.output();
  EXPECT_TRUE(fs::exists(dir / "polygon_wall" / "snapshots-deadlock.png"));
  r = run_polywall(
      {"render", filtered(dir), "--out", dir / "off", "--snapshots", "--colour", "deadlock", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("control.liveness"), std::string::npos) << r.output();
  fs::remove_all(dir);
}

}  // namespace
