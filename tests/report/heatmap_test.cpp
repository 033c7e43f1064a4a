// The heat map's colours, against matplotlib's viridis and at known pixels of a drawn map.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "report/colour_map.h"
#include "report/plot_heatmap.h"

namespace polywall::report {
namespace {

// One 8-bit level, and the fit's own error against matplotlib's table (about 0.015 at worst).
constexpr double kLevel = 1.0 / 255;
constexpr double kFit = 0.02;

double luminance(Rgb c) {
  auto lin = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

TEST(Viridis, MatchesMatplotlibsStops) {
  // viridis(5) as R's viridisLite and matplotlib give it: #440154 #3B528B #21908C #5DC863 #FDE725.
  const struct {
    double t;
    int r, g, b;
  } stops[] = {{0, 0x44, 0x01, 0x54},
               {0.25, 0x3b, 0x52, 0x8b},
               {0.5, 0x21, 0x90, 0x8c},
               {0.75, 0x5d, 0xc8, 0x63},
               {1, 0xfd, 0xe7, 0x25}};
  for (const auto& s : stops) {
    const Rgb c = viridis(s.t);
    EXPECT_NEAR(c.r, s.r / 255.0, kFit) << s.t;
    EXPECT_NEAR(c.g, s.g / 255.0, kFit) << s.t;
    EXPECT_NEAR(c.b, s.b / 255.0, kFit) << s.t;
  }
}

TEST(Viridis, LightnessRisesMonotonically) {
  // What makes the map readable in grey: each step up is lighter than the last.
  double last = -1;
  for (int i = 0; i <= 100; ++i) {
    const double l = luminance(viridis(i / 100.0));
    EXPECT_GT(l, last) << i;
    last = l;
  }
  EXPECT_EQ(viridis(-1).r, viridis(0).r);  // clamped
  EXPECT_EQ(viridis(2).g, viridis(1).g);
}

struct Pixel {
  double r, g, b;
};

Pixel at(const render::Image& img, double x, double y, double scale) {
  const int px = static_cast<int>(x * scale), py = static_cast<int>(y * scale);
  const uint8_t* p = &img.rgba[(static_cast<size_t>(py) * img.width + px) * 4];
  return {p[0] / 255.0, p[1] / 255.0, p[2] / 255.0};
}

void expect_colour(const Pixel& p, Rgb want, const char* what) {
  EXPECT_NEAR(p.r, want.r, kLevel) << what;
  EXPECT_NEAR(p.g, want.g, kLevel) << what;
  EXPECT_NEAR(p.b, want.b, kLevel) << what;
}

TEST(Heatmap, CellsShowTheirValueCrossOrGrey) {
  // 3 x 2 cells on the scale [0, 2]; the base value ringed in the top-left cell.
  HeatmapSpec s;
  s.title = "test map";
  s.x = {"x", {"a", "b", "c"}, 0.0};
  s.y = {"y", {"lo", "hi"}, 1.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.values = {0, 1, 2, 0.5, nan, 1.5};
  s.marks = {CellMark::none, CellMark::none,     CellMark::none,
             CellMark::none, CellMark::diverged, CellMark::collision};
  s.lo = 0;
  s.hi = 2;
  s.colour_title = "value (units)";
  s.base_label = "base";
  constexpr double scale = 2;
  const render::Image img = render_heatmap(s, scale);
  const HeatmapCells c = heatmap_cells(s);
  const double w = c.w / 3, h = c.h / 2;
  auto centre_x = [&](int ix) { return c.x + (ix + 0.5) * w; };
  auto centre_y = [&](int iy) { return c.y + (1 - iy + 0.5) * h; };  // row 0 at the bottom
  // Plain cells, away from the centre (where the ring of the base cell is): viridis of (v - lo) / (hi - lo).
  expect_colour(at(img, centre_x(0) + 0.1 * w, centre_y(0), scale), viridis(0), "bottom left, 0");
  expect_colour(at(img, centre_x(1), centre_y(0), scale), viridis(0.5), "bottom middle, 1");
  expect_colour(at(img, centre_x(2), centre_y(0), scale), viridis(1), "bottom right, 2");
  expect_colour(at(img, centre_x(1), centre_y(1), scale), kDivergedGrey, "top middle, diverged");
  // The collided cell: its colour off the diagonals, the cross's white at the centre.
  expect_colour(at(img, centre_x(2), centre_y(1) - 0.3 * h, scale), viridis(0.75),
                "top right, off the cross");
  const Pixel x = at(img, centre_x(2), centre_y(1), scale);
  EXPECT_GT(std::min({x.r, x.g, x.b}), 0.9) << "the cross's white line";
  // The ring in the top-left cell: white on its circle, the cell's colour inside it.
  const double radius = std::clamp(0.36 * std::min(w, h), 4.0, 16.0);
  const Pixel ring = at(img, centre_x(0) + radius, centre_y(1), scale);
  EXPECT_GT(std::min({ring.r, ring.g, ring.b}), 0.8) << "the ring";
  expect_colour(at(img, centre_x(0), centre_y(1), scale), viridis(0.25), "inside the ring");
  // Nothing is drawn right of the colour bar's title or below the legend: the frame is white there.
  const Pixel corner = at(img, s.width - 2, s.height - 2, scale);
  EXPECT_EQ(corner.r + corner.g + corner.b, 3);
}

TEST(Heatmap, LogColourScaleSpacesDecadesEvenly) {
  HeatmapSpec s;
  s.lo = 0.001;
  s.hi = 0.1;
  s.log = true;
  EXPECT_NEAR(colour_fraction(s, 0.01), 0.5, 1e-12);  // one decade of two
  EXPECT_EQ(colour_fraction(s, 0.0005), 0);           // below the scale: its low end
  s.log = false;
  EXPECT_NEAR(colour_fraction(s, 0.0505), 0.5, 1e-12);
}

TEST(Heatmap, MismatchedCellsAreRefused) {
  HeatmapSpec s;
  s.x = {"x", {"a", "b"}, std::nullopt};
  s.y = {"y", {"a"}, std::nullopt};
  s.values = {1};
  s.marks = {CellMark::none};
  EXPECT_THROW(render_heatmap(s, 1), std::invalid_argument);
}

}  // namespace
}  // namespace polywall::report
