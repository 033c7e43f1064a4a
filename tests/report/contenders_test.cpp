// The page's pieces for any number of contenders: the verdict never assumes two, the metrics table has a
// column per contender in order with the best value marked, and the summary and report.json name them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "report/html_summary.h"
#include "report/html_tables.h"
#include "report/html_verdict.h"
#include "tests/common/test_scenario.h"

namespace polywall::report {
namespace {

RunResult contender_run(const std::string& name, Method m, long long wall_collisions, double detour,
                        int behind = 0) {
  RunResult r;
  r.method = m;
  r.contender = name;
  r.metrics.has_obstacles = true;
  r.metrics.wall_collision_steps = wall_collisions;
  r.metrics.wall_collision_robots = wall_collisions > 0 ? 1 : 0;
  r.metrics.min_wall_distance = wall_collisions > 0 ? 0.05 : 0.4;
  r.metrics.min_pair_distance = 0.3;
  r.metrics.detour_mean = detour;
  r.metrics.detour_max = detour;
  r.metrics.behind_robots = behind;
  r.metrics.tunable_parameters = m == Method::potential ? 10 : 2;
  return r;
}

// A scenario naming four contenders, as its file would.
Scenario four_contenders() {
  nlohmann::json j = nlohmann::json::parse(R"({"name": "four", "obstacles": [{"type": "polygon",
    "vertices": [[59, 169], [61, 169], [61, 171], [59, 171]]}]})");
  j["contenders"] = nlohmann::json::parse(R"([{"name": "polygon_wall"},
    {"name": "pw-safe", "method": "polygon_wall", "control": {"safety": {"filter": "barrier"}}},
    {"name": "pw-b", "method": "polygon_wall"}, {"name": "pot", "method": "potential"}])");
  return polywall::testing::test_scenario(j.dump());
}

TEST(ContendersVerdict, IsWrittenForAnyNumber) {
  const RunResult a = contender_run("polygon_wall", Method::polygon_wall, 6, 1.0030);
  const RunResult b = contender_run("pw-safe", Method::polygon_wall, 0, 1.0020);
  const RunResult c = contender_run("pw-b", Method::polygon_wall, 0, 1.0500, 12);
  const RunResult d = contender_run("pot", Method::potential, 3, 1.0100);
  const std::string v = verdict({&a, &b, &c, &d}, true);
  EXPECT_EQ(v.rfind("pw-safe and pw-b avoid every collision; polygon_wall (6 robot–wall collision steps) and "
                    "pot (3 robot–wall collision steps) collide;",
                    0),
            0u)
      << v;
  EXPECT_NE(v.find("robots are left behind the obstacles at the last step by pw-b (12)"), std::string::npos)
      << v;
  EXPECT_NE(v.find("pw-safe detours least"), std::string::npos) << v;
  EXPECT_NE(v.find("passes closest to the walls"), std::string::npos) << v;
  // Nothing that speaks of two.
  for (const char* two : {"Both", "both", "while", "against", "their mean detours"})
    EXPECT_EQ(v.find(two), std::string::npos) << two << ": " << v;
  // Every one collision-free, and all alike.
  const RunResult e = contender_run("pw-safe", Method::polygon_wall, 0, 1.0020);
  const RunResult f = contender_run("pw-b", Method::polygon_wall, 0, 1.0020);
  const RunResult g = contender_run("pw-c", Method::polygon_wall, 0, 1.0020);
  const std::string w = verdict({&e, &f, &g}, true);
  EXPECT_EQ(w.rfind("Every contender avoids every collision; every contender brings every robot past the "
                    "obstacles; their mean detours are equal to within 0.05%",
                    0),
            0u)
      << w;
  // One contender alone.
  EXPECT_EQ(verdict({&e}, true).rfind("pw-safe avoids every collision", 0), 0u) << verdict({&e}, true);
}

TEST(ContendersTable, HasAColumnPerContenderInOrder) {
  const Scenario sc = four_contenders();
  const RunResult a = contender_run("polygon_wall", Method::polygon_wall, 6, 1.0030);
  const RunResult b = contender_run("pw-safe", Method::polygon_wall, 0, 1.0020);
  const RunResult c = contender_run("pw-b", Method::polygon_wall, 0, 1.0500);
  const RunResult d = contender_run("pot", Method::potential, 3, 1.0100);
  const std::string t = metrics_table(sc, {&a, &b, &c, &d});
  EXPECT_NE(t.find("<table class=\"metrics many\">"), std::string::npos) << t;
  size_t at = 0;
  for (const char* name : {"polygon_wall", "pw-safe", "pw-b", "pot"}) {
    const size_t k = t.find(std::string(">") + name + "</th>", at);
    ASSERT_NE(k, std::string::npos) << name;
    at = k;
  }
  // The palette's classes, by place.
  EXPECT_NE(t.find("class=\"c-1\">pw-safe</th>"), std::string::npos) << t;
  // The mean detour's best is pw-safe's alone; collisions in red.
  const size_t row = t.find("mean detour");
  const std::string detour = t.substr(row, t.find("</tr>", row) - row);
  EXPECT_EQ(detour.find("num better"), detour.rfind("num better"));
  EXPECT_NE(detour.find("1.002 <span class=\"mark\""), std::string::npos) << detour;
  EXPECT_NE(t.find("<td class=\"num bad\">6</td>"), std::string::npos) << t;
  // The filter's rows apply: pw-safe runs it, though the scenario's own control does not.
  EXPECT_NE(t.find("safety filter"), std::string::npos) << t;
}

TEST(ContendersSummary, RowsAndReportJsonAreByContender) {
  const Scenario sc = four_contenders();
  const RunResult a = contender_run("polygon_wall", Method::polygon_wall, 6, 1.0030);
  const RunResult b = contender_run("pw-safe", Method::polygon_wall, 0, 1.0020);
  ScenarioSection s;
  s.scenario = &sc;
  s.runs = {&a, &b};
  const std::string table = summary_table({s});
  EXPECT_NE(table.find(">pw-<wbr>safe</th>"), std::string::npos) << table;
  EXPECT_EQ(table.find("potential"), std::string::npos) << table;  // no empty column of a method
  // A row per contender under one scenario cell, a column per metric: as wide with six as with two.
  EXPECT_NE(table.find("<th scope=\"rowgroup\" rowspan=\"2\"><a href=\"#scenario-1\">four</a>"),
            std::string::npos)
      << table;
  const auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = table.find(what); at != std::string::npos; at = table.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<tr>"), 3u);  // the head's and a row per contender
  EXPECT_EQ(count(">mean detour</th>"), 1u);
  EXPECT_LT(table.find("class=\"c-0\">polygon_<wbr>wall</th>"),
            table.find("class=\"c-1\">pw-<wbr>safe</th>"));
  // Each contender's own filter, and its own filter's metric: pw-safe runs it, polygon_wall does not.
  const size_t safe_row = table.find("pw-<wbr>safe</th>");
  EXPECT_LT(table.find("<td>none</td>"), safe_row);
  EXPECT_GT(table.find("<td>barrier</td>"), safe_row);
  EXPECT_NE(table.find("filter&#39;s changed robot-steps</th>"), std::string::npos) << table;
  // Best values are marked among the scenario's contenders, as in the metrics table.
  const size_t safe_detour = table.find("1.002 <span class=\"mark\"");
  EXPECT_GT(safe_detour, safe_row) << table;
  const nlohmann::json j = nlohmann::json::parse(report_json({s}));
  const nlohmann::json& one = j["scenarios"][0];
  ASSERT_EQ(one["contenders"].size(), 2u);
  EXPECT_EQ(one["contenders"][1]["name"], "pw-safe");
  EXPECT_EQ(one["contenders"][1]["method"], "polygon_wall");
  EXPECT_TRUE(one["methods"].contains("pw-safe"));
}

}  // namespace
}  // namespace polywall::report
