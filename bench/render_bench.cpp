// Renderer figures for the paper's diamond scenario (1600 robots) at 1280x720 (issue 3):
//   render + readback frames/s (target >= 200), render + PNG encode frames/s, and a 300-frame video
//   against ffmpeg alone encoding the same 300 raw frames (target <= 1.2x).
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>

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
  RunResult run = simulate(scenario, Method::polygon_wall, RunOptions{.steps = {}, .save_every = kSaveEvery, .progress = {}});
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

// CPU seconds of finished children (ffmpeg): a busy machine stretches wall time, not this.
double children_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("polywall-bench-" + std::to_string(::getpid()) + "-" + name)).string();
}

void BM_RenderReadback(benchmark::State& state) {
  const Diamond& d = diamond();
  long long i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderer().snapshot(d.scene, 0, d.step(i++)).image.rgba.data());
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderReadback)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_RenderPng(benchmark::State& state) {
  const Diamond& d = diamond();
  const std::string path = temp_path("frame.png");
  long long i = 0;
  for (auto _ : state) render::write_png(path, renderer().snapshot(d.scene, 0, d.step(i++)).image, render::kPngFast);
  std::filesystem::remove(path);
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderPng)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// Rendering overlapped with the encode of the frame before, as `polywall render --video` does.
void BM_Video300(benchmark::State& state) {
  const Diamond& d = diamond();
  const std::string path = temp_path("video.mp4");
  const double cpu0 = children_cpu_seconds();
  for (auto _ : state) {
    render::VideoEncoder video(path, kWidth, kHeight);
    for (int k = 0; k < kVideoFrames; ++k) video.add(renderer().snapshot(d.scene, 0, d.step(k)).image);
    video.finish();
  }
  std::filesystem::remove(path);
  state.counters["ffmpeg_cpu_s"] = (children_cpu_seconds() - cpu0) / double(state.iterations());
}
BENCHMARK(BM_Video300)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

// The same 300 frames, rendered beforehand: what ffmpeg's encode alone costs.
void BM_FfmpegAlone300(benchmark::State& state) {
  const Diamond& d = diamond();
  std::vector<render::Image> frames;
  for (int k = 0; k < kVideoFrames; ++k) frames.push_back(renderer().snapshot(d.scene, 0, d.step(k)).image);
  const std::string path = temp_path("ffmpeg.mp4");
  const double cpu0 = children_cpu_seconds();
  for (auto _ : state) {
    render::VideoEncoder video(path, kWidth, kHeight);
    for (const auto& f : frames) video.add(f);
    video.finish();
  }
  std::filesystem::remove(path);
  state.counters["ffmpeg_cpu_s"] = (children_cpu_seconds() - cpu0) / double(state.iterations());
}
BENCHMARK(BM_FfmpegAlone300)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

}  // namespace
