// A small hand-made scenario and run for render tests: 3 x 3 robots, a square and a circle obstacle,
// robot 5 tracked. Known positions make known pixels.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "render/render.h"
#include "render/style.h"
#include "tests/common/test_scenario.h"

namespace polywall::render::test {

// llvmpipe may move a channel by a level between CPUs; colours within this many levels match.
inline constexpr int kChannelTolerance = 2;

inline ::testing::AssertionResult colour_near(Rgba actual, Rgba expected, int tol = kChannelTolerance) {
  auto d = [](int a, int b) { return std::abs(a - b); };
  if (d(actual.r, expected.r) <= tol && d(actual.g, expected.g) <= tol && d(actual.b, expected.b) <= tol &&
      d(actual.a, expected.a) <= tol)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "colour (" << int(actual.r) << ", " << int(actual.g) << ", " << int(actual.b) << ", "
         << int(actual.a) << ") is not (" << int(expected.r) << ", " << int(expected.g) << ", "
         << int(expected.b) << ", " << int(expected.a) << ") within " << tol;
}

inline Scenario small_scenario() {
  return polywall::testing::test_scenario(R"({
    "name": "render-test", "steps": 10, "swarm": {"rows": 3, "cols": 3, "robot_radius": 0.1},
    "obstacles": [
      {"name": "square", "type": "polygon", "vertices": [[5, 0], [7, 0], [7, 2], [5, 2]], "center": [6, 1],
       "size": 1.4},
      {"name": "circle", "type": "circle", "center": [6, 5], "radius": 1, "size": 1}],
    "tracked": [5], "snapshots": [0, 5, 10]})");
}

// Robot id (1-based) = 3 * column + row + 1 on a unit grid at the origin; each saved frame (every 5
// steps) moves the swarm by `shift` along x.
inline RunResult small_run(Method method, double shift = 0.5) {
  RunResult r;
  r.method = method;
  r.steps = 10;
  r.save_every = 5;
  Eigen::MatrixXd frames(18, 3);
  for (int f = 0; f < 3; ++f)
    for (int i = 0; i < 9; ++i) {
      frames(2 * i, f) = (i / 3) + f * shift;
      frames(2 * i + 1, f) = i % 3;
    }
  r.trajectory = Trajectory(std::move(frames));
  return r;
}

// Camera of a sidecar transform, read back the way a user would.
inline Camera camera_from_json(const nlohmann::json& t) {
  Camera c;
  c.scale = t.at("scale");
  c.x0 = t.at("x0");
  c.y1 = t.at("y1");
  c.left = t.at("left");
  c.top = t.at("top");
  c.width = t.at("width");
  c.height = t.at("height");
  return c;
}

// The pixel that holds world point p, under a sidecar's transform.
inline Rgba pixel_at(const Image& image, const Camera& c, const Eigen::Vector2d& p) {
  Eigen::Vector2d px = c.to_pixel(p);
  return image.at(static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y())));
}

// A folder of this test process's files, removed when the process ends.
inline const std::string& temp_dir() {
  struct Dir {
    std::string path;
    ~Dir() { std::filesystem::remove_all(path); }
  };
  static const Dir d{[] {
    std::string name = "polywall-render-test-";  // appended, not operator+: GCC 12's -Wrestrict misfires
    name += std::to_string(::getpid());
    auto p = std::filesystem::temp_directory_path() / name;
    std::filesystem::create_directories(p);
    return p.string();
  }()};
  return d.path;
}

// Both backends; EGL is skipped where it cannot make a context.
class BackendTest : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    // The renderer must need no display at all.
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    open_renderer(320, 240);
  }
  // renderer_ of width x height; skips the test only where EGL cannot make a context (callers outside
  // SetUp return when IsSkipped()). OSMesa must always start: its failure fails the test.
  void open_renderer(int width, int height) {
    try {
      renderer_ = std::make_unique<Renderer>(GetParam(), width, height);
    } catch (const RenderError& e) {
      if (GetParam() == Backend::egl) GTEST_SKIP() << "no EGL context here: " << e.what();
      throw;
    }
  }
  std::unique_ptr<Renderer> renderer_;
};

inline std::string backend_label(const ::testing::TestParamInfo<Backend>& info) {
  return backend_name(info.param);
}

}  // namespace polywall::render::test
