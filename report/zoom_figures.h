// The report's snapshot grid and zoom panels (issue 25): one camera for every method, so a reader compares
// across a row, and panels framed on the obstacles, where the methods differ.
#pragma once

#include <string>

#include "render/render.h"
#include "report/html_assets.h"
#include "report/html_page.h"

namespace polywall::report {

// Fills section.grid (the snapshots, one row per step, one column per run, then each run's zoom) and,
// when the scenario has obstacles, section.overlay_zoom (each run's paths zoomed, then every run's
// tracked paths in one panel). Adds the seconds spent to `times`. Throws as add_rendered_figures does.
void add_grid_and_zooms(render::Renderer& renderer, const render::Scene& scene, ScenarioSection& section,
                        AssetStore& store, const std::string& stem, PhaseTimes& times);

}  // namespace polywall::report
