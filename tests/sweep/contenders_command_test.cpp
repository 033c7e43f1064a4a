// A sweep over a scenario's contenders through the real binary (docs/sweeps.md, "Contenders"): each
// point's run is, to the byte, the run `polywall run` makes of that contender, and the tables, the plan
// and the report name each run by its contender.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/common/process.h"
#include "tests/sweep/sweep_test_files.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using polywall::testing::read_file;
using polywall::testing::run_polywall;
using polywall::testing::write_text;
using Result = polywall::testing::ProcessResult;

// The header fields of a metrics.json that say where and when it was made, not what the run did: the
// sweep hashes the contender's scenario with only its method, `polywall run` the whole file.
json without_header(json m) {
  for (const char* key : {"scenario_hash", "seconds", "status", "run_id"}) m.erase(key);
  if (m.contains("field") && m["field"].is_object()) m["field"].erase("solve_seconds");  // a wall time
  return m;
}

// results.csv without its field.solve_seconds column: the field's solve time is a metric of the metrics
// table (sim/metrics_table.h), the one wall time among them, so a guided run's row differs in it from run
// to run.
std::string without_solve_time(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) rows.back().push_back(cell);
    if (!line.empty() && line.back() == ',') rows.back().push_back("");
  }
  const auto at = std::find(rows[0].begin(), rows[0].end(), "field.solve_seconds") - rows[0].begin();
  std::string out;
  for (auto& row : rows) {
    if (at < static_cast<long>(row.size())) row.erase(row.begin() + at);
    for (size_t c = 0; c < row.size(); ++c) out += (c ? "," : "") + row[c];
    out += "\n";
  }
  return out;
}

class SweepContendersCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-sweep-contenders-cmd");
    json j = json::parse(read_file(std::string(POLYWALL_SWEEP_TEST_DIR) + "/tiny.json"));
    j["steps"] = 40;
    // A contender of each stage the base leaves off: the MPS law, the filter, the field (with the potential).
    j["contenders"] = json::parse(R"([
      {"name": "polygon_wall"},
      {"name": "pw-mps", "method": "polygon_wall", "control": {"collision": {"law": "mps"}}},
      {"name": "pw-safe", "method": "polygon_wall", "control": {"safety": {"filter": "barrier"}}},
      {"name": "pot-guided", "method": "potential", "control": {"guidance": {"field": "harmonic"}}}])");
    write_text(dir_, "four.json", j.dump(2));
    sweep_ = write_text(dir_, "s.json", R"({"name": "c", "base": "four.json", "studies": [
      {"name": "all", "axes": {"contender": ["polygon_wall", "pw-mps", "pw-safe", "pot-guided"]}},
      {"name": "mps-rounds", "contender": "pw-mps", "axes": {"control.collision.rounds": [1, 2]}}]})");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string sweep_;
};

TEST_F(SweepContendersCommand, EachPointIsTheRunOfItsContenderAlone) {
  Result s = run_polywall({"sweep", sweep_, "--out", dir_ / "s", "--keep-trajectories", "--quiet"});
  ASSERT_EQ(s.code, 0) << s.output();
  Result run = run_polywall({"run", dir_ / "four.json", "--out", dir_ / "run", "--quiet", "--threads", "2"});
  ASSERT_EQ(run.code, 0) << run.output();
  const json plan = json::parse(read_file(dir_ / "s" / "plan.json"));
  for (int i = 0; i < 4; ++i) {
    const json& r = plan["runs"][i];
    const std::string name = r["values"]["contender"];
    SCOPED_TRACE(name);
    const std::string id = r["run_id"];
    const fs::path folder = dir_ / "s" / "runs" / id.substr(0, 2) / id;
    EXPECT_EQ(read_file(folder / "trajectory.npy"), read_file(dir_ / "run" / name / "trajectory.npy"));
    const json swept = json::parse(read_file(folder / "metrics.json"));
    const json alone = json::parse(read_file(dir_ / "run" / name / "metrics.json"));
    EXPECT_EQ(without_header(swept), without_header(alone));
    EXPECT_EQ(swept.value("contender", "polygon_wall"), name) << "the record names its contender";
  }
  // results.csv: the contender column names every run, the study's own as the axis's.
  const std::string csv = read_file(dir_ / "s" / "results.csv");
  EXPECT_EQ(csv.rfind("index,study,method,run_id,status,contender,control.collision.rounds,", 0), 0u) << csv;
  for (const char* row : {"1,all,polygon_wall,", "3,all,potential,", "4,mps-rounds,polygon_wall,"})
    EXPECT_NE(csv.find(std::string("\n") + row), std::string::npos) << row;
  EXPECT_NE(csv.find(",ok,pot-guided,,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",ok,pw-mps,2,"), std::string::npos) << csv;
}

TEST_F(SweepContendersCommand, TheReportNamesTheContenders) {
  ASSERT_EQ(run_polywall({"sweep", sweep_, "--out", dir_ / "s", "--quiet"}).code, 0);
  Result rep = run_polywall({"report", "--sweep", dir_ / "s", "--out", dir_ / "rep", "--no-video"});
  ASSERT_EQ(rep.code, 0) << rep.output();
  const std::string html = read_file(dir_ / "rep" / "index.html");
  EXPECT_NE(html.find("<h3>Matrix: scenario &times; contender</h3>"), std::string::npos);
  for (const char* name : {"pw-mps", "pw-safe", "pot-guided"})
    EXPECT_NE(html.find(fmt::format("class=\"mx-edge m-{}\">{}</th>",
                                    name == std::string("pot-guided") ? "potential" : "polygon_wall", name)),
              std::string::npos)
        << name;
  // The headline row of the study of one contender names it.
  EXPECT_NE(html.find("<th scope=\"row\">mps-rounds</th><td class=\"m-polygon_wall\">pw-mps</td>"),
            std::string::npos);
}

// Resuming, sharding and merging go by run id as for methods: a contender's run is found done again.
TEST_F(SweepContendersCommand, ShardsResumeAndMergeAsForMethods) {
  ASSERT_EQ(run_polywall({"sweep", sweep_, "--out", dir_ / "whole", "--quiet"}).code, 0);
  for (int k = 0; k < 2; ++k)
    ASSERT_EQ(
        run_polywall({"sweep", sweep_, "--out", dir_ / "sharded", "--shard", fmt::format("{}/2", k)}).code,
        0);
  ASSERT_EQ(run_polywall({"sweep", sweep_, "--out", dir_ / "sharded", "--merge"}).code, 0);
  EXPECT_EQ(without_solve_time(read_file(dir_ / "sharded" / "results.csv")),
            without_solve_time(read_file(dir_ / "whole" / "results.csv")));
  Result again = run_polywall({"sweep", sweep_, "--out", dir_ / "whole"});
  ASSERT_EQ(again.code, 0) << again.output();
  EXPECT_NE(again.output().find("6 runs planned: 0 to simulate, 6 found done"), std::string::npos)
      << again.output();
}

TEST_F(SweepContendersCommand, AnUnknownContenderExitsTwoWithItsPath) {
  const std::string bad = write_text(dir_, "bad.json", R"({"name": "c", "base": "four.json", "studies": [
      {"name": "all", "axes": {"contender": ["polygon_wall", "pw-mpps"]}}]})");
  Result r = run_polywall({"sweep", bad, "--out", dir_ / "b"});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("studies[0].axes[\"contender\"][1]: \"pw-mpps\" is not a contender"),
            std::string::npos)
      << r.output();
  EXPECT_FALSE(fs::exists(dir_ / "b" / "plan.json"));
}

}  // namespace
