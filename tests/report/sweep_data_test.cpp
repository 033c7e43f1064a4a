// Reading a sweep folder's plan.json and results.csv: what the report gets, and the messages of files
// that can't be used. The inputs are written here by hand, in the format polywall sweep writes.
#include "report/sweep_data.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/common/files.h"
#include "tests/report/sweep_fixture.h"

namespace polywall::report {
namespace {

using ::testing::HasSubstr;

std::string message_of(const std::string& plan, const std::string& csv) {
  try {
    parse_sweep(plan, csv, "/sweeps/s");
  } catch (const SweepDataError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepData, ReadsStudiesAxesAndRows) {
  const SweepData d = parse_sweep(fixture::plan(), fixture::results(), "/sweeps/s");
  EXPECT_EQ(d.name, "tiny");
  EXPECT_EQ(d.description, "two studies <b>");
  ASSERT_EQ(d.studies.size(), 2u);
  const SweepStudy& w = d.studies[0];
  EXPECT_EQ(w.method, Method::polygon_wall);
  EXPECT_EQ(w.scenario, "paper-three-obstacles");
  ASSERT_EQ(w.axes.size(), 2u);
  EXPECT_EQ(w.axes[0].scale, AxisScale::log);
  EXPECT_EQ(w.axes[1].scale, AxisScale::list);
  ASSERT_TRUE(w.axes[0].base_value.has_value());
  EXPECT_EQ(*w.axes[0].base_value, 0.4);
  EXPECT_FALSE(d.studies[1].axes[1].base_value.has_value());  // null in the file
  ASSERT_EQ(d.rows.size(), 8u);
  // The first axis varies slowest: run 1 is k_w's first value and H's second.
  EXPECT_EQ(d.rows[1].cell, (std::vector<size_t>{0, 1}));
  EXPECT_EQ(d.rows[2].cell, (std::vector<size_t>{1, 0}));
  EXPECT_EQ(d.rows[1].get(kColWallSteps), 3);
  EXPECT_TRUE(d.rows[3].diverged);
  EXPECT_TRUE(std::isnan(d.rows[3].get(kColMinWall)));  // diverged rows have empty metric cells
  EXPECT_TRUE(std::isnan(d.rows[4].get("methods.polygon_wall.k_w")));  // not an axis of its study
  EXPECT_EQ(d.rows[4].get("methods.potential.k_o"), 400);
}

TEST(SweepData, AcceptsQuotedFieldsAndCrLf) {
  std::string csv;
  for (char c : fixture::results()) {
    if (c == '\n') csv += '\r';
    csv += c;
  }
  const SweepData d = parse_sweep(fixture::plan(), csv, "/s");
  EXPECT_EQ(d.rows[7].get(kColDetourMean), 1.004);
}

TEST(SweepData, MissingFilesAreNamed) {
  const auto dir = polywall::testing::fresh_test_dir("polywall-sweep-data-test");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "plan.json") << fixture::plan();
  try {
    load_sweep(dir.string());
    FAIL() << "no error";
  } catch (const SweepDataError& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir / "results.csv").string() + ": missing"));
  }
  EXPECT_THROW(load_sweep((dir / "nowhere").string()), SweepDataError);
  std::filesystem::remove_all(dir);
}

TEST(SweepData, PlanErrorsNameTheFileAndTheJsonPath) {
  const std::string csv = fixture::results();
  auto plan_with = [](const std::string& from, const std::string& to) {
    std::string p = fixture::plan();
    const size_t at = p.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return p.replace(at, from.size(), to);
  };
  EXPECT_THAT(message_of("{", csv), HasSubstr("/sweeps/s/plan.json: not JSON"));
  EXPECT_THAT(
      message_of(plan_with("\"scale\": \"log\"", "\"scale\": \"exp\""), csv),
      HasSubstr(
          "plan.json: studies[0].axes[0].scale: expected \"linear\", \"log\" or \"list\", got \"exp\""));
  EXPECT_THAT(
      message_of(plan_with("\"method\": \"potential\", \"base\"", "\"method\": \"potentail\", \"base\""),
                 csv),
      HasSubstr(
          "studies[1].method: expected \"potential\", \"polygon_wall\" or \"orca\", got \"potentail\""));
  EXPECT_THAT(message_of(plan_with("\"study\": \"pot\"", "\"study\": \"pott\""), csv),
              HasSubstr("runs[4].study: no study named \"pott\" (did you mean \"pot\"?)"));
  EXPECT_THAT(message_of(plan_with("\"methods.polygon_wall.H\": 2", "\"methods.polygon_wall.H\": 3"), csv),
              HasSubstr("runs[1].values.methods.polygon_wall.H: 3 is not one of the axis's values"));
  EXPECT_THAT(message_of(plan_with("[0.5, 2]", "[0.5, 2, 4]"), csv),
              HasSubstr("plan.json: runs: study \"wall\" has 4 runs; its axes make 6"));
}

TEST(SweepData, ResultsErrorsNameTheFileTheLineAndTheColumn) {
  const std::string plan = fixture::plan();
  auto csv_with = [](const std::string& from, const std::string& to) {
    std::string c = fixture::results();
    const size_t at = c.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return c.replace(at, from.size(), to);
  };
  EXPECT_THAT(message_of(plan, ""), HasSubstr("/sweeps/s/results.csv: empty"));
  EXPECT_THAT(message_of(plan, csv_with("index,study", "idx,study")),
              HasSubstr("results.csv: line 1: the header must begin index,study,method,run_id,status"));
  EXPECT_THAT(message_of(plan, csv_with(",1.01,", ",1.o1,")),
              HasSubstr("results.csv: line 2: column detour.mean: \"1.o1\" is not a number"));
  EXPECT_THAT(message_of(plan, csv_with(",ok,", ",done,")), HasSubstr("line 2: status \"done\""));
  EXPECT_THAT(message_of(plan, csv_with("detour.mean", "detour_mean")),
              HasSubstr("no column \"detour.mean\" (did you mean \"detour_mean\"?)"));
  EXPECT_THAT(message_of(plan, csv_with("0003", "0009")), HasSubstr("line 5: expected run 3"));
  std::string short_csv = fixture::results();
  short_csv.erase(short_csv.rfind('\n', short_csv.size() - 2) + 1);
  EXPECT_THAT(message_of(plan, short_csv), HasSubstr("results.csv: 7 rows for plan.json's 8 runs"));
  EXPECT_THAT(message_of(plan, csv_with(",0.4,", ",0.4,,")), HasSubstr("fields; the header has"));
}

}  // namespace
}  // namespace polywall::report

namespace polywall::report {
namespace {

// A study over control.collision whose values are a name and objects (the MPS laws), and one run of it.
TEST(SweepData, ListsOfObjectsAreAxisValuesWithLabels) {
  const std::string plan = R"({
  "name": "laws", "description": "", "sweep_file": "/sweeps/laws.json",
  "studies": [
    {"name": "laws", "method": "polygon_wall", "base": "/s/three.json", "scenario": "paper-three-obstacles",
     "axes": [{"path": "control.collision", "scale": "list",
               "values": ["gaussian", {"law": "mps", "solver": "central"}], "base_value": null}]}
  ],
  "runs": [
    {"index": 0, "study": "laws", "method": "polygon_wall", "values": {"control.collision": "gaussian"}, "run_id": "a"},
    {"index": 1, "study": "laws", "method": "polygon_wall", "values": {"control.collision": {"law": "mps", "solver": "central"}}, "run_id": "b"}
  ]
})";
  const std::string csv =
      "index,study,method,run_id,status,control.collision,robot_robot.min_distance,"
      "robot_robot.collision_pair_steps,robot_obstacle.min_distance,robot_obstacle.collision_robot_steps,"
      "detour.mean,tunable_parameters\n"
      "0,laws,polygon_wall,a,ok,gaussian,0.216,0,0.0973,6,1.0027,2\n"
      "1,laws,polygon_wall,b,ok,\"{\"\"law\"\":\"\"mps\"\",\"\"solver\"\":\"\"central\"\"}\",0.44,0,0.194,0,"
      "1.003,2\n";
  const SweepData d = parse_sweep(plan, csv, "/sweeps/laws");
  const SweepAxis& a = d.studies.at(0).axes.at(0);
  EXPECT_EQ(a.labels, (std::vector<std::string>{"gaussian", "law mps, solver central"}));
  EXPECT_EQ(a.values, (std::vector<double>{0, 1}));
  EXPECT_FALSE(a.base_value.has_value());
  ASSERT_EQ(d.rows.size(), 2u);
  EXPECT_EQ(d.rows[1].cell, (std::vector<size_t>{1}));
  EXPECT_EQ(d.rows[1].get(kColMinWall), 0.194);
  EXPECT_EQ(axis_value_text(a, 1, 4), "law mps, solver central");
}

}  // namespace
}  // namespace polywall::report
