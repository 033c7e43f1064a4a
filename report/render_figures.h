// The report's pictures that come from the renderer: Fig. 6 strips, trajectory overlays and the
// side-by-side video of one scenario, written under DIR/assets/ and added to its section.
#pragma once

#include <functional>
#include <string>

#include "render/render.h"
#include "report/html_assets.h"
#include "report/html_page.h"

namespace polywall::report {

struct VideoPlan {
  bool enabled = true;
  int every_steps = 10;  // one video frame per this many steps (a multiple of the runs' save_every)
  int fps = 30;
  std::function<void(long long, long long)> progress;  // (frames done, frames total), may be empty
};

// Fills section.strips, .overlays and .video_href from `renderer`; adds the seconds spent rendering,
// encoding and writing to `times`. Throws RenderError (the renderer or ffmpeg failed) or another Error (the
// disk); the caller decides what a failure means.
void add_rendered_figures(render::Renderer& renderer, ScenarioSection& section, AssetStore& store,
                          const std::string& stem, const VideoPlan& video, PhaseTimes& times);

}  // namespace polywall::report
