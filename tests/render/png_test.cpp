// PNG write and read back: the bytes survive, the sidecar sits beside the image, errors name the file.
#include <filesystem>
#include <fstream>

#include "render/output_file.h"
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

TEST(Png, AnOutputPlaceThatRefusesIsBadInput) {
  EXPECT_THROW(write_png("/nonexistent-dir/x.png", Image(2, 2)), InputError);
}

}  // namespace
}  // namespace polywall::render::test
