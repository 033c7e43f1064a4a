// results.csv cells, and the Slurm script's quoting and checks.
#include "sweep/results.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "sweep/slurm.h"
#include "tests/common/process.h"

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
  const std::string text = slurm_script(def, "/scratch/out dir", "/scratch/out dir/sweep.sbatch", s);
  EXPECT_NE(text.find("#SBATCH --job-name=polywall-paper-robustness\n"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --cpus-per-task=2\n"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --time=1-12:00\n"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --partition=short,long\n"), std::string::npos);
  EXPECT_NE(text.find("polywall='/opt/poly wall/polywall'\n"), std::string::npos);
  EXPECT_NE(text.find("sweep='/data/it'\\''s here/sweep.json'\n"), std::string::npos);
  EXPECT_NE(text.find("--array=0-$((shards - 1))"), std::string::npos);
  EXPECT_NE(text.find("shards=3\n"), std::string::npos);
  EXPECT_NE(text.find("--dependency=afterok:\"$array\""), std::string::npos);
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

}  // namespace
}  // namespace polywall::sweep
