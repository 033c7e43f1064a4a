// `polywall sweep` through the real binary: results against `polywall run`, independence from --jobs
// and from sharding, resuming, surviving SIGKILL, and its exit codes.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/common/process.h"
#include "tests/sweep/sweep_test_files.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using polywall::testing::Args;
using polywall::testing::read_file;
using polywall::testing::run_polywall;
using Result = polywall::testing::ProcessResult;

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) rows.back().push_back(cell);
    if (!line.empty() && line.back() == ',') rows.back().push_back("");
  }
  return rows;
}

// A run's folder in a sweep folder: runs/<the id's first two hex digits>/<id>/.
fs::path run_folder(const fs::path& sweep_dir, const std::string& id) {
  return sweep_dir / "runs" / id.substr(0, 2) / id;
}

class SweepCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-sweep-cmd");
    polywall::testing::copy_tiny(dir_);
    sweep_ = polywall::testing::write_text(
        dir_, "tiny-sweep.json", read_file(std::string(POLYWALL_SWEEP_TEST_DIR) + "/tiny-sweep.json"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Runs the sweep into dir_/name, with `more` arguments, and returns the command's result.
  Result sweep(const std::string& name, const Args& more = {}) {
    Args args = {"sweep", sweep_, "--out", dir_ / name};
    args.insert(args.end(), more.begin(), more.end());
    return run_polywall(args);
  }
  fs::path dir_;
  std::string sweep_;
};

TEST_F(SweepCommand, ARowEqualsTheMetricsOfPolywallRun) {
  Result r = sweep("s", {"--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  const auto rows = csv_rows(read_file(dir_ / "s" / "results.csv"));
  ASSERT_EQ(rows.size(), 13u) << "a header and twelve runs";
  const std::vector<std::string>& header = rows[0];
  ASSERT_EQ(header[4], "status");
  for (int index : {2, 9}) {
    const std::vector<std::string>& row = rows[index + 1];
    SCOPED_TRACE(index);
    // The run's own resolved scenario, through `polywall run`.
    const fs::path scenario = run_folder(dir_ / "s", row[3]) / "scenario.json";
    Result run = run_polywall({"run", scenario, "--method", row[2], "--out", dir_ / "run", "--quiet"});
    ASSERT_EQ(run.code, 0) << run.output();
    const json metrics = json::parse(read_file(dir_ / "run" / row[2] / "metrics.json"));
    int compared = 0;
    for (size_t c = 0; c < header.size(); ++c) {
      std::string pointer = "/" + header[c];
      std::replace(pointer.begin(), pointer.end(), '.', '/');
      if (c < 5 || header[c].find("methods.") == 0) continue;
      // A group none of whose metrics applies (pressure with the Gaussian) is null as a whole.
      const std::string group = header[c].substr(0, header[c].find('.'));
      if (group != header[c] && metrics.contains(group) && metrics[group].is_null()) {
        EXPECT_EQ(row[c], "") << header[c];
        compared++;
        continue;
      }
      if (!metrics.contains(json::json_pointer(pointer))) continue;
      const json& want = metrics[json::json_pointer(pointer)];
      if (want.is_null()) {
        EXPECT_EQ(row[c], "") << header[c];
      } else {
        EXPECT_EQ(std::strtod(row[c].c_str(), nullptr), want.get<double>()) << header[c] << ": " << row[c];
      }
      compared++;
    }
    const auto metric_columns = std::count_if(header.begin() + 5, header.end(),
                                              [](const std::string& h) { return h.find("methods.") != 0; });
    EXPECT_EQ(compared, metric_columns) << "every metric column is one of metrics.json's values";
    EXPECT_EQ(row[4], "ok");
  }
  // The run-id folder's metrics carry status and seconds too.
  const json rec = json::parse(read_file(run_folder(dir_ / "s", rows[1][3]) / "metrics.json"));
  EXPECT_EQ(rec["status"], "ok");
  EXPECT_TRUE(rec["seconds"].is_number());
}

TEST_F(SweepCommand, ResultsDoNotDependOnJobs) {
  ASSERT_EQ(sweep("one", {"--jobs", "1", "--quiet"}).code, 0);
  ASSERT_EQ(sweep("two", {"--jobs", "2", "--quiet"}).code, 0);
  const std::string one = read_file(dir_ / "one" / "results.csv");
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, read_file(dir_ / "two" / "results.csv"));
  EXPECT_EQ(read_file(dir_ / "one" / "plan.json"), read_file(dir_ / "two" / "plan.json"));
}

TEST_F(SweepCommand, ShardsThenMergeGiveTheSameBytes) {
  ASSERT_EQ(sweep("whole", {"--quiet"}).code, 0);
  for (int k = 0; k < 3; ++k) {
    Result r = sweep("sharded", {"--shard", fmt::format("{}/3", k), "--jobs", "1"});
    ASSERT_EQ(r.code, 0) << r.output();
    EXPECT_NE(r.output().find("12 runs planned, 4 in shard"), std::string::npos) << r.output();
    EXPECT_FALSE(fs::exists(dir_ / "sharded" / "results.csv")) << "a shard writes no results.csv";
    if (k == 0) {
      Result early = sweep("sharded", {"--merge"});
      EXPECT_EQ(early.code, 1) << early.output();
      EXPECT_NE(early.output().find("8 of 12 runs are missing"), std::string::npos) << early.output();
      EXPECT_NE(early.output().find("shards 1/3, 2/3"), std::string::npos) << early.output();
    }
  }
  Result merge = sweep("sharded", {"--merge"});
  ASSERT_EQ(merge.code, 0) << merge.output();
  EXPECT_EQ(read_file(dir_ / "sharded" / "results.csv"), read_file(dir_ / "whole" / "results.csv"));
}

TEST_F(SweepCommand, ResumeSimulatesOnlyTheMissingRuns) {
  ASSERT_EQ(sweep("s", {"--quiet"}).code, 0);
  const std::string before = read_file(dir_ / "s" / "results.csv");
  const auto rows = csv_rows(before);
  fs::remove(run_folder(dir_ / "s", rows[3][3]) / "metrics.json");
  fs::remove(run_folder(dir_ / "s", rows[8][3]) / "metrics.json");
  Result again = sweep("s");
  ASSERT_EQ(again.code, 0) << again.output();
  EXPECT_NE(again.output().find("12 runs planned: 2 to simulate, 10 found done"), std::string::npos)
      << again.output();
  EXPECT_NE(again.output().find("simulated 2 runs"), std::string::npos) << again.output();
  EXPECT_EQ(read_file(dir_ / "s" / "results.csv"), before);
  Result forced = sweep("s", {"--force"});
  EXPECT_NE(forced.output().find("12 to simulate, 0 found done"), std::string::npos) << forced.output();
}

// Waits up to `seconds` for `done` to hold.
template <typename F>
bool wait_for(F done, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

int count_metrics(const fs::path& runs) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(runs, ec))
    if (e.path().filename() == "metrics.json") n++;
  return n;
}

TEST_F(SweepCommand, ASweepKilledMidwayCompletesWhenRunAgain) {
  // 24 runs of 400 robots: long enough (tens of milliseconds each) to be killed between runs and within one.
  const std::string slow =
      polywall::testing::write_text(dir_, "slow.json", R"({"name": "slow", "base": "tiny.json",
    "overrides": {"swarm.rows": 20, "swarm.cols": 20, "steps": 300, "tracked": []},
    "studies": [{"name": "g", "method": "polygon_wall",
                 "axes": {"methods.polygon_wall.k_w": {"from": 0.1, "to": 1, "num": 8}, "methods.polygon_wall.H": [0.5, 1, 2]}}]})");
  const fs::path out = dir_ / "killed";
  polywall::testing::Process child =
      polywall::testing::start_polywall({"sweep", slow, "--out", out, "--jobs", "2", "--quiet"});
  ASSERT_TRUE(wait_for([&] { return count_metrics(out / "runs") >= 3; }, 60)) << "the sweep never got going";
  child.kill(SIGKILL);
  ASSERT_EQ(child.wait().signal, SIGKILL) << "the sweep finished before the kill; make its runs longer";
  const int done = count_metrics(out / "runs");
  ASSERT_LT(done, 24);
  // Whatever the kill left, every metrics.json there is whole.
  for (const auto& e : fs::recursive_directory_iterator(out / "runs")) {
    if (e.path().filename() == "metrics.json") {
      EXPECT_NO_THROW(json::parse(read_file(e.path()))) << e.path();
    }
  }
  Result again = run_polywall({"sweep", slow, "--out", out, "--jobs", "2"});
  ASSERT_EQ(again.code, 0) << again.output();
  EXPECT_NE(again.output().find(fmt::format("{} to simulate, {} found done", 24 - done, done)),
            std::string::npos)
      << again.output();
  const auto rows = csv_rows(read_file(out / "results.csv"));
  ASSERT_EQ(rows.size(), 25u);
  for (size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i][4], "ok") << i;
  for (const auto& e : fs::recursive_directory_iterator(out / "runs"))
    EXPECT_EQ(e.path().filename().string().find("claim"), std::string::npos) << "left behind: " << e.path();
}

TEST_F(SweepCommand, ADivergedRunIsAResultNotAFailure) {
  // A wall gain of 1e12 pushes a robot within H of the diamond by far more than the runaway bound at once.
  const std::string wild =
      polywall::testing::write_text(dir_, "wild.json", R"({"name": "w", "base": "tiny.json",
    "studies": [{"name": "g", "method": "polygon_wall", "axes": {"methods.polygon_wall.k_w": [0.4, 1e12]}}]})");
  Result r = run_polywall({"sweep", wild, "--out", dir_ / "w", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  const auto rows = csv_rows(read_file(dir_ / "w" / "results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][4], "ok");
  EXPECT_EQ(rows[2][4], "diverged");
  EXPECT_EQ(std::strtod(rows[2][5].c_str(), nullptr), 1e12);
  ASSERT_EQ(rows[2].size(), rows[0].size());
  for (size_t c = 6; c < rows[2].size(); ++c) EXPECT_EQ(rows[2][c], "") << rows[0][c] << ": no metrics";
  const json rec = json::parse(read_file(run_folder(dir_ / "w", rows[2][3]) / "metrics.json"));
  EXPECT_EQ(rec["status"], "diverged");
  EXPECT_TRUE(rec["diverged_step"].is_number_integer());
}

TEST_F(SweepCommand, ReportWritesTheRobustnessSection) {
  Result r = sweep("s", {"--report"});
  ASSERT_EQ(r.code, 0) << r.output();
  const fs::path index = dir_ / "s" / "report" / "index.html";
  EXPECT_NE(r.output().find(index.string()), std::string::npos) << r.output();
  const std::string html = read_file(index);
  EXPECT_NE(html.find("Twelve short runs"), std::string::npos) << "the sweep's description heads the section";
  EXPECT_TRUE(fs::exists(dir_ / "s" / "report" / "assets" / "tiny-wall-gains-heatmap-min_wall.png"));
}

// Every trajectory.npy under `runs`.
int count_trajectories(const fs::path& runs) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(runs))
    if (e.path().filename() == "trajectory.npy") n++;
  return n;
}

TEST_F(SweepCommand, KeepTrajectoriesWritesEachRunsTrajectory) {
  ASSERT_EQ(sweep("keep", {"--keep-trajectories", "--save-every", "20", "--quiet"}).code, 0);
  const auto rows = csv_rows(read_file(dir_ / "keep" / "results.csv"));
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(count_trajectories(dir_ / "keep" / "runs"), 12);
  const std::vector<std::string>& row = rows[3];
  const fs::path run = run_folder(dir_ / "keep", row[3]);
  EXPECT_EQ(json::parse(read_file(run / "metrics.json"))["save_every"], 20);
  // The same run through `polywall run` at the same stride: the sweep kept the very same trajectory.
  Result again = run_polywall({"run", run / "scenario.json", "--method", row[2], "--save-every", "20",
                               "--out", dir_ / "run", "--quiet"});
  ASSERT_EQ(again.code, 0) << again.output();
  // 60 steps at a stride of 20 keep steps 0, 20, 40 and 60, of the 4 x 4 swarm.
  const std::string check = polywall::testing::write_text(dir_, "check.py", R"(import sys, numpy as np
kept, ran = np.load(sys.argv[1]), np.load(sys.argv[2])
assert kept.shape == (4, 16, 2) and kept.dtype == np.float64, (kept.shape, kept.dtype)
assert np.array_equal(kept, ran), "differs from polywall run"
)");
  Result py = polywall::testing::run_process(
      {"/usr/bin/python3", check, run / "trajectory.npy", dir_ / "run" / row[2] / "trajectory.npy"});
  EXPECT_EQ(py.code, 0) << py.output();
}

TEST_F(SweepCommand, WithoutKeepTrajectoriesNoTrajectoryIsWritten) {
  Result plain = sweep("s", {"--quiet"});
  ASSERT_EQ(plain.code, 0) << plain.output();
  EXPECT_EQ(plain.output(), "") << "--quiet prints nothing but errors";
  EXPECT_EQ(count_trajectories(dir_ / "s" / "runs"), 0);
  // Runs done without their trajectories are not done for a sweep that keeps them.
  Result keep = sweep("s", {"--keep-trajectories", "--save-every", "30"});
  ASSERT_EQ(keep.code, 0) << keep.output();
  EXPECT_NE(keep.output().find("12 to simulate, 0 found done"), std::string::npos) << keep.output();
  EXPECT_EQ(count_trajectories(dir_ / "s" / "runs"), 12);
  EXPECT_EQ(sweep("s", {"--save-every", "30"}).code, 2) << "--save-every without --keep-trajectories";
}

TEST_F(SweepCommand, QuietSlurmScriptPassesKeepTrajectoriesToTheShards) {
  Result r = sweep("s", {"--slurm", "3", "--keep-trajectories", "--save-every", "5", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_EQ(r.output(), "") << "--quiet prints nothing but errors";
  const std::string script = read_file(dir_ / "s" / "sweep.sbatch");
  const size_t shard = script.find("  shard)"), merge = script.find("  merge)");
  const size_t flag = script.find("--keep-trajectories --save-every 5");
  EXPECT_TRUE(shard < flag && flag < merge) << "on the shards' command line:\n" << script;
  EXPECT_EQ(read_file(dir_ / "s" / "sweep.sbatch").find("--keep-trajectories", flag + 1), std::string::npos);
}

TEST_F(SweepCommand, BadInputExitsTwoAndNamesIt) {
  const std::string bad =
      polywall::testing::write_text(dir_, "bad.json", R"({"name": "b", "base": "tiny.json",
    "studies": [{"name": "g", "method": "polygon_wall", "axes": {"methods.polygon_wall.H": [1, 0]}}]})");
  Result r = run_polywall({"sweep", bad, "--out", dir_ / "b"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("study \"g\", axis methods.polygon_wall.H = 0"), std::string::npos) << r.output();
  EXPECT_FALSE(fs::exists(dir_ / "b" / "runs")) << "nothing runs before every scenario is valid";
  EXPECT_EQ(sweep("s", {"--shard", "3/3"}).code, 2);
  EXPECT_EQ(sweep("s", {"--jobs=-1"}).code, 2);
  EXPECT_EQ(sweep("s", {"--slurm", "2", "--time", "1h"}).code, 2);
}

TEST_F(SweepCommand, MoreSlurmShardsThanRunsAreReducedWithANote) {
  Result r = sweep("s", {"--slurm", "13", "--max-array-size", "1001"});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(r.err.find("--slurm 13: the sweep has only 12 runs, so it runs in 12 shards"), std::string::npos)
      << r.output();
  EXPECT_NE(read_file(dir_ / "s" / "sweep.sbatch").find("shards=12\n"), std::string::npos);
  EXPECT_EQ(read_file(dir_ / "s" / "shards.json"), "{\"count\":12}\n");
}

TEST_F(SweepCommand, WithoutScontrolTheDefaultMaxArraySizeIsUsedAndSaid) {
  // Slurm's tools are not on this PATH; polywall-draw finds its own libraries without it.
  Result r = run_polywall({"sweep", sweep_, "--out", dir_ / "s", "--slurm", "3"},
                          {.env = {{"PATH", "/nonexistent"}}});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(r.err.find("scontrol is not on PATH: using Slurm's default MaxArraySize of 1001"),
            std::string::npos)
      << r.output();
  EXPECT_NE(read_file(dir_ / "s" / "sweep.sbatch").find("max_array=1001\n"), std::string::npos);
}

// 10^8 runs are refused from their count alone: under 16 MB of data (the binary's own libraries need
// about 10) and 2 s of CPU, where planning them would need gigabytes and minutes. Under ASan, whose shadow
// memory does not fit a data limit, its own watchdog aborts the process past 256 MB of resident memory.
TEST_F(SweepCommand, TooManyRunsAreRefusedBeforeAnythingIsPlanned) {
  const std::string huge =
      polywall::testing::write_text(dir_, "huge.json", R"({"name": "huge", "base": "tiny.json",
    "studies": [{"name": "g", "method": "polygon_wall",
                 "axes": {"methods.polygon_wall.k_w": {"from": 0.1, "to": 1, "num": 100000},
                          "methods.polygon_wall.H": {"from": 0.5, "to": 2, "num": 1000}}}]})");
#ifdef POLYWALL_TEST_ASAN
  const char* own = std::getenv("ASAN_OPTIONS");
  const polywall::testing::ProcessOptions small = {
      .env = {{"ASAN_OPTIONS",
               std::string(own && *own ? own + std::string(":") : "") + "hard_rss_limit_mb=256"}},
      .limits = {{RLIMIT_CPU, 2}}};
#else
  const polywall::testing::ProcessOptions small = {.limits = {{RLIMIT_DATA, 16ul << 20}, {RLIMIT_CPU, 2}}};
#endif
  for (const Args& mode : {Args{}, Args{"--slurm", "1000"}, Args{"--merge"}}) {
    Args args = {"sweep", huge, "--out", dir_ / "h"};
    args.insert(args.end(), mode.begin(), mode.end());
    Result r = run_polywall(args, small);
    EXPECT_EQ(r.code, 2) << r.output();
    EXPECT_NE(r.err.find("the sweep has 100000000 runs (the largest study, studies[0]: 100000 x 1000), more "
                         "than the limit of 10000000"),
              std::string::npos)
        << r.output();
    EXPECT_NE(r.err.find("--max-runs"), std::string::npos) << r.output();
  }
  EXPECT_FALSE(fs::exists(dir_ / "h" / "plan.json"));
  // The limit is the option's: 12 runs against 11 and 12.
  Result over = sweep("s", {"--max-runs", "11"});
  EXPECT_EQ(over.code, 2) << over.output();
  EXPECT_NE(over.err.find("has 12 runs (the largest study, studies[0]: 3 x 2), more than the limit of 11"),
            std::string::npos)
      << over.output();
  EXPECT_EQ(sweep("s", {"--max-runs", "12", "--quiet"}).code, 0);
}

TEST_F(SweepCommand, RunsFanOutByTheFirstTwoDigitsOfTheirId) {
  ASSERT_EQ(sweep("s", {"--quiet"}).code, 0);
  const auto rows = csv_rows(read_file(dir_ / "s" / "results.csv"));
  int runs = 0;
  for (const auto& bucket : fs::directory_iterator(dir_ / "s" / "runs")) {
    const std::string b = bucket.path().filename().string();
    EXPECT_TRUE(bucket.is_directory() && b.size() == 2 &&
                b.find_first_not_of("0123456789abcdef") == std::string::npos)
        << b;
    for (const auto& run : fs::directory_iterator(bucket.path())) {
      EXPECT_EQ(run.path().filename().string().substr(0, 2), b) << run.path();
      runs++;
    }
  }
  EXPECT_EQ(runs, 12);
  for (size_t i = 1; i < rows.size(); ++i)
    EXPECT_TRUE(fs::exists(run_folder(dir_ / "s", rows[i][3]) / "metrics.json"));
}

// runs/ is the sweep's own account: status.json names it once, and no command walks it whole; a run's
// stale temporary is cleared when that run is simulated again.
TEST_F(SweepCommand, StatusNamesRunsOnceAndAResimulatedRunLosesItsStaleTemporary) {
  ASSERT_EQ(sweep("s", {"--quiet"}).code, 0);
  const json outputs = json::parse(read_file(dir_ / "s" / "status.json"))["outputs"];
  EXPECT_EQ(outputs, json::parse(R"(["plan.json", "results.csv", "runs/", "timings.csv"])"));
  const auto rows = csv_rows(read_file(dir_ / "s" / "results.csv"));
  const fs::path run = run_folder(dir_ / "s", rows[4][3]);
  fs::remove(run / "metrics.json");
  std::ofstream(run / "metrics.json.tmp-999999999") << "half a record";  // no such pid
  ASSERT_EQ(sweep("s", {"--quiet"}).code, 0);
  EXPECT_FALSE(fs::exists(run / "metrics.json.tmp-999999999"));
  EXPECT_TRUE(fs::exists(run / "metrics.json"));
}

TEST_F(SweepCommand, TheOldLayoutIsRefusedWithTheLinesThatMoveIt) {
  ASSERT_EQ(sweep("s", {"--quiet"}).code, 0);
  const std::string before = read_file(dir_ / "s" / "results.csv");
  // Back to the layout of earlier versions: runs/<id>/.
  const fs::path runs = dir_ / "s" / "runs";
  for (const auto& bucket : std::vector<fs::directory_entry>(fs::directory_iterator(runs), {})) {
    for (const auto& run : std::vector<fs::directory_entry>(fs::directory_iterator(bucket.path()), {}))
      fs::rename(run.path(), runs / run.path().filename());
    fs::remove(bucket.path());
  }
  fs::remove(dir_ / "s" / "results.csv");
  for (const Args& mode : {Args{}, Args{"--merge"}, Args{"--shard", "0/2"}, Args{"--slurm", "2"}}) {
    Result r = sweep("s", mode);
    EXPECT_EQ(r.code, 2) << r.output();
    EXPECT_NE(r.err.find("holds runs in the layout of polywall before the fan-out"), std::string::npos)
        << r.output();
  }
  // The message's own shell line moves them; then every run is found done.
  Result r = sweep("s");
  const size_t at = r.err.find("  cd ");
  ASSERT_NE(at, std::string::npos) << r.output();
  const std::string line = r.err.substr(at, r.err.find('\n', at) - at);
  Result moved = polywall::testing::run_process({"/bin/bash", "-c", line});
  ASSERT_EQ(moved.code, 0) << line << "\n" << moved.output();
  Result again = sweep("s");
  ASSERT_EQ(again.code, 0) << again.output();
  EXPECT_NE(again.output().find("12 runs planned: 0 to simulate, 12 found done"), std::string::npos)
      << again.output();
  EXPECT_EQ(read_file(dir_ / "s" / "results.csv"), before);
}

TEST_F(SweepCommand, SubmitWithoutSlurmExitsTwo) {
  Result r = run_polywall({"sweep", sweep_, "--out", dir_ / "s", "--slurm", "3", "--submit"},
                          {.env = {{"PATH", "/nonexistent"}}});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("sbatch is not on PATH"), std::string::npos) << r.output();
  const std::string script = read_file(dir_ / "s" / "sweep.sbatch");
  // The binary that wrote it: polywall-draw, beside polywall, which runs sweep (app/draw_binary.h).
  const fs::path writer = fs::path(polywall::testing::polywall_exe()).parent_path() / "polywall-draw";
  EXPECT_NE(script.find(fmt::format("polywall='{}'", writer.string())), std::string::npos)
      << "the binary that wrote it";
  EXPECT_NE(script.find(fmt::format("sweep='{}'", fs::weakly_canonical(sweep_).string())), std::string::npos);
  EXPECT_NE(script.find("shards=3"), std::string::npos);
}

}  // namespace
