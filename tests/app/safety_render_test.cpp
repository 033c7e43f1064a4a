// `polywall render --colour safety` through the real binary: robots coloured by the filter's correction,
// from the run's correction.npy or a fresh simulation, and a clear input error without the filter.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using polywall::testing::read_file;

polywall::testing::ProcessResult polywall(const std::string& args) {
  std::istringstream words(args);
  polywall::testing::Args argv;
  for (std::string w; words >> w;) argv.emplace_back(w);
  return polywall::testing::run_polywall(argv);
}

class SafetyRender : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = polywall::testing::fresh_test_dir("polywall-safety-render"); }
  void TearDown() override { fs::remove_all(dir_); }
  // small.json (36 robots, one obstacle, 200 steps) with the barrier filter, in the test's folder.
  std::string filtered() const {
    json j = json::parse(read_file(kSmall));
    j["name"] = "small-safety";
    j["control"]["safety"] = {{"filter", "barrier"}};
    fs::create_directories(dir_);
    const std::string path = (dir_ / "safety.json").string();
    std::ofstream(path) << j.dump(2);
    return path;
  }
  const std::string kSmall = std::string(POLYWALL_TEST_DIR) + "/small.json";
  fs::path dir_;
};

TEST_F(SafetyRender, ColoursByCorrectionFromTheRunsFiles) {
  const std::string sc = filtered();
  auto r = polywall(fmt::format("run {} --out {} --quiet", sc, dir_.string()));
  ASSERT_EQ(r.code, 0) << r.output();
  ASSERT_TRUE(fs::exists(dir_ / "polygon_wall" / "correction.npy"));
  r = polywall(
      fmt::format("render {} --out {} --snapshots --colour safety --size 640x360 --method polygon_wall", sc,
                  dir_.string()));
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(r.output().find("using the trajectories in"), std::string::npos) << r.output();
  for (const char* f : {"snapshot-0-safety.png", "snapshot-100-safety.png", "snapshots-safety.png"})
    EXPECT_TRUE(fs::exists(dir_ / "polygon_wall" / f)) << f;
  EXPECT_FALSE(fs::exists(dir_ / "polygon_wall" / "snapshot-0.png"));  // plain snapshots keep their names
  // The plain snapshot of the same step differs: the robots' colours and the colour bar.
  r = polywall(fmt::format("render {} --out {} --snapshots --size 640x360 --method polygon_wall --quiet", sc,
                           dir_.string()));
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(read_file(dir_ / "polygon_wall" / "snapshot-100.png"),
            read_file(dir_ / "polygon_wall" / "snapshot-100-safety.png"));
}

TEST_F(SafetyRender, WithoutTheFilterIsABadInputNamed) {
  auto r =
      polywall(fmt::format("render {} --out {} --snapshots --colour safety --quiet", kSmall, dir_.string()));
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("--colour safety"), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("control.safety"), std::string::npos) << r.output();
  r = polywall(fmt::format("render {} --out {} --trajectories --colour safety", filtered(), dir_.string()));
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("--snapshots, --frames and --video"), std::string::npos) << r.output();
}

}  // namespace
