// The sweep file's boundary: every error names the file, the JSON path and what was expected; scenario
// errors of a resolved run name the study, the axis and the value. And run-id stability.
#include "sweep/sweep_file.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scenario/scenario.h"
#include "sweep/plan.h"
#include "tests/sweep/sweep_test_files.h"

namespace polywall::sweep {
namespace {

namespace fs = std::filesystem;
using polywall::testing::read_file;
using polywall::testing::write_text;

class SweepErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-sweep-file");
    polywall::testing::copy_tiny(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The message planning `text` fails with, or "" when it plans.
  std::string error_of(const std::string& text) {
    try {
      make_plan(load_sweep(write_text(dir_, "s.json", text)));
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }
  // A sweep of one polygon_wall study with these axes.
  std::string study(const std::string& axes, const std::string& extra = "") {
    return fmt::format(R"({{"name": "t", "base": "tiny.json"{}, "studies": [
      {{"name": "wall", "method": "polygon_wall", "axes": {}}}]}})",
                       extra, axes);
  }
  fs::path dir_;
};

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST_F(SweepErrors, UnknownKeysSuggestTheNearest) {
  const std::string top = error_of(R"({"name": "t", "base": "tiny.json", "studys": []})");
  EXPECT_HAS(top, "s.json: studys: unknown key; did you mean \"studies\"?");
  const std::string in_study =
      error_of(R"({"base": "tiny.json", "studies": [{"name": "a", "method": "potential",
    "axis": {}}]})");
  EXPECT_HAS(in_study, "studies[0].axis: unknown key; did you mean \"axes\"?");
  const std::string in_range = error_of(study(R"({"swarm.rows": {"from": 1, "to": 4, "nun": 2}})"));
  EXPECT_HAS(in_range, "studies[0].axes[\"swarm.rows\"].nun: unknown key; did you mean \"num\"?");
}

TEST_F(SweepErrors, BadValuesSayWhatWasExpected) {
  EXPECT_HAS(error_of(study(R"({"swarm.rows": {"from": 1, "to": 4, "num": 1}})")),
             "studies[0].axes[\"swarm.rows\"].num: expected an integer from 2");
  EXPECT_HAS(
      error_of(study(R"({"methods.polygon_wall.k_w": {"from": 0, "to": 1, "num": 3, "scale": "log"}})")),
      "a log axis needs from > 0 and to > 0");
  EXPECT_HAS(error_of(study(R"({"swarm.rows": {"from": 1, "to": 4, "num": 2, "scale": "cubic"}})")),
             "expected \"linear\" or \"log\", got \"cubic\"");
  EXPECT_HAS(error_of(study(R"({"swarm.rows": []})")), "expected at least one value");
  EXPECT_HAS(error_of(R"({"base": "tiny.json", "studies": [{"name": "a", "method": "wall", "axes": {}}]})"),
             "studies[0].method: expected \"potential\", \"polygon_wall\" or \"orca\", got \"wall\"");
  EXPECT_HAS(error_of(R"({"base": "nowhere.json", "studies": [{"name": "a", "method": "potential",
    "axes": {"steps": [1]}}]})"),
             "nowhere.json: cannot open the scenario file");
  EXPECT_HAS(error_of(R"({"name": "a b", "base": "tiny.json", "studies": []})"),
             "s.json: name: a space (character 2) is not allowed");
  EXPECT_HAS(error_of("{\"name\": \"t\",\n \"studies\": [}"), "s.json:2:14: invalid JSON");
}

TEST_F(SweepErrors, AnAxisPathThatLeadsNowhereIsNamed) {
  EXPECT_HAS(error_of(study(R"({"obstacles[3].vertices[0][1]": [1.0]})")),
             "axis obstacles[3].vertices[0][1]: in ");
  EXPECT_HAS(error_of(study(R"({"obstacles[3].vertices[0][1]": [1.0]})")),
             "index 3 is out of range: obstacles has 1 element");
  EXPECT_HAS(
      error_of(study(R"({"obstacles[0].vertices[0][1]": [1.0]})", R"(, "overrides": {"swarn.rows": 2})")),
      "overrides[\"swarn.rows\"]: in ");
}

TEST_F(SweepErrors, AResolvedScenarioThatFailsNamesStudyAxisAndValue) {
  const std::string msg =
      error_of(study(R"({"methods.polygon_wall.k_w": [0.4], "methods.polygon_wall.H": [1, -2]})"));
  EXPECT_HAS(msg, "s.json: study \"wall\", axis methods.polygon_wall.H = -2: ");
  EXPECT_HAS(msg, "methods.polygon_wall.H: expected a positive number, got -2");
  const std::string typo = error_of(study(R"({"methods.polygon_wall.kw": [0.4]})"));
  EXPECT_HAS(typo, "did you mean \"k_w\"?");
  EXPECT_HAS(error_of(study(R"({"methods.potential.k_o": [1]})")), "the study runs polygon_wall only");
}

TEST_F(SweepErrors, AStudyMayNameItsOwnBase) {
  fs::create_directories(dir_ / "other");
  write_text(dir_ / "other", "b.json", read_file(dir_ / "tiny.json"));
  const SweepDef def =
      load_sweep(write_text(dir_, "s.json", R"({"name": "t", "base": "tiny.json", "studies": [
    {"name": "a", "method": "potential", "axes": {"steps": [5]}},
    {"name": "b", "method": "potential", "base": "other/b.json", "axes": {"steps": [5]}}]})"));
  EXPECT_EQ(def.studies[0].base_file, fs::weakly_canonical(dir_ / "tiny.json").string());
  EXPECT_EQ(def.studies[1].base_file, fs::weakly_canonical(dir_ / "other" / "b.json").string());
  EXPECT_EQ(def.studies[1].scenario, "tiny-diamond");
}

// Runs are checked on several threads in chunks of 2048, but the error is the first in plan order: k_w
// turns negative at run 2500 (1 - 2 i / 4999 < 0), in the second chunk, whichever thread fails first.
TEST_F(SweepErrors, OfSeveralBadRunsTheFirstInPlanOrderIsNamed) {
  const std::string text = R"({"name": "t", "base": "tiny.json", "studies": [{"name": "g", "method":
    "polygon_wall", "axes": {"methods.polygon_wall.k_w": {"from": 1, "to": -1, "num": 5000}}}]})";
  const std::string first = fmt::format("axis methods.polygon_wall.k_w = {}:", 1.0 - 2.0 * (2500.0 / 4999));
  for (int threads : {1, 2, 3}) {
    try {
      make_plan(load_sweep(write_text(dir_, "s.json", text)), threads);
      ADD_FAILURE() << "planned with negative gains";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(first), std::string::npos) << threads << ": " << e.what();
    }
  }
}

// Run ids: the same resolved scenario from files with another key order and spacing gives the same id,
// and a changed value another.
TEST_F(SweepErrors, RunIdsDependOnTheScenarioNotOnItsSpelling) {
  const std::string sweep = R"({"name": "t", "base": "BASE", "studies": [
    {"name": "a", "method": "polygon_wall", "axes": {"methods.polygon_wall.k_w": [0.2, 0.3]}}]})";
  auto ids_with_base = [&](const std::string& base_text) {
    write_text(dir_, "base.json", base_text);
    std::string text = sweep;
    text.replace(text.find("BASE"), 4, "base.json");
    const Plan plan = make_plan(load_sweep(write_text(dir_, "s.json", text)));
    return std::vector<std::string>{run_id_text(plan.ids[0]), run_id_text(plan.ids[1])};
  };
  const std::string original = read_file(dir_ / "tiny.json");
  // The same scenario, keys in reverse order at every level, and no whitespace.
  std::function<nlohmann::ordered_json(const nlohmann::ordered_json&)> reverse =
      [&](const nlohmann::ordered_json& j) {
        if (!j.is_object()) return j;
        nlohmann::ordered_json out = nlohmann::ordered_json::object();
        std::vector<std::string> keys;
        for (const auto& [k, _] : j.items()) keys.push_back(k);
        for (auto k = keys.rbegin(); k != keys.rend(); ++k) out[*k] = reverse(j[*k]);
        return out;
      };
  const std::string respelled = reverse(nlohmann::ordered_json::parse(original)).dump();
  ASSERT_NE(respelled.substr(0, 20), original.substr(0, 20));
  const auto a = ids_with_base(original), b = ids_with_base(respelled);
  EXPECT_EQ(a, b);
  EXPECT_NE(a[0], a[1]) << "another k_w, another id";
  std::string changed = original;
  changed.replace(changed.find("\"k_g\": 0.01"), 11, "\"k_g\": 0.02");
  EXPECT_NE(ids_with_base(changed)[0], a[0]) << "a changed base value changes the id";
  EXPECT_EQ(a[0].size(), 16u);
}

TEST(RunId, TheMethodIsPartOfTheId) {
  const nlohmann::json j = nlohmann::json::parse(R"({"steps": 1})");
  EXPECT_NE(run_id(j, Method::potential), run_id(j, Method::polygon_wall));
  EXPECT_EQ(run_id(j, Method::potential),
            run_id(nlohmann::json::parse("{ \"steps\" :1 }"), Method::potential));
}

}  // namespace
}  // namespace polywall::sweep
