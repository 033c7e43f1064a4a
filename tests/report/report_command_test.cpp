// `polywall report` as a user runs it. Mainly the report as a reader gets it: a small scenario's report
// opened in real headless Chromium. Every image must decode, the video must have a duration, nothing may log
// an error, and the scenario's "<script>" description must show as text. A screenshot stays in the test's
// output folder (build-*/tests/report/chromium/screenshot.png) for people to look at.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "render/png.h"
#include "tests/common/chromium.h"
#include "tests/common/files.h"
#include "tests/common/process.h"

namespace fs = std::filesystem;

namespace {

const fs::path kOut = fs::path(POLYWALL_TEST_OUT) / "chromium";

using polywall::testing::read_file;

using polywall::testing::chromium_screenshot;
using polywall::testing::probe_in_chromium;
using polywall::testing::ProcessResult;
using polywall::testing::run_polywall;

class ReportInChromium : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in its own process, so each makes the report afresh; the other files of the
    // folder (the screenshot above all) stay for people to look at.
    fs::remove_all(kOut / "report");
    fs::create_directories(kOut);
    report_ = run_polywall({"report", POLYWALL_SMALL_SCENARIO, "--out", kOut / "report", "--quiet"});
  }
  static inline ProcessResult report_;
};

TEST_F(ReportInChromium, LoadsCleanly) {
  ASSERT_EQ(report_.code, 0) << report_.output();
  const polywall::testing::ChromiumProbe probe = probe_in_chromium(kOut / "report" / "index.html", kOut);
  ASSERT_EQ(probe.failure, "");
  const nlohmann::json& r = probe.report;

  EXPECT_TRUE(r["errors"].empty()) << r["errors"].dump(2);
  ASSERT_FALSE(r["images"].empty());
  for (const auto& img : r["images"]) EXPECT_GT(img["w"].get<int>(), 0) << img["src"];
  ASSERT_EQ(r["videos"].size(), 1u);
  EXPECT_EQ(r["videos"][0]["error"].get<int>(), 0);
  ASSERT_TRUE(r["videos"][0]["duration"].is_number()) << r["videos"].dump();
  EXPECT_GT(r["videos"][0]["duration"].get<double>(), 0.5);
  // The description's <script> is text on the page, and never ran.
  EXPECT_NE(r["description"].get<std::string>().find("<script>document.title"), std::string::npos);
  EXPECT_EQ(r["title"], "polywall report: potential vs polygon_wall");
}

TEST_F(ReportInChromium, Screenshot) {
  ASSERT_EQ(report_.code, 0) << report_.output();
  const fs::path shot = kOut / "screenshot.png";
  ASSERT_EQ(chromium_screenshot(kOut / "report" / "index.html", shot, kOut / "screenshot.log"), 0)
      << read_file(kOut / "screenshot.log");
  const polywall::render::Image img = polywall::render::read_png(shot.string());
  EXPECT_EQ(img.width, 1400);
  EXPECT_EQ(img.height, 2000);
}

TEST_F(ReportInChromium, PageEscapesScenarioText) {
  ASSERT_EQ(report_.code, 0) << report_.output();
  const std::string html = read_file(kOut / "report" / "index.html");
  EXPECT_EQ(html.find("<script>document.title"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;document.title"), std::string::npos);
  // Nothing is fetched from the network: no absolute URL in any src or href.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  // The only scripts are the player's own files beside the page (report/player.js and its data).
  size_t scripts = 0;
  for (size_t p = html.find("<script"); p != std::string::npos; p = html.find("<script", p + 1), ++scripts)
    EXPECT_EQ(html.compare(p, 20, "<script src=\"assets/"), 0) << html.substr(p, 80);
  EXPECT_EQ(scripts, 2u);  // the scenario's player data, then player.js
}

TEST_F(ReportInChromium, SelfContainedInlinesImages) {
  const fs::path dir = kOut / "self-contained";
  const ProcessResult r = run_polywall(
      {"report", POLYWALL_SMALL_SCENARIO, "--out", dir, "--self-contained", "--no-video", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  const std::string html = read_file(dir / "index.html");
  EXPECT_EQ(html.find("src=\"assets/"), std::string::npos);
  EXPECT_NE(html.find("src=\"data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(html.find(".svg\""), std::string::npos);  // no links to files beside a lone page
  EXPECT_EQ(html.find("<video"), std::string::npos);  // --no-video
  // The player inlined too: its data and its code, with no <script src>.
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_NE(html.find("window.polywall.data.push("), std::string::npos);
  EXPECT_NE(html.find("Player.prototype.seek"), std::string::npos);
}

TEST(ReportCommand, NoScenariosFoundIsAnInputError) {
  // The default scenarios come from the installation's share/polywall/scenarios, whatever the current
  // folder: a copy of the binary whose share/polywall holds no scenarios has nothing to report (exit 2,
  // saying where it looked).
  const fs::path prefix = kOut / "no-scenarios";
  fs::remove_all(prefix);
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "lib/polywall");
  fs::create_directories(prefix / "share/polywall");
  const fs::path exe = polywall::testing::polywall_exe();
  fs::copy_file(exe, prefix / "bin/polywall");
  // As installed: polywall hands report to polywall-draw (app/draw_binary.h).
  fs::copy_file(exe.parent_path() / "polywall-draw", prefix / "lib/polywall/polywall-draw");
  fs::copy_file(exe.parent_path().parent_path() / "share/polywall/fonts.conf",
                prefix / "share/polywall/fonts.conf");
  // The copy, run from the prefix as an installed polywall is.
  const ProcessResult r =
      polywall::testing::run_process({prefix / "bin/polywall", "report", "--quiet"}, {.cwd = prefix});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("no paper-*.json in " + (prefix / "share/polywall/scenarios").string()),
            std::string::npos)
      << r.output();
  EXPECT_FALSE(fs::exists(prefix / "out"));
}

TEST(ReportCommand, ReusesTheRunsOfPolywallRun) {
  // `polywall run` into RUNS/<name>, then a report that looks there: it must read those runs, not simulate.
  const fs::path dir = kOut / "reuse";
  fs::remove_all(dir);
  const fs::path runs = dir / "runs";
  ASSERT_EQ(run_polywall({"run", POLYWALL_SMALL_SCENARIO, "--quiet", "--out", runs / "small-report"}).code,
            0);
  // A mark only the file can carry: a parameter count no simulation gives.
  const fs::path metrics = runs / "small-report" / "polygon_wall" / "metrics.json";
  nlohmann::json m = nlohmann::json::parse(read_file(metrics));
  m["tunable_parameters"] = 97;
  std::ofstream(metrics) << m.dump(2);
  const ProcessResult r = run_polywall(
      {"report", POLYWALL_SMALL_SCENARIO, "--no-video", "--runs", runs, "--out", dir / "report"});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(r.output().find("small-report: reused the potential and polygon_wall runs in " +
                            (runs / "small-report").string()),
            std::string::npos)
      << r.output();
  EXPECT_NE(read_file(dir / "report" / "index.html").find("<td class=\"num\">97</td>"), std::string::npos);
}

}  // namespace
