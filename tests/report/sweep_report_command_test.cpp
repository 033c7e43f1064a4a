// `polywall report --sweep DIR` as a user runs it, on the hand-made sweep folder tests/report/sweep/ (two
// paired two-axis studies, a one-axis and a three-axis study; collisions, diverged runs, and a name and
// description full of HTML). The report opens in real headless Chromium and every image must load; a
// screenshot stays in build-*/tests/report/chromium-sweep/ for people to look at.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/png.h"
#include "tests/common/chromium.h"
#include "tests/common/files.h"
#include "tests/common/process.h"

namespace fs = std::filesystem;

namespace {

using polywall::testing::read_file;
using polywall::testing::run_polywall;

const fs::path kOut = fs::path(POLYWALL_TEST_OUT) / "chromium-sweep";
const fs::path kFixture = POLYWALL_SWEEP_FIXTURE;
// The sweep's name, "robust<ness> & \"friends\"", made safe for file names.
const std::string kStem = "robust_ness_____friends_";

class SweepReportInChromium : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(kOut / "report");
    fs::create_directories(kOut);
    result_ = run_polywall({"report", "--sweep", kFixture, "--out", kOut / "report", "--quiet"});
  }
  static inline polywall::testing::ProcessResult result_;
};

TEST_F(SweepReportInChromium, WritesEveryFigure) {
  ASSERT_EQ(result_.code, 0) << result_.output();
  for (const char* study : {"wall-gains", "potential-gains"})
    for (const char* metric : {"min_wall", "wall_collision_steps", "min_pair", "detour_mean"})
      for (const char* ext : {".png", ".svg"}) {
        const fs::path f = kOut / "report" / "assets" / (kStem + "-" + study + "-heatmap-" + metric + ext);
        EXPECT_TRUE(fs::exists(f)) << f;
      }
  EXPECT_TRUE(fs::exists(kOut / "report" / "assets" / (kStem + "-wall-k_w-line-min_pair.png")));
  // The three-axis study gets no figure but a note saying which axis to fix.
  const std::string html = read_file(kOut / "report" / "index.html");
  EXPECT_NE(
      html.find(
          "Study three-axes varies 3 axes; a map shows two. Fix <code>methods.potential.k_sigma</code>"),
      std::string::npos);
  EXPECT_EQ(html.find("three-axes-heatmap"), std::string::npos);
  // The maps' axes show the parameters' symbols; the captions name the paths of the sweep file.
  EXPECT_NE(html.find("Across: methods.polygon_wall.k_w; up: methods.polygon_wall.H."), std::string::npos);
  EXPECT_NE(html.find("Across: methods.potential.k_o; up: methods.potential.sigma_o."), std::string::npos);
  EXPECT_NE(html.find("Along x: methods.polygon_wall.k_w."), std::string::npos);
}

TEST_F(SweepReportInChromium, EveryImageLoads) {
  ASSERT_EQ(result_.code, 0) << result_.output();
  const polywall::testing::ChromiumProbe probe =
      polywall::testing::probe_in_chromium(kOut / "report" / "index.html", kOut);
  ASSERT_EQ(probe.failure, "");
  const nlohmann::json& r = probe.report;
  EXPECT_TRUE(r["errors"].empty()) << r["errors"].dump(2);
  // 2 studies x 4 heat maps, and 4 line plots of the one-axis study.
  ASSERT_EQ(r["images"].size(), 12u) << r["images"].dump(2);
  for (const auto& img : r["images"]) EXPECT_GT(img["w"].get<int>(), 0) << img["src"];
  // The description's <script> is text on the page, and never ran.
  EXPECT_NE(r["description"].get<std::string>().find("<script>document.title='x'</script>"),
            std::string::npos);
  EXPECT_EQ(r["title"], "polywall report: potential vs polygon_wall");
}

TEST_F(SweepReportInChromium, Screenshot) {
  ASSERT_EQ(result_.code, 0) << result_.output();
  const fs::path shot = kOut / "screenshot.png";
  ASSERT_EQ(
      polywall::testing::chromium_screenshot(kOut / "report" / "index.html", shot, kOut / "screenshot.log"),
      0)
      << read_file(kOut / "screenshot.log");
  EXPECT_EQ(polywall::render::read_png(shot.string()).width, 1400);
}

TEST_F(SweepReportInChromium, PageEscapesTheSweepsText) {
  ASSERT_EQ(result_.code, 0) << result_.output();
  const std::string html = read_file(kOut / "report" / "index.html");
  EXPECT_NE(html.find("<h2>Robustness: robust&lt;ness&gt; &amp; &quot;friends&quot;</h2>"),
            std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  // The generated sentences: the paired studies of each scenario, fractions side by side.
  EXPECT_NE(html.find("On paper-three-obstacles, polygon_wall is collision-free in 7 of 12 runs (58.3%)"),
            std::string::npos);
  EXPECT_NE(html.find("the potential method in 3 of 12 runs (25%)"), std::string::npos);
}

TEST(SweepReportCommand, DefaultsToTheSweepsOwnFolder) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-sweep-report");
  fs::create_directories(dir);
  fs::copy(kFixture, dir / "sweep");
  const auto r = run_polywall({"report", "--sweep", dir / "sweep", "--quiet"});
  EXPECT_EQ(r.code, 0) << r.output();
  EXPECT_TRUE(fs::exists(dir / "sweep" / "report" / "index.html")) << r.output();
  fs::remove_all(dir);
}

TEST(SweepReportCommand, UnreadableSweepIsAnInputError) {
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-sweep-report");
  fs::create_directories(dir / "sweep");
  fs::copy(kFixture / "plan.json", dir / "sweep" / "plan.json");
  const auto r = run_polywall({"report", "--sweep", dir / "sweep", "--out", dir / "out", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find((dir / "sweep" / "results.csv").string() + ": missing"), std::string::npos)
      << r.output();
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing is written before the inputs are read";
  fs::remove_all(dir);
}

}  // namespace
