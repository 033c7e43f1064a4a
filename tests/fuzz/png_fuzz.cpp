// Fuzz target: the PNG reader of `polywall diff`, and the comparison it feeds. Any bytes must give
// either an InputError or a whole RGBA8 image that compares equal to itself.
#include <cstdint>

#include "render/image_diff.h"
#include "render/png.h"
#include "scenario/error.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/memory_file.h"

namespace {

// Comparing is linear in pixels; bigger images would only slow the search down.
constexpr long long kMaxComparedPixels = 64 * 64;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  MemoryFile file(data, size);
  polywall::render::Image image;
  try {
    image = polywall::render::read_png(file.path());
  } catch (const polywall::InputError&) {
    return 0;
  }
  FUZZ_CHECK(image.width > 0 && image.height > 0);
  FUZZ_CHECK(image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4);
  if (static_cast<long long>(image.width) * image.height > kMaxComparedPixels) return 0;
  auto same = polywall::render::compare_images(image, image, {.want_diff_image = true});
  FUZZ_CHECK(!same.size_mismatch && same.differing_pixels == 0 && same.max_channel_delta == 0);
  auto other = polywall::render::compare_images(image, polywall::render::Image(3, 2));
  FUZZ_CHECK(other.size_mismatch == (image.width != 3 || image.height != 2));
  return 0;
}
