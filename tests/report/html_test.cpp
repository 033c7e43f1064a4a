// HTML pieces: escaping, base64, number formats, the verdict and the metrics table's marks.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "report/html_page.h"
#include "report/html_tables.h"
#include "report/html_text.h"
#include "report/html_verdict.h"
#include "tests/common/test_scenario.h"

namespace polywall::report {
namespace {

TEST(HtmlText, EscapesEverythingMarkupCouldUse) {
  EXPECT_EQ(html_escape("<script>alert('x') & \"y\"</script>"),
            "&lt;script&gt;alert(&#39;x&#39;) &amp; &quot;y&quot;&lt;/script&gt;");
  EXPECT_EQ(html_escape("plain ε text"), "plain ε text");
}

TEST(HtmlText, Base64MatchesRfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(HtmlText, NumbersKeepFourSignificantDigits) {
  EXPECT_EQ(format_number(0.41234), "0.4123");
  EXPECT_EQ(format_number(1.0011), "1.001");
  EXPECT_EQ(format_number(3000), "3000");
  EXPECT_EQ(format_number(0.5), "0.5");
  EXPECT_EQ(format_number(0.000251), "0.000251");
  EXPECT_EQ(format_number(-0.00001, 2), "-0.00001");
  EXPECT_EQ(format_number(0), "0");
}

RunResult run_of(Method m, long long pair_collisions, double detour, int params, double wall = 0.5) {
  RunResult r;
  r.method = m;
  r.metrics.pair_collision_steps = pair_collisions;
  r.metrics.pair_collision_robots = pair_collisions > 0 ? 2 : 0;
  r.metrics.detour_mean = detour;
  r.metrics.detour_max = detour;
  r.metrics.tunable_parameters = params;
  r.metrics.has_obstacles = true;
  r.metrics.min_wall_distance = wall;
  r.metrics.min_pair_distance = 0.3;
  return r;
}

TEST(Verdict, ComesFromTheMetrics) {
  const RunResult a = run_of(Method::potential, 0, 1.0100, 6, 0.7);
  const RunResult b = run_of(Method::polygon_wall, 0, 1.0060, 2, 0.4);
  EXPECT_EQ(verdict({&a, &b}, true),
            "Both methods avoid every collision; polygon_wall's mean detour is 0.4% shorter; it passes "
            "closer to the "
            "walls (closest 0.4 against 0.7); it needs 2 tunable parameters against 6.");
}

// ORCA beside the paper's pair: three runs under their methods' names. The sentences are the ones written
// for any number (never "Both methods"), and each figure is its own run's: ORCA's closest wall is not
// reported as polygon_wall's.
TEST(Verdict, ThreeMethodsAreNotReadAsThePaperPair) {
  const RunResult a = run_of(Method::potential, 0, 1.0100, 6, 0.7);
  const RunResult b = run_of(Method::polygon_wall, 0, 1.0060, 2, 0.4);
  const RunResult c = run_of(Method::orca, 0, 1.0020, 6, 0.11);
  const std::string v = verdict({&a, &b, &c}, true);
  EXPECT_EQ(v.find("Both"), std::string::npos) << v;
  EXPECT_EQ(v.rfind("Every method avoids every collision", 0), 0u) << v;
  EXPECT_NE(v.find("orca detours least"), std::string::npos) << v;
  EXPECT_NE(v.find("orca passes closest to the walls (0.11)"), std::string::npos) << v;
  // Two runs, one of them ORCA: not the paper's pair either.
  const std::string w = verdict({&b, &c}, true);
  EXPECT_EQ(w.find("polygon_wall's mean detour"), std::string::npos) << w;
}

TEST(Verdict, NamesTheMethodThatCollides) {
  const RunResult a = run_of(Method::potential, 12, 1.01, 6);
  const RunResult b = run_of(Method::polygon_wall, 0, 1.01, 2);
  const std::string v = verdict({&a, &b}, true);
  EXPECT_EQ(
      v.rfind("polygon_wall avoids every collision, while potential has 12 robot–robot collision steps", 0),
      0u)
      << v;
  EXPECT_NE(v.find("equal to within 0.05%"), std::string::npos) << v;
}

TEST(Verdict, NamesRobotsLeftBehindAndWhatTheFilterChanged) {
  RunResult a = run_of(Method::potential, 0, 1.01, 6);
  RunResult b = run_of(Method::polygon_wall, 0, 1.01, 2);
  // Without the filter, no filter clause; robots behind are named whatever the filter.
  b.metrics.behind_robots = 12;
  std::string v = verdict({&a, &b}, true);
  EXPECT_NE(v.find("Both methods avoid every collision; 12 polygon_wall robots are still behind the "
                   "obstacles at the last step;"),
            std::string::npos)
      << v;
  EXPECT_EQ(v.find("filter"), std::string::npos) << v;
  a.metrics.has_safety = b.metrics.has_safety = true;
  b.metrics.safety_changed_steps = 5210;
  b.metrics.safety_correction_max = 0.0213;
  b.metrics.safety_zeroed_steps = 3;
  v = verdict({&a, &b}, true);
  EXPECT_NE(
      v.find("; the safety filter changed 0 potential robot-steps and 5210 polygon_wall robot-steps (the "
             "largest correction 0.0213), stopping 3 for rounding;"),
      std::string::npos)
      << v;
  // One method alone: its sentences.
  v = verdict({&b}, true);
  EXPECT_NE(v.find(". The safety filter changed 5210 polygon_wall robot-steps"), std::string::npos) << v;
}

// Both methods, and one obstacle.
Scenario scenario_with_obstacle(const std::string& description = "", const std::string& obstacle = "box") {
  nlohmann::json j = nlohmann::json::parse(R"({"name": "scenario-t", "obstacles": [{"type": "polygon",
    "vertices": [[59, 169], [61, 169], [61, 171], [59, 171]]}]})");
  j["description"] = description;
  j["obstacles"][0]["name"] = obstacle;
  return polywall::testing::test_scenario(j.dump());
}

TEST(MetricsTable, MarksTheBetterValueAndCollisionsInRed) {
  const Scenario sc = scenario_with_obstacle();
  const RunResult a = run_of(Method::potential, 5, 1.02, 6);
  const RunResult b = run_of(Method::polygon_wall, 0, 1.01, 2);
  const std::string t = metrics_table(sc, {&a, &b});
  // Collision steps: 5 is red, 0 is the better one.
  EXPECT_NE(t.find("<td class=\"num bad\">5</td>"), std::string::npos) << t;
  EXPECT_NE(t.find("<td class=\"num better\">0 <span class=\"mark\""), std::string::npos) << t;
  // Equal values (min pair distance 0.3 both) mark nobody.
  const size_t row = t.find("closest robot pair");
  const size_t end = t.find("</tr>", row);
  EXPECT_EQ(t.substr(row, end - row).find("better"), std::string::npos);
}

TEST(Page, ScenarioTextIsEscaped) {
  // The obstacle's name would close an attribute if one held it unescaped.
  Scenario sc = scenario_with_obstacle("<script>alert(1)</script>", "\" onerror=\"alert(2)");
  // The parser refuses such a name (it becomes a folder); the page escapes it even so.
  sc.name = "evil <b>name</b>";
  const RunResult a = run_of(Method::potential, 0, 1.01, 6);
  const RunResult b = run_of(Method::polygon_wall, 0, 1.0, 2);
  ScenarioSection s;
  s.scenario = &sc;
  s.runs = {&a, &b};
  const std::string html = html_page({s}, PhaseTimes{});
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<b>name</b>"), std::string::npos);
  EXPECT_EQ(html.find("\" onerror="), std::string::npos);
  EXPECT_NE(html.find("&quot; onerror=&quot;alert(2)"), std::string::npos);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
}

}  // namespace
}  // namespace polywall::report
