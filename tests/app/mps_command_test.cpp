// The MPS pressure through the real binary: the same bytes run after run and whatever --threads says,
// pressure.npy beside the trajectory, metrics.json's `pressure` group, and `render --colour pressure`.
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

// polywall with `args` split at spaces (the test's paths have none).
polywall::testing::ProcessResult polywall(const std::string& args) {
  std::istringstream words(args);
  polywall::testing::Args argv;
  for (std::string w; words >> w;) argv.emplace_back(w);
  return polywall::testing::run_polywall(argv);
}

class MpsCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = polywall::testing::fresh_test_dir("polywall-mps"); }
  void TearDown() override { fs::remove_all(dir_); }
  // small-mps.json with the distributed solve, written into the test's folder.
  std::string distributed() const {
    json j = json::parse(read_file(kCentral));
    j["name"] = "small-mps-distributed";
    j["control"]["collision"] = {{"law", "mps"}, {"solver", "distributed"}, {"rounds", 3}};
    fs::create_directories(dir_);
    const std::string path = (dir_ / "distributed.json").string();
    std::ofstream(path) << j.dump(2);
    return path;
  }
  const std::string kCentral = std::string(POLYWALL_TEST_DIR) + "/small-mps.json";
  fs::path dir_;
};

constexpr const char* kFiles[] = {"trajectory.npy", "pressure.npy", "series.csv", "tracked.csv"};

TEST_F(MpsCommand, TwoRunsAndAnyThreadCountGiveTheSameBytes) {
  for (const std::string& file : {kCentral, distributed()}) {
    SCOPED_TRACE(file);
    const std::string a = (dir_ / "a").string(), b = (dir_ / "b").string(), c = (dir_ / "c").string();
    for (const auto& [out, threads] : {std::pair{a, 1}, std::pair{b, 1}, std::pair{c, 2}}) {
      auto r = polywall(fmt::format("run {} --out {} --threads {} --quiet", file, out, threads));
      ASSERT_EQ(r.code, 0) << r.output();
    }
    for (const char* m : {"potential", "polygon_wall"})
      for (const char* f : kFiles) {
        const std::string first = read_file(fs::path(a) / m / f);
        EXPECT_GT(first.size(), 0u) << m << "/" << f;
        EXPECT_EQ(first, read_file(fs::path(b) / m / f)) << m << "/" << f << ": a second run differs";
        EXPECT_EQ(first, read_file(fs::path(c) / m / f)) << m << "/" << f << ": --threads 2 differs";
      }
    for (const std::string& out : {a, b, c}) fs::remove_all(out);
  }
}

TEST_F(MpsCommand, PressureNpyAndMetricsJsonHoldThePressure) {
  auto r = polywall(fmt::format("run {} --out {} --save-every 100 --quiet", kCentral, dir_.string()));
  ASSERT_EQ(r.code, 0) << r.output();
  // numpy reads it as (frames, N): steps 0, 100, 200, 300 of 144 robots, none below 0 (the clamp).
  const std::string check =
      "import numpy, sys; p = numpy.load(sys.argv[1]); t = numpy.load(sys.argv[2]); "
      "assert p.shape == (4, 144), p.shape; assert t.shape == (4, 144, 2); assert (p >= 0).all(); "
      "assert p.max() > 0; assert (p[0] == 0).sum() > 40";
  auto py =
      polywall::testing::run_process({"/usr/bin/python3", "-c", check, dir_ / "polygon_wall" / "pressure.npy",
                                      dir_ / "polygon_wall" / "trajectory.npy"});
  EXPECT_EQ(py.code, 0) << py.output();
  const json m = json::parse(read_file(dir_ / "polygon_wall" / "metrics.json"));
  ASSERT_TRUE(m["pressure"].is_object()) << m.dump(2);
  EXPECT_LT(m["pressure"]["residual_mean"].get<double>(), 1e-12);  // the central solve is exact
  // A sparse factorization solves it: conjugate gradients would only refine a residual above 1e-13.
  EXPECT_EQ(m["pressure"]["iterations_mean"].get<double>(), 0);
  EXPECT_GT(m["pressure"]["free_surface_mean"].get<double>(), 0);
  EXPECT_TRUE(m["pressure"]["messages_per_robot"].is_null());  // nothing is exchanged between robots
  // The Gaussian has no pressure: the group is null, and no pressure.npy is written.
  const std::string gaussian = (dir_ / "gaussian.json").string();
  json g = json::parse(read_file(kCentral));
  g["control"].erase("collision");
  g["control"]["k_c"] = 1.0;
  g["control"]["sigma_c"] = 0.5;
  std::ofstream(gaussian) << g.dump();
  r = polywall(fmt::format("run {} --out {}/g --steps 20 --quiet", gaussian, dir_.string()));
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_TRUE(json::parse(read_file(dir_ / "g" / "polygon_wall" / "metrics.json"))["pressure"].is_null());
  EXPECT_FALSE(fs::exists(dir_ / "g" / "polygon_wall" / "pressure.npy"));
  // --colour pressure on the Gaussian is a bad input, named.
  r = polywall(fmt::format("render {} --out {}/g --colour pressure --quiet", gaussian, dir_.string()));
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("--colour pressure"), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("Gaussian"), std::string::npos) << r.output();
  r = polywall(fmt::format("render {} --out {} --colour heat", kCentral, dir_.string()));
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("expected plain, pressure, safety or deadlock"), std::string::npos) << r.output();
}

TEST_F(MpsCommand, RenderColoursByPressureFromTheRunsFiles) {
  auto r = polywall(fmt::format("run {} --out {} --quiet", kCentral, dir_.string()));
  ASSERT_EQ(r.code, 0) << r.output();
  r = polywall(
      fmt::format("render {} --out {} --snapshots --colour pressure --size 640x360 --method polygon_wall",
                  kCentral, dir_.string()));
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(r.output().find("using the trajectories in"), std::string::npos) << r.output();
  for (const char* f : {"snapshot-0-pressure.png", "snapshot-150-pressure.png", "snapshots-pressure.png"})
    EXPECT_TRUE(fs::exists(dir_ / "polygon_wall" / f)) << f;
  EXPECT_FALSE(fs::exists(dir_ / "polygon_wall" / "snapshot-0.png"));  // plain snapshots keep their names
}

}  // namespace
