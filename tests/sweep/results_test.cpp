// results.csv cells, and the Slurm script's quoting and checks.
#include "sweep/results.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <tuple>

#include "sweep/slurm.h"
#include "tests/common/process.h"
#include "tests/sweep/sweep_test_files.h"

namespace polywall::sweep {
namespace {

using nlohmann::json;

TEST(CsvCell, NumbersAreShortestAndReadBackExactly) {
  EXPECT_EQ(csv_cell(json(0.1)), "0.1");
  EXPECT_EQ(csv_cell(json(3000)), "3000");
  EXPECT_EQ(csv_cell(json(1.0)), "1");
  EXPECT_EQ(csv_cell(json(nullptr)), "");
  for (double x : {1.0 / 3, 0.05 * 1.9999999999999998, 1e-300, 6.02214076e23, -0.0972899999999999}) {
    const std::string text = csv_cell(json(x));
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
    EXPECT_LE(text.size(), 24u);
  }
}

TEST(CsvCell, TextWithCommasOrQuotesIsQuoted) {
  EXPECT_EQ(csv_cell(json("binary")), "binary");
  EXPECT_EQ(csv_cell(json("a,b")), "\"a,b\"");
  EXPECT_EQ(csv_cell(json::parse(R"({"k": "v", "n": 1})")), R"("{""k"":""v"",""n"":1}")");
  EXPECT_EQ(csv_cell(json::parse("[1,2]")), "\"[1,2]\"");
}

TEST(ShellQuote, AnyTextComesBackFromTheShellUnchanged) {
  for (std::string text :
       {"plain", "with space", "it's", "$(touch /tmp/x) `id` ${HOME} \\ \" ;|&", "new\nline", "'''", ""}) {
    const auto r = polywall::testing::run_process({"/bin/bash", "-c", "printf %s " + shell_quote(text)});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, text) << shell_quote(text);
  }
}

TEST(SlurmScript, SbatchLinesHoldOnlyCheckedValues) {
  SweepDef def;
  def.name = "paper-robustness";
  def.file = "/data/it's here/sweep.json";
  SlurmOptions s;
  s.shards = 3;
  s.cpus = 2;
  s.time = "1-12:00";
  s.partition = "short,long";
  s.polywall_exe = "/opt/poly wall/polywall";
  s.max_array_size = 1001;
  const std::string text = slurm_script(def, "/scratch/out dir", "/scratch/out dir/sweep.sbatch", s);
  EXPECT_NE(text.find("#SBATCH --job-name=polywall-paper-robustness\n"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --cpus-per-task=2\n"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --time=1-12:00\n"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --partition=short,long\n"), std::string::npos);
  EXPECT_NE(text.find("polywall='/opt/poly wall/polywall'\n"), std::string::npos);
  EXPECT_NE(text.find("sweep='/data/it'\\''s here/sweep.json'\n"), std::string::npos);
  EXPECT_NE(text.find("--array=0-$((count - 1))"), std::string::npos);
  EXPECT_NE(text.find("shards=3\n"), std::string::npos);
  EXPECT_NE(text.find("max_array=1001\n"), std::string::npos);
  EXPECT_NE(text.find("--dependency=afterany\"$after\""), std::string::npos);
  EXPECT_EQ(text.find("--keep-trajectories"), std::string::npos) << "no trajectories unless asked for";
  for (const char* bad : {"a b", "x\n#SBATCH --uid=0", "p;rm"}) {
    s.partition = bad;
    EXPECT_THROW(slurm_script(def, "/o", "/o/s", s), ScenarioError) << bad;
  }
  s.partition = "";
  for (const char* bad : {"1h", "2:00:00\n", "-1", "1-"}) {
    s.time = bad;
    EXPECT_THROW(slurm_script(def, "/o", "/o/s", s), ScenarioError) << bad;
  }
}

// The submit step against a stand-in sbatch that logs its arguments: 5 shards with MaxArraySize 2 are
// three arrays (shards 0-1, 2-3, 4), each task index below 2, and one merge job after all three.
TEST(SlurmScript, ShardsBeyondMaxArraySizeGoInSeveralArraysAndOneMerge) {
  const std::filesystem::path dir = polywall::testing::fresh_test_dir("polywall-slurm-arrays");
  const std::string log = (dir / "sbatch.log").string();
  polywall::testing::write_text(dir, "sbatch",
                                fmt::format(R"(#!/bin/bash
n=$(( $(wc -l < '{0}' 2>/dev/null || echo 0) + 101 ))
echo "$*" >> '{0}'
echo "$n;cluster"
)",
                                            log));
  std::filesystem::permissions(dir / "sbatch", std::filesystem::perms::owner_all);
  SweepDef def;
  def.name = "s";
  def.file = "/data/s.json";
  SlurmOptions s;
  s.shards = 5;
  s.max_array_size = 2;
  s.polywall_exe = "/bin/true";
  const std::string script = polywall::testing::write_text(
      dir, "sweep.sbatch", slurm_script(def, dir.string(), (dir / "sweep.sbatch").string(), s));
  const auto r = polywall::testing::run_process({"/bin/bash", script, "submit"},
                                                {.env = {{"PATH", dir.string() + ":/usr/bin:/bin"}}});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_EQ(r.out,
            "array job 101 (shards 0-1)\narray job 102 (shards 2-3)\narray job 103 (shards 4-4)\n"
            "merge job 104\n");
  std::vector<std::string> calls;
  std::istringstream lines(polywall::testing::read_file(log));
  for (std::string line; std::getline(lines, line);) calls.push_back(line);
  ASSERT_EQ(calls.size(), 4u);
  for (auto [k, array, first] : {std::tuple{0, "0-1", "0"}, {1, "0-1", "2"}, {2, "0-0", "4"}}) {
    EXPECT_NE(calls[k].find(fmt::format("--array={} ", array)), std::string::npos) << calls[k];
    EXPECT_NE(calls[k].find(fmt::format("sweep.sbatch shard {}", first)), std::string::npos) << calls[k];
  }
  EXPECT_NE(calls[3].find("--dependency=afterany:101:102:103 "), std::string::npos) << calls[3];
  EXPECT_NE(calls[3].find("sweep.sbatch merge"), std::string::npos) << calls[3];
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace polywall::sweep
