// Many contenders in the grid and the zoomed overlay: past three runs the zoom panels form a second
// block under the full panels (as wide as them), the overlay wraps into two rows, every panel is named
// after its contender, and the shared panel draws each contender in the palette's colour by its place.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <nlohmann/json.hpp>

#include "render/layout.h"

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

std::vector<const RunResult*> pointers(const std::vector<RunResult>& runs) {
  std::vector<const RunResult*> ptrs;
  for (const RunResult& r : runs) ptrs.push_back(&r);
  return ptrs;
}

TEST_P(ContendersGrid, PastThreeTheZoomPanelsGoBelow) {
  Scenario s = small_scenario();
  s.named_contenders = true;
  for (int n : {3, 4}) {
    SCOPED_TRACE(n);
    const std::vector<RunResult> runs = named_runs(n);
    const Frame f = renderer_->grid(make_scene(s, pointers(runs)), {0, 10});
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

// The columns of a full panel's title band (from the image's top to its plot) that hold any ink.
std::vector<int> inked_columns(const Frame& f, const Camera& c) {
  std::vector<int> out;
  for (int x = 0; x < f.image.width; ++x) {
    if (x < c.left - 1 || x >= c.left + c.width + 8) continue;
    for (int y = 0; y < c.top - 3; ++y)
      if (!colour_near(f.image.at(x, y), kBackground)) {
        out.push_back(x);
        break;
      }
  }
  return out;
}

// A long contender name in a grid of five (each panel a fifth of the report's 1280 px) keeps clear of
// its panel's scale bar: set smaller beside it, or in a band of its own without it. The bar's ink is
// where a one-letter name's panel has ink past its name.
TEST_P(ContendersGrid, ALongNameKeepsClearOfTheScaleBar) {
  open_renderer(1280, 720);  // each panel a fifth or sixth of the report's frame
  if (IsSkipped()) return;
  Scenario s = small_scenario();
  s.named_contenders = true;
  const auto grid_with = [&](const std::string& name) {
    std::vector<RunResult> runs = named_runs(5);
    for (RunResult& r : runs) r.contender = name;
    return renderer_->grid(make_scene(s, pointers(runs)), {0, 10});
  };
  const Frame ref = grid_with("x"), named = grid_with("potential-mps-safe");
  const Camera c = camera_from_json(nlohmann::json::parse(sidecar_json(named))["panels"][0]["transform"]);
  const std::vector<int> ref_ink = inked_columns(ref, c), ink = inked_columns(named, c);
  ASSERT_FALSE(ref_ink.empty());
  const double font = render::font_px_for(1280, 720);
  std::vector<int> bar;  // past the one-letter name: the scale bar and its label
  for (int x : ref_ink)
    if (x > c.left + font) bar.push_back(x);
  ASSERT_FALSE(bar.empty()) << "the reference panel has its scale bar";
  const bool bar_kept = std::includes(ink.begin(), ink.end(), bar.begin(), bar.end());
  std::vector<int> title;
  std::set_difference(ink.begin(), ink.end(), bar.begin(), bar.end(), std::back_inserter(title));
  ASSERT_FALSE(title.empty());
  if (bar_kept) {
    EXPECT_LE(title.back() + 0.4 * font, bar.front()) << "the title ends clear of the bar's label";
  } else {
    EXPECT_LE(title.back(), c.left + c.width + 8) << "alone in its band, the title stays in its panel";
  }
  // A short name is drawn as before, beside the bar at full size.
  const std::vector<int> short_ink = inked_columns(grid_with("pw"), c);
  EXPECT_TRUE(std::includes(short_ink.begin(), short_ink.end(), bar.begin(), bar.end()));
}

// The same fit in a side-by-side frame of six (render --side-by-side, the report's video): a long name in
// the first panel is set smaller or takes the band alone, so it stays in its panel and leaves the gap
// before the next panel's title blank, as a short name does.
TEST_P(ContendersGrid, ALongNameStaysInItsSideBySidePanel) {
  open_renderer(1280, 720);  // each panel a fifth or sixth of the report's frame
  if (IsSkipped()) return;
  Scenario s = small_scenario();
  s.named_contenders = true;
  const auto frame_with = [&](const std::string& first) {
    std::vector<RunResult> runs = named_runs(6);
    runs[0].contender = first;
    return renderer_->side_by_side(make_scene(s, pointers(runs)), 10);
  };
  for (const std::string name : {"c0", "pw-mps-safe-guided-and-a-name-of-forty-c"}) {
    SCOPED_TRACE(name);
    const Frame f = frame_with(name);
    const nlohmann::json panels = nlohmann::json::parse(sidecar_json(f))["panels"];
    ASSERT_EQ(panels.size(), 6u);
    const Camera first = camera_from_json(panels[0]["transform"]),
                 next = camera_from_json(panels[1]["transform"]);
    // In the title band, between the first plot's right edge (and its frame) and the next's, above the
    // next panel's top tick label (it reaches about half a font height above its plot).
    const int band = std::min(first.top, next.top) - 3 - static_cast<int>(0.6 * font_px_for(1280, 720));
    int inked = 0;
    for (int x = first.left + first.width + 8; x < next.left - 1; ++x)
      for (int y = 0; y < band; ++y) inked += colour_near(f.image.at(x, y), kBackground) ? 0 : 1;
    EXPECT_EQ(inked, 0);
  }
}

TEST_P(ContendersGrid, TheSharedPanelColoursEachContenderByItsPlace) {
  Scenario s = small_scenario();
  s.named_contenders = true;
  const std::vector<RunResult> runs = named_runs(5);
  const Frame f = renderer_->trajectories_zoom(make_scene(s, pointers(runs)));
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
