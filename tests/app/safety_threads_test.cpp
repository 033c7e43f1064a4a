// The safety filter inside a split step: `polywall run --threads T` writes the same bytes for T = 1, 2 and
// 3 with the filter on, 25,600 robots, both methods and both collision laws (the MPS pressure is one solve,
// the filter after it is split all the same). Each robot solves alone from positions and its own nominal
// input, so no split can change a bit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;
using polywall::testing::read_file;

TEST(SafetyThreads, SameBytesForOneTwoAndThreeThreads) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-safety-threads");
  auto sc = nlohmann::json::parse(read_file(fs::path(POLYWALL_TEST_DIR) / "split_swarm_safety.json"));
  const fs::path mps = dir / "mps.json";
  {
    fs::create_directories(dir);
    auto m = sc;
    m["control"]["collision"] = {{"law", "mps"}, {"solver", "distributed"}};
    std::ofstream(mps) << m.dump();
  }
  const std::string gaussian = std::string(POLYWALL_TEST_DIR) + "/split_swarm_safety.json";
  for (const auto& law_scenario : {std::pair("gaussian", gaussian), std::pair("mps", mps.string())})
    for (const char* method : {"potential", "polygon_wall"}) {
      // Plain names, not a structured binding: the lambda below captures them, which clang 14 refuses.
      const char* law = law_scenario.first;
      const std::string& scenario = law_scenario.second;
      SCOPED_TRACE(fmt::format("{} {}", law, method));
      const auto out = [&](int t) { return dir / fmt::format("{}-{}-{}", law, method, t); };
      for (int t : {1, 2, 3}) {
        const auto r = polywall::testing::run_polywall({"run", scenario, "--method", method, "--threads",
                                                        std::to_string(t), "--quiet", "--out", out(t)});
        ASSERT_EQ(r.code, 0) << r.output();
      }
      const auto metrics = [](const fs::path& run) {
        auto m = nlohmann::json::parse(read_file(run / "metrics.json"));
        m.erase("seconds");
        return m;
      };
      const fs::path one = out(1) / method;
      // The filter did work, and what it guarantees held.
      EXPECT_GT(metrics(one)["safety"]["changed_steps"].get<long long>(), 25'600);
      EXPECT_EQ(metrics(one)["robot_robot"]["collision_pair_steps"].get<long long>(), 0);
      EXPECT_EQ(metrics(one)["robot_obstacle"]["collision_robot_steps"].get<long long>(), 0);
      for (int t : {2, 3}) {
        const fs::path other = out(t) / method;
        EXPECT_EQ(metrics(other), metrics(one)) << "metrics.json with " << t << " threads";
        for (const char* file : {"trajectory.npy", "correction.npy", "series.csv"}) {
          const std::string expected = read_file(one / file);
          ASSERT_FALSE(expected.empty()) << file;
          EXPECT_EQ(read_file(other / file), expected) << file << " with " << t << " threads";
        }
      }
    }
  fs::remove_all(dir);
}

}  // namespace
