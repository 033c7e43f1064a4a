// Renderer figures for the paper's diamond scenario (1600 robots) at 1280x720 (issue 3):
//   render + readback frames/s (target >= 200), render + PNG encode frames/s, and a 300-frame video
//   against ffmpeg alone encoding the same 300 raw frames (target <= 1.2x).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "render/png.h"
#include "render/render.h"
#include "render/video.h"
#include "sim/run.h"

namespace {

using namespace polywall;

constexpr int kWidth = 1280, kHeight = 720;
constexpr int kVideoFrames = 300;
constexpr int kSaveEvery = 10;  // 301 saved frames over the scenario's 3000 steps

// Simulated once for every benchmark of this file.
struct Diamond {
  Scenario scenario = load_scenario(POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json");
  RunResult run =
      simulate(scenario, Method::polygon_wall,
               RunOptions{.steps = {}, .save_every = kSaveEvery, .progress = {}, .sink = {}, .field = {}});
  render::Scene scene = render::make_scene(scenario, {&run});
  int step(long long i) const { return static_cast<int>(i % run.frames()) * kSaveEvery; }
};

const Diamond& diamond() {
  static const Diamond d;
  return d;
}

render::Renderer& renderer() {
  static render::Renderer r(render::Backend::osmesa, kWidth, kHeight);
  return r;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("polywall-bench-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

void BM_RenderReadback(benchmark::State& state) {
  const Diamond& d = diamond();
  long long i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(renderer().snapshot(d.scene, 0, d.step(i++)).image.rgba.data());
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderReadback)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_RenderPng(benchmark::State& state) {
  const Diamond& d = diamond();
  const std::string path = temp_path("frame.png");
  long long i = 0;
  for (auto _ : state)
    render::write_png(path, renderer().snapshot(d.scene, 0, d.step(i++)).image, render::kPngFast);
  std::filesystem::remove(path);
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderPng)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// A 300-frame video rendered while ffmpeg encodes, as `polywall render --video` does, beside
//  - ffmpeg alone: the ffmpeg command line encoding the same 300 RGBA frames from a file (with the
//    encoder settings of render/video.cpp), its own colour conversion included;
//  - encode alone: the same frames, rendered beforehand, through VideoEncoder (our conversion + pipe).
// They alternate, three times each, and the fastest of each counts: other work on the machine only
// ever adds time.
void BM_Video300VsFfmpegAlone(benchmark::State& state) {
  const Diamond& d = diamond();
  std::vector<render::Image> frames;
  for (int k = 0; k < kVideoFrames; ++k) frames.push_back(renderer().snapshot(d.scene, 0, d.step(k)).image);
  const std::string raw = temp_path("frames.rgba"), path = temp_path("video.mp4");
  {
    std::FILE* f = std::fopen(raw.c_str(), "wb");
    for (const auto& im : frames) std::fwrite(im.rgba.data(), 1, im.rgba.size(), f);
    std::fclose(f);
  }
  const std::string ffmpeg_cmd = fmt::format(
      "nice -n 5 ffmpeg -hide_banner -loglevel error -f rawvideo -pix_fmt rgba -s {}x{} -framerate 30 -i {} "
      "-an "
      "-vf scale=out_color_matrix=bt709:out_range=tv -colorspace bt709 -color_primaries bt709 -color_trc "
      "bt709 "
      "-c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p -movflags +faststart -f mp4 -y {}",
      kWidth, kHeight, raw, path);
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point t0) {
    return std::chrono::duration<double>(clock::now() - t0).count();
  };
  double video_s = 1e9, ffmpeg_s = 1e9, encode_s = 1e9;
  for (auto _ : state) {
    for (int round = 0; round < 3; ++round) {
      auto t0 = clock::now();
      if (std::system(ffmpeg_cmd.c_str()) != 0) state.SkipWithError("ffmpeg failed");
      ffmpeg_s = std::min(ffmpeg_s, seconds(t0));
      t0 = clock::now();
      {
        render::VideoEncoder video(path, kWidth, kHeight);
        for (const auto& f : frames) video.add(f);
        video.finish();
      }
      encode_s = std::min(encode_s, seconds(t0));
      t0 = clock::now();
      {
        render::VideoEncoder video(path, kWidth, kHeight);
        for (int k = 0; k < kVideoFrames; ++k) video.add(renderer().snapshot(d.scene, 0, d.step(k)).image);
        video.finish();
      }
      video_s = std::min(video_s, seconds(t0));
    }
  }
  std::filesystem::remove(path);
  std::filesystem::remove(raw);
  state.counters["video_s"] = video_s;
  state.counters["ffmpeg_alone_s"] = ffmpeg_s;
  state.counters["encode_alone_s"] = encode_s;
  state.counters["ratio_to_ffmpeg"] = video_s / ffmpeg_s;
  state.counters["ratio_to_encode"] = video_s / encode_s;
}
BENCHMARK(BM_Video300VsFfmpegAlone)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
