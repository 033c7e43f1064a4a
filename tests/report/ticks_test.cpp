// Nice ticks: each expected set below was worked out by hand from the rule in plot_ticks.h
// (step = 1, 2 or 5 x 10^k nearest to range / (target - 1); ticks are the multiples of it enclosing the
// range).
#include <gtest/gtest.h>

#include "report/plot_ticks.h"

namespace polywall::report {
namespace {

constexpr double kTickTol = 1e-12;  // ticks are integer multiples of the step; only rounding may differ

void expect_ticks(const Ticks& t, const std::vector<double>& values, const std::vector<std::string>& labels) {
  ASSERT_EQ(t.values.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(t.values[i], values[i], kTickTol) << "tick " << i;
  EXPECT_EQ(t.labels, labels);
  EXPECT_NEAR(t.lo, values.front(), kTickTol);
  EXPECT_NEAR(t.hi, values.back(), kTickTol);
}

TEST(NiceNumber, RoundsToOneTwoFiveTimesPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_number(0.25, true), 0.2);  // f = 2.5 < 3
  EXPECT_DOUBLE_EQ(nice_number(3.5, true), 5);     // 3 <= f < 7
  EXPECT_DOUBLE_EQ(nice_number(8.3, true), 10);    // f >= 7
  EXPECT_DOUBLE_EQ(nice_number(140, true), 100);   // f = 1.4 < 1.5
  EXPECT_DOUBLE_EQ(nice_number(1.4, false), 2);    // ceiling: smallest nice >= x
  EXPECT_DOUBLE_EQ(nice_number(5, false), 5);
  EXPECT_DOUBLE_EQ(nice_number(5.01, false), 10);
}

TEST(LinearTicks, UnitRange) {
  // 1 / 4 = 0.25 -> step 0.2; 0 and 1 are multiples of it.
  expect_ticks(linear_ticks(0, 1, 5), {0, 0.2, 0.4, 0.6, 0.8, 1.0},
               {"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"});
}

TEST(LinearTicks, Hundred) {
  // 100 / 4 = 25 -> step 20.
  expect_ticks(linear_ticks(0, 100, 5), {0, 20, 40, 60, 80, 100}, {"0", "20", "40", "60", "80", "100"});
}

TEST(LinearTicks, StraddlesZeroAndWidensToWholeSteps) {
  // 15.8 / 4 = 3.95 -> step 5; -3.7 widens down to -5 and 12.1 up to 15.
  expect_ticks(linear_ticks(-3.7, 12.1, 5), {-5, 0, 5, 10, 15}, {"-5", "0", "5", "10", "15"});
}

TEST(LinearTicks, NarrowRangeAwayFromZero) {
  // 0.14 / 4 = 0.035 -> step 0.05; 0.93 -> 0.90, 1.07 -> 1.10; two decimals tell 0.95 from 1.00.
  expect_ticks(linear_ticks(0.93, 1.07, 5), {0.90, 0.95, 1.00, 1.05, 1.10},
               {"0.90", "0.95", "1.00", "1.05", "1.10"});
}

TEST(LinearTicks, ThreeThousandSteps) {
  // 3000 / 6 = 500 -> step 500 (rounding the range first, as Heckbert does, would give 1000).
  expect_ticks(linear_ticks(0, 3000, 7), {0, 500, 1000, 1500, 2000, 2500, 3000},
               {"0", "500", "1000", "1500", "2000", "2500", "3000"});
}

TEST(LinearTicks, FlatSeriesGetsAWindow) {
  // 2 +- 10% = 1.8..2.2; 0.4 / 4 = 0.1 -> step 0.1.
  expect_ticks(linear_ticks(2, 2, 5), {1.8, 1.9, 2.0, 2.1, 2.2}, {"1.8", "1.9", "2.0", "2.1", "2.2"});
  // Zero: +-1; 2 / 4 = 0.5 -> step 0.5.
  expect_ticks(linear_ticks(0, 0, 5), {-1, -0.5, 0, 0.5, 1}, {"-1.0", "-0.5", "0.0", "0.5", "1.0"});
}

TEST(LinearTicks, NoNegativeZeroLabel) {
  const Ticks t = linear_ticks(-0.3, 0.3, 4);  // 0.6 / 3 = 0.2 -> -0.4..0.4
  EXPECT_EQ(t.labels, (std::vector<std::string>{"-0.4", "-0.2", "0.0", "0.2", "0.4"}));
  EXPECT_EQ(format_tick(-0.0001, 1), "0.0");
}

TEST(LogTicks, ThreeDecadesLabelOneTwoFive) {
  // 0.08..150 is 3.3 decades: 1-2-5 ticks inside the range; the range itself is kept.
  const Ticks t = log_ticks(0.08, 150);
  EXPECT_EQ(t.labels,
            (std::vector<std::string>{"0.1", "0.2", "0.5", "1", "2", "5", "10", "20", "50", "100"}));
  EXPECT_DOUBLE_EQ(t.lo, 0.08);
  EXPECT_DOUBLE_EQ(t.hi, 150);
}

TEST(LogTicks, LongRangesLabelDecadesOnly) {
  const Ticks t = log_ticks(0.5, 5000);  // 4 decades
  EXPECT_EQ(t.labels, (std::vector<std::string>{"1", "10", "100", "1000"}));
}

TEST(LogTicks, ShortRangeWidensToTwoTicks) {
  // No 1-2-5 value lies in 2.5..4: the axis widens to 2 and 5.
  const Ticks t = log_ticks(2.5, 4);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"2", "5"}));
  EXPECT_DOUBLE_EQ(t.lo, 2);
  EXPECT_DOUBLE_EQ(t.hi, 5);
}

}  // namespace
}  // namespace polywall::report
