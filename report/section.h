// What a scenario's section of the report holds (its figures, its runs in column order), apart from the
// page that lays it out (report/html_page.h), so that the page and the summary across sections
// (report/html_summary.h) both read it and neither includes the other.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall::report {

// A part of a figure that leads somewhere (a heat map's cell to its run's player), in fractions of the
// image's width and height from its top-left corner.
struct FigureLink {
  double x = 0, y = 0, w = 0, h = 0;
  std::string href, title;
};

struct Figure {
  std::string src;                // what <img src> holds: a relative path or a data: URL
  std::string svg_href;           // the same figure as SVG, "" when there is none
  std::string alt;                // plain text
  std::string caption;            // plain text
  int width = 0, height = 0;      // CSS px, so the page lays out before images load
  std::vector<FigureLink> links;  // over the image; none: the image links to itself
};

// At most this many contenders side by side in a section: six columns still read on a 1400-pixel page.
inline constexpr size_t kMaxContendersShown = 6;

struct ScenarioSection {
  const Scenario* scenario = nullptr;
  std::vector<const RunResult*> runs;          // in column order
  std::vector<Figure> strips;                  // Fig. 6, one per run, shown one above the other
  std::vector<Figure> grid;                    // the snapshots as one grid (zoom_figures.h), when drawn
  std::vector<Figure> pressure_strips;         // mps only: one strip of robots coloured by pressure
  std::vector<Figure> correction_strips;       // safety filter only: a strip per run, by its correction
  std::vector<Figure> overlays;                // trajectory overlays, side by side
  std::vector<Figure> overlay_zoom;            // the overlays zoomed on the obstacles, when drawn
  std::string player_html;                     // the in-page player (player_data.h), "" without one
  std::vector<std::vector<Figure>> distances;  // per tracked robot, one per run, side by side
  std::vector<Figure> comparisons;             // both methods on one axis
  std::string video_href;                      // "" without video
  int video_width = 0, video_height = 0;
  std::vector<std::string> notes;  // plain-text problems met making the figures (shown in the section)
  // The scenario's contenders left out of the section (past report::kMaxContendersShown, or not picked by
  // --contenders), named on the page.
  std::vector<std::string> hidden;
};

// The id of the i-th (0-based) scenario's section: "scenario-1", ...
inline std::string section_anchor(size_t index) { return "scenario-" + std::to_string(index + 1); }

}  // namespace polywall::report
