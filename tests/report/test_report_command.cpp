// `polywall report` as a user runs it. Mainly the report as a reader gets it: a small scenario's report
// opened in real headless Chromium. Every image must decode, the video must have a duration, nothing may log
// an error, and the scenario's "<script>" description must show as text. A screenshot stays in the test's
// output folder (build-*/tests/report/chromium/screenshot.png) for people to look at.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "render/png.h"
#include "tests/common/files.h"

namespace fs = std::filesystem;

namespace {

const fs::path kOut = fs::path(POLYWALL_TEST_OUT) / "chromium";

using polywall::testing::read_file;

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// A fresh Chromium profile in /tmp, removed when the test is done with it.
struct TempProfile {
  fs::path dir;
  TempProfile() {
    char templ[] = "/tmp/polywall-chromium-XXXXXX";
    dir = mkdtemp(templ) ? fs::path(templ) : fs::temp_directory_path() / "polywall-chromium";
  }
  ~TempProfile() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

std::string chromium_flags(const TempProfile& profile) {
  return "--headless --no-sandbox --disable-gpu --disable-background-networking --no-first-run "
         "--hide-scrollbars --user-data-dir=" +
         profile.dir.string();
}

// Collects load errors and console errors from the first moment, and once everything (video metadata
// included) has loaded, writes what it found into the DOM for --dump-dom to carry out.
constexpr const char* kProbeHead = R"(<script>
window.__pw = {errors: []};
window.addEventListener('error', function (e) {
  __pw.errors.push('error: ' + (e.message || (e.target && (e.target.src || e.target.currentSrc)) || 'unknown'));
}, true);
(function () { var orig = console.error; console.error = function () {
  __pw.errors.push('console.error: ' + Array.prototype.join.call(arguments, ' ')); orig.apply(console, arguments); }; })();
</script>
)";
constexpr const char* kProbeTail = R"(<script>
window.addEventListener('load', function () {
  var vids = Array.prototype.slice.call(document.querySelectorAll('video'));
  Promise.all(vids.map(function (v) {
    return v.readyState >= 1 ? null : new Promise(function (r) {
      v.addEventListener('loadedmetadata', r); v.addEventListener('error', r); });
  })).then(function () {
    var imgs = Array.prototype.slice.call(document.images);
    var out = {
      title: document.title,
      images: imgs.map(function (i) { return {src: i.getAttribute('src').slice(0, 60), w: i.naturalWidth}; }),
      videos: vids.map(function (v) { return {duration: v.duration, error: v.error ? v.error.code : 0}; }),
      errors: __pw.errors,
      description: (document.querySelector('.description') || {}).textContent || ''
    };
    var pre = document.createElement('pre');
    pre.id = 'pw-probe';
    pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  });
});
</script>
)";

class ReportInChromium : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in its own process, so each makes the report afresh; the other files of the
    // folder (the screenshot above all) stay for people to look at.
    fs::remove_all(kOut / "report");
    fs::create_directories(kOut);
    const std::string cmd = std::string(POLYWALL_EXE) + " report " + POLYWALL_SMALL_SCENARIO + " --out " +
                            (kOut / "report").string() + " --quiet > " + (kOut / "report.log").string() +
                            " 2>&1";
    report_rc_ = run(cmd);
  }
  static inline int report_rc_ = -1;
};

TEST_F(ReportInChromium, LoadsCleanly) {
  ASSERT_EQ(report_rc_, 0) << read_file(kOut / "report.log");
  ASSERT_EQ(run("command -v chromium > /dev/null"), 0) << "chromium is not installed (make deps installs it)";
  const fs::path index = kOut / "report" / "index.html";
  std::string html = read_file(index);
  ASSERT_FALSE(html.empty());

  // A test copy of the page with the probe; the page itself stays as shipped.
  std::string probe = html;
  probe.insert(probe.find("<head>") + 6, kProbeHead);
  probe.insert(probe.rfind("</body>"), kProbeTail);
  const fs::path probe_page = kOut / "report" / "probe.html";
  std::ofstream(probe_page) << probe;

  // Virtual time lets Chromium run the page's timers and loads to the end before dumping the DOM.
  const fs::path dom = kOut / "dom.html";
  const TempProfile profile;
  ASSERT_EQ(run("timeout 120 chromium " + chromium_flags(profile) +
                " --virtual-time-budget=15000 --dump-dom file://" + probe_page.string() + " > " +
                dom.string() + " 2> " + (kOut / "chromium.log").string()),
            0)
      << read_file(kOut / "chromium.log");
  const std::string dumped = read_file(dom);
  const std::string open = "<pre id=\"pw-probe\">", close = "</pre>";
  const size_t a = dumped.find(open);
  ASSERT_NE(a, std::string::npos) << "the probe never reported; DOM: " << dumped.substr(0, 2000);
  const size_t b = dumped.find(close, a);
  std::string text = dumped.substr(a + open.size(), b - a - open.size());
  // The DOM dump escapes the JSON's text; undo the three escapes it uses.
  for (auto [from, to] :
       {std::pair{"&quot;", "\""}, std::pair{"&lt;", "<"}, std::pair{"&gt;", ">"}, std::pair{"&amp;", "&"}}) {
    for (size_t p = text.find(from); p != std::string::npos; p = text.find(from, p + 1))
      text.replace(p, strlen(from), to);
  }
  const nlohmann::json r = nlohmann::json::parse(text);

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
  ASSERT_EQ(report_rc_, 0) << read_file(kOut / "report.log");
  const fs::path shot = kOut / "screenshot.png";
  const TempProfile profile;
  ASSERT_EQ(run("timeout 120 chromium " + chromium_flags(profile) + " --screenshot=" + shot.string() +
                " --window-size=1400,2000 file://" + (kOut / "report" / "index.html").string() + " > " +
                (kOut / "screenshot.log").string() + " 2>&1"),
            0)
      << read_file(kOut / "screenshot.log");
  const polywall::render::Image img = polywall::render::read_png(shot.string());
  EXPECT_EQ(img.width, 1400);
  EXPECT_EQ(img.height, 2000);
}

TEST_F(ReportInChromium, PageEscapesScenarioText) {
  ASSERT_EQ(report_rc_, 0) << read_file(kOut / "report.log");
  const std::string html = read_file(kOut / "report" / "index.html");
  EXPECT_EQ(html.find("<script>document.title"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;document.title"), std::string::npos);
  // Nothing is fetched from the network: no absolute URL in any src or href.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);  // the page needs no script at all
}

TEST_F(ReportInChromium, SelfContainedInlinesImages) {
  const fs::path dir = kOut / "self-contained";
  ASSERT_EQ(run(std::string(POLYWALL_EXE) + " report " + POLYWALL_SMALL_SCENARIO + " --out " + dir.string() +
                " --self-contained --no-video --quiet > /dev/null 2>&1"),
            0);
  const std::string html = read_file(dir / "index.html");
  EXPECT_EQ(html.find("src=\"assets/"), std::string::npos);
  EXPECT_NE(html.find("src=\"data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(html.find(".svg\""), std::string::npos);  // no links to files beside a lone page
  EXPECT_EQ(html.find("<video"), std::string::npos);  // --no-video
}

TEST(ReportCommand, NoScenariosFoundIsAnInputError) {
  // The default scenarios come from the installation's share/polywall/scenarios, whatever the current
  // folder: a copy of the binary whose share/polywall holds no scenarios has nothing to report (exit 2,
  // saying where it looked).
  const fs::path prefix = kOut / "no-scenarios";
  fs::remove_all(prefix);
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share/polywall");
  fs::copy_file(POLYWALL_EXE, prefix / "bin/polywall");
  fs::copy_file(fs::path(POLYWALL_EXE).parent_path().parent_path() / "share/polywall/fonts.conf",
                prefix / "share/polywall/fonts.conf");
  const fs::path log = kOut / "no-scenarios.log";
  EXPECT_EQ(run("cd " + prefix.string() + " && bin/polywall report --quiet > " + log.string() + " 2>&1"), 2);
  EXPECT_NE(read_file(log).find("no paper-*.json in " + (prefix / "share/polywall/scenarios").string()),
            std::string::npos)
      << read_file(log);
  EXPECT_FALSE(fs::exists(prefix / "out"));
}

}  // namespace
