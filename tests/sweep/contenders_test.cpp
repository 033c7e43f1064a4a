// A sweep's studies of contenders (docs/sweeps.md, "Contenders"): a study naming one contender of its
// base, an axis `contender`, the errors of each with their JSON paths, and the runs they plan.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scenario/scenario.h"
#include "sweep/plan.h"
#include "sweep/results.h"
#include "sweep/sweep_file.h"
#include "tests/sweep/sweep_test_files.h"

namespace polywall::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using polywall::testing::read_file;
using polywall::testing::write_text;

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

// tiny.json with four contenders: polygon_wall as it is, polygon_wall over the MPS law, the potential, and
// polygon_wall again under another name.
std::string with_contenders(const std::string& tiny) {
  json j = json::parse(tiny);
  j["contenders"] = json::parse(R"([
    {"name": "polygon_wall"},
    {"name": "pw-mps", "method": "polygon_wall", "control": {"collision": {"law": "mps"}}},
    {"name": "pot", "method": "potential"},
    {"name": "pw-plain", "method": "polygon_wall"}])");
  return j.dump(2);
}

class SweepContenders : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-sweep-contenders");
    polywall::testing::copy_tiny(dir_);
    write_text(dir_, "three.json", with_contenders(read_file(dir_ / "tiny.json")));
  }
  void TearDown() override { fs::remove_all(dir_); }

  SweepDef load(const std::string& studies, const std::string& base = "three.json") {
    return load_sweep(write_text(
        dir_, "s.json", fmt::format(R"({{"name": "t", "base": "{}", "studies": [{}]}})", base, studies)));
  }
  std::string error_of(const std::string& studies, const std::string& base = "three.json") {
    try {
      make_plan(load(studies, base));
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(SweepContenders, BadContendersAreNamedWithTheirJsonPath) {
  EXPECT_HAS(error_of(R"({"name": "a", "contender": "pw-msp", "axes": {"steps": [5]}})"),
             "s.json: studies[0].contender: \"pw-msp\" is not a contender of ");
  EXPECT_HAS(
      error_of(R"({"name": "a", "contender": "pw-msp", "axes": {"steps": [5]}})"),
      "(did you mean \"pw-mps\"?); its contenders are \"polygon_wall\", \"pw-mps\", \"pot\", \"pw-plain\"");
  EXPECT_HAS(error_of(R"({"name": "a", "axes": {"contender": ["pot", "nope"]}})"),
             "studies[0].axes[\"contender\"][1]: \"nope\" is not a contender of ");
  EXPECT_HAS(error_of(R"({"name": "a", "method": "potential", "contender": "pot", "axes": {"steps": [5]}})"),
             "studies[0].contender: give \"method\" or \"contender\", not both");
  EXPECT_HAS(error_of(R"({"name": "a", "method": "potential", "axes": {"contender": ["pot"]}})"),
             "studies[0].axes[\"contender\"]: a study with a contender axis gives no \"method\"");
  EXPECT_HAS(error_of(R"({"name": "a", "contender": "pot", "axes": {"contender": ["pot"]}})"),
             "studies[0].axes[\"contender\"]: a study with a contender axis gives no \"contender\"");
  EXPECT_HAS(error_of(R"({"name": "a", "axes": {"contender": []}})"),
             "studies[0].axes[\"contender\"]: expected at least one contender name");
  EXPECT_HAS(error_of(R"({"name": "a", "axes": {"contender": {"from": 1, "to": 2, "num": 2}}})"),
             "studies[0].axes[\"contender\"]: expected a list of the base scenario's contender names");
  EXPECT_HAS(error_of(R"({"name": "a", "axes": {"contender": ["pot", "pot"]}})"),
             "studies[0].axes[\"contender\"][1]: \"pot\" is already [0]");
  EXPECT_HAS(error_of(R"({"name": "a", "axes": {"steps": [5]}})"), "studies[0].method: missing required key");
  // A contender's axis on a method it does not run would change nothing.
  EXPECT_HAS(error_of(R"({"name": "a", "contender": "pw-mps", "axes": {"methods.potential.k_o": [1]}})"),
             "the study runs polygon_wall only");
}

TEST_F(SweepContenders, ABaseWithoutContendersHasItsMethods) {
  EXPECT_HAS(error_of(R"({"name": "a", "contender": "pw-mps", "axes": {"steps": [5]}})", "tiny.json"),
             "its contenders are \"potential\", \"polygon_wall\"");
  // The default contender of a method is the study of that method: the same run, the same id.
  const Plan by_name =
      make_plan(load(R"({"name": "a", "contender": "potential", "axes": {"steps": [5, 6]}})", "tiny.json"));
  const Plan by_method =
      make_plan(load(R"({"name": "a", "method": "potential", "axes": {"steps": [5, 6]}})", "tiny.json"));
  EXPECT_EQ(by_name.ids, by_method.ids);
}

// A study of a method runs the base's own control: contenders that name the method it drops do not stop it.
TEST_F(SweepContenders, AStudyOfAMethodLeavesTheBasesContendersOut) {
  const SweepDef def = load(R"({"name": "a", "method": "potential", "axes": {"steps": [5]}})");
  const PlannedRun r = planned_run(def, make_plan(def), 0);
  EXPECT_FALSE(r.resolved.contains("contenders"));
  EXPECT_EQ(r.contender, "");
  EXPECT_EQ(r.scenario.contenders.size(), 1u);
}

TEST_F(SweepContenders, ARunIsTheContenderAlone) {
  const SweepDef def = load(R"({"name": "a", "axes": {"contender": ["pw-mps", "pot"], "steps": [5, 6]}})");
  const Plan plan = make_plan(def);
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_EQ(plan.axis_columns, (std::vector<std::string>{"contender", "steps"}));
  const PlannedRun mps = planned_run(def, plan, 1);
  EXPECT_EQ(mps.contender, "pw-mps");
  EXPECT_EQ(mps.method, Method::polygon_wall);
  EXPECT_EQ(mps.resolved["steps"], 6);
  EXPECT_FALSE(mps.resolved.contains("contenders"));
  EXPECT_EQ(mps.resolved["control"]["collision"]["law"], "mps");
  EXPECT_EQ(mps.resolved["methods"].size(), 1u);
  EXPECT_EQ(mps.scenario.control.collision.law, CollisionLaw::mps);
  const PlannedRun pot = planned_run(def, plan, 2);
  EXPECT_EQ(pot.contender, "pot");
  EXPECT_EQ(pot.method, Method::potential);
  EXPECT_FALSE(pot.resolved["control"].contains("collision"));
  EXPECT_TRUE(pot.resolved["methods"].contains("potential"));
  // The scenario the contender amounts to, as `polywall run` hashes it, with the run's steps.
  const Scenario base = load_scenario((dir_ / "three.json").string());
  EXPECT_EQ(pot.scenario.control.k_c, find_contender(base, "pot")->control.k_c);
}

TEST_F(SweepContenders, AnAxisOnTheContendersScenarioAppliesAfterItsPatch) {
  const SweepDef def =
      load(R"({"name": "a", "contender": "pw-mps", "axes": {"control.collision.rounds": [2, 3]}})");
  const Plan plan = make_plan(def);
  const PlannedRun r = planned_run(def, plan, 1);
  EXPECT_EQ(r.resolved["control"]["collision"]["law"], "mps");
  EXPECT_EQ(r.resolved["control"]["collision"]["rounds"], 3);
  EXPECT_EQ(plan.axis_columns, (std::vector<std::string>{"contender", "control.collision.rounds"}));
}

TEST_F(SweepContenders, TablesAndThePlanLabelEachRunByItsContender) {
  const SweepDef def = load(R"({"name": "a", "axes": {"contender": ["pw-mps", "pot"]}},
    {"name": "b", "contender": "pw-mps", "axes": {"steps": [5]}},
    {"name": "c", "method": "potential", "axes": {"steps": [5]}})");
  const Plan plan = make_plan(def);
  const std::string header = results_header(plan, {});
  EXPECT_EQ(header, "index,study,method,run_id,status,contender,steps\n");
  const json rec = {{"status", "ok"}};
  std::string rows;
  for (size_t i = 0; i < plan.size(); ++i) {
    const Study& st = def.studies[study_of(plan, i)];
    append_results_row(rows, def, plan, i, axis_values(st, i - plan.study_begin[study_of(plan, i)]), rec, {});
  }
  const auto id = [&](size_t i) { return run_id_text(plan.ids[i]); };
  EXPECT_EQ(rows, fmt::format("0,a,polygon_wall,{},ok,pw-mps,\n1,a,potential,{},ok,pot,\n"
                              "2,b,polygon_wall,{},ok,pw-mps,5\n3,c,potential,{},ok,,5\n",
                              id(0), id(1), id(2), id(3)));
  // A contender named otherwise than its method has a run folder of its own (its record names it):
  // pw-plain is polygon_wall's run under another name.
  const SweepDef same = load(R"({"name": "d", "axes": {"contender": ["polygon_wall", "pw-plain"]}})");
  const Plan twins = make_plan(same);
  EXPECT_EQ(planned_run(same, twins, 0).resolved, planned_run(same, twins, 1).resolved);
  EXPECT_NE(twins.ids[0], twins.ids[1]);
  write_plan_json((dir_ / "plan.json").string(), def, plan);
  const json p = json::parse(read_file(dir_ / "plan.json"));
  EXPECT_FALSE(p["studies"][0].contains("method"));
  EXPECT_EQ(p["studies"][0]["contenders"][1], json({{"name", "pot"}, {"method", "potential"}}));
  EXPECT_EQ(p["studies"][1]["contender"], "pw-mps");
  EXPECT_EQ(p["studies"][1]["method"], "polygon_wall");
  EXPECT_FALSE(p["studies"][2].contains("contender"));
  EXPECT_EQ(p["runs"][1]["method"], "potential");
  EXPECT_EQ(p["runs"][1]["values"]["contender"], "pot");
}

}  // namespace
}  // namespace polywall::sweep
