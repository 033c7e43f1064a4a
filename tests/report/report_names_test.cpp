// The report names each scenario file as the user gave it on the command line, and a shipped scenario by
// its name: never by the absolute path of the machine's build or install folder (a temporary clone's
// build/share/polywall/scenarios/..., say), on the page or in report.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace fs = std::filesystem;

namespace {

const fs::path kOut = fs::path(POLYWALL_TEST_OUT) / "names";

using polywall::testing::ProcessResult;
using polywall::testing::read_file;

// The scenario file the page's header shows, as the HTML writes it.
std::string header_file(const std::string& file) { return "<dt>scenario file</dt><dd>" + file + "</dd>"; }

std::string report_json_file(const fs::path& report) {
  const nlohmann::json j = nlohmann::json::parse(read_file(report / "report.json"));
  return j.at("scenarios").at(0).at("file").get<std::string>();
}

TEST(ReportNames, AScenarioGivenByARelativePathKeepsThatPath) {
  const fs::path dir = kOut / "given";
  fs::remove_all(dir);
  fs::create_directories(dir / "mine");
  fs::copy_file(POLYWALL_SMALL_SCENARIO, dir / "mine" / "small.json");
  const ProcessResult r = polywall::testing::run_polywall(
      {"report", "mine/small.json", "--no-video", "--quiet", "--out", "out/report"}, {.cwd = dir});
  ASSERT_EQ(r.code, 0) << r.output();
  const std::string html = read_file(dir / "out/report/index.html");
  EXPECT_NE(html.find(header_file("mine/small.json")), std::string::npos);
  EXPECT_EQ(report_json_file(dir / "out/report"), "mine/small.json");
  // The folder it ran in appears nowhere: the files name only what the user typed.
  EXPECT_EQ(html.find(fs::canonical(dir).string()), std::string::npos);
  EXPECT_EQ(read_file(dir / "out/report/report.json").find(fs::canonical(dir).string()), std::string::npos);
}

TEST(ReportNames, AShippedScenarioIsNamedNotLocated) {
  // A polywall laid out as installed under a prefix of the test's own, with one shipped scenario; run
  // without a scenario from a folder outside the prefix, as `make report` and `polywall report` are.
  const fs::path prefix = kOut / "prefix";
  const fs::path work = kOut / "work";
  fs::remove_all(prefix);
  fs::remove_all(work);
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "lib/polywall");
  fs::create_directories(prefix / "share/polywall/scenarios");
  fs::create_directories(work);
  const fs::path exe = polywall::testing::polywall_exe();
  fs::copy_file(exe, prefix / "bin/polywall");
  fs::copy_file(exe.parent_path() / "polywall-draw", prefix / "lib/polywall/polywall-draw");
  fs::copy_file(exe.parent_path().parent_path() / "share/polywall/fonts.conf",
                prefix / "share/polywall/fonts.conf");
  fs::copy_file(POLYWALL_SMALL_SCENARIO, prefix / "share/polywall/scenarios/paper-small.json");

  const ProcessResult r = polywall::testing::run_process(
      {prefix / "bin/polywall", "report", "--no-video", "--quiet", "--out", "out/report"}, {.cwd = work});
  ASSERT_EQ(r.code, 0) << r.output();
  const std::string label = "paper-small.json (shipped with polywall)";
  const std::string html = read_file(work / "out/report/index.html");
  EXPECT_NE(html.find(header_file(label)), std::string::npos);
  EXPECT_EQ(report_json_file(work / "out/report"), label);
  EXPECT_EQ(html.find(fs::canonical(prefix).string()), std::string::npos);
  EXPECT_EQ(read_file(work / "out/report/report.json").find(fs::canonical(prefix).string()),
            std::string::npos);
}

}  // namespace
