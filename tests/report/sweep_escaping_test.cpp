// A sweep folder from someone else in the report: a sweep name, a study name and an axis path holding
// markup show as text on the page, and its figures' files stay in the report's assets/.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "report/html_assets.h"
#include "report/html_page.h"
#include "report/sweep_data.h"
#include "report/sweep_section.h"
#include "tests/common/files.h"
#include "tests/report/sweep_fixture.h"

namespace polywall::report {
namespace {

namespace fs = std::filesystem;

// Closes a tag's attribute and opens a script, wherever a text lands unescaped.
constexpr const char* kInPlanJson = R"(<script>alert(1)</script>\" onerror=\"alert(2))";  // JSON-escaped
constexpr const char* kInCsv = R"(<script>alert(1)</script>"" onerror=""alert(2))";       // CSV-escaped
constexpr const char* kEscaped = "&lt;script&gt;alert(1)&lt;/script&gt;&quot; onerror=&quot;alert(2)";

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// The fixture's sweep "tiny", study "wall" and axis path "methods.polygon_wall.H", each with the markup
// appended, consistently in plan.json and results.csv.
SweepData hostile_sweep() {
  std::string plan = fixture::plan(), csv = fixture::results();
  const std::string j = kInPlanJson, c = kInCsv;
  plan = replace_all(plan, "\"name\": \"tiny\"", "\"name\": \"tiny" + j + "\"");
  plan = replace_all(plan, "\"wall\"", "\"wall" + j + "\"");
  plan = replace_all(plan, "\"methods.polygon_wall.H\"", "\"methods.polygon_wall.H" + j + "\"");
  csv = replace_all(csv, ",wall,", ",\"wall" + c + "\",");
  csv = replace_all(csv, ",methods.polygon_wall.H,", ",\"methods.polygon_wall.H" + c + "\",");
  return parse_sweep(plan, csv, "/sweeps/tiny");
}

TEST(SweepEscaping, SweepAndStudyNamesAndAxisPathsShowAsText) {
  const SweepData sweep = hostile_sweep();
  ASSERT_EQ(sweep.studies.at(0).name, "wall<script>alert(1)</script>\" onerror=\"alert(2)");
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-sweep-escaping");
  AssetStore store(dir.string(), false);
  PhaseTimes times;
  const RawSection section = sweep_section(sweep, store, "sweep-1", times);
  const std::string html = html_page({}, times, {section});

  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("\" onerror="), std::string::npos);
  for (const std::string text : {"tiny", "wall", "methods.polygon_wall.H"})
    EXPECT_NE(html.find(text + kEscaped), std::string::npos) << text;
  // The figures named after the sweep and the study are files inside assets/, nowhere else.
  size_t figures = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(fs::relative(e.path(), dir).begin()->string(), "assets") << e.path();
    figures += e.path().extension() == ".png";
  }
  EXPECT_GT(figures, 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polywall::report
