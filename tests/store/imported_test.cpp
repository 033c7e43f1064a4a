// The user's own method as a contender (store/imported.h): a built-in run's own trajectory.npy read back
// as a trajectory gives its metrics, series and tracked distances to the bit (one code path, sim/replay.h);
// bad files are bad input naming the file and what is wrong; a run folder is read whatever its hash.
#include "store/imported.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "sim/metrics_table.h"
#include "store/run_files.h"
#include "store/store.h"
#include "tests/common/files.h"

namespace polywall::store {
namespace {

namespace fs = std::filesystem;

class OwnMethod : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-imported").string();
    sc_ = load_scenario(POLYWALL_SOURCE_DIR "/tests/app/small.json");
    sc_.steps = 80;
    RunOptions opt;
    opt.save_every = 1;
    runs_ = simulate_methods(sc_, sc_.methods(), opt, 1);
    write_runs(dir_, sc_, runs_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Contender trajectory(const std::string& path) const {
    Contender c{"mine", Method::polygon_wall, sc_.control, sc_.hash};
    c.source = ContenderSource::trajectory;
    c.path = path;
    return c;
  }
  std::string message(const Contender& c) const {
    try {
      read_own_run(sc_, c);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  void write_npy(const std::string& path, const Eigen::MatrixXd& frames, int robots) const {
    std::ofstream out(path, std::ios::binary);
    std::string header = fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}, 2), }}",
                                     frames.cols(), robots);
    header.resize(118, ' ');
    header += '\n';
    out << "\x93NUMPY" << char(1) << char(0) << char(header.size() & 0xff) << char(header.size() >> 8)
        << header;
    out.write(reinterpret_cast<const char*>(frames.data()), frames.size() * 8);
  }
  Eigen::MatrixXd frames_of(const RunResult& run) const {
    Eigen::MatrixXd f(2 * run.robots(), run.frames());
    for (int k = 0; k < run.frames(); ++k) f.col(k) = run.trajectory.frame(k).reshaped();
    return f;
  }
  std::string dir_;
  Scenario sc_;
  std::vector<RunResult> runs_;
};

TEST_F(OwnMethod, ABuiltInRunsOwnTrajectoryGivesItsMetricsToTheBit) {
  for (const RunResult& built : runs_) {
    const std::string name = method_name(built.method);
    const RunResult back = read_own_run(sc_, trajectory(dir_ + "/" + name + "/trajectory.npy"));
    EXPECT_EQ(back.trajectory, built.trajectory) << name;
    EXPECT_EQ(back.series.min_pair_distance, built.series.min_pair_distance) << name;
    EXPECT_EQ(back.series.min_wall_distance, built.series.min_wall_distance) << name;
    EXPECT_EQ(back.series.formation_rms, built.series.formation_rms) << name;
    ASSERT_EQ(back.tracked.size(), built.tracked.size());
    for (size_t i = 0; i < built.tracked.size(); ++i) {
      EXPECT_EQ(back.tracked[i].neighbours, built.tracked[i].neighbours);
      EXPECT_EQ(back.tracked[i].neighbour_distance, built.tracked[i].neighbour_distance);
      EXPECT_EQ(back.tracked[i].wall_distance, built.tracked[i].wall_distance);
    }
    for (const MetricDef& def : metric_defs()) {
      if (def.key.starts_with("pressure") || def.key.starts_with("safety") || def.key.starts_with("field") ||
          def.key == "tunable_parameters")
        continue;  // need the run's inputs or its method: absent from a trajectory
      EXPECT_EQ(metric_value(def, back.metrics), metric_value(def, built.metrics)) << name << " " << def.key;
    }
    EXPECT_FALSE(back.metrics.has_pressure || back.metrics.has_safety);
  }
}

// Past 1e5 robot-frames the replay measures the pairs on a second thread (sim/replay.cpp): the same bits.
TEST_F(OwnMethod, ALargeTrajectoryReplayedOnTwoThreadsGivesItsMetricsToTheBit) {
  Scenario sc = load_scenario(POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json");
  sc.steps = 70;  // 1600 robots x 71 frames
  RunOptions opt;
  opt.save_every = 1;
  const RunResult built = simulate(sc, Method::polygon_wall, opt, 1);
  write_npy(dir_ + "/diamond.npy", frames_of(built), built.robots());
  Contender c{"mine", Method::polygon_wall, sc.control, sc.hash};
  c.source = ContenderSource::trajectory;
  c.path = dir_ + "/diamond.npy";
  const RunResult back = read_own_run(sc, c);
  EXPECT_EQ(back.series.min_pair_distance, built.series.min_pair_distance);
  EXPECT_EQ(back.series.min_wall_distance, built.series.min_wall_distance);
  EXPECT_EQ(back.series.formation_rms, built.series.formation_rms);
  EXPECT_EQ(metrics_to_json(sc, back)["robot_robot"], metrics_to_json(sc, built)["robot_robot"]);
  EXPECT_EQ(metrics_to_json(sc, back)["robot_obstacle"], metrics_to_json(sc, built)["robot_obstacle"]);
  EXPECT_EQ(metrics_to_json(sc, back)["detour"], metrics_to_json(sc, built)["detour"]);

  // The values are checked frame by frame as the two threads replay them: a bad one late in the file
  // stops the replay, and the first bad value, not the second, is named.
  Eigen::MatrixXd bad = frames_of(built);
  bad(2 * 99 + 1, 60) = std::numeric_limits<double>::infinity();
  bad(2 * 9, 65) = std::numeric_limits<double>::quiet_NaN();
  write_npy(dir_ + "/diamond.npy", bad, built.robots());
  try {
    read_own_run(sc, c);
    ADD_FAILURE() << "no error for a trajectory with inf at frame 60";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("index [60, 99, 1] (step 60, robot 100) is inf"), std::string::npos)
        << e.what();
  }
}

TEST_F(OwnMethod, AnImportedCsvInAnyOrderIsTheSameRun) {
  const RunResult& built = runs_[0];
  const std::string path = dir_ + "/mine.csv";
  {
    std::ofstream out(path);
    out << "step,id,x,y\n";
    for (int k = built.frames() - 1; k >= 0; --k)
      for (int i = built.robots() - 1; i >= 0; --i)
        out << fmt::format("{},{},{:.17g},{:.17g}\n", k, i + 1, built.trajectory.frame(k)(0, i),
                           built.trajectory.frame(k)(1, i));
  }
  const RunResult back = read_own_run(sc_, trajectory(path));
  EXPECT_EQ(back.trajectory, built.trajectory);
  EXPECT_EQ(back.series.min_pair_distance, built.series.min_pair_distance);
}

TEST_F(OwnMethod, BadTrajectoriesNameTheFileAndWhatIsWrong) {
  const RunResult& built = runs_[0];
  const int n = built.robots();
  Eigen::MatrixXd f = frames_of(built);
  const std::string p = dir_ + "/bad.npy";

  write_npy(p, f.topRows(2 * (n - 1)), n - 1);
  EXPECT_NE(message(trajectory(p)).find(fmt::format("{} robots, the scenario has N = {}", n - 1, n)),
            std::string::npos)
      << message(trajectory(p));

  write_npy(p, f.leftCols(f.cols() - 1), n);
  EXPECT_NE(message(trajectory(p)).find("the scenario's 80 steps need 81"), std::string::npos)
      << message(trajectory(p));

  Eigen::MatrixXd nan = f;
  nan(7, 30) = std::numeric_limits<double>::quiet_NaN();
  write_npy(p, nan, n);
  EXPECT_NE(message(trajectory(p)).find("index [30, 3, 1] (step 30, robot 4) is nan"), std::string::npos)
      << message(trajectory(p));

  Eigen::MatrixXd moved = f;
  moved(0, 0) += 1e-3;
  write_npy(p, moved, n);
  EXPECT_NE(message(trajectory(p)).find("robot 1 starts at"), std::string::npos) << message(trajectory(p));
  Contender unchecked = trajectory(p);
  unchecked.check_start = false;
  EXPECT_NO_THROW(read_own_run(sc_, unchecked));

  write_npy(p, f, n);
  fs::resize_file(p, fs::file_size(p) - 16);
  EXPECT_NE(message(trajectory(p)).find("truncated or damaged"), std::string::npos) << message(trajectory(p));

  const std::string csv = dir_ + "/bad.csv";
  std::ofstream(csv) << "step,id,x,y\n0,1,0,0\n";
  EXPECT_NE(message(trajectory(csv)).find("no row for robot 2 at step 0"), std::string::npos)
      << message(trajectory(csv));
  std::ofstream(csv) << "step,id,x,y\n0,99,0,0\n";
  EXPECT_NE(message(trajectory(csv)).find("row 2: id 99: expected 1 to N"), std::string::npos)
      << message(trajectory(csv));
}

// A trajectory kept every S steps is measured at those steps (MetricsRecorder::sample_every): its frames
// and its series at the kept steps are the run's to the bit, every other metric is the run's sampled
// (no closer pair, no more collisions, no longer path than the run's own), and it says so.
TEST_F(OwnMethod, AKeptEverySStepsTrajectoryIsMeasuredAtItsFrames) {
  constexpr int kEvery = 4;
  const RunResult& built = runs_[1];
  const Eigen::MatrixXd all = frames_of(built);
  Eigen::MatrixXd kept(all.rows(), built.steps / kEvery + 1);
  for (Eigen::Index f = 0; f < kept.cols(); ++f) kept.col(f) = all.col(f * kEvery);
  const std::string p = dir_ + "/every4.npy";
  write_npy(p, kept, built.robots());
  Contender c = trajectory(p);
  c.save_every = kEvery;
  const RunResult back = read_own_run(sc_, c);
  EXPECT_EQ(back.save_every, kEvery);
  EXPECT_EQ(back.steps, built.steps);
  EXPECT_EQ(back.metrics.sampled_every, kEvery);
  EXPECT_EQ(back.trajectory, built.trajectory.every(kEvery));
  ASSERT_EQ(back.series.min_pair_distance.size(), built.series.min_pair_distance.size());
  for (int k = 0; k <= built.steps; ++k) {
    const int measured = k - k % kEvery;  // the kept step whose row holds at k
    EXPECT_EQ(back.series.min_pair_distance[k], built.series.min_pair_distance[measured]) << k;
    EXPECT_EQ(back.series.min_wall_distance[k], built.series.min_wall_distance[measured]) << k;
    EXPECT_EQ(back.series.formation_rms[k], built.series.formation_rms[measured]) << k;
    EXPECT_EQ(back.tracked[0].wall_distance[k], built.tracked[0].wall_distance[measured]) << k;
  }
  const Metrics &b = back.metrics, &m = built.metrics;
  EXPECT_GE(b.min_pair_distance, m.min_pair_distance);
  EXPECT_GE(b.min_wall_distance, m.min_wall_distance);
  EXPECT_LE(b.pair_collision_steps, m.pair_collision_steps);
  EXPECT_LE(b.detour_mean, m.detour_mean);
  EXPECT_EQ(b.formation_rms_final, m.formation_rms_final);  // step K is kept
  const auto j = metrics_to_json(sc_, back);
  ASSERT_TRUE(j.contains("sampled")) << j.dump();
  EXPECT_EQ(j["sampled"]["every"], kEvery);
  EXPECT_FALSE(metrics_to_json(sc_, built).contains("sampled"));

  // Frames that do not cover the steps, or a stride that does not divide them, are named.
  write_npy(p, kept.leftCols(kept.cols() - 1), built.robots());
  EXPECT_NE(message(c).find("every4.npy: 20 frames (steps 0 to 76, save_every 4): the scenario's 80 steps "
                            "need 21"),
            std::string::npos)
      << message(c);
  c.save_every = 3;
  EXPECT_NE(message(c).find("save_every = 3 does not divide the scenario's 80 steps"), std::string::npos)
      << message(c);
}

// A run folder of a run with the liveness stage brings its deadlock record, as the filter's correction and
// MPS's pressure come with theirs: the player's deadlock mode draws from it.
TEST_F(OwnMethod, ARunFolderKeepsItsDeadlockRecord) {
  Scenario live = sc_;
  live.control.safety.filter = SafetyFilter::barrier;
  live.control.liveness.rule = LivenessRule::tangent;
  live.control.liveness.window = 5;
  RunOptions opt;
  opt.save_every = 1;
  const std::vector<RunResult> runs = simulate_methods(live, {Method::polygon_wall}, opt, 1);
  ASSERT_GT(runs[0].deadlock.size(), 0);
  const std::string dir = dir_ + "/live";
  write_runs(dir, live, runs);
  ASSERT_TRUE(fs::exists(dir + "/polygon_wall/deadlock.npy"));
  Contender c{"theirs", Method::polygon_wall, live.control, live.hash};
  c.source = ContenderSource::run;
  c.path = dir + "/polygon_wall";
  const RunResult back = read_own_run(live, c);
  EXPECT_TRUE(back.metrics.has_liveness);
  EXPECT_EQ(back.deadlock, runs[0].deadlock);
}

TEST_F(OwnMethod, ARunFolderIsReadWhateverItsScenarioHash) {
  Scenario other = sc_;
  other.hash = "another";  // the comparison's file, not the one the run was made from
  Contender c{"theirs", Method::polygon_wall, sc_.control, other.hash};
  c.source = ContenderSource::run;
  c.path = dir_ + "/polygon_wall";
  const RunResult back = read_own_run(other, c);
  EXPECT_EQ(back.trajectory, runs_[1].trajectory);
  EXPECT_EQ(back.contender, "theirs");
  other.steps = 90;
  try {
    read_own_run(other, c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("80 steps, the scenario"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace polywall::store
