// Video through ffmpeg: K frames in, K frames out, the size and yuv420p; ffmpeg's errors reported.
#include <cstring>
#include <filesystem>

#include "render/video.h"
#include "render/yuv.h"
#include "tests/common/process.h"
#include "tests/render/render_fixture.h"

namespace polywall::render::test {
namespace {

TEST(Video, FfprobeSeesEveryFrameTheSizeAndYuv420p) {
  // ffmpeg is a real component of these tests (make test installs it): without it they fail, never skip.
  ASSERT_FALSE(find_program("ffmpeg").empty() || find_program("ffprobe").empty())
      << "ffmpeg or ffprobe is not on PATH";
  constexpr int kFrames = 12;
  Scenario s = small_scenario();
  RunResult run = small_run(Method::polygon_wall);
  Scene scene = make_scene(s, {&run});
  Renderer renderer(Backend::osmesa, 320, 240);
  std::string path = temp_dir() + "/k.mp4";
  {
    VideoEncoder video(path, 320, 240, {.fps = 10});
    for (int k = 0; k < kFrames; ++k) video.add(renderer.snapshot(scene, 0, 5 * (k % 3)).image);
    EXPECT_FALSE(std::filesystem::exists(path)) << "the file appears only when finished";
    video.finish();
    EXPECT_EQ(video.frames(), kFrames);
  }
  const polywall::testing::ProcessResult probe = polywall::testing::run_process(
      {"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
       "stream=nb_read_frames,width,height,pix_fmt,codec_name", "-of", "csv=p=0", path});
  EXPECT_EQ(probe.out, "h264,320,240,yuv420p,12\n") << probe.err;
}

TEST(Video, Bt709LimitedRangeOfKnownColours) {
  struct Case {
    Rgba rgb;
    int y, cb, cr;
  } cases[] = {{{255, 255, 255, 255}, 235, 128, 128},
               {{0, 0, 0, 255}, 16, 128, 128},
               {{255, 0, 0, 255}, 63, 102, 240},
               {{0, 0, 255, 255}, 32, 240, 118}};
  constexpr int kLevels = 1;  // integer coefficients round the exact matrix by up to a level
  for (const Case& c : cases) {
    Image img(4, 2);
    for (int i = 0; i < 8; ++i) std::memcpy(&img.rgba[4 * i], &c.rgb, 4);
    std::vector<std::uint8_t> yuv;
    rgba_to_yuv420(img, yuv);
    ASSERT_EQ(yuv.size(), 8u + 2u + 2u);
    EXPECT_NEAR(yuv[0], c.y, kLevels) << int(c.rgb.r) << "," << int(c.rgb.g) << "," << int(c.rgb.b);
    EXPECT_NEAR(yuv[8], c.cb, kLevels);
    EXPECT_NEAR(yuv[10], c.cr, kLevels);
  }
}

TEST(Video, OddSizesAreRefused) {
  EXPECT_THROW(VideoEncoder(temp_dir() + "/odd.mp4", 321, 240), RenderError);
}

TEST(Video, FfmpegErrorsComeWithTheTailOfItsStderr) {
  ASSERT_FALSE(find_program("ffmpeg").empty()) << "ffmpeg is not on PATH";
  std::string path = temp_dir() + "/bad.mp4";
  try {
    VideoEncoder video(path, 32, 32, {.fps = 10, .preset = "no-such-preset"});
    video.add(Image(32, 32));
    video.finish();
    FAIL() << "no error";
  } catch (const RenderError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("ffmpeg said"), std::string::npos) << what;
    EXPECT_NE(what.find("no-such-preset"), std::string::npos) << what;
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Video, FindProgramLooksOnPath) {
  EXPECT_EQ(find_program("polywall-no-such-program"), "");
  EXPECT_NE(find_program("sh"), "");
}

}  // namespace
}  // namespace polywall::render::test
