// `polywall sweep` through the real binary: results against `polywall run`, independence from --jobs
// and from sharding, resuming, surviving SIGKILL, and its exit codes.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/common/shell.h"
#include "tests/sweep/sweep_test_files.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using polywall::testing::read_file;
using polywall::testing::ShellResult;

ShellResult polywall_cmd(const std::string& args) {
  return polywall::testing::run_shell(fmt::format("{} {}", POLYWALL_EXE, args));
}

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

class SweepCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-sweep-cmd");
    polywall::testing::copy_tiny(dir_);
    sweep_ = polywall::testing::write_text(
        dir_, "tiny-sweep.json", read_file(std::string(POLYWALL_SWEEP_TEST_DIR) + "/tiny-sweep.json"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Runs the sweep into dir_/name and returns the command's result.
  ShellResult sweep(const std::string& name, const std::string& more = "") {
    return polywall_cmd(fmt::format("sweep {} --out {} {}", sweep_, (dir_ / name).string(), more));
  }
  fs::path dir_;
  std::string sweep_;
};

TEST_F(SweepCommand, ARowEqualsTheMetricsOfPolywallRun) {
  ShellResult r = sweep("s", "--quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = csv_rows(read_file(dir_ / "s" / "results.csv"));
  ASSERT_EQ(rows.size(), 13u) << "a header and twelve runs";
  const std::vector<std::string>& header = rows[0];
  ASSERT_EQ(header[4], "status");
  for (int index : {2, 9}) {
    const std::vector<std::string>& row = rows[index + 1];
    SCOPED_TRACE(index);
    // The run's own resolved scenario, through `polywall run`.
    const fs::path scenario = dir_ / "s" / "runs" / row[3] / "scenario.json";
    ShellResult run = polywall_cmd(fmt::format("run {} --method {} --out {} --quiet", scenario.string(),
                                               row[2], (dir_ / "run").string()));
    ASSERT_EQ(run.code, 0) << run.output;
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
  const json rec = json::parse(read_file(dir_ / "s" / "runs" / rows[1][3] / "metrics.json"));
  EXPECT_EQ(rec["status"], "ok");
  EXPECT_TRUE(rec["seconds"].is_number());
}

TEST_F(SweepCommand, ResultsDoNotDependOnJobs) {
  ASSERT_EQ(sweep("one", "--jobs 1 --quiet").code, 0);
  ASSERT_EQ(sweep("two", "--jobs 2 --quiet").code, 0);
  const std::string one = read_file(dir_ / "one" / "results.csv");
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, read_file(dir_ / "two" / "results.csv"));
  EXPECT_EQ(read_file(dir_ / "one" / "plan.json"), read_file(dir_ / "two" / "plan.json"));
}

TEST_F(SweepCommand, ShardsThenMergeGiveTheSameBytes) {
  ASSERT_EQ(sweep("whole", "--quiet").code, 0);
  for (int k = 0; k < 3; ++k) {
    ShellResult r = sweep("sharded", fmt::format("--shard {}/3 --jobs 1", k));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("12 runs planned, 4 in shard"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "sharded" / "results.csv")) << "a shard writes no results.csv";
    if (k == 0) {
      ShellResult early = sweep("sharded", "--merge");
      EXPECT_EQ(early.code, 1) << early.output;
      EXPECT_NE(early.output.find("8 of 12 runs are missing"), std::string::npos) << early.output;
      EXPECT_NE(early.output.find("shards 1/3, 2/3"), std::string::npos) << early.output;
    }
  }
  ShellResult merge = sweep("sharded", "--merge");
  ASSERT_EQ(merge.code, 0) << merge.output;
  EXPECT_EQ(read_file(dir_ / "sharded" / "results.csv"), read_file(dir_ / "whole" / "results.csv"));
}

TEST_F(SweepCommand, ResumeSimulatesOnlyTheMissingRuns) {
  ASSERT_EQ(sweep("s", "--quiet").code, 0);
  const std::string before = read_file(dir_ / "s" / "results.csv");
  const auto rows = csv_rows(before);
  fs::remove(dir_ / "s" / "runs" / rows[3][3] / "metrics.json");
  fs::remove(dir_ / "s" / "runs" / rows[8][3] / "metrics.json");
  ShellResult again = sweep("s");
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("12 runs planned: 2 to simulate, 10 found done"), std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("simulated 2 runs"), std::string::npos) << again.output;
  EXPECT_EQ(read_file(dir_ / "s" / "results.csv"), before);
  ShellResult forced = sweep("s", "--force");
  EXPECT_NE(forced.output.find("12 to simulate, 0 found done"), std::string::npos) << forced.output;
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
  const pid_t child = ::fork();
  if (child == 0) {
    ::execl(POLYWALL_EXE, POLYWALL_EXE, "sweep", slow.c_str(), "--out", out.c_str(), "--jobs", "2", "--quiet",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ASSERT_TRUE(wait_for([&] { return count_metrics(out / "runs") >= 3; }, 60)) << "the sweep never got going";
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before the kill; make its runs longer";
  const int done = count_metrics(out / "runs");
  ASSERT_LT(done, 24);
  // Whatever the kill left, every metrics.json there is whole.
  for (const auto& e : fs::recursive_directory_iterator(out / "runs")) {
    if (e.path().filename() == "metrics.json") {
      EXPECT_NO_THROW(json::parse(read_file(e.path()))) << e.path();
    }
  }
  ShellResult again = polywall_cmd(fmt::format("sweep {} --out {} --jobs 2", slow, out.string()));
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find(fmt::format("{} to simulate, {} found done", 24 - done, done)),
            std::string::npos)
      << again.output;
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
  ShellResult r = polywall_cmd(fmt::format("sweep {} --out {} --quiet", wild, (dir_ / "w").string()));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = csv_rows(read_file(dir_ / "w" / "results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][4], "ok");
  EXPECT_EQ(rows[2][4], "diverged");
  EXPECT_EQ(std::strtod(rows[2][5].c_str(), nullptr), 1e12);
  ASSERT_EQ(rows[2].size(), rows[0].size());
  for (size_t c = 6; c < rows[2].size(); ++c) EXPECT_EQ(rows[2][c], "") << rows[0][c] << ": no metrics";
  const json rec = json::parse(read_file(dir_ / "w" / "runs" / rows[2][3] / "metrics.json"));
  EXPECT_EQ(rec["status"], "diverged");
  EXPECT_TRUE(rec["diverged_step"].is_number_integer());
}

TEST_F(SweepCommand, ReportWritesTheRobustnessSection) {
  ShellResult r = sweep("s", "--quiet --report");
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path index = dir_ / "s" / "report" / "index.html";
  EXPECT_NE(r.output.find(index.string()), std::string::npos) << r.output;
  const std::string html = read_file(index);
  EXPECT_NE(html.find("Twelve short runs"), std::string::npos) << "the sweep's description heads the section";
  EXPECT_TRUE(fs::exists(dir_ / "s" / "report" / "assets" / "tiny-wall-gains-heatmap-min_wall.png"));
}

TEST_F(SweepCommand, BadInputExitsTwoAndNamesIt) {
  const std::string bad =
      polywall::testing::write_text(dir_, "bad.json", R"({"name": "b", "base": "tiny.json",
    "studies": [{"name": "g", "method": "polygon_wall", "axes": {"methods.polygon_wall.H": [1, 0]}}]})");
  ShellResult r = polywall_cmd(fmt::format("sweep {} --out {}", bad, (dir_ / "b").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("study \"g\", axis methods.polygon_wall.H = 0"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "b" / "runs")) << "nothing runs before every scenario is valid";
  EXPECT_EQ(sweep("s", "--shard 3/3").code, 2);
  EXPECT_EQ(sweep("s", "--jobs=-1").code, 2);
  EXPECT_EQ(sweep("s", "--slurm 2 --time 1h").code, 2);
  EXPECT_EQ(sweep("s", "--slurm 13").code, 2) << "more shards than runs";
}

TEST_F(SweepCommand, SubmitWithoutSlurmExitsTwo) {
  ShellResult r =
      polywall::testing::run_shell(fmt::format("PATH=/nonexistent {} sweep {} --out {} --slurm 3 --submit",
                                               POLYWALL_EXE, sweep_, (dir_ / "s").string()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("sbatch is not on PATH"), std::string::npos) << r.output;
  const std::string script = read_file(dir_ / "s" / "sweep.sbatch");
  EXPECT_NE(script.find(fmt::format("polywall='{}'", POLYWALL_EXE)), std::string::npos)
      << "the binary that wrote it";
  EXPECT_NE(script.find(fmt::format("sweep='{}'", fs::weakly_canonical(sweep_).string())), std::string::npos);
  EXPECT_NE(script.find("shards=3"), std::string::npos);
}

}  // namespace
