// The robustness section's numbers and words, against the hand-counted grid of sweep_fixture.h.
#include "report/sweep_summary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "report/axis_names.h"
#include "report/html_assets.h"
#include "report/sweep_figures.h"
#include "report/sweep_section.h"
#include "tests/common/files.h"
#include "tests/report/sweep_fixture.h"

namespace polywall::report {
namespace {

using ::testing::HasSubstr;

const SweepData& tiny() {
  static const SweepData d = parse_sweep(fixture::plan(), fixture::results(), "/sweeps/tiny");
  return d;
}

TEST(SweepSummary, CountsTheGridByHand) {
  // wall: runs 0 and 2 are collision-free, 1 hits a wall, 3 diverged.
  const StudySummary w = summarise(tiny(), tiny().studies[0]);
  EXPECT_EQ(w.rows.size(), 4u);
  EXPECT_EQ(w.diverged, 1u);
  EXPECT_EQ(w.collision_free, 2u);
  EXPECT_DOUBLE_EQ(w.free_fraction(), 0.5);
  // The best collision-free detour is run 2's 1.005; run 0's 1.01 is within 1% of it (1.01505), and run 1's
  // lower 1.003 does not count: it collided.
  ASSERT_NE(w.best, nullptr);
  EXPECT_EQ(w.best->index, 2);
  EXPECT_EQ(w.near_best, 2u);
  // pot: a robot-robot collision (4), two wall collisions (5, 6), one collision-free run (7).
  const StudySummary p = summarise(tiny(), tiny().studies[1]);
  EXPECT_EQ(p.collision_free, 1u);
  EXPECT_DOUBLE_EQ(p.free_fraction(), 0.25);
  ASSERT_NE(p.best, nullptr);
  EXPECT_EQ(p.best->index, 7);
  EXPECT_EQ(p.near_best, 1u);
  EXPECT_EQ(cell_text(tiny().studies[1], *p.best), "k_o = 800, sigma_o = 2");
}

TEST(SweepSummary, NearBestIsWithinOnePercent) {
  // 1.01 is 0.4975% above 1.005; a run 1.5% above the best would not count.
  std::string csv = fixture::results();
  csv.replace(csv.find(",1.01,"), 6, ",1.02,");
  const SweepData d = parse_sweep(fixture::plan(), csv, "/s");
  EXPECT_EQ(summarise(d, d.studies[0]).near_best, 1u);
}

TEST(SweepSummary, NoCollisionFreeRunHasNoBest) {
  std::string csv = fixture::results();
  csv.replace(csv.find("0.23,0,0.14,0,"), 14, "0.23,0,0.14,2,");
  const SweepData d = parse_sweep(fixture::plan(), csv, "/s");
  const StudySummary p = summarise(d, d.studies[1]);
  EXPECT_EQ(p.collision_free, 0u);
  EXPECT_EQ(p.best, nullptr);
  EXPECT_EQ(p.near_best, 0u);
}

TEST(SweepSummary, PairsOneStudyOfEachMethodPerScenario) {
  std::vector<SweepStudy> s(5);
  const char* scen[] = {"a", "a", "b", "a", "b"};
  const Method m[] = {Method::polygon_wall, Method::polygon_wall, Method::potential, Method::potential,
                      Method::potential};
  for (size_t i = 0; i < s.size(); ++i) s[i].scenario = scen[i], s[i].method = m[i];
  const auto pairs = pair_studies(s);
  ASSERT_EQ(pairs.size(), 4u);
  EXPECT_EQ(pairs[0], (std::pair<size_t, size_t>{0, 3}));
  EXPECT_EQ(pairs[1], (std::pair<size_t, size_t>{1, kNoStudy}));
  EXPECT_EQ(pairs[2], (std::pair<size_t, size_t>{2, kNoStudy}));  // same method as 4: not compared
  EXPECT_EQ(pairs[3], (std::pair<size_t, size_t>{4, kNoStudy}));
}

TEST(SweepSummary, SentencePutsTheFractionsSideBySide) {
  const StudySummary w = summarise(tiny(), tiny().studies[0]), p = summarise(tiny(), tiny().studies[1]);
  const std::string s = comparison_sentence(p, w);  // either order
  EXPECT_THAT(s, HasSubstr("polygon_wall is collision-free in 2 of 4 runs (50%)"));
  EXPECT_THAT(s, HasSubstr("the potential method in 1 of 4 runs (25%)"));
  EXPECT_THAT(s, HasSubstr("2 tunable parameters to the potential's 10"));
  EXPECT_THAT(s, HasSubstr("polygon_wall is the easier method to design here, as the paper claims"));
  // The other way round, the sentence says so.
  std::string csv = fixture::results();
  for (const char* run : {"4,\"pot\",potential,id0004,ok,,,400,1,0.15,5,",
                          "5,pot,potential,id0005,ok,,,400,2,0.21,0,-0.1,10,"}) {
    const std::string from(run);
    std::string to = from;
    to.replace(to.rfind(',', to.size() - 2) + 1, std::string::npos, "0,");
    csv.replace(csv.find(from), from.size(), to);
  }
  const SweepData d = parse_sweep(fixture::plan(), csv, "/s");
  const std::string flipped = comparison_sentence(summarise(d, d.studies[0]), summarise(d, d.studies[1]));
  EXPECT_THAT(flipped, HasSubstr("the potential method in 3 of 4 runs (75%)"));
  EXPECT_THAT(flipped, HasSubstr("contrary to the paper's claim"));
}

TEST(SweepFigures, HeatmapCellsMarksAndBase) {
  const StudySummary w = summarise(tiny(), tiny().studies[0]);
  const HeatmapSpec h = study_heatmap(w, kSweepMetrics[0], -0.1, 0.2);
  EXPECT_EQ(h.x.title, "k_w (1/step), log scale");
  EXPECT_EQ(h.y.title, "H (length units)");
  EXPECT_EQ(h.x.labels, (std::vector<std::string>{"0.4", "0.8"}));
  ASSERT_EQ(h.values.size(), 4u);
  // Row-major from the bottom row (H = 0.5): k_w 0.4 then 0.8.
  EXPECT_EQ(h.values[0], 0.15);
  EXPECT_EQ(h.values[1], 0.2);
  EXPECT_EQ(h.values[2], 0.09);
  EXPECT_EQ(h.marks[2], CellMark::collision);
  EXPECT_EQ(h.marks[3], CellMark::diverged);
  EXPECT_EQ(h.marks[0], CellMark::none);
  // The base k_w = 0.4 is the first column; H = 1 lies between 0.5 and 2 of a list axis, linearly a third
  // of the way.
  ASSERT_TRUE(h.x.base && h.y.base);
  EXPECT_DOUBLE_EQ(*h.x.base, 0);
  EXPECT_DOUBLE_EQ(*h.y.base, 1.0 / 3.0);
  EXPECT_EQ(h.base_label, "base scenario (k_w = 0.4, H = 1)");
  EXPECT_EQ(h.lo, -0.1);
  EXPECT_EQ(h.hi, 0.2);
}

TEST(SweepFigures, AxesNameTheParameterAndItsUnit) {
  // Units from docs/model.md's step p[k+1] = p[k] + u in length units: eq. 26's k_w (H - s) and eq. 25's
  // alpha V 2 (x - p_ox) / a^2 are lengths a step, so k_w is 1/step and k_o length² a step; H and sigma_o
  // are lengths.
  EXPECT_EQ(axis_label("methods.polygon_wall.k_w"), "k_w (1/step)");
  EXPECT_EQ(axis_label("methods.polygon_wall.H"), "H (length units)");
  EXPECT_EQ(axis_label("methods.potential.k_o"), "k_o (length units²/step)");
  EXPECT_EQ(axis_label("methods.potential.sigma_o"), "sigma_o (length units)");
  // sigma = (k_sigma R / r) delta widens sigma_o, a length, per radian of delta.
  EXPECT_EQ(axis_label("methods.potential.k_sigma"), "k_sigma (length units/rad)");
  // A path that is no method parameter is shown as it is: no symbol to give it.
  EXPECT_EQ(axis_label("obstacles[0].transform.rotate_deg"), "obstacles[0].transform.rotate_deg");
}

TEST(SweepFigures, DetourMapsColourTheExcessOnALogScale) {
  const StudySummary w = summarise(tiny(), tiny().studies[0]), p = summarise(tiny(), tiny().studies[1]);
  const SweepMetric& detour = kSweepMetrics[3];
  ASSERT_STREQ(detour.column, kColDetourMean);
  const auto [lo, hi] = metric_range({&w, &p}, detour);  // 1.001 (pot) .. 1.01 (wall)
  const HeatmapSpec h = study_heatmap(w, detour, lo, hi);
  EXPECT_TRUE(h.log);
  EXPECT_NEAR(h.lo, 0.001, 1e-12);
  EXPECT_NEAR(h.hi, 0.01, 1e-12);
  EXPECT_NEAR(h.values[0], 0.01, 1e-12);  // run 0's detour 1.01
  EXPECT_THAT(h.colour_title, HasSubstr("log scale"));
}

TEST(SweepFigures, BaseOnALogAxisIsPlacedInLogSpace) {
  // 0.4 * sqrt(2) is halfway between 0.4 and 0.8 in log space.
  std::string plan = fixture::plan();
  plan.replace(plan.find("\"base_value\": 0.4"), 17, "\"base_value\": 0.565685424949238");
  const SweepData d = parse_sweep(plan, fixture::results(), "/s");
  const HeatmapSpec h = study_heatmap(summarise(d, d.studies[0]), kSweepMetrics[0], 0, 1);
  ASSERT_TRUE(h.x.base);
  EXPECT_NEAR(*h.x.base, 0.5, 1e-12);
  // pot's sigma_o has no base value: no ring, and no legend entry for it.
  const HeatmapSpec p = study_heatmap(summarise(d, d.studies[1]), kSweepMetrics[0], 0, 1);
  EXPECT_FALSE(p.y.base);
  EXPECT_EQ(p.base_label, "");
}

TEST(SweepFigures, SharedRangeCoversBothStudies) {
  const StudySummary w = summarise(tiny(), tiny().studies[0]), p = summarise(tiny(), tiny().studies[1]);
  const auto [lo, hi] = metric_range({&w, &p}, kSweepMetrics[0]);  // min wall distance
  EXPECT_EQ(lo, -0.1);
  EXPECT_EQ(hi, 0.2);
}

TEST(SweepSection, EscapesTextFromTheFiles) {
  const auto dir = polywall::testing::fresh_test_dir("polywall-sweep-section-test");
  AssetStore store(dir.string(), false);
  PhaseTimes t;
  const RawSection s = sweep_section(tiny(), store, "sweep-1", t);
  EXPECT_EQ(s.title, "Robustness: tiny");
  EXPECT_THAT(s.html, HasSubstr("two studies &lt;b&gt;"));
  EXPECT_EQ(s.html.find("<b>"), std::string::npos);
  EXPECT_THAT(s.html, HasSubstr("assets/tiny-wall-heatmap-min_wall.png"));
  EXPECT_THAT(s.html, HasSubstr("assets/tiny-pot-heatmap-detour_mean.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "assets" / "tiny-wall-heatmap-wall_collision_steps.svg"));
  // Headline: 50% and 25% collision-free, and the best cells.
  EXPECT_THAT(s.html, HasSubstr("50% (2)"));
  EXPECT_THAT(s.html, HasSubstr("25% (1)"));
  EXPECT_THAT(s.html, HasSubstr("k_w = 0.8, H = 0.5; mean detour 1.005"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace polywall::report
