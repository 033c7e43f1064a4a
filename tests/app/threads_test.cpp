// Threads inside one method: `polywall run --threads T` writes the same bytes for T = 1, 2 and 3, on a
// swarm large enough for each method's step to be split three ways (sim/simulation.h,
// kMinRobotsPerThread), with wall contacts and pair collisions in it so that every reduction is exercised.
#include <gtest/gtest.h>

#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;
using polywall::testing::read_file;

TEST(ThreadsInsideOneMethod, SameBytesForOneTwoAndThreeThreads) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-threads");
  const std::string scenario = std::string(POLYWALL_TEST_DIR) + "/split_swarm.json";
  for (const char* method : {"potential", "polygon_wall"}) {
    SCOPED_TRACE(method);
    for (int t : {1, 2, 3}) {
      const auto r = polywall::testing::run_polywall({"run", scenario, "--method", method, "--threads",
                                                      std::to_string(t), "--quiet", "--out",
                                                      dir / fmt::format("{}-{}", method, t)});
      ASSERT_EQ(r.code, 0) << r.output();
    }
    const fs::path one = dir / fmt::format("{}-1", method) / method;
    // metrics.json without "seconds", the run's wall time, which no two runs share.
    const auto metrics = [](const fs::path& run) {
      auto m = nlohmann::json::parse(read_file(run / "metrics.json"));
      m.erase("seconds");
      return m;
    };
    // The run did reach what the reductions count: pair collisions and wall contacts.
    EXPECT_GT(metrics(one)["robot_robot"]["collision_pair_steps"].get<long long>(), 0);
    EXPECT_GT(metrics(one)["robot_obstacle"]["collision_robot_steps"].get<long long>(), 0);
    for (int t : {2, 3}) {
      const fs::path other = dir / fmt::format("{}-{}", method, t) / method;
      EXPECT_EQ(metrics(other), metrics(one)) << "metrics.json with " << t << " threads";
      for (const char* file : {"trajectory.npy", "tracked.csv", "series.csv"}) {
        const std::string expected = read_file(one / file);
        ASSERT_FALSE(expected.empty()) << file;
        EXPECT_EQ(read_file(other / file), expected) << file << " with " << t << " threads";
      }
    }
  }
  fs::remove_all(dir);
}

}  // namespace
