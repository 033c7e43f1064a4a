// The report page: every scenario's header, tables, verdict, figures and video, then the phase times.
// Valid HTML5 with the styles inline; nothing is fetched from the network, so it works from file://.
#pragma once

#include <string>
#include <vector>

#include "report/phase_times.h"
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

// A section made elsewhere, such as a sweep's robustness section: its anchor, its entry in the page's
// contents, and its HTML (a whole <section>).
struct RawSection {
  std::string id, title, html;
};

// One <figure>: the image (a link to itself when it is a file), its caption and its SVG link.
std::string figure_html(const Figure& f);

// The id of the i-th (0-based) scenario's section: "scenario-1", ...
std::string section_anchor(size_t index);

// With more than one scenario, the page opens with the summary table (report/html_summary.h). `more`
// follows the scenarios' sections; `scripts` goes last in the body (player_script()).
std::string html_page(const std::vector<ScenarioSection>& sections, const PhaseTimes& times,
                      const std::vector<RawSection>& more = {}, const std::string& scripts = "");

}  // namespace polywall::report
