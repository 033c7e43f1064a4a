// Plots as pictures: size at 2x, same bytes every time, both methods' colours on a comparison plot.
#include <gtest/gtest.h>

#include <cmath>

#include "report/plot_draw.h"
#include "report/plot_layout.h"
#include "report/plot_style.h"

namespace polywall::report {
namespace {

PlotSpec two_lines() {
  PlotSpec p;
  p.title = "Closest robot pair at each step";
  p.x_label = "step k";
  p.y_label = "distance (length units)";
  for (Method m : {Method::potential, Method::polygon_wall}) {
    Series s;
    s.label = method_name(m);
    s.colour = method_colour(m);
    s.width = 3;
    for (int k = 0; k <= 3000; ++k) {
      s.x.push_back(k);
      s.y.push_back(1.0 - (m == Method::potential ? 0.3 : 0.15) * std::exp(-std::pow((k - 1200) / 300.0, 2)));
    }
    p.series.push_back(s);
  }
  p.refs.push_back({"2r = 0.2: robots touch", 0.2, okabe_ito::vermillion, Dash::dashed});
  return p;
}

bool has_colour(const render::Image& img, Rgb c) {
  constexpr int kTol = 6;  // anti-aliasing leaves the line's core at its colour give or take a little
  const int r = static_cast<int>(std::lround(c.r * 255)), g = static_cast<int>(std::lround(c.g * 255)),
            b = static_cast<int>(std::lround(c.b * 255));
  for (size_t i = 0; i < img.rgba.size(); i += 4)
    if (std::abs(img.rgba[i] - r) <= kTol && std::abs(img.rgba[i + 1] - g) <= kTol &&
        std::abs(img.rgba[i + 2] - b) <= kTol)
      return true;
  return false;
}

TEST(Plot, DrawsAtTwiceTheCssSize) {
  const render::Image img = render_plot(two_lines(), 2);
  EXPECT_EQ(img.width, static_cast<int>(2 * kPlotWidth));
  EXPECT_EQ(img.height, static_cast<int>(2 * kPlotHeight));
  EXPECT_EQ(img.at(0, 0), (render::Rgba{255, 255, 255, 255}));  // opaque white background
  EXPECT_TRUE(has_colour(img, method_colour(Method::potential)));
  EXPECT_TRUE(has_colour(img, method_colour(Method::polygon_wall)));
}

TEST(Plot, SameSpecSameBytes) {
  const PlotSpec p = two_lines();
  EXPECT_EQ(plot_png(p), plot_png(p));
  EXPECT_EQ(plot_svg(p), plot_svg(p));
  EXPECT_EQ(plot_png(p).substr(1, 3), "PNG");
  EXPECT_NE(plot_svg(p).find("<svg"), std::string::npos);
}

TEST(Plot, EmptySpecStillDraws) {
  PlotSpec p;
  p.title = "nothing";
  const render::Image img = render_plot(p, 1);
  EXPECT_EQ(img.width, static_cast<int>(kPlotWidth));
}

TEST(PlotAxis, AutomaticScaleIsLogOnlyForWidePositiveData) {
  PlotSpec p;
  Series s;
  s.x = {0, 1, 2};
  s.y = {0.15, 1, 80};  // 0.15..80: more than 30x
  p.series.push_back(s);
  EXPECT_TRUE(make_y_axis(p).log);
  p.series[0].y = {0.5, 1, 8};  // 16x: linear is fine
  EXPECT_FALSE(make_y_axis(p).log);
  p.series[0].y = {-0.05, 1, 80};  // inside an obstacle: a log axis could not show it
  const Axis a = make_y_axis(p);
  EXPECT_FALSE(a.log);
  EXPECT_LE(a.lo, -0.05);
}

TEST(PlotAxis, LegendHeadroomLeavesTheTopFree) {
  PlotSpec p;
  Series s;
  s.x = {0, 1};
  s.y = {0, 10};
  p.series.push_back(s);
  const Axis plain = make_y_axis(p), roomy = make_y_axis(p, 0.25);
  // The data's top (10) sits at most 75% up the roomy axis.
  EXPECT_LE(roomy.fraction(10), 0.75 + 1e-9);
  EXPECT_LT(roomy.fraction(10), plain.fraction(10));
}

}  // namespace
}  // namespace polywall::report
