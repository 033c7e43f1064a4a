// Pixel tests through the sidecar transform: robots, the tracked robot, obstacles and background
// are where the sidecar says, in the colours of render/style.h, on both backends.
#include <nlohmann/json.hpp>

#include "tests/render/render_fixture.h"

namespace polywall::render::test {
namespace {

class Pixels : public BackendTest {};

TEST_P(Pixels, SnapshotShowsRobotsObstaclesTrackedAndBackground) {
  Scenario s = small_scenario();
  RunResult run = small_run(Method::polygon_wall);
  Scene scene = make_scene(s, {&run});
  const int step = 5;
  Frame f = renderer_->snapshot(scene, 0, step);
  ASSERT_EQ(f.image.width, 320);
  ASSERT_EQ(f.image.height, 240);
  auto side = nlohmann::json::parse(sidecar_json(f));
  EXPECT_EQ(side["scenario"], "render-test");
  EXPECT_EQ(side["method"], "polygon_wall");
  EXPECT_EQ(side["step"], step);
  Camera c = camera_from_json(side["transform"]);

  auto p = run.positions_at(step);
  for (int id = 1; id <= run.robots(); ++id) {
    Rgba expected = id == 5 ? kTracked : kRobot;
    EXPECT_TRUE(colour_near(pixel_at(f.image, c, p.col(id - 1)), expected)) << "robot " << id;
  }
  // Inside the square, near each corner and at its centre; the circle's centre and near its rim.
  for (Eigen::Vector2d q : {Eigen::Vector2d(6, 1), Eigen::Vector2d(5.3, 0.3), Eigen::Vector2d(6.7, 1.7),
                            Eigen::Vector2d(6, 5), Eigen::Vector2d(6.7, 5), Eigen::Vector2d(6, 4.3)})
    EXPECT_TRUE(colour_near(pixel_at(f.image, c, q), kObstacleFill))
        << "inside obstacle at " << q.transpose();
  EXPECT_TRUE(colour_near(pixel_at(f.image, c, {2.5, 5.5}), kBackground)) << "far from everything";
}

TEST_P(Pixels, MinimumRadiusKeepsAZoomedOutSwarmVisible) {
  Scenario s = small_scenario();
  s.view = ViewDef{-500, 500, -500, 500};  // about 0.2 px per world unit: r = 0.1 would vanish
  RunResult run = small_run(Method::potential, 0);
  Frame f = renderer_->snapshot(make_scene(s, {&run}), 0, 0);
  Camera c = camera_from_json(nlohmann::json::parse(sidecar_json(f))["transform"]);
  Eigen::Vector2d px = c.to_pixel({-200, -200});  // 40 px from the swarm and its label
  int x = int(std::floor(px.x())), y = int(std::floor(px.y()));
  EXPECT_TRUE(colour_near(f.image.at(x, y), kBackground));
  Eigen::Vector2d robot = c.to_pixel(run.positions_at(0).col(0));
  // A pixel 1.5 px from the centre lies within the 2 px minimum radius.
  EXPECT_FALSE(
      colour_near(f.image.at(int(std::floor(robot.x() - 1.5)), int(std::floor(robot.y()))), kBackground));
}

TEST_P(Pixels, SameInputGivesSameBytes) {
  Scenario s = small_scenario();
  RunResult run = small_run(Method::polygon_wall);
  Scene scene = make_scene(s, {&run});
  Frame a = renderer_->snapshot(scene, 0, 10);
  Frame b = renderer_->snapshot(scene, 0, 10);
  EXPECT_EQ(a.image.rgba, b.image.rgba);
}

TEST_P(Pixels, TrajectoriesDrawTrackedPathsUnderObstacles) {
  Scenario s = small_scenario();
  RunResult run = small_run(Method::polygon_wall, 3);  // robots end at x + 6: their paths cross the square
  Frame f = renderer_->trajectories(make_scene(s, {&run}), 0);
  auto side = nlohmann::json::parse(sidecar_json(f));
  EXPECT_EQ(side["kind"], "trajectories");
  EXPECT_EQ(side["step"], 10);
  Camera c = camera_from_json(side["transform"]);
  // Robot 5 runs from (1, 1) to (7, 1): its path shows in the tracked colour before the square and is
  // hidden by the square, which is drawn on top.
  EXPECT_TRUE(colour_near(pixel_at(f.image, c, {2.5, 1}), kTracked));
  EXPECT_TRUE(colour_near(pixel_at(f.image, c, {6, 1}), kObstacleFill));
  // Robot 1 runs along y = 0 from x = 0: a thin light path.
  EXPECT_TRUE(colour_near(pixel_at(f.image, c, {2.5, 0}), kPath, 40));
  EXPECT_TRUE(colour_near(pixel_at(f.image, c, {2.5, 5.5}), kBackground));
}

TEST_P(Pixels, SideBySideHasOnePanelPerMethod) {
  Scenario s = small_scenario();
  RunResult a = small_run(Method::potential), b = small_run(Method::polygon_wall, 1);
  Frame f = renderer_->side_by_side(make_scene(s, {&a, &b}), 5);
  auto side = nlohmann::json::parse(sidecar_json(f));
  ASSERT_EQ(side["panels"].size(), 2u);
  EXPECT_EQ(side["panels"][0]["method"], "potential");
  EXPECT_EQ(side["panels"][1]["method"], "polygon_wall");
  const RunResult* runs[] = {&a, &b};
  for (int k = 0; k < 2; ++k) {
    Camera c = camera_from_json(side["panels"][k]["transform"]);
    auto p = runs[k]->positions_at(5);
    EXPECT_TRUE(colour_near(pixel_at(f.image, c, p.col(0)), kRobot)) << "panel " << k;
    EXPECT_TRUE(colour_near(pixel_at(f.image, c, p.col(4)), kTracked)) << "panel " << k;
  }
}

TEST_P(Pixels, StripStacksOnePanelPerStep) {
  Scenario s = small_scenario();
  RunResult run = small_run(Method::polygon_wall);
  Frame f = renderer_->strip(make_scene(s, {&run}), 0, {0, 5, 10});
  auto side = nlohmann::json::parse(sidecar_json(f));
  ASSERT_EQ(side["panels"].size(), 3u);
  EXPECT_EQ(f.image.width, 320);
  EXPECT_EQ(f.image.height % 3, 0);
  for (int k = 0; k < 3; ++k) {
    Camera c = camera_from_json(side["panels"][k]["transform"]);
    EXPECT_EQ(side["panels"][k]["step"], 5 * k);
    EXPECT_GE(c.top, k * f.image.height / 3);
    EXPECT_TRUE(colour_near(pixel_at(f.image, c, run.positions_at(5 * k).col(4)), kTracked)) << "panel " << k;
  }
}

TEST_P(Pixels, RejectsAStepThatWasNotSaved) {
  Scenario s = small_scenario();
  RunResult run = small_run(Method::polygon_wall);
  Scene scene = make_scene(s, {&run});
  EXPECT_THROW(renderer_->snapshot(scene, 0, 3), RenderError);
  EXPECT_THROW(renderer_->snapshot(scene, 0, 15), RenderError);
  EXPECT_THROW(renderer_->snapshot(scene, 1, 5), RenderError);
}

// Two renderers of one backend at once, and one of them closed: the other keeps drawing the same pixels
// (EGL's display is the process's, shared by every context: closing one must not terminate it).
TEST_P(Pixels, ClosingOneRendererLeavesAnotherOfItsBackendDrawing) {
  Scenario s = small_scenario();
  RunResult run = small_run(Method::polygon_wall);
  Scene scene = make_scene(s, {&run});
  const Frame before = renderer_->snapshot(scene, 0, 5);
  auto other = std::make_unique<Renderer>(GetParam(), 160, 120);
  other.reset();
  EXPECT_EQ(renderer_->snapshot(scene, 0, 5).image.rgba, before.image.rgba);
}

TEST(Renderers, TwoBackendsInOneProcessTakeTurns) {
  ::unsetenv("DISPLAY");
  Scenario s = small_scenario();
  RunResult run = small_run(Method::polygon_wall);
  Scene scene = make_scene(s, {&run});
  auto a = std::make_unique<Renderer>(Backend::osmesa, 160, 120);
  Frame first = a->snapshot(scene, 0, 5);
  std::unique_ptr<Renderer> b;
  try {
    b = std::make_unique<Renderer>(Backend::egl, 160, 120);
  } catch (const RenderError& e) {
    GTEST_SKIP() << "no EGL context here: " << e.what();
  }
  Frame other = b->snapshot(scene, 0, 5);
  EXPECT_EQ(a->snapshot(scene, 0, 5).image.rgba, first.image.rgba)
      << "a renderer makes its own context current";
  a.reset();  // while b's context is the current one
  EXPECT_EQ(b->snapshot(scene, 0, 5).image.rgba, other.image.rgba);
  a = std::make_unique<Renderer>(Backend::osmesa, 160, 120);
  b.reset();  // while a's context is the current one
  EXPECT_EQ(a->snapshot(scene, 0, 5).image.rgba, first.image.rgba);
}

INSTANTIATE_TEST_SUITE_P(Backends, Pixels, ::testing::Values(Backend::osmesa, Backend::egl), backend_label);

}  // namespace
}  // namespace polywall::render::test
