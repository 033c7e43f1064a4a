// Contenders through the real binary: one folder per contender, each the same bytes as the scenario
// written with its patch applied and run with its method alone, --contenders and --method picking them,
// and validate naming them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using polywall::testing::read_file;

polywall::testing::ProcessResult polywall(const std::string& args) {
  std::istringstream words(args);
  polywall::testing::Args argv;
  for (std::string w; words >> w;) argv.emplace_back(w);
  return polywall::testing::run_polywall(argv);
}

const std::string kFile = std::string(POLYWALL_TEST_DIR) + "/contenders.json";

// contenders.json as the file each contender amounts to, written out by hand from the patches (not with
// polywall's merge): the base control with the contender's keys, and no `contenders`.
json alone(const std::string& name) {
  json j = json::parse(read_file(kFile));
  j.erase("contenders");
  json& c = j["control"];
  if (name == "pw-safe") c["safety"] = {{"filter", "barrier"}, {"gamma", 0.4}};
  if (name == "pw-guided") {
    c["safety"] = {{"filter", "barrier"}};
    c["guidance"] = {{"field", "harmonic"}, {"spacing", 0.5}};
  }
  if (name == "potential-mps") {
    c["collision"] = {{"law", "mps"}, {"solver", "distributed"}};
    c["k_g"] = 0.012;
  }
  return j;
}

// metrics.json without what may differ: the wall times, and the contender's name.
json metrics_of(const fs::path& dir) {
  json m = json::parse(read_file(dir / "metrics.json"));
  m.erase("seconds");
  if (m["field"].is_object()) m["field"].erase("solve_seconds");
  m.erase("contender");
  return m;
}

class ContendersCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = polywall::testing::fresh_test_dir("polywall-contenders"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

const std::pair<const char*, const char*> kContenders[] = {{"polygon_wall", "polygon_wall"},
                                                           {"pw-safe", "polygon_wall"},
                                                           {"pw-guided", "polygon_wall"},
                                                           {"potential-mps", "potential"}};

TEST_F(ContendersCommand, EachRunIsTheScenarioItAmountsToRunAlone) {
  const fs::path all = dir_ / "all";
  auto r = polywall(fmt::format("run {} --out {} --threads 2 --quiet", kFile, all.string()));
  ASSERT_EQ(r.code, 0) << r.output();
  const json summary = json::parse(read_file(all / "summary.json"));
  EXPECT_EQ(summary["methods"].size(), 4u);
  for (const auto& [name, method] : kContenders) {
    SCOPED_TRACE(name);
    fs::create_directories(dir_);
    const fs::path file = dir_ / fmt::format("{}.json", name), out = dir_ / name;
    std::ofstream(file) << alone(name).dump(2);
    auto one = polywall(
        fmt::format("run {} --method {} --out {} --threads 1 --quiet", file.string(), method, out.string()));
    ASSERT_EQ(one.code, 0) << one.output();
    const fs::path mine = all / name, theirs = out / method;
    for (const char* f : {"trajectory.npy", "tracked.csv", "series.csv", "pressure.npy", "correction.npy"}) {
      EXPECT_EQ(fs::exists(mine / f), fs::exists(theirs / f)) << f;
      if (fs::exists(theirs / f)) EXPECT_TRUE(read_file(mine / f) == read_file(theirs / f)) << f;
    }
    EXPECT_EQ(metrics_of(mine), metrics_of(theirs));
    const json m = json::parse(read_file(mine / "metrics.json"));
    EXPECT_EQ(m["method"], method);
    if (std::string(name) != method) EXPECT_EQ(m["contender"], name);
    EXPECT_EQ(summary["methods"][name]["scenario_hash"], m["scenario_hash"]);
  }
  // The guided contender keeps its field in its own folder.
  EXPECT_TRUE(fs::exists(all / "pw-guided" / "field.json"));
  EXPECT_FALSE(fs::exists(all / "field.json"));
}

TEST_F(ContendersCommand, ContendersAndMethodPickThem) {
  const fs::path out = dir_ / "some";
  auto r = polywall(
      fmt::format("run {} --out {} --contenders potential-mps,pw-safe --steps 10", kFile, out.string()));
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_TRUE(fs::exists(out / "potential-mps" / "metrics.json"));
  EXPECT_TRUE(fs::exists(out / "pw-safe" / "metrics.json"));
  EXPECT_FALSE(fs::exists(out / "polygon_wall"));
  // The table's columns in the order asked for.
  EXPECT_LT(r.output().find("potential-mps"), r.output().find("pw-safe")) << r.output();
  const fs::path pot = dir_ / "potential";
  r = polywall(fmt::format("run {} --out {} --method potential --steps 10 --quiet", kFile, pot.string()));
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_TRUE(fs::exists(pot / "potential-mps" / "metrics.json"));
  EXPECT_FALSE(fs::exists(pot / "pw-safe"));
  r = polywall(fmt::format("run {} --out {} --contenders pw-fast --steps 10", kFile, (dir_ / "x").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("no contender \"pw-fast\""), std::string::npos) << r.output();
}

TEST_F(ContendersCommand, ValidateNamesThemAndTheirErrors) {
  auto r = polywall("validate " + kFile);
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(r.output().find("contenders polygon_wall, pw-safe (polygon_wall), pw-guided (polygon_wall), "
                            "potential-mps (potential)"),
            std::string::npos)
      << r.output();
  json bad = json::parse(read_file(kFile));
  bad["contenders"][2]["control"]["safety"]["gamma"] = 0;
  fs::create_directories(dir_);
  const fs::path file = dir_ / "bad.json";
  std::ofstream(file) << bad.dump(2);
  r = polywall("validate " + file.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("contenders[2].control.safety.gamma"), std::string::npos) << r.output();
  // --print writes them back as a file that validates to the same contenders.
  r = polywall("validate --print " + kFile);
  ASSERT_EQ(r.code, 0) << r.output();
  const fs::path printed = dir_ / "printed.json";
  std::ofstream(printed) << r.out;
  auto again = polywall("validate " + printed.string());
  EXPECT_EQ(again.code, 0) << again.output();
  EXPECT_NE(again.output().find("pw-guided (polygon_wall)"), std::string::npos) << again.output();
}

}  // namespace
