#include "render/png.h"

#include <fmt/format.h>
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>

#include "scenario/error.h"
#include "store/output_file.h"

namespace polywall::render {

namespace {

// libpng reports errors by longjmp; these carry the message out to where it becomes an exception.
struct PngErrorState {
  std::jmp_buf jump;
  char message[256] = "";
};

void on_png_error(png_structp png, png_const_charp msg) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", msg);
  std::longjmp(state->jump, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

}  // namespace

void write_png(const std::string& path, const Image& image, int compression) {
  AtomicFile file(path);
  PngErrorState state;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw RuntimeError(fmt::format("cannot write {}: out of memory", path));
  }
  if (setjmp(state.jump)) {
    png_destroy_write_struct(&png, &info);
    throw RuntimeError(fmt::format("cannot write {}: {}", path, state.message));
  }
  png_init_io(png, file.handle());
  png_set_compression_level(png, compression);
  // Frames are mostly flat colour, which zlib's matcher handles alone: with no row filter, fast level
  // frames came out both quicker and smaller (measured on the paper's snapshots) than with "up".
  png_set_filter(png, 0, compression <= kPngFast ? PNG_FILTER_NONE : PNG_ALL_FILTERS);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, &image.rgba[static_cast<size_t>(y) * image.width * 4]);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  file.commit();
}

// A header may claim any size. Refuses, before anything is allocated for the pixels, a side larger than
// any image polywall makes or an RGBA copy larger than `max_bytes`.
void check_png_size(const std::string& path, png_uint_32 width, png_uint_32 height, size_t max_bytes) {
  const double bytes = 4.0 * width * height;
  if (width <= kMaxPngSide && height <= kMaxPngSide && bytes <= static_cast<double>(max_bytes)) return;
  throw InputError(
      fmt::format("cannot read {}: its header claims {}x{} pixels ({:.1f} GB as RGBA); "
                  "at most {}x{} and {:.1f} GB are read",
                  path, width, height, bytes / 1e9, kMaxPngSide, kMaxPngSide, max_bytes / 1e9));
}

Image read_png(const std::string& path, size_t max_bytes) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw InputError(fmt::format("cannot read {}: no such file or not readable", path));
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw InputError(fmt::format("cannot read {}: not a PNG file", path));
  PngErrorState state;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw InputError(fmt::format("cannot read {}: out of memory", path));
  }
  // Declared before setjmp so a longjmp never skips their construction.
  Image image;
  std::vector<png_bytep> rows;
  if (setjmp(state.jump)) {
    png_destroy_read_struct(&png, &info, nullptr);
    // libpng's words for a file that ends early ("Read Error") say little; name the likely cause.
    throw InputError(
        fmt::format("cannot read {}: truncated or damaged PNG (libpng: {})", path, state.message));
  }
  png_init_io(png, file.get());
  png_set_sig_bytes(png, 8);
  // libpng's own side limit would call a large header "damaged"; check_png_size says what it claims.
  png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
  // Only the pixels are read: every ancillary chunk but tRNS (a palette's transparency) is skipped in small
  // reads. libpng reads such a chunk whole into one buffer of the length its header claims, and only warns
  // when that is over a limit, so a damaged length asks for gigabytes (the PNG fuzzer found a 1.5 GB sPLT).
  static constexpr png_byte kSkipped[] =
      "bKGD\0cHRM\0eXIf\0gAMA\0hIST\0iCCP\0iTXt\0oFFs\0pCAL\0pHYs\0sBIT\0sCAL\0sPLT\0sRGB\0tEXt\0tIME\0zTXt";
  png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, kSkipped, sizeof kSkipped / 5);
  png_read_info(png, info);
  check_png_size(path, png_get_image_width(png, info), png_get_image_height(png, info), max_bytes);
  // Normalise every PNG flavour to 8-bit RGBA.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  int width = static_cast<int>(png_get_image_width(png, info));
  int height = static_cast<int>(png_get_image_height(png, info));
  if (png_get_rowbytes(png, info) != static_cast<size_t>(width) * 4) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(fmt::format("cannot read {}: unsupported PNG layout", path));
  }
  image = Image(width, height);
  rows.resize(height);
  for (int y = 0; y < height; ++y) rows[y] = &image.rgba[static_cast<size_t>(y) * width * 4];
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace polywall::render
