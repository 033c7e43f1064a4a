// The summary across scenarios and report.json, from hand-made metrics.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "report/html_page.h"
#include "report/html_summary.h"

namespace polywall::report {
namespace {

RunResult run_of(Method m, long long wall_collisions, std::optional<int> cleared, int stuck, double detour) {
  RunResult r;
  r.method = m;
  r.steps = 3000;
  r.metrics.has_obstacles = true;
  r.metrics.min_pair_distance = 0.3;
  r.metrics.min_wall_distance = 0.4;
  r.metrics.wall_collision_steps = wall_collisions;
  r.metrics.cleared_step = cleared;
  r.metrics.stuck_robots = stuck;
  if (stuck) r.metrics.stuck_first_id = 41;
  r.metrics.detour_mean = detour;
  return r;
}

struct Fixture {
  Scenario a, b;
  RunResult a_pot = run_of(Method::potential, 0, 1500, 0, 1.002);
  RunResult a_pw = run_of(Method::polygon_wall, 6, 1400, 0, 1.001);
  RunResult b_pot = run_of(Method::potential, 0, std::nullopt, 9, 1.5);
  RunResult b_pw = run_of(Method::polygon_wall, 0, 2000, 0, 1.2);
  std::vector<ScenarioSection> sections;
  Fixture() {
    a.name = "plain";
    a.hash = "00000000000000aa";
    a.source = "a.json";
    b.name = "trap <&> \"quoted\"";
    b.hash = "00000000000000bb";
    b.source = "b.json";
    ScenarioSection sa, sb;
    sa.scenario = &a;
    sa.runs = {&a_pot, &a_pw};
    sa.overlays = {Figure{"assets/plain-potential.png", "", "plain potential", "", 1280, 720, {}}};
    sb.scenario = &b;
    sb.runs = {&b_pot, &b_pw};
    sections = {sa, sb};
  }
};

// The n-th <tr> of the table body.
std::string body_row(const std::string& table, int n) {
  size_t at = table.find("<tbody>");
  for (int i = 0; i <= n; ++i) at = table.find("<tr>", at + 1);
  return table.substr(at, table.find("</tr>", at) - at);
}

TEST(Summary, OneRowPerScenarioWithTheMethodsSideBySide) {
  Fixture f;
  const std::string t = summary_table(f.sections);
  EXPECT_NE(t.find("colspan=\"2\">stuck robots</th>"), std::string::npos);
  EXPECT_NE(t.find("colspan=\"2\">robot–wall collisions</th>"), std::string::npos);
  // 8 metrics x 2 methods under the scenario column (the filter's columns only with a filter).
  size_t n = 0;
  for (size_t at = t.find("class=\"m-potential\""); at != std::string::npos;
       at = t.find("class=\"m-potential\"", at + 1))
    n++;
  EXPECT_EQ(n, 8u);
  EXPECT_NE(t.find("colspan=\"2\">robots behind</th>"), std::string::npos);
  EXPECT_EQ(t.find("filter"), std::string::npos);
  size_t rows = 0;
  for (size_t at = t.find("<tbody>"); (at = t.find("<tr>", at + 1)) != std::string::npos;) rows++;
  EXPECT_EQ(rows, 2u);
}

TEST(Summary, EscapesNamesAndLinksThumbnailsToSections) {
  Fixture f;
  const std::string t = summary_table(f.sections);
  EXPECT_NE(t.find("trap &lt;&amp;&gt; &quot;quoted&quot;"), std::string::npos);
  EXPECT_EQ(t.find("trap <&>"), std::string::npos);
  const std::string row = body_row(t, 0);
  EXPECT_NE(row.find("<a class=\"thumbs\" href=\"#scenario-1\"><img src=\"assets/plain-potential.png\""),
            std::string::npos)
      << row;
  EXPECT_NE(row.find("width=\"64\" height=\"36\""), std::string::npos) << row;  // 1280 x 720 shrunk
  EXPECT_NE(body_row(t, 1).find("href=\"#scenario-2\""), std::string::npos);
}

TEST(Summary, NeverAndRedCellsAndTheBetterMark) {
  Fixture f;
  const std::string t = summary_table(f.sections);
  const std::string trap = body_row(t, 1), plain = body_row(t, 0);
  // The trap's potential never cleared and has 9 stuck robots (red); polygon_wall cleared at 2000.
  EXPECT_NE(trap.find("<td class=\"num\">never</td>"), std::string::npos) << trap;
  EXPECT_NE(trap.find("<td class=\"num bad\">9</td>"), std::string::npos) << trap;
  // As in the metrics table, a value only one method has marks nobody better.
  EXPECT_NE(trap.find("<td class=\"num\">2000</td>"), std::string::npos) << trap;
  // The plain scenario's polygon_wall wall collisions are red; its potential's zero is better, not red.
  EXPECT_NE(plain.find("<td class=\"num bad\">6</td>"), std::string::npos) << plain;
  EXPECT_NE(plain.find("<td class=\"num better\">0 <span"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("num better bad"), std::string::npos);
}

TEST(Summary, ThePageOpensWithItOnlyForSeveralScenarios) {
  Fixture f;
  const std::string two = html_page(f.sections, {});
  ASSERT_NE(two.find("<table class=\"summary\">"), std::string::npos);
  EXPECT_LT(two.find("<table class=\"summary\">"), two.find("<section id=\"scenario-1\">"));
  const std::string one = html_page({f.sections[0]}, {});
  EXPECT_EQ(one.find("<table class=\"summary\">"), std::string::npos);
}

TEST(ReportJson, RoundTripsWithTheDocumentedKeys) {
  Fixture f;
  const nlohmann::json j = nlohmann::json::parse(report_json(f.sections));
  ASSERT_EQ(j["scenarios"].size(), 2u);
  const nlohmann::json& trap = j["scenarios"][1];
  EXPECT_EQ(trap["name"], "trap <&> \"quoted\"");
  EXPECT_EQ(trap["hash"], "00000000000000bb");
  EXPECT_EQ(trap["file"], "b.json");
  EXPECT_EQ(trap["section"], "index.html#scenario-2");
  const nlohmann::json& pot = trap["methods"]["potential"];
  EXPECT_TRUE(pot["cleared_step"].is_null());
  EXPECT_EQ(pot["stuck.robots"], 9);
  EXPECT_EQ(pot["stuck.first_robot"], 41);
  EXPECT_EQ(pot["robot_obstacle.collision_robot_steps"], 0);
  EXPECT_DOUBLE_EQ(pot["detour.mean"].get<double>(), 1.5);
  EXPECT_EQ(pot["steps"], 3000);
  EXPECT_EQ(j["scenarios"][0]["methods"]["polygon_wall"]["robot_obstacle.collision_robot_steps"], 6);
  EXPECT_EQ(j["scenarios"][0]["methods"]["polygon_wall"]["cleared_step"], 1400);
}

}  // namespace
}  // namespace polywall::report

namespace polywall::report {
namespace {

TEST(Summary, TheLawsOfOneScenarioSitInAdjacentRowsWithTheirNames) {
  Fixture f;
  Scenario mps = f.a, dist = f.a;  // the same scenario as a, with the MPS pressure
  mps.name = "plain-mps-central";
  mps.control.collision.law = CollisionLaw::mps;
  dist.name = "plain-mps-distributed";
  dist.control.collision.law = CollisionLaw::mps;
  dist.control.collision.solver = PressureSolver::distributed;
  f.b.steps = 100;  // another scenario
  ScenarioSection sm = f.sections[0], sd = f.sections[0];
  sm.scenario = &mps;
  sd.scenario = &dist;
  std::vector<ScenarioSection> sections = {f.sections[0], f.sections[1], sm, sd};
  const std::string t = summary_table(sections);
  EXPECT_NE(t.find("robot–robot law</th>"), std::string::npos);
  const size_t plain = t.find(">plain<"), central = t.find(">plain-mps-central<"),
               distributed = t.find(">plain-mps-distributed<"), other = t.find(">trap &lt;");
  ASSERT_NE(other, std::string::npos);
  EXPECT_LT(plain, central);
  EXPECT_LT(central, distributed);
  EXPECT_LT(distributed, other);  // the other scenario after the three laws of the first
  EXPECT_NE(t.find("<td>gaussian</td>"), std::string::npos);
  EXPECT_NE(t.find("<td>mps central</td>"), std::string::npos);
  EXPECT_NE(t.find("<td>mps distributed, 5 rounds</td>"), std::string::npos);
  // Each scenario's first row opens a group; the rows' links still lead to their own sections.
  EXPECT_NE(t.find("<tr class=\"family\"><th scope=\"row\"><a href=\"#scenario-2\">"), std::string::npos);
  EXPECT_NE(t.find("<a href=\"#scenario-3\">plain-mps-central</a>"), std::string::npos);
}

}  // namespace
}  // namespace polywall::report

namespace polywall::report {
namespace {

TEST(Summary, AFilteredScenarioSitsBesideItsUnfilteredOneWithTheFiltersColumns) {
  Fixture f;
  Scenario filtered = f.a;  // a with the barrier filter
  filtered.name = "plain-safety";
  filtered.control.safety.filter = SafetyFilter::barrier;
  RunResult pot = f.a_pot, pw = f.a_pw;
  pot.metrics.has_safety = pw.metrics.has_safety = true;
  pw.metrics.safety_changed_steps = 5210;
  pw.metrics.safety_correction_max = 0.0213;
  pw.metrics.behind_robots = 12;
  ScenarioSection sf = f.sections[0];
  sf.scenario = &filtered;
  sf.runs = {&pot, &pw};
  f.b.steps = 100;  // another scenario
  const std::string t = summary_table({f.sections[0], f.sections[1], sf});
  EXPECT_NE(t.find("safety filter</th>"), std::string::npos);
  EXPECT_NE(t.find("filter&#39;s changed robot-steps</th>"), std::string::npos) << t;
  const size_t plain = t.find(">plain<"), safety = t.find(">plain-safety<"), other = t.find(">trap &lt;");
  EXPECT_LT(plain, safety);
  EXPECT_LT(safety, other);  // grouped with its unfiltered scenario
  EXPECT_NE(t.find("<td>barrier</td>"), std::string::npos);
  EXPECT_NE(t.find("<td>none</td>"), std::string::npos);
  EXPECT_NE(t.find(">5210<"), std::string::npos) << t;
  EXPECT_NE(t.find("bad\">12<"), std::string::npos) << t;  // robots behind are a failure, in red
}

}  // namespace
}  // namespace polywall::report
