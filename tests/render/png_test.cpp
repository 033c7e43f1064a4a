// PNG write and read back: the bytes survive, the sidecar sits beside the image, errors name the file.
#include <filesystem>
#include <fstream>

#include "store/output_file.h"
#include "tests/common/claimed_png.h"
#include "tests/render/render_fixture.h"

namespace polywall::render::test {
namespace {

TEST(Png, RoundTripsEveryByteAtBothLevels) {
  Image img(37, 11);  // odd sizes catch row-stride mistakes
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = static_cast<std::uint8_t>((i * 7919) % 251);
  for (int level : {kPngFast, kPngSmall}) {
    std::string path = temp_dir() + "/round-" + std::to_string(level) + ".png";
    write_png(path, img, level);
    Image back = read_png(path);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 11);
    EXPECT_EQ(back.rgba, img.rgba);
  }
}

TEST(Png, WriteFrameLeavesImageAndSidecar) {
  Frame f{Image(8, 8), "png-test", "snapshot", {{"polygon_wall", 0, fit_camera({0, 1, 0, 1}, 0, 0, 8, 8)}}};
  std::string path = temp_dir() + "/frame.png";
  write_frame(path, f);
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::exists(temp_dir() + "/frame.json"));
}

TEST(Png, ReadErrorsNameTheFile) {
  std::string missing = temp_dir() + "/missing.png";
  try {
    read_png(missing);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  std::string text = temp_dir() + "/not.png";
  std::ofstream(text) << "not a png at all";
  EXPECT_THROW(read_png(text), InputError);
}

// A header is refused for what it claims, before a row is read: the files below have no rows at all.
std::string claimed_png(std::uint32_t width, std::uint32_t height) {
  const std::string path =
      temp_dir() + "/claims-" + std::to_string(width) + "x" + std::to_string(height) + ".png";
  std::ofstream(path, std::ios::binary) << polywall::testing::png_claiming(width, height);
  return path;
}

std::string read_error(const std::string& path, size_t max_bytes) {
  try {
    read_png(path, max_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Png, HeaderClaimingASideOverTheLimitIsRefused) {
  const std::string path = claimed_png(100000, 100000);
  const std::string msg = read_error(path, size_t{4} * kMaxPngSide * kMaxPngSide);
  EXPECT_NE(msg.find(path + ": its header claims 100000x100000 pixels (40.0 GB as RGBA)"), std::string::npos)
      << msg;
  EXPECT_NE(read_error(claimed_png(kMaxPngSide + 1, 1), 1u << 30).find("claims 16385x1 pixels"),
            std::string::npos);
}

TEST(Png, HeaderClaimingMoreBytesThanAllowedIsRefused) {
  // 16 x 16 RGBA pixels are 1024 bytes: one byte less is refused, exactly that reaches the missing rows.
  const std::string path = claimed_png(16, 16);
  EXPECT_NE(read_error(path, 1023).find("its header claims 16x16 pixels"), std::string::npos);
  const std::string msg = read_error(path, 1024);
  EXPECT_NE(msg.find("truncated or damaged PNG"), std::string::npos) << msg;
}

TEST(Png, AnOutputPlaceThatRefusesIsBadInput) {
  EXPECT_THROW(write_png("/nonexistent-dir/x.png", Image(2, 2)), InputError);
}

}  // namespace
}  // namespace polywall::render::test
