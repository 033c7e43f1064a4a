// Legend placement: the box goes where no plotted point is, and leaves the plot when there is no such place.
#include <gtest/gtest.h>

#include <cmath>

#include "report/plot_layout.h"

namespace polywall::report {
namespace {

constexpr double kLegendW = 150, kLegendH = 70;
const Rect kPlot{60, 40, 540, 300};

// Data as fractions of the plot area (0..1 across, 0..1 down), so it can be mapped into a narrowed plot.
using Data = std::vector<Point>;

std::vector<Point> to_px(const Data& d, const Rect& plot) {
  std::vector<Point> out;
  for (const Point& p : d) out.push_back({plot.x + p.x * plot.w, plot.y + p.y * plot.h});
  return out;
}

// Lines through every part of the plot: the crowded case of five neighbours weaving about.
Data crowded() {
  Data d;
  for (int line = 0; line < 12; ++line)
    for (int i = 0; i <= 2000; ++i) {
      const double u = i / 2000.0;
      d.push_back({u, 0.5 + 0.48 * std::sin(6.283 * (u * (1 + line * 0.37)) + line)});
    }
  for (int i = 0; i <= 2000; ++i) d.push_back({i / 2000.0, 0.02}), d.push_back({i / 2000.0, 0.98});
  return d;
}

int covered(const LegendPlacement& lp, const Data& d) {
  int n = 0;
  for (const Point& p : to_px(d, lp.plot)) n += lp.legend.contains(p);
  return n;
}

TEST(LegendPlacement, CrowdedPlotMovesLegendOutside) {
  const Data d = crowded();
  const LegendPlacement lp = place_legend(kPlot, kLegendW, kLegendH, to_px(d, kPlot));
  EXPECT_EQ(lp.spot, LegendSpot::outside_right);
  EXPECT_EQ(covered(lp, d), 0);
  EXPECT_GE(lp.legend.x, lp.plot.right());             // beside the narrowed plot...
  EXPECT_LE(lp.legend.right(), kPlot.right() + 1e-9);  // ...within the space the plot gave up
}

TEST(LegendPlacement, TakesTheOnlyEmptyCorner) {
  // Everything but the bottom-left corner is filled.
  Data d;
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 100; ++j) {
      const Point p{i / 200.0, j / 100.0};
      if (!(p.x < 0.4 && p.y > 0.6)) d.push_back(p);
    }
  const LegendPlacement lp = place_legend(kPlot, kLegendW, kLegendH, to_px(d, kPlot));
  EXPECT_EQ(lp.spot, LegendSpot::bottom_left);
  EXPECT_EQ(covered(lp, d), 0);
  EXPECT_DOUBLE_EQ(lp.plot.w, kPlot.w);  // inside: the plot keeps its width
}

TEST(LegendPlacement, PrefersTopRightWhenAllIsEmpty) {
  const LegendPlacement lp = place_legend(kPlot, kLegendW, kLegendH, {});
  EXPECT_EQ(lp.spot, LegendSpot::top_right);
}

TEST(LegendPlacement, AvoidsDataNearlyTouchingABox) {
  // A point 2 px left of where a top-right box would start: within the clearance, so not top-right.
  const double box_x = kPlot.right() - 8 - kLegendW;
  const LegendPlacement lp = place_legend(kPlot, kLegendW, kLegendH, {{box_x - 2, kPlot.y + 20}});
  EXPECT_NE(lp.spot, LegendSpot::top_right);
}

TEST(LegendPlacement, NeverOverlapsOnRandomisedLines) {
  // Many random-walk line sets: whatever spot is chosen, no point lies under the legend.
  unsigned seed = 12345;
  auto rnd = [&] { return (seed = seed * 1103515245u + 12345u) / 4294967296.0; };
  for (int trial = 0; trial < 200; ++trial) {
    Data d;
    const int lines = 1 + trial % 6;
    for (int l = 0; l < lines; ++l) {
      double v = rnd();
      for (int i = 0; i <= 400; ++i) {
        v = std::clamp(v + (rnd() - 0.5) * 0.05, 0.0, 1.0);
        d.push_back({i / 400.0, v});
      }
    }
    const LegendPlacement lp = place_legend(kPlot, kLegendW, kLegendH, to_px(d, kPlot));
    EXPECT_EQ(covered(lp, d), 0) << "trial " << trial;
  }
}

}  // namespace
}  // namespace polywall::report
