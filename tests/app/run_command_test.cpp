// `polywall run` and `polywall validate` through the real binary.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using Result = polywall::testing::ProcessResult;
using polywall::testing::Args;
using polywall::testing::read_file;
using polywall::testing::run_polywall;
using polywall::testing::run_process;

class RunCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = polywall::testing::fresh_test_dir("polywall-app"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string small_ = std::string(POLYWALL_TEST_DIR) + "/small.json";
  fs::path dir_;
};

TEST_F(RunCommand, WritesEveryOutputInTheDocumentedShapes) {
  Result r = run_polywall({"run", small_, "--steps", "120", "--save-every", "50", "--out", dir_});
  ASSERT_EQ(r.code, 0) << r.output();
  for (const char* m : {"potential", "polygon_wall"}) {
    SCOPED_TRACE(m);
    // .npy 1.0: magic, version, header with the shape (floor(120/50)+1, 36, 2), 64-byte aligned data.
    std::string npy = read_file(dir_ / m / "trajectory.npy");
    ASSERT_GT(npy.size(), 10u);
    EXPECT_EQ(npy.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
    const size_t header = 10 + (static_cast<unsigned char>(npy[8]) | static_cast<unsigned char>(npy[9]) << 8);
    EXPECT_EQ(header % 64, 0u);
    EXPECT_NE(npy.find("'shape': (3, 36, 2)"), std::string::npos);
    EXPECT_NE(npy.find("'descr': '<f8'"), std::string::npos);
    EXPECT_EQ(npy.size(), header + 3 * 36 * 2 * 8);
    // Row 0 is the start: robot 1 at (front_x, bottom_y) = (40, 167.5).
    double xy[2];
    std::memcpy(xy, npy.data() + header, sizeof xy);
    EXPECT_EQ(xy[0], 40.0);
    EXPECT_EQ(xy[1], 167.5);

    // tracked.csv: a row per step 0..120, robot 8 (column 2, row 2) has neighbours 2, 7, 9 and 14.
    std::istringstream csv(read_file(dir_ / m / "tracked.csv"));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "step,d8_2,d8_7,d8_9,d8_14,d8_wall");
    int rows = 0;
    while (std::getline(csv, line)) rows++;
    EXPECT_EQ(rows, 121);

    json metrics = json::parse(read_file(dir_ / m / "metrics.json"));
    EXPECT_EQ(metrics["method"], m);
    EXPECT_EQ(metrics["steps"], 120);
    EXPECT_EQ(metrics["robot_obstacle"]["min_obstacle"], "diamond");
    EXPECT_EQ(metrics["tunable_parameters"], std::string(m) == "potential" ? 6 : 2);
  }
  json summary = json::parse(read_file(dir_ / "summary.json"));
  EXPECT_TRUE(summary["methods"].contains("potential"));
  EXPECT_TRUE(summary["methods"].contains("polygon_wall"));
  for (const auto& e : fs::recursive_directory_iterator(dir_))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "left behind: " << e.path();
}

TEST_F(RunCommand, NumpyReadsTheTrajectory) {
  // numpy is part of the test (make test installs python3-numpy): without it the test fails, never skips.
  ASSERT_EQ(run_process({"/usr/bin/python3", "-c", "import numpy"}).code, 0)
      << "python3-numpy is not installed";
  ASSERT_EQ(run_polywall({"run", small_, "--method", "polygon_wall", "--steps", "10", "--out", dir_}).code,
            0);
  Result r = run_process({"/usr/bin/python3", "-c",
                          "import sys, numpy as np; a = np.load(sys.argv[1]); "
                          "print(a.shape, a.dtype, a[0, 0, 0], a[0, 0, 1], a[0, 6, 0])",
                          dir_ / "polygon_wall" / "trajectory.npy"});
  ASSERT_EQ(r.code, 0) << r.output();
  // Robot 7 is column 2, row 1: one spacing behind the front.
  EXPECT_EQ(r.out, "(11, 36, 2) float64 40.0 167.5 39.0\n");
  EXPECT_FALSE(fs::exists(dir_ / "potential"));  // only the method asked for
}

TEST_F(RunCommand, SameScenarioSameBytes) {
  ASSERT_EQ(run_polywall({"run", small_, "--steps", "60", "--out", dir_ / "a", "--threads", "1"}).code, 0);
  ASSERT_EQ(run_polywall({"run", small_, "--steps", "60", "--out", dir_ / "b", "--threads", "2"}).code, 0);
  for (const char* f :
       {"potential/trajectory.npy", "polygon_wall/trajectory.npy", "polygon_wall/tracked.csv"})
    EXPECT_EQ(read_file(dir_ / "a" / f), read_file(dir_ / "b" / f)) << f;
}

TEST_F(RunCommand, BadInputExitsTwoWithAMessage) {
  struct Case {
    Args args;
    std::string words;
  };
  // 10^8 robots (the most one simulation takes), two methods: about 190 GB of working state, which no
  // --save-every or --steps changes, since frames and rows stream to files.
  fs::create_directories(dir_);
  json huge = json::parse(read_file(small_));
  huge["swarm"]["rows"] = huge["swarm"]["cols"] = 10000;
  const fs::path huge_file = dir_ / "huge.json";
  std::ofstream(huge_file) << huge.dump();
  const std::vector<Case> cases = {
      {{"run"}, "expected one SCENARIO"},
      {{"run", "/nonexistent.json"}, "/nonexistent.json: cannot open"},
      {{"run", dir_.string()}, dir_.string() + ": is a folder; expected a scenario file"},
      {{"run", small_, "--method", "potentail"},
       "--method potentail: expected potential, polygon_wall or both"},
      {{"run", small_, "--stpes", "10"}, "unknown option --stpes (did you mean --steps?)"},
      {{"run", small_, "--save-every", "0"}, "--save-every 0: expected an integer in 1.."},
      {{"run", small_, "--out", "/proc/polywall"}, "cannot create output folder /proc/polywall"},
      // A streamed run's memory does not grow with its steps, its files do: 1.4 TB here.
      {{"run", small_, "--steps", "900000000", "--out", dir_}, "of disk"},
      {{"run", huge_file, "--out", dir_ / "huge"}, "of memory, "},
      {{"run", huge_file, "--out", dir_ / "huge"}, "even one step does not fit: use fewer robots"},
      {{"rnu"}, "unknown command 'rnu' (did you mean 'run'?)"},
  };
  for (const Case& c : cases) {
    Result r = run_polywall(c.args);
    EXPECT_EQ(r.code, 2) << c.words << "\n" << r.output();
    EXPECT_NE(r.output().find(c.words), std::string::npos) << r.output();
  }
}

TEST_F(RunCommand, ScenarioWithoutTheAskedMethod) {
  fs::create_directories(dir_);
  json j = json::parse(read_file(small_));
  j["methods"].erase("potential");
  std::ofstream(dir_ / "wall-only.json") << j.dump();
  Result r = run_polywall({"run", dir_ / "wall-only.json", "--method", "potential", "--out", dir_});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("defines no methods.potential"), std::string::npos) << r.output();
}

TEST_F(RunCommand, UnstableGainsStopWithARuntimeFailureThatNamesTheInputAndNoOutputs) {
  // k_g = 1e9 is within range, but every robot starts 460 short of its goal, so the goal input of step 0
  // is alpha 2 k_g 460 = 4.6e9 for all of them: robot 1, the lowest id, is named.
  fs::create_directories(dir_);
  json j = json::parse(read_file(small_));
  j["control"]["k_g"] = 1e9;
  std::ofstream(dir_ / "unstable.json") << j.dump();
  Result r = run_polywall({"run", dir_ / "unstable.json", "--out", dir_ / "out"});
  EXPECT_EQ(r.code, 1) << r.output();
  EXPECT_NE(r.output().find("diverged at step 0: robot 1 at (40, 167.5) got a goal input (section 3.2) "
                            "of size 4.6e+09"),
            std::string::npos)
      << r.output();
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(RunCommand, AStartFarOutIsABadInputNamedWhereItIs) {
  // The case: x = 1e300 once failed as a divergence blamed on the gains.
  fs::create_directories(dir_);
  json j = json::parse(read_file(small_));
  j["swarm"]["front_x"] = 1e300;
  std::ofstream(dir_ / "far.json") << j.dump();
  Result r = run_polywall({"run", dir_ / "far.json", "--out", dir_ / "out"});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("far.json: swarm.front_x: expected a number of magnitude at most 1e+12, "
                            "got 1e+300"),
            std::string::npos)
      << r.output();
}

TEST_F(RunCommand, ValidateReportsEachFile) {
  fs::create_directories(dir_);
  json j = json::parse(read_file(small_));
  j["control"]["sigmac"] = 0.5;
  std::ofstream(dir_ / "typo.json") << j.dump();
  Result ok = run_polywall({"validate", small_});
  EXPECT_EQ(ok.code, 0) << ok.output();
  EXPECT_NE(ok.output().find("small.json: ok"), std::string::npos);
  Result bad = run_polywall({"validate", small_, dir_ / "typo.json"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output().find("typo.json: control.sigmac: unknown key; did you mean \"sigma_c\"?"),
            std::string::npos)
      << bad.output();
}

TEST_F(RunCommand, HelpDescribesEveryOption) {
  Result top = run_polywall({"--help"});
  EXPECT_EQ(top.code, 0);
  for (const char* cmd : {"run", "validate", "render", "report", "diff"})
    EXPECT_NE(top.output().find(cmd), std::string::npos);
  Result run = run_polywall({"run", "--help"});
  EXPECT_EQ(run.code, 0);
  for (const char* opt : {"--method", "--steps", "--save-every", "--out", "--threads", "--quiet"})
    EXPECT_NE(run.output().find(opt), std::string::npos) << opt;
}

}  // namespace
