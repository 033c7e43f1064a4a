// The report's robustness section for one sweep: its name and description, the generated sentence per
// pair of compared studies, a headline table, and per study heat maps (two axes) or line plots (one).
#pragma once

#include <string>

#include "report/html_assets.h"
#include "report/html_page.h"
#include "report/phase_times.h"
#include "report/sweep_data.h"

namespace polywall::report {

// Draws the section's figures into `store` (as <sweep>-<study>-heatmap-<metric>.png and .svg, or
// -line-<metric> for one-axis studies) and returns the section; `id` is its HTML anchor.
RawSection sweep_section(const SweepData& sweep, AssetStore& store, const std::string& id, PhaseTimes& times);

// The headline table: one row per study (plain HTML, every text from the files escaped).
std::string sweep_headline_table(const SweepData& sweep);

}  // namespace polywall::report
