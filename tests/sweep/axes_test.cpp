// Axis expansion: lists, linear and log ranges, num = 2; and the product order of a study's runs.
#include "sweep/axes.h"

#include <gtest/gtest.h>

#include "sweep/plan.h"
#include "sweep/sweep_file.h"
#include "tests/sweep/sweep_test_files.h"

namespace polywall::sweep {
namespace {

using nlohmann::json;

TEST(Axes, LinearRangeIncludesBothEnds) {
  // 0, 0.25, 0.5, 0.75, 1: quarters are exact in binary, so the formula gives them exactly.
  EXPECT_EQ(expand_range(0, 1, 5, AxisScale::linear), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(expand_range(3, -1, 3, AxisScale::linear), (std::vector<double>{3, 1, -1}));
}

TEST(Axes, LogRangeIsFromTimesRatioToTheFraction) {
  // 1 * 100^(i/2): 1, 10, 100; 0.05 * 32^(i/5) doubles each step: 0.05, 0.1, 0.2, 0.4, 0.8, 1.6.
  EXPECT_EQ(expand_range(1, 100, 3, AxisScale::log), (std::vector<double>{1, 10, 100}));
  const std::vector<double> v = expand_range(0.05, 1.6, 6, AxisScale::log);
  ASSERT_EQ(v.size(), 6u);
  const double kUlps = 4e-16;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(v[i], 0.05 * (1 << i), kUlps * (1 << i)) << i;
  EXPECT_EQ(v.front(), 0.05);
  EXPECT_EQ(v.back(), 1.6) << "the end reads back as written";
}

TEST(Axes, NumTwoIsJustTheEnds) {
  EXPECT_EQ(expand_range(0.3, 0.7, 2, AxisScale::linear), (std::vector<double>{0.3, 0.7}));
  EXPECT_EQ(expand_range(100, 3200, 2, AxisScale::log), (std::vector<double>{100, 3200}));
}

class SweepFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-sweep-axes");
    polywall::testing::copy_tiny(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& text) { return polywall::testing::write_text(dir_, "s.json", text); }
  std::filesystem::path dir_;
};

TEST_F(SweepFile, ListAxesKeepTheirValuesAndAnyJson) {
  const SweepDef def = load_sweep(write(R"({"name": "t", "base": "tiny.json", "studies": [
    {"name": "a", "method": "polygon_wall", "axes": {"methods.polygon_wall.H": [0.5, 2, 1.0],
                                                      "tracked": [[1], [2, 3]]}}]})"));
  ASSERT_EQ(def.studies[0].axes.size(), 2u);
  const Axis& h = def.studies[0].axes[0];
  EXPECT_EQ(h.path, "methods.polygon_wall.H") << "axes keep the file's order";
  EXPECT_EQ(h.scale, AxisScale::list);
  EXPECT_EQ(json(h.values), json::parse("[0.5, 2, 1.0]"));
  EXPECT_EQ(h.base_value, 1.0);
  EXPECT_EQ(json(def.studies[0].axes[1].values), json::parse("[[1], [2, 3]]"));
}

TEST_F(SweepFile, TheFirstAxisVariesSlowest) {
  const SweepDef def = load_sweep(write(R"({"name": "t", "base": "tiny.json", "studies": [
    {"name": "a", "method": "polygon_wall",
     "axes": {"methods.polygon_wall.k_w": [0.1, 0.2], "methods.polygon_wall.H": {"from": 1, "to": 3, "num": 3}}},
    {"name": "b", "method": "potential", "axes": {"methods.potential.k_o": [100]}}]})"));
  const Plan plan = make_plan(def);
  ASSERT_EQ(plan.size(), 7u);
  std::vector<PlannedRun> runs;
  for (size_t i = 0; i < plan.size(); ++i) runs.push_back(planned_run(def, plan, i));
  const std::vector<std::pair<double, double>> expected = {{0.1, 1}, {0.1, 2}, {0.1, 3},
                                                           {0.2, 1}, {0.2, 2}, {0.2, 3}};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(runs[i].index, static_cast<int>(i));
    EXPECT_EQ(runs[i].values[0], expected[i].first) << i;
    EXPECT_EQ(runs[i].values[1], expected[i].second) << i;
    EXPECT_EQ(runs[i].scenario.polygon_wall->k_w, expected[i].first) << "the value reached the scenario";
    EXPECT_EQ(runs[i].scenario.polygon_wall->H, expected[i].second);
    EXPECT_FALSE(runs[i].scenario.potential) << "only the study's method runs";
    EXPECT_EQ(run_id_text(plan.ids[i]), runs[i].run_id) << "resolved again, the run is the one planned";
  }
  EXPECT_EQ(runs[6].study, 1);
  EXPECT_EQ(runs[6].scenario.potential->k_o, 100);
  EXPECT_EQ(plan.axis_columns, (std::vector<std::string>{"methods.polygon_wall.k_w", "methods.polygon_wall.H",
                                                         "methods.potential.k_o"}));
}

}  // namespace
}  // namespace polywall::sweep
