// Comparing two images for regression tests: a count of the pixels that really differ, the figures
// that say by how much, and a diff image that shows where.
//
// A pixel differs when any of its R, G, B, A channels differs by more than `channel_tolerance`
// levels (of 255). The default of 3 absorbs llvmpipe, whose output moves by a level or two from one
// CPU to another.
//
// Anti-aliased pixels are then set aside, in the manner of pixelmatch (mapbox/pixelmatch, after
// V. Vysniauskas, "Anti-aliased pixel and intensity slope detector", 2009). A differing pixel is
// anti-aliased when, in either image, all of this holds over its 8 neighbours:
//   - at most 2 neighbours (counting the image border as one) have exactly its brightness;
//   - some neighbour is darker and some brighter: the pixel sits on an intensity slope;
//   - the darkest or the brightest neighbour has 3 or more neighbours of exactly its own RGBA
//     value in BOTH images: the slope ends on a flat region, an edge that merely moved.
// Brightness is the YIQ luma of the pixel composited over white. A shape edge shifted by a fraction
// of a pixel changes only such slope pixels. The price: a small shape that moves by a pixel or less
// passes too (a 5 px disc moved by 1 px does; by 1.5 px it does not), so regression tests still see
// it in max_channel_delta, rms_error and ssim, and ignore_antialiasing = false counts every pixel.
//
// Images of different sizes always differ: the top-left overlap is compared as above and every
// pixel of the enclosing box outside the overlap counts as differing.
#pragma once

#include <cstdint>

#include "render/image.h"

namespace polywall::render {

struct ImageDiffOptions {
  // A channel must move by more than this many levels for its pixel to differ. Higher hides
  // renderer noise, and also faint real changes (a recoloured line by a few levels).
  int channel_tolerance = 3;
  // Ignore pixels that look like a moved anti-aliased edge (see above). Off counts them as differing.
  bool ignore_antialiasing = true;
  // Whether compare_images fills ImageDiffResult::diff_image.
  bool want_diff_image = false;
};

// The diff image's palette (RGBA): unchanged pixels are the expected image's luma faded towards
// white by kDiffFade, so the red and yellow marks stand out over a recognisable picture.
inline constexpr double kDiffFade = 0.1;  // 0: white, 1: the full luma
inline constexpr Rgba kDiffRed{255, 0, 0, 255};
inline constexpr Rgba kDiffYellow{255, 255, 0, 255};

struct ImageDiffResult {
  bool size_mismatch = false;
  int expected_width = 0, expected_height = 0;
  int actual_width = 0, actual_height = 0;
  long long total_pixels = 0;        // pixels of the box enclosing both images
  long long differing_pixels = 0;    // counted differences, anti-aliased pixels excluded
  long long antialiased_pixels = 0;  // over tolerance but set aside as anti-aliasing
  double differing_ratio = 0;        // differing_pixels / total_pixels
  int max_channel_delta = 0;         // largest |expected - actual| of any channel in the overlap, 0..255
  double rms_error = 0;              // root mean square of the channel differences in the overlap, in levels
  // Mean SSIM of the luma (Wang et al., IEEE TIP 2004) in the overlap, 8x8 windows sliding by a pixel, the
  // square window of the paper's earlier work: 1 for identical images, lower as structure changes.
  // A box window (not the 11x11 Gaussian) keeps a 1280x720 comparison within its 20 ms budget.
  double ssim = 1;
  // Box-sized diff image when requested (else empty): red differs, yellow anti-aliased, grey unchanged.
  Image diff_image;
};

// Compares `actual` against `expected`.
ImageDiffResult compare_images(const Image& expected, const Image& actual,
                               const ImageDiffOptions& options = {});

// Whether `result` passes with at most `max_differing_ratio` of its pixels differing; a size
// mismatch never passes.
bool diff_passes(const ImageDiffResult& result, double max_differing_ratio);

}  // namespace polywall::render
