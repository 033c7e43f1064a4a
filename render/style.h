// Colours and sizes of every image, in one place so tests and annotations can rely on them.
#pragma once

#include <iterator>

#include "render/image.h"
#include "scenario/scenario.h"

namespace polywall::render {

inline constexpr Rgba kBackground{255, 255, 255, 255};
inline constexpr Rgba kRobot{31, 86, 160, 255};    // every robot of a snapshot
inline constexpr Rgba kTracked{214, 39, 40, 255};  // tracked robots and their paths
inline constexpr Rgba kObstacleFill{176, 176, 176, 255};
inline constexpr Rgba kObstacleOutline{64, 64, 64, 255};
inline constexpr Rgba kPath{178, 196, 222, 255};           // every robot's path, thin and light
inline constexpr Rgba kFieldBent{70, 150, 230, 255};       // --field: an arrow where the field bends the pull
inline constexpr Rgba kFieldStraight{215, 215, 215, 255};  // --field: an arrow where the pull is straight
inline constexpr Rgba kFieldHeld{255, 236, 200, 255};      // --field: nodes where the straight pull is held
inline constexpr double kFieldArrowSpacingPx = 22;         // --field: the arrow grid's pitch
inline constexpr double kFieldArrowWidthPx = 1.2;
inline constexpr Rgba kFrame{120, 120, 120, 255};  // plot frame and ticks
inline constexpr Rgba kText{20, 20, 20, 255};
// Zoom panels: each tracked robot its own colour, in scenario.tracked order (the first is kTracked), and
// each method its own where runs share a panel (the report's page colours their names alike).
inline constexpr Rgba kTrackedPalette[] = {
    {214, 39, 40, 255}, {44, 160, 44, 255}, {148, 103, 189, 255}, {255, 127, 14, 255}, {23, 190, 207, 255}};
inline constexpr Rgba kPotentialColour{154, 100, 0, 255};
inline constexpr Rgba kPolygonWallColour{0, 114, 178, 255};
// ORCA: Okabe-Ito bluish green, apart from both paper methods.
inline constexpr Rgba kOrcaColour{0, 158, 115, 255};
// A scenario's named contenders where runs share a panel, in their order: Okabe & Ito's palette (yellow
// left out, it vanishes on white), the first its blue. The report's plots and page take the same.
inline constexpr Rgba kContenderPalette[] = {{0, 114, 178, 255},   {213, 94, 0, 255},  {0, 158, 115, 255},
                                             {204, 121, 167, 255}, {230, 159, 0, 255}, {86, 180, 233, 255},
                                             {0, 0, 0, 255}};
// Run `index` of `runs`' colour: the palette's by its place when the scenario names its contenders, else
// its method's, as a scenario without contenders always had.
inline Rgba run_colour(bool named_contenders, Method method, size_t index) {
  if (named_contenders) return kContenderPalette[index % std::size(kContenderPalette)];
  return method == Method::potential ? kPotentialColour
         : method == Method::orca    ? kOrcaColour
                                     : kPolygonWallColour;
}

// A grid keeps each run's zoom panel beside the full ones up to this many runs (the two methods, or three
// contenders); past it they form a second block below, so the grid stays as wide as the page.
inline constexpr int kMaxGridBesideZoom = 3;

// Robots are discs of their radius r, but never below this many pixels of radius, so a swarm stays
// visible when zoomed out.
inline constexpr double kMinRobotRadiusPx = 2.0;
// Tracked robots are drawn larger so they stand out in a dense swarm.
inline constexpr double kMinTrackedRadiusPx = 4.0;
inline constexpr double kPathWidthPx = 1.0;
inline constexpr double kTrackedPathWidthPx = 3.0;
inline constexpr double kOutlineWidthPx = 1.5;
// A zoom panel's tracked path: its width, the radius of its plot points, and about how many points a
// whole run's path holds.
inline constexpr double kZoomPathWidthPx = 2.0;
inline constexpr double kPlotPointPx = 2.5;
inline constexpr int kPlotPointsPerRun = 60;
// The default view leaves this share of the swarm's extent (and at least kViewMarginMin world units)
// free on every side.
inline constexpr double kViewMargin = 0.04;
inline constexpr double kViewMarginMin = 1.0;
// Paths drop vertices closer than this to the last one kept: invisible, and a 3000-step path of a
// slow robot otherwise costs thousands of sub-pixel segments.
inline constexpr double kPathDecimatePx = 0.5;

}  // namespace polywall::render
