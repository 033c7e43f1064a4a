// Many contenders in the grid and the zoomed overlay: past three runs the zoom panels form a second
// block under the full panels (as wide as them), the overlay wraps into two rows, every panel is named
// after its contender, and the shared panel draws each contender in the palette's colour by its place.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "tests/render/render_fixture.h"

namespace polywall::render::test {
namespace {

class ContendersGrid : public BackendTest {};

// `n` runs of the small scenario, named as contenders c0, c1, ..., each shifted up by 0.6 from the last.
std::vector<RunResult> named_runs(int n) {
  std::vector<RunResult> runs;
  for (int i = 0; i < n; ++i) {
    runs.push_back(small_run(Method::polygon_wall, 2.0));  // far enough to cross into the zoom
    // Each contender's swarm a little higher, so no path hides another's.
    Eigen::MatrixXd frames(18, 3);
    for (int f = 0; f < 3; ++f) frames.col(f) = runs.back().trajectory.frame(f).reshaped();
    for (int r = 1; r < 18; r += 2) frames.row(r).array() += 0.6 * i;
    runs.back().trajectory = Trajectory(std::move(frames));
    runs.back().contender = fmt::format("c{}", i);
  }
  return runs;
}

TEST_P(ContendersGrid, PastThreeTheZoomPanelsGoBelow) {
  Scenario s = small_scenario();
  s.named_contenders = true;
  for (int n : {3, 4}) {
    SCOPED_TRACE(n);
    std::vector<RunResult> runs = named_runs(n);
    std::vector<const RunResult*> ptrs;
    for (const RunResult& r : runs) ptrs.push_back(&r);
    const Frame f = renderer_->grid(make_scene(s, ptrs), {0, 10});
    const nlohmann::json side = nlohmann::json::parse(sidecar_json(f));
    const auto& panels = side["panels"];
    ASSERT_EQ(panels.size(), size_t(2 * 2 * n));  // two rows, a full and a zoom panel per run
    const int full_w = 320 / std::max(n, 2);
    // Row 0: the full panels, then the zoom panels (sidecar order).
    const Camera last_full = camera_from_json(panels[size_t(n - 1)]["transform"]);
    const Camera first_zoom = camera_from_json(panels[size_t(n)]["transform"]);
    EXPECT_EQ(panels[size_t(n)]["method"], "c0");
    if (n <= kMaxGridBesideZoom) {
      EXPECT_GE(first_zoom.left, last_full.left + last_full.width) << "beside";
      EXPECT_GT(f.image.width, n * full_w);
    } else {
      EXPECT_LT(first_zoom.left, full_w) << "under the first column";
      EXPECT_GE(first_zoom.top, 2 * (last_full.top + last_full.height) - last_full.top) << "below both rows";
      EXPECT_EQ(f.image.width, n * full_w);
    }
  }
}

TEST_P(ContendersGrid, TheSharedPanelColoursEachContenderByItsPlace) {
  Scenario s = small_scenario();
  s.named_contenders = true;
  std::vector<RunResult> runs = named_runs(5);
  std::vector<const RunResult*> ptrs;
  for (const RunResult& r : runs) ptrs.push_back(&r);
  const Frame f = renderer_->trajectories_zoom(make_scene(s, ptrs));
  const nlohmann::json side = nlohmann::json::parse(sidecar_json(f));
  ASSERT_EQ(side["panels"].size(), 6u);
  // Six panels in two rows of three.
  const Camera first = camera_from_json(side["panels"][0]["transform"]);
  const Camera fourth = camera_from_json(side["panels"][3]["transform"]);
  EXPECT_GT(fourth.top, first.top);
  EXPECT_EQ(side["panels"][4]["method"], "c4");
  // The last panel holds every contender's tracked path, contender k in kContenderPalette[k].
  const Camera shared = camera_from_json(side["panels"][5]["transform"]);
  for (int k = 0; k < 5; ++k) {
    int found = 0;
    for (int y = shared.top; y < shared.top + shared.height; ++y)
      for (int x = shared.left; x < shared.left + shared.width; ++x)
        found += colour_near(f.image.at(x, y), kContenderPalette[k]) ? 1 : 0;
    EXPECT_GT(found, 0) << "contender " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, ContendersGrid, ::testing::Values(Backend::osmesa, Backend::egl),
                         backend_label);

}  // namespace
}  // namespace polywall::render::test
