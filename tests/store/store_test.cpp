// The run store: a run written and found again is the run that was written, bit for bit; another
// scenario's run is not found; a damaged file is bad input that names it.
#include "store/store.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "sim/metrics_table.h"
#include "store/run_files.h"
#include "store/step_csv.h"
#include "tests/common/files.h"

namespace polywall::store {
namespace {

namespace fs = std::filesystem;

class RunStore : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-store").string();
    sc_ = load_scenario(POLYWALL_SOURCE_DIR "/tests/app/small.json");
    RunOptions opt;
    opt.steps = 60;
    opt.save_every = 3;
    runs_ = simulate_methods(sc_, sc_.methods(), opt, 1);
    sc_.steps = 60;  // the runs are of the whole (shortened) scenario
    write_runs(dir_, sc_, runs_);
    // What main() writes last after a command that succeeded (store/output_folder.h): the folder is then
    // one whose runs may be reused.
    std::ofstream(dir_ + "/status.json") << R"({"command": "run", "exit_status": 0})";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
  Scenario sc_;
  std::vector<RunResult> runs_;
};

TEST_F(RunStore, FindsTheRunItWroteBitForBit) {
  for (const RunResult& written : runs_) {
    const std::optional<RunResult> found =
        find_run(dir_, sc_, *find_contender(sc_, method_name(written.method)));
    ASSERT_TRUE(found) << method_name(written.method);
    EXPECT_EQ(found->steps, written.steps);
    EXPECT_EQ(found->save_every, 3);
    EXPECT_EQ(found->trajectory, written.trajectory);
    EXPECT_EQ(found->series.min_pair_distance, written.series.min_pair_distance);
    EXPECT_EQ(found->series.min_wall_distance, written.series.min_wall_distance);
    EXPECT_EQ(found->series.formation_rms, written.series.formation_rms);
    ASSERT_EQ(found->tracked.size(), written.tracked.size());
    for (size_t i = 0; i < written.tracked.size(); ++i) {
      EXPECT_EQ(found->tracked[i].id, written.tracked[i].id);
      EXPECT_EQ(found->tracked[i].neighbours, written.tracked[i].neighbours);
      EXPECT_EQ(found->tracked[i].neighbour_distance, written.tracked[i].neighbour_distance);
      EXPECT_EQ(found->tracked[i].wall_distance, written.tracked[i].wall_distance);
    }
    for (const MetricDef& def : metric_defs())
      EXPECT_EQ(metric_value(def, found->metrics), metric_value(def, written.metrics)) << def.key;
  }
}

TEST_F(RunStore, AnotherScenariosRunIsNotFound) {
  Scenario other = sc_;
  other.hash = "another";
  for (Contender& c : other.contenders) c.hash = other.hash;  // a run is matched by its contender's hash
  EXPECT_FALSE(find_run(dir_, other, *find_contender(other, "potential")));
  EXPECT_FALSE(find_run(dir_ + "/nowhere", sc_, *find_contender(sc_, "potential")));
}

TEST_F(RunStore, ReusesWhatHoldsTheStepsAndSimulatesTheRest) {
  // Stride 6 is kept by a stride-3 run, thinned to what a fresh stride-6 run keeps; stride 2 is not, so
  // that run is simulated again.
  ObtainedRuns six = reuse_or_simulate(dir_, sc_, sc_.contenders, 6, {});
  EXPECT_EQ(six.reused, (std::vector<std::string>{"potential", "polygon_wall"}));
  RunOptions opt;
  opt.save_every = 6;
  const RunResult fresh = simulate(sc_, sc_.methods()[0], opt);
  EXPECT_EQ(six.runs[0].save_every, 6);
  EXPECT_EQ(six.runs[0].trajectory, fresh.trajectory);
  ObtainedRuns two = reuse_or_simulate(dir_, sc_, sc_.contenders, 2, {});
  EXPECT_TRUE(two.reused.empty());
  EXPECT_EQ(two.runs[0].save_every, 2);
}

TEST_F(RunStore, ATruncatedTrajectoryIsBadInputNamingIt) {
  const std::string npy = contender_dir(dir_, "polygon_wall") + "/trajectory.npy";
  fs::resize_file(npy, fs::file_size(npy) - 8);
  try {
    find_run(dir_, sc_, *find_contender(sc_, "polygon_wall"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(npy), std::string::npos) << e.what();
  }
}

TEST(StepCsv, RowsGoOutAsTheyComeAndMissingRowsLeaveNoFile) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-step-csv");
  fs::create_directories(dir);
  const std::vector<TrackedSeries> tracked = {{5, {2, 4}, {}, {}}};
  const double far = std::numeric_limits<double>::infinity();
  {
    StepCsv rows(dir.string(), 2);  // rows 0, 1 and 2
    rows.begin(tracked);
    const double d[] = {1.5, 0.25, far};
    rows.record({0, 1.0, far, 0.0, d});
    rows.record({1, 0.5, -0.125, 1e-20, d});
    EXPECT_THROW(rows.commit(), RuntimeError) << "a row is missing";
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "neither file, nor a temporary";
  StepCsv rows(dir.string(), 1);
  rows.begin(tracked);
  const double d[] = {1.5, 0.25, far};
  rows.record({0, 1.0, far, 0.0, d});
  rows.record({1, 0.5, -0.125, 1e-20, d});
  rows.commit();
  // The shortest text that reads back exactly (1e-20, not 1.0000000000000001e-20); no distance, no text.
  EXPECT_EQ(polywall::testing::read_file(dir / "series.csv"),
            "step,min_pair_distance,min_wall_distance,formation_rms\n0,1,,0\n1,0.5,-0.125,1e-20\n");
  EXPECT_EQ(polywall::testing::read_file(dir / "tracked.csv"),
            "step,d5_2,d5_4,d5_wall\n0,1.5,0.25,\n1,1.5,0.25,\n");
  fs::remove_all(dir);
}

TEST(SaveEvery, TheGcdOfTheStepsDrawnAndTheLimit) {
  EXPECT_EQ(save_every_for({0, 600, 1200}, 5), 5);
  EXPECT_EQ(save_every_for({0, 600, 1202}, 5), 1);
  EXPECT_EQ(save_every_for({0, 600, 1200}, 0), 600);
  EXPECT_EQ(save_every_for({0, 600}, 1), 1);
  EXPECT_EQ(save_every_for({0}, 0), 1);
  EXPECT_EQ(save_every_for({}, 0), 1);
}

}  // namespace
}  // namespace polywall::store
