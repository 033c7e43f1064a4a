// Video through ffmpeg: K frames in, K frames out, the size and yuv420p; ffmpeg's errors reported.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "render/video.h"
#include "tests/render/render_fixture.h"

namespace polywall::render::test {
namespace {

std::string run_output(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
  std::string out;
  char buf[256];
  while (p && std::fgets(buf, sizeof buf, p.get())) out += buf;
  return out;
}

std::string video_dir() {
  auto d = std::filesystem::temp_directory_path() / ("polywall-video-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

TEST(Video, FfprobeSeesEveryFrameTheSizeAndYuv420p) {
  if (find_program("ffmpeg").empty() || find_program("ffprobe").empty()) GTEST_SKIP() << "no ffmpeg";
  constexpr int kFrames = 12;
  Scenario s = small_scenario();
  RunResult run = small_run(Method::polygon_wall);
  Scene scene = make_scene(s, {&run});
  Renderer renderer(Backend::osmesa, 320, 240);
  std::string path = video_dir() + "/k.mp4";
  {
    VideoEncoder video(path, 320, 240, {.fps = 10});
    for (int k = 0; k < kFrames; ++k) video.add(renderer.snapshot(scene, 0, 5 * (k % 3)).image);
    EXPECT_FALSE(std::filesystem::exists(path)) << "the file appears only when finished";
    video.finish();
    EXPECT_EQ(video.frames(), kFrames);
  }
  std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                    "stream=nb_read_frames,width,height,pix_fmt,codec_name -of csv=p=0 '";
  cmd += path;
  cmd += "'";
  std::string probe = run_output(cmd);
  EXPECT_EQ(probe, "h264,320,240,yuv420p,12\n");
}

TEST(Video, OddSizesAreRefused) { EXPECT_THROW(VideoEncoder(video_dir() + "/odd.mp4", 321, 240), RenderError); }

TEST(Video, FfmpegErrorsComeWithTheTailOfItsStderr) {
  if (find_program("ffmpeg").empty()) GTEST_SKIP() << "no ffmpeg";
  std::string path = video_dir() + "/bad.mp4";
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
