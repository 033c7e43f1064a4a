// `polywall run` streams each saved frame to trajectory.npy: what NumPy reads back is the positions of a
// Simulation stepped here, frame for frame; the memory estimate follows where the frames are kept.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "scenario/scenario_json.h"
#include "sim/simulation.h"
#include "tests/common/files.h"
#include "tests/common/process.h"

namespace polywall {
namespace {

namespace fs = std::filesystem;
using testing::run_polywall;
using testing::run_process;

class Streamed : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::fresh_test_dir("polywall-stream"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string small_ = std::string(POLYWALL_TEST_DIR) + "/small.json";
  fs::path dir_;
};

// The positions after 0, S, 2S, ... steps of `method`, read from a Simulation stepped here (its positions,
// not its saved frames), written raw: frames x N x 2 little-endian doubles.
int write_stepped_positions(const Scenario& sc, Method method, int steps, int save_every,
                            const fs::path& raw) {
  Simulation sim(sc, method, steps, 1);
  std::ofstream out(raw, std::ios::binary);
  auto keep = [&] {
    const Eigen::Matrix2Xd& p = sim.positions();
    out.write(reinterpret_cast<const char*>(p.data()),
              static_cast<std::streamsize>(p.size() * sizeof(double)));
  };
  int frames = 1;
  keep();  // step 0
  while (sim.step())
    if (sim.steps_done() % save_every == 0) keep(), ++frames;
  return frames;
}

TEST_F(Streamed, TrajectoryReadByNumpyEqualsTheSteppedPositions) {
  const Scenario sc = load_scenario(small_);
  // Every frame, and a stride that does not divide the steps (the last kept frame is step 28).
  for (auto [steps, save_every] : {std::pair{30, 1}, std::pair{31, 4}}) {
    SCOPED_TRACE(fmt::format("--steps {} --save-every {}", steps, save_every));
    const fs::path out = dir_ / fmt::format("s{}", save_every);
    const auto r = run_polywall({"run", small_, "--steps", std::to_string(steps), "--save-every",
                                 std::to_string(save_every), "--out", out, "--quiet"});
    ASSERT_EQ(r.code, 0) << r.output();
    for (Method m : sc.methods()) {
      SCOPED_TRACE(method_name(m));
      const fs::path raw = dir_ / fmt::format("{}-{}.raw", method_name(m), save_every);
      const int frames = write_stepped_positions(sc, m, steps, save_every, raw);
      EXPECT_EQ(frames, steps / save_every + 1);
      const std::string check = fmt::format(
          "import numpy as np, sys; a = np.load(sys.argv[1]); "
          "b = np.fromfile(sys.argv[2], dtype='<f8').reshape({}, {}, 2); "
          "print(a.shape, a.dtype); sys.exit(0 if a.shape == b.shape and a.dtype == np.float64 and "
          "np.array_equal(a, b) else 1)",
          frames, sc.swarm.count());
      const auto py =
          run_process({"/usr/bin/python3", "-c", check, out / method_name(m) / "trajectory.npy", raw});
      EXPECT_EQ(py.code, 0) << py.output();
    }
  }
}

// A run's in-memory series (no sink: the recorder keeps every row), written raw: series (K+1 x 3) and
// tracked (K+1 x columns), row after row, little-endian doubles; returns tracked.csv's column names.
std::vector<std::string> write_kept_series(const Scenario& sc, Method method, int steps,
                                           const fs::path& series, const fs::path& tracked) {
  RunOptions opt;
  opt.steps = steps;
  const RunResult run = simulate(sc, method, opt);
  std::ofstream s(series, std::ios::binary), t(tracked, std::ios::binary);
  std::vector<std::string> names;
  for (const TrackedSeries& ts : run.tracked) {
    for (int j : ts.neighbours) names.push_back(fmt::format("d{}_{}", ts.id, j));
    names.push_back(fmt::format("d{}_wall", ts.id));
  }
  const auto put = [](std::ofstream& out, double x) {
    out.write(reinterpret_cast<const char*>(&x), sizeof x);
  };
  for (int k = 0; k <= steps; ++k) {
    for (const Eigen::VectorXd* v :
         {&run.series.min_pair_distance, &run.series.min_wall_distance, &run.series.formation_rms})
      put(s, (*v)[k]);
    for (const TrackedSeries& ts : run.tracked) {
      for (Eigen::Index c = 0; c < ts.neighbour_distance.cols(); ++c) put(t, ts.neighbour_distance(k, c));
      put(t, ts.wall_distance[k]);
    }
  }
  return names;
}

// NumPy reads each streamed CSV as its header's columns and one row per step, the step first, and an empty
// field (a distance that does not exist: +inf in memory) as nan. Exit 0 when both equal the raw series.
constexpr const char* kCsvCheck = R"(
import sys, numpy as np
csv, raw, names, steps = sys.argv[1], sys.argv[2], sys.argv[3].split(), int(sys.argv[4])
header = open(csv).readline().rstrip('\n').split(',')
got = np.genfromtxt(csv, delimiter=',', skip_header=1, ndmin=2)
want = np.fromfile(raw, dtype='<f8').reshape(steps + 1, len(names))
want[np.isinf(want)] = np.nan
ok = header == ['step'] + names and got.shape == (steps + 1, len(names) + 1)
ok = ok and np.array_equal(got[:, 0], np.arange(steps + 1)) and np.array_equal(got[:, 1:], want, equal_nan=True)
print(csv, header, got.shape, 'equal' if ok else 'DIFFERENT')
sys.exit(0 if ok else 1)
)";

TEST_F(Streamed, CsvsReadByNumpyEqualTheSeriesKeptInMemory) {
  // With the small diamond, and without it (its wall distances do not exist: empty fields), two robots
  // tracked, one of them on the swarm's corner.
  Scenario with = load_scenario(small_);
  with.tracked = {1, 8};
  Scenario without = with;
  without.obstacles.clear();
  constexpr int kSteps = 40;
  fs::create_directories(dir_);
  for (const Scenario* sc : {&with, &without}) {
    const bool obstacle = !sc->obstacles.empty();
    SCOPED_TRACE(obstacle ? "with the diamond" : "without obstacles");
    const fs::path file = dir_ / fmt::format("scenario-{}.json", obstacle),
                   out = dir_ / fmt::format("out-{}", obstacle);
    std::ofstream(file) << scenario_to_json(*sc).dump(2);
    const auto r = run_polywall({"run", file, "--steps", std::to_string(kSteps), "--out", out, "--quiet"});
    ASSERT_EQ(r.code, 0) << r.output();
    for (Method m : sc->methods()) {
      SCOPED_TRACE(method_name(m));
      const fs::path series = dir_ / "series.raw", tracked = dir_ / "tracked.raw";
      const std::vector<std::string> names = write_kept_series(*sc, m, kSteps, series, tracked);
      const std::string series_names = "min_pair_distance min_wall_distance formation_rms";
      std::string tracked_names;
      for (const std::string& n : names) tracked_names += n + " ";
      for (auto [csv, raw, cols] : {std::tuple{"series.csv", series, series_names},
                                    std::tuple{"tracked.csv", tracked, tracked_names}}) {
        const auto py = run_process({"/usr/bin/python3", "-c", kCsvCheck, out / method_name(m) / csv, raw,
                                     cols, std::to_string(kSteps)});
        EXPECT_EQ(py.code, 0) << py.output();
      }
    }
  }
}

TEST(MemoryEstimate, StreamedFramesAndRowsCostNoMemoryAndKeptOnesTheirBytes) {
  const Scenario sc = load_scenario(std::string(POLYWALL_TEST_DIR) + "/small.json");
  const double streamed = estimate_run_bytes(sc, 1000, 1, FrameStorage::streamed);
  EXPECT_EQ(estimate_run_bytes(sc, 1000, 7, FrameStorage::streamed), streamed);
  EXPECT_EQ(estimate_run_bytes(sc, 5000, 1, FrameStorage::streamed), streamed) << "nothing grows with K";
  // Keeping them adds the (floor(K/S)+1, N, 2) float64 array of trajectory.npy, and K+1 float64 rows of
  // series.csv (3 values) and tracked.csv (robot 8's 4 neighbours and its wall: the estimate counts 5).
  EXPECT_DOUBLE_EQ(estimate_run_bytes(sc, 1000, 7, FrameStorage::memory) - streamed,
                   (1000 / 7 + 1) * 36 * 16.0 + 1001 * 8 * (3 + 5));
}

TEST_F(Streamed, ARenderThatWouldKeepTooManyFramesIsRefusedNamingTheRunThatFits) {
  // 1M robots, 10^6 steps, a frame every 10 steps: 100001 frames of 16 MB, which no machine holds. The
  // streamed run at the stride render draws needs under 2 GB.
  fs::create_directories(dir_);
  std::ifstream in(small_);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("\"steps\": 200"), 12, "\"steps\": 1000000");
  text.replace(text.find("\"rows\": 6, \"cols\": 6"), 20, "\"rows\": 1000, \"cols\": 1000");
  text.replace(text.find("\"snapshots\": [0, 100, 200]"), 26, "\"snapshots\": [0]");
  const fs::path big = dir_ / "big.json", out = dir_ / "out";
  std::ofstream(big) << text;
  const auto r = run_polywall({"render", big, "--frames", "--every", "10", "--out", out, "--quiet"});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("1000000 robots x 1000000 steps here keeps every frame drawn in memory"),
            std::string::npos)
      << r.output();
  EXPECT_NE(r.output().find(fmt::format("`polywall run {} --save-every 10 --out {}` would fit", big.string(),
                                        out.string())),
            std::string::npos)
      << r.output();
  EXPECT_FALSE(fs::exists(out / "potential")) << "nothing is simulated or drawn";
}

}  // namespace
}  // namespace polywall
