// The image comparison on the renderer's own anti-aliasing (llvmpipe via OSMesa): a sub-pixel shift of
// the swarm must pass with the default tolerances, a robot moved by 2 px must not.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "render/image_diff.h"
#include "render/render.h"
#include "render/style.h"
#include "tests/common/test_scenario.h"

namespace polywall::render {
namespace {

constexpr int kWidth = 640, kHeight = 360;
constexpr int kRows = 5, kCols = 8;
constexpr int kMovedRobot = 17;  // 0-based, inside the block

// A fixed view, so every image shares one camera whatever the robots do.
// The robot radius, 0.2, is several pixels at this view, so edges are anti-aliased arcs.
Scenario grid_scenario() {
  return polywall::testing::test_scenario(fmt::format(R"({{
    "name": "diff-test", "steps": 0, "swarm": {{"rows": {}, "cols": {}, "robot_radius": 0.2}},
    "methods": {{"potential": null}}, "view": {{"x": [0, 16], "y": [0, 9]}}, "snapshots": [],
    "obstacles": [{{"name": "diamond", "type": "polygon", "vertices": [[11, 4.5], [12.5, 3.5], [14, 4.5],
                   [12.5, 5.5]], "center": [12.5, 4.5], "size": 1.25}}]}})",
                                                      kRows, kCols));
}

// The robots on a lattice, robot `moved` displaced by (dx, dy) world units, all by (sx, sy) more.
RunResult grid_run(double sx, double sy, int moved = -1, double dx = 0) {
  RunResult run;
  run.method = Method::polygon_wall;
  run.steps = 0;
  Eigen::MatrixXd frame(2 * kRows * kCols, 1);
  for (int i = 0; i < kRows * kCols; ++i) {
    frame(2 * i, 0) = 2 + (i / kRows) * 1.0 + sx + (i == moved ? dx : 0);
    frame(2 * i + 1, 0) = 2.5 + (i % kRows) * 1.0 + sy;
  }
  run.trajectory = Trajectory(std::move(frame));
  return run;
}

class RendererDiff : public ::testing::Test {
 protected:
  Image draw(const RunResult& run) {
    const Scene scene = make_scene(scenario_, {&run});
    Frame f = renderer_.snapshot(scene, 0, 0);
    scale_ = f.panels.at(0).camera.scale;
    return f.image;
  }
  Scenario scenario_ = grid_scenario();
  Renderer renderer_{kDefaultBackend, kWidth, kHeight};
  double scale_ = 0;  // pixels per world unit of the last image
};

TEST_F(RendererDiff, SubPixelShiftOfTheSwarmPassesWithDefaults) {
  const Image a = draw(grid_run(0, 0));
  const double px = 1 / scale_;  // one pixel in world units
  const Image b = draw(grid_run(0.1 * px, 0.1 * px));
  const ImageDiffResult r = compare_images(a, b);
  EXPECT_GT(r.max_channel_delta, ImageDiffOptions{}.channel_tolerance) << "the shift changed nothing visible";
  EXPECT_EQ(r.differing_pixels, 0) << r.antialiased_pixels << " anti-aliased";
  EXPECT_TRUE(diff_passes(r, 0));
}

TEST_F(RendererDiff, RobotMovedByTwoPixelsFailsAndIsMarked) {
  const Image a = draw(grid_run(0, 0));
  const double px = 1 / scale_;
  const Image b = draw(grid_run(0, 0, kMovedRobot, 2 * px));
  ImageDiffOptions options;
  options.want_diff_image = true;
  const ImageDiffResult r = compare_images(a, b, options);
  EXPECT_GT(r.differing_pixels, 0);
  EXPECT_FALSE(diff_passes(r, 0));

  // The red marks sit on the moved robot, old or new place, and nowhere else.
  const RunResult moved = grid_run(0, 0, kMovedRobot, 2 * px);
  const Scene scene = make_scene(scenario_, {&moved});
  const Camera cam = renderer_.snapshot(scene, 0, 0).panels.at(0).camera;
  const Eigen::Vector2d now = cam.to_pixel(moved.positions_at(0).col(kMovedRobot));
  const double radius = std::max(scenario_.swarm.robot_radius * scale_, kMinRobotRadiusPx);
  int red = 0;
  for (int y = 0; y < r.diff_image.height; ++y)
    for (int x = 0; x < r.diff_image.width; ++x) {
      if (!(r.diff_image.at(x, y) == kDiffRed)) continue;
      ++red;
      const double ex = x + 0.5, ey = y + 0.5;
      const bool near = std::hypot(ex - now.x(), ey - now.y()) < radius + 1.5 ||
                        std::hypot(ex - (now.x() - 2), ey - now.y()) < radius + 1.5;
      ASSERT_TRUE(near) << "red at " << x << "," << y << ", robot at " << now.transpose();
    }
  EXPECT_GT(red, 0);
}

}  // namespace
}  // namespace polywall::render
