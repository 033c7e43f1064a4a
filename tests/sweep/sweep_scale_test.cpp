// Sweeps at cluster scale through the real binary (label slow): a million-run plan and its Slurm script
// under an address-space limit of 1 GB, where the plans of earlier versions took 7 GB.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <fstream>
#include <string>

#include "tests/common/process.h"
#include "tests/sweep/sweep_test_files.h"

namespace {

namespace fs = std::filesystem;
using polywall::testing::read_file;
using polywall::testing::run_polywall;

TEST(SweepScale, AMillionRunPlanWithSlurmFitsInAGigabyte) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-sweep-scale");
  polywall::testing::copy_tiny(dir);
  const std::string sweep = polywall::testing::write_text(dir, "million.json", R"({"name": "million",
    "base": "tiny.json", "overrides": {"steps": 60, "tracked": []},
    "studies": [{"name": "g", "method": "polygon_wall",
                 "axes": {"methods.polygon_wall.k_w": {"from": 0.1, "to": 1.6, "num": 1000},
                          "methods.polygon_wall.H": {"from": 0.5, "to": 2, "num": 1000}}}]})");
  const auto r =
      run_polywall({"sweep", sweep, "--out", dir / "out", "--slurm", "1000", "--max-array-size", "1001"},
                   {.limits = {{RLIMIT_AS, 1ul << 30}}, .timeout_seconds = 600});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(r.out.find("1000 shards in 1 job array(s) of at most 1001 tasks"), std::string::npos) << r.out;
  // plan.json: one run a line, every index once and in order, each with a run id of 16 hex digits.
  std::ifstream plan(dir / "out" / "plan.json");
  long long next = 0;
  for (std::string line; std::getline(plan, line);) {
    if (line.rfind("    {\"index\": ", 0) != 0) continue;
    const long long index = std::stoll(line.substr(14));
    if (index != next) {
      ADD_FAILURE() << "run " << next << " expected, got: " << line;
      break;
    }
    const size_t id = line.find("\"run_id\": \"");
    ASSERT_NE(id, std::string::npos) << line;
    const std::string hex = line.substr(id + 11, 16);
    ASSERT_EQ(hex.find_first_not_of("0123456789abcdef"), std::string::npos) << line;
    ASSERT_EQ(line.substr(id + 27, 2), "\"}") << line;
    next++;
  }
  EXPECT_EQ(next, 1'000'000);
  const std::string script = read_file(dir / "out" / "sweep.sbatch");
  EXPECT_NE(script.find("shards=1000\n"), std::string::npos);
  EXPECT_EQ(read_file(dir / "out" / "shards.json"), "{\"count\":1000}\n");
  fs::remove_all(dir);
}

}  // namespace
