// The world-to-pixel transform: equal aspect, the view fitted and centred, round trips within half a
// pixel, and the sidecar that carries it.
#include <nlohmann/json.hpp>

#include <random>

#include "render/layout.h"
#include "tests/render/render_fixture.h"

namespace polywall::render::test {
namespace {

constexpr double kHalfPixel = 0.5;
constexpr double kExact = 1e-9;

TEST(Camera, FitsTheBoxWithEqualAspectAndCentres) {
  WorldBox box{10, 30, 100, 105};  // 20 x 5: x is the tight direction in a 400 x 300 viewport
  Camera c = fit_camera(box, 7, 9, 400, 300);
  EXPECT_NEAR(c.scale, 20.0, kExact);
  Eigen::Vector2d left_mid = c.to_pixel({10, 102.5}), right_mid = c.to_pixel({30, 102.5});
  EXPECT_NEAR(left_mid.x(), 7, kExact);
  EXPECT_NEAR(right_mid.x(), 407, kExact);
  EXPECT_NEAR(left_mid.y(), 9 + 150, kExact);  // centred vertically
  // y points up in the world and down in the image.
  EXPECT_LT(c.to_pixel({20, 105}).y(), c.to_pixel({20, 100}).y());
}

TEST(Camera, WorldPixelWorldRoundTripsWithinHalfAPixel) {
  Camera c = fit_camera({40, 160, 150, 190}, 51, 30, 1219, 648);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(40, 160), uy(150, 190);
  for (int k = 0; k < 1000; ++k) {
    Eigen::Vector2d w(ux(rng), uy(rng));
    Eigen::Vector2d px = c.to_pixel(w);
    // The pixel that holds w, taken at its centre, maps back within half a pixel on each axis.
    Eigen::Vector2d centre(std::floor(px.x()) + 0.5, std::floor(px.y()) + 0.5);
    Eigen::Vector2d back = c.to_world(centre);
    EXPECT_LE(std::abs(back.x() - w.x()) * c.scale, kHalfPixel);
    EXPECT_LE(std::abs(back.y() - w.y()) * c.scale, kHalfPixel);
    EXPECT_NEAR((c.to_world(px) - w).norm(), 0, kExact);
  }
}

TEST(Camera, SidecarTransformRoundTripsThroughJson) {
  Frame f;
  f.image = Image(64, 48);
  f.scenario = "s";
  f.kind = "snapshot";
  Camera c = fit_camera({0, 3, 0, 2}, 5, 6, 50, 40);
  f.panels.push_back({"potential", 600, c});
  auto j = nlohmann::json::parse(sidecar_json(f));
  EXPECT_EQ(j["width"], 64);
  EXPECT_EQ(j["height"], 48);
  EXPECT_EQ(j["kind"], "snapshot");
  Camera back = camera_from_json(j["transform"]);
  for (Eigen::Vector2d w : {Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 2), Eigen::Vector2d(1.234, 0.5)})
    EXPECT_NEAR((back.to_pixel(w) - c.to_pixel(w)).norm(), 0, kExact);
  EXPECT_EQ(sidecar_path("out/a/snapshot-600.png"), "out/a/snapshot-600.json");
}

TEST(Camera, DefaultViewFitsPathsAndObstaclesUnlessTheScenarioSetsIt) {
  Scenario s = small_scenario();
  RunResult run = small_run(Method::polygon_wall, 4);  // robots reach x = 2 + 8 = 10
  WorldBox v = default_view(s, {&run});
  EXPECT_LT(v.x0, 0);
  EXPECT_GT(v.x1, 10);
  EXPECT_LT(v.y0, 0);
  EXPECT_GT(v.y1, 6);  // the circle's top
  s.view = ViewDef{1, 2, 3, 4};
  v = default_view(s, {&run});
  EXPECT_EQ(v.x0, 1);
  EXPECT_EQ(v.y1, 4);
}

TEST(Layout, SideBySideStacksWideViewsAndPlacesTallOnesInARow) {
  double f = font_px_for(1280, 720);
  auto wide = tile_panels({0, 160, 0, 40}, 2, 1280, 720, f);
  EXPECT_EQ(wide[1].top, 360);
  auto tall = tile_panels({0, 10, 0, 40}, 2, 1280, 720, f);
  EXPECT_EQ(tall[1].left, 640);
}

// Five runs of a roughly square view on a 16:9 frame: one row would make five tall, narrow panels and one
// column five flat ones; two rows of three (the last row two) show the view larger than either.
TEST(Layout, ManyPanelsTileTheGridThatShowsTheViewLargest) {
  const double f = font_px_for(1280, 720);
  const WorldBox view{30, 100, 140, 200};
  const auto grid = tile_panels(view, 5, 1280, 720, f);
  ASSERT_EQ(grid.size(), 5u);
  EXPECT_EQ(grid[2].left, 1280 * 2 / 3);
  EXPECT_EQ(grid[3].left, 0);
  EXPECT_EQ(grid[3].top, 360);
  EXPECT_EQ(grid[4].top, 360);
  const double shown = panel_camera(view, grid[0], f).scale;
  EXPECT_GT(shown, panel_camera(view, {0, 0, 1280 / 5, 720}, f).scale);
  EXPECT_GT(shown, panel_camera(view, {0, 0, 1280, 720 / 5}, f).scale);
}

TEST(Layout, NiceStepsAreOneTwoFive) {
  EXPECT_DOUBLE_EQ(nice_step(100, 10), 10);
  EXPECT_DOUBLE_EQ(nice_step(100, 5), 20);
  EXPECT_DOUBLE_EQ(nice_step(1, 2), 0.5);
  // One rounding with the report's plots (render/ticks.h): a raw step of 3.2 rounds to 5 and one of 7.2 to
  // 10, as Heckbert's thresholds 3 and 7 say.
  EXPECT_DOUBLE_EQ(nice_step(32, 10), 5);
  EXPECT_DOUBLE_EQ(nice_step(72, 10), 10);
  EXPECT_DOUBLE_EQ(nice_step(0, 10), 1);  // no range: a unit step rather than a division by zero
}

}  // namespace
}  // namespace polywall::render::test
