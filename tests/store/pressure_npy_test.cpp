// pressure.npy goes through the run store's one .npy reader (store/npy.h map_npy), the trajectory's: an MPS
// run's pressure comes back bit for bit, and a damaged file gets the mapped reader's checks and messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "store/npy.h"
#include "store/store.h"
#include "tests/common/files.h"

namespace polywall::store {
namespace {

namespace fs = std::filesystem;

class PressureNpy : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-pressure").string();
    nlohmann::json j = nlohmann::json::parse(std::ifstream(POLYWALL_SOURCE_DIR "/tests/app/small.json"));
    j["steps"] = 120;
    j["snapshots"] = {0, 120};
    j["control"]["collision"] = {{"law", "mps"}, {"solver", "distributed"}, {"rounds", 2}};
    sc_ = parse_scenario(j.dump(), "small-mps.json");
    RunOptions opt;
    opt.save_every = 12;
    runs_ = simulate_methods(sc_, {Method::polygon_wall}, opt, 1);
    write_runs(dir_, sc_, runs_);
    std::ofstream(dir_ + "/status.json") << R"({"command": "run", "exit_status": 0})";
    npy_ = contender_dir(dir_, "polygon_wall") + "/pressure.npy";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string input_error_of_find() {
    try {
      find_run(dir_, sc_, *find_contender(sc_, "polygon_wall"));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string dir_, npy_;
  Scenario sc_;
  std::vector<RunResult> runs_;
};

TEST_F(PressureNpy, ComesBackBitForBit) {
  const std::optional<RunResult> found = find_run(dir_, sc_, *find_contender(sc_, "polygon_wall"));
  ASSERT_TRUE(found);
  ASSERT_EQ(found->pressure.rows(), 36);
  ASSERT_EQ(found->pressure.cols(), 120 / 12 + 1);
  EXPECT_EQ(found->pressure, runs_[0].pressure);
  EXPECT_GT(found->pressure.maxCoeff(), 0);  // a pressure that is not all zeros, so the test can see
}

TEST_F(PressureNpy, ATruncatedFileGetsTheMappedReadersCheck) {
  fs::resize_file(npy_, fs::file_size(npy_) - 8);
  const std::string msg = input_error_of_find();
  EXPECT_NE(msg.find(npy_ + ": its header claims 396 float64 elements"), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated or padded"), std::string::npos) << msg;
}

TEST_F(PressureNpy, AnotherShapeIsNamed) {
  // A header for 37 robots instead of 36, over a body of the right length for it.
  std::ofstream(npy_, std::ios::binary | std::ios::trunc)
      << npy_header({11, 37}) << std::string(11 * 37 * sizeof(double), '\0');
  const std::string msg = input_error_of_find();
  EXPECT_NE(msg.find(npy_ + ": not the (frames=11, N=36) float64 array its metrics.json describes"),
            std::string::npos)
      << msg;
}

}  // namespace
}  // namespace polywall::store
