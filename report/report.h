// `polywall report` as a library call: simulate every scenario with each of its methods, draw the
// figures (renderer) and plots (Cairo), and write DIR/index.html with its assets.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "report/html_page.h"
#include "sim/scenario.h"

namespace polywall::report {

struct ReportOptions {
  std::string out_dir = "out/report";
  bool self_contained = false;  // inline images as base64; the video stays a file in DIR/assets/
  bool video = true;            // the side-by-side video per scenario
  // About this many frames per video (fewer when the run is short): 200 frames of a 3000-step run is a
  // frame every 15 steps, smooth at 25 fps, and keeps rendering and encoding within `make report`'s budget.
  int video_frames = 200;
  int video_fps = 25;
  int threads = 0;  // for the simulation: 0 is one per core
  // Called now and then with (part, done, total), e.g. ("paper-diamond potential", 1200, 3000).
  std::function<void(const std::string&, long long, long long)> progress;
};

struct ReportSummary {
  std::string index_path;             // DIR/index.html
  PhaseTimes times;                   // writing index.html included
  std::vector<std::string> warnings;  // figures that could not be made (the page says so too)
};

// Throws InputError when DIR can't be written, RuntimeError when a write fails; a renderer failure is not
// fatal: the report is written without those figures and the failure is listed in warnings and on the page.
ReportSummary build_report(const std::vector<Scenario>& scenarios, const ReportOptions& options);

}  // namespace polywall::report
