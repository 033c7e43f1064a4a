// The image comparison on real anti-aliased pictures: what must count as a change and what must not.
#include "render/image_diff.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/golden/disc_scene.h"

namespace polywall::render {
namespace {

using test::DiscScene;
using test::draw_disc_scene;

// The comparison a golden test makes: the defaults, with the diff image.
ImageDiffResult compare(const Image& expected, const Image& actual) {
  ImageDiffOptions options;
  options.want_diff_image = true;
  return compare_images(expected, actual, options);
}

bool is(const Image& im, int x, int y, Rgba c) { return im.at(x, y) == c; }

TEST(ImageDiff, IdenticalImagesMatchExactly) {
  const Image a = draw_disc_scene({});
  const ImageDiffResult r = compare(a, a);
  EXPECT_FALSE(r.size_mismatch);
  EXPECT_EQ(r.differing_pixels, 0);
  EXPECT_EQ(r.antialiased_pixels, 0);
  EXPECT_EQ(r.max_channel_delta, 0);
  EXPECT_EQ(r.rms_error, 0);
  EXPECT_EQ(r.ssim, 1);
  EXPECT_TRUE(diff_passes(r, 0));
  // Nothing is marked: the diff image is the faded grey copy only.
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const Rgba c = r.diff_image.at(x, y);
      ASSERT_TRUE(c.r == c.g && c.g == c.b) << x << "," << y;
    }
}

TEST(ImageDiff, RobotMovedByTwoPixelsDiffersAndIsMarkedWhereItMoved) {
  DiscScene moved;
  moved.moved_robot = 23;
  moved.moved_dx = 2;
  const Image a = draw_disc_scene({}), b = draw_disc_scene(moved);
  const ImageDiffResult r = compare(a, b);
  EXPECT_GT(r.differing_pixels, 0);
  EXPECT_FALSE(diff_passes(r, 0));
  EXPECT_LT(r.ssim, 1);

  // Every red pixel lies on the old or new disc (with a pixel of slack for anti-aliasing), and the
  // crescents the move uncovered and covered both carry red.
  double cx, cy;
  test::disc_centre(moved, moved.moved_robot, cx, cy);
  const double old_cx = cx - moved.moved_dx, reach = moved.radius + 1.5;
  bool red_left = false, red_right = false;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (!is(r.diff_image, x, y, kDiffRed)) continue;
      const double px = x + 0.5, py = y + 0.5;
      const bool near_old = std::hypot(px - old_cx, py - cy) < reach,
                 near_new = std::hypot(px - cx, py - cy) < reach;
      ASSERT_TRUE(near_old || near_new) << "red at " << x << "," << y << " away from the moved robot";
      if (px < old_cx) red_left = true;
      if (px > cx) red_right = true;
    }
  EXPECT_TRUE(red_left) << "the uncovered side is not marked";
  EXPECT_TRUE(red_right) << "the newly covered side is not marked";
}

TEST(ImageDiff, SubPixelShiftOfWholeSceneIsAntiAliasingOnly) {
  DiscScene shifted;
  shifted.shift_x = 0.1;
  shifted.shift_y = 0.1;
  const Image a = draw_disc_scene({}), b = draw_disc_scene(shifted);
  const ImageDiffResult r = compare(a, b);
  // The shift really changed edge pixels beyond the tolerance...
  EXPECT_GT(r.max_channel_delta, ImageDiffOptions{}.channel_tolerance);
  EXPECT_GT(r.antialiased_pixels, 0);
  // ...and all of them were recognised as anti-aliasing.
  EXPECT_EQ(r.differing_pixels, 0);
  EXPECT_TRUE(diff_passes(r, 0));
  // They show in yellow, on the disc edges.
  double cx, cy;
  test::disc_centre(shifted, 0, cx, cy);
  bool yellow_on_first_edge = false;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (is(r.diff_image, x, y, kDiffYellow) &&
          std::abs(std::hypot(x + 0.5 - cx, y + 0.5 - cy) - shifted.radius) < 1.5)
        yellow_on_first_edge = true;
  EXPECT_TRUE(yellow_on_first_edge);
}

TEST(ImageDiff, WithoutAntiAliasDetectionTheSubPixelShiftCounts) {
  DiscScene shifted;
  shifted.shift_x = 0.1;
  ImageDiffOptions options;
  options.ignore_antialiasing = false;
  const ImageDiffResult r = compare_images(draw_disc_scene({}), draw_disc_scene(shifted), options);
  EXPECT_GT(r.differing_pixels, 0);
  EXPECT_EQ(r.antialiased_pixels, 0);
}

TEST(ImageDiff, RecolouredRobotIsNotMistakenForAntiAliasing) {
  Image a = draw_disc_scene({}), b = a;
  double cx, cy;
  test::disc_centre({}, 5, cx, cy);
  // Repaint the robot's interior a different hue; its edge pixels stay as they were.
  for (int y = 0; y < b.height; ++y)
    for (int x = 0; x < b.width; ++x)
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) < 3.0)
        b.rgba[(static_cast<size_t>(y) * b.width + x) * 4] = 200;
  const ImageDiffResult r = compare(a, b);
  EXPECT_GT(r.differing_pixels, 0);
  EXPECT_TRUE(is(r.diff_image, static_cast<int>(cx), static_cast<int>(cy), kDiffRed));
}

TEST(ImageDiff, ChannelToleranceIsAStrictBound) {
  constexpr int kTolerance = 3;
  Image a(16, 16), b(16, 16);
  for (auto& v : a.rgba) v = 100;
  b = a;
  b.rgba[(5 * 16 + 5) * 4 + 1] = 100 + kTolerance;      // green up by exactly T: not a difference
  b.rgba[(9 * 16 + 9) * 4 + 2] = 100 - kTolerance - 1;  // blue down by T + 1: a difference
  ImageDiffOptions options;
  options.channel_tolerance = kTolerance;
  const ImageDiffResult r = compare_images(a, b, options);
  EXPECT_EQ(r.differing_pixels, 1);
  EXPECT_EQ(r.max_channel_delta, kTolerance + 1);
  EXPECT_DOUBLE_EQ(r.differing_ratio, 1.0 / 256);
  EXPECT_FALSE(diff_passes(r, 0));
  EXPECT_TRUE(diff_passes(r, 1.0 / 256));  // the ratio bound is inclusive
}

TEST(ImageDiff, RmsErrorIsOverEveryChannel) {
  // One channel off by 20 among 10 x 10 x 4 channels: sqrt(20^2 / 400) = 1 level.
  Image a(10, 10), b(10, 10);
  b.rgba[0] = 20;
  EXPECT_DOUBLE_EQ(compare_images(a, b).rms_error, 1.0);
}

TEST(ImageDiff, SsimFallsWithStructureLost) {
  const Image a = draw_disc_scene({});
  Image blank(a.width, a.height);
  for (auto& v : blank.rgba) v = 255;
  DiscScene moved;
  moved.moved_robot = 0;
  moved.moved_dx = 2;
  const double small_change = compare_images(a, draw_disc_scene(moved)).ssim;
  const double everything_gone = compare_images(a, blank).ssim;
  EXPECT_LT(small_change, 1);
  EXPECT_GT(small_change, 0.99);  // one robot of 60: most windows are untouched
  EXPECT_LT(everything_gone, small_change);
}

TEST(ImageDiff, DifferentSizesAlwaysDiffer) {
  DiscScene wider;
  wider.width = 330;
  const Image a = draw_disc_scene({}), b = draw_disc_scene(wider);
  const ImageDiffResult r = compare(a, b);
  EXPECT_TRUE(r.size_mismatch);
  EXPECT_EQ(r.total_pixels, 330LL * 240);
  // The extra 10 columns differ; the shared part is the same picture.
  EXPECT_EQ(r.differing_pixels, 10LL * 240);
  EXPECT_FALSE(diff_passes(r, 1.0));  // even when any ratio is allowed
  EXPECT_EQ(r.diff_image.width, 330);
  EXPECT_TRUE(is(r.diff_image, 325, 10, kDiffRed));
  EXPECT_FALSE(is(r.diff_image, 10, 10, kDiffRed));
}

TEST(ImageDiff, TransparentPixelsCompareByTheirChannels) {
  // Alpha is a channel like any other: a pixel turned transparent differs.
  Image a(8, 8), b(8, 8);
  for (auto& v : a.rgba) v = 255;
  b = a;
  b.rgba[(3 * 8 + 3) * 4 + 3] = 0;
  EXPECT_EQ(compare_images(a, b).differing_pixels, 1);
}

}  // namespace
}  // namespace polywall::render
