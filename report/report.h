// `polywall report` as a library call: simulate every scenario with each of its methods (or reuse the
// runs `polywall run` left, through the run store), draw the
// figures (renderer) and plots (Cairo), and write DIR/index.html with its assets.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "report/html_page.h"
#include "scenario/scenario.h"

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
  // Where `polywall run` left runs to reuse: a scenario's are in RUNS/<name>/ (run's default folder is
  // out/<name>). Runs of the same scenario (same hash) that hold every step drawn are not simulated again.
  std::string runs_dir = "out";
  // The contenders each scenario's section shows, by name, in this order; a scenario that has none of
  // them shows its first kMaxContendersShown. Empty: those first ones of every scenario.
  std::vector<std::string> contenders;
  // Folders written by `polywall sweep`: a robustness section each, after the scenarios' sections.
  std::vector<std::string> sweep_dirs;
  // Called now and then with (part, done, total), e.g. ("paper-diamond potential", 1200, 3000).
  std::function<void(const std::string&, long long, long long)> progress;
};

struct ReportSummary {
  std::string index_path;             // DIR/index.html
  PhaseTimes times;                   // writing index.html included
  std::vector<std::string> warnings;  // figures that could not be made (the page says so too)
  std::vector<std::string> reused;    // "NAME: reused the potential and polygon_wall runs in DIR"
};

// Throws InputError when DIR can't be written or a sweep folder can't be read (SweepDataError, before any
// simulation starts), RuntimeError when a write fails; a renderer failure is not fatal: the report is
// written without those figures and the failure is listed in warnings and on the page.
ReportSummary build_report(const std::vector<Scenario>& scenarios, const ReportOptions& options);

// The report of one sweep alone, for `polywall sweep --report`: DIR/plan.json and DIR/results.csv as a
// robustness section, written to options.out_dir (options.sweep_dirs is ignored). Nothing is simulated.
ReportSummary build_sweep_report(const std::string& sweep_dir, const ReportOptions& options);

}  // namespace polywall::report
